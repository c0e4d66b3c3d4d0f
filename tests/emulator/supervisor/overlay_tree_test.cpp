// The overlay tree (emulator/supervisor/overlay_structure.h, overlay_supervisor.h): a root in
// the resident region, segments placed as the linkage editor places them, a path loaded on
// entry, every entry verified, calls charged and gated (R-O3, R-M1).
#include "emulator/core/error.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

OverlaySegmentSpec seg(std::string name, std::string parent, std::uint32_t code_bytes) {
    return OverlaySegmentSpec{.name = std::move(name),
                              .parent = std::move(parent),
                              .code_bytes = code_bytes,
                              .data_bytes = 0,
                              .holds = ""};
}

// ROOT; A and B the root's sons; A1 and A2 A's sons. Sizes in bytes of code (no data).
OverlayStructure tree() {
    OverlayStructure s;
    s.program = "TEST";
    s.root = seg("ROOT", "", 800);
    s.segments = {seg("A", "", 400), seg("A1", "A", 240), seg("A2", "A", 160), seg("B", "", 320)};
    s.groups = {
        {"MAIN", "ROOT"}, {"AWORK", "A"}, {"A1WORK", "A1"}, {"A2WORK", "A2"}, {"BWORK", "B"}};
    return s;
}

InstallationConfig with(OverlayStructure s, std::uint32_t overlay_bytes) {
    InstallationConfig c;
    c.overlay_structure = std::move(s);
    c.overlay_bytes = overlay_bytes;
    return c;
}

SegmentId id(OverlaySupervisor& o, std::string_view name) {
    return *o.find(name);
}

TEST(OverlayTree, RO3TheLongestPathSizesTheAreaAndATreeThatDoesNotFitIsRefused) {
    EXPECT_EQ(tree().longest_path_bytes(), 640U);
    EXPECT_EQ(tree().longest_path(), "A > A1");
    try {
        test::TestInstallation t{with(tree(), 1'024 - 8)};
        (void)t;
        FAIL() << "a 1,016-byte area was accepted";
    } catch (const ConfigError& e) {
        // 1,016 holds the path; what is refused is the area below the minimum of 1,024.
        EXPECT_NE(std::string(e.what()).find("core budget"), std::string::npos) << e.what();
    }
    OverlayStructure big = tree();
    big.segments[1].code_bytes = 1'000; // A > A1 is now 1,400 bytes
    try {
        test::TestInstallation t{with(big, 1'024)};
        FAIL() << "a tree longer than the area was accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "installation:\noverlay structure TEST: the path A > A1 needs 1400 bytes; the "
                  "overlay area has 1024");
    }
}

TEST(OverlayTree, BadStructuresAreRefusedNamingTheSegment) {
    OverlayStructure s = tree();
    s.segments[1].parent = "A9";
    s.groups.push_back({"LOST", "NOWHERE"});
    const std::vector<std::string> p = s.problems(4'096, 4'096);
    ASSERT_EQ(p.size(), 2U);
    EXPECT_EQ(p[0], "overlay structure TEST: segment A1: its father A9 is not declared before it");
    EXPECT_EQ(p[1], "overlay structure TEST: routine group LOST: segment NOWHERE is not declared");
}

TEST(OverlayTree, RO3SonsStackOnTheirFatherAndBrothersOverlayWhenTheAreaIsTight) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    const std::uint32_t origin = o.overlay_origin();
    EXPECT_EQ(o.place(id(o, "A")).origin, origin);
    EXPECT_EQ(o.place(id(o, "A1")).origin, origin + 400);
    // A2 would fit after A1 (at 640, ending at 800 of 1,024): it overlays nothing there.
    EXPECT_EQ(o.place(id(o, "A2")).origin, origin + 640);
    // B fits after A2 (800 + 320 > 1,024) nowhere apart: at its father's end, the origin.
    EXPECT_EQ(o.place(id(o, "B")).origin, origin);
    // The root is in the resident region.
    EXPECT_LT(o.place(id(o, "ROOT")).origin, origin);
    EXPECT_TRUE(o.place(id(o, "ROOT")).root);
}

TEST(OverlayTree, RO3EnteringASonLoadsItsPathAndABrotherEvictsIt) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    o.enter(id(o, "A1"));
    EXPECT_TRUE(o.resident(id(o, "ROOT")));
    EXPECT_TRUE(o.resident(id(o, "A")));
    EXPECT_TRUE(o.resident(id(o, "A1")));
    EXPECT_EQ(o.total_loads(), 3U);
    o.enter(id(o, "A2")); // apart from A1: only A2 is read
    EXPECT_TRUE(o.resident(id(o, "A1")));
    EXPECT_EQ(o.total_loads(), 4U);
    o.enter(id(o, "B")); // over A's first 320 bytes: A stops being resident, A1 and A2 do not
    EXPECT_FALSE(o.resident(id(o, "A")));
    EXPECT_TRUE(o.resident(id(o, "A1")));
    EXPECT_TRUE(o.resident(id(o, "A2")));
    o.enter(id(o, "A1")); // its path needs A again (B overlaid); A1's own bytes are intact
    EXPECT_EQ(o.stats(id(o, "A")).loads, 2U);
    EXPECT_EQ(o.stats(id(o, "A1")).loads, 1U);
    EXPECT_EQ(o.stats(id(o, "ROOT")).loads, 1U);
    EXPECT_FALSE(o.resident(id(o, "B")));
    // The area's high-water mark: A > A2 ends at 800.
    EXPECT_EQ(o.overlay_high_water(), 800U);
}

TEST(OverlayTree, RO3CodeStoredOverIsDetectedOnTheNextEntry) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    o.enter(id(o, "A"));
    const std::uint32_t at = o.place(id(o, "A")).origin + 100;
    t.machine->storage().store_u8(at, static_cast<std::uint8_t>(~t.machine->storage().load_u8(at)));
    try {
        o.enter(id(o, "A"));
        FAIL() << "the overwritten code was entered";
    } catch (const OverlayError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "overlay segment A: its code in core differs from its image at X'006064' "
                  "(offset 100): something was stored over it since it was loaded");
    }
}

TEST(OverlayTree, DataAreasAfterTheCodeMayBeWrittenFreely) {
    OverlayStructure s = tree();
    s.segments[0].data_bytes = 80; // A's card buffer, say
    test::TestInstallation t{with(s, 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    o.enter(id(o, "A"));
    const SegmentPlace a = o.place(id(o, "A"));
    EXPECT_EQ(a.code_bytes, 400U);
    EXPECT_EQ(a.data_bytes, 80U);
    t.machine->storage().fill(a.origin + a.code_bytes, 80, 0x40);
    EXPECT_EQ(o.enter(id(o, "A")), 0U); // still resident, its code intact
}

TEST(OverlayTree, RO3ACallLoadsItsSegmentAndChargesTheLinkage) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    Supervisor& s = t.machine->supervisor();
    const Model44CostModel& model = t.machine->cost_model();
    {
        RoutineCall main(o, *o.find_group("MAIN"), "main");
        const std::uint64_t loads = o.total_loads();
        {
            RoutineCall work(o, *o.find_group("A1WORK"), "a1work");
            EXPECT_TRUE(o.resident(id(o, "A1")));
            EXPECT_EQ(o.total_loads() - loads, 2U); // A, then A1
        }
        const Ticks again = s.cpu().total_ns();
        {
            RoutineCall work(o, *o.find_group("AWORK"), "awork"); // A is resident: no load
        }
        // A call from the root to a resident segment still goes through the supervisor.
        EXPECT_EQ(s.cpu().total_ns() - again,
                  model.cost_of(call_linkage_profile()) + model.cost_of(segment_entry_profile()));
    }
    // An upward call, from A1 to the root, is a direct branch: the linkage only.
    RoutineCall work(o, *o.find_group("A1WORK"), "a1work");
    const Ticks before = s.cpu().total_ns();
    { RoutineCall up(o, *o.find_group("MAIN"), "main"); }
    EXPECT_EQ(s.cpu().total_ns() - before, model.cost_of(call_linkage_profile()));
}

TEST(OverlayTree, RO3ACallAcrossTheTreeIsRefusedAsAnExclusiveCall) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    RoutineCall a1(o, *o.find_group("A1WORK"), "a1work");
    try {
        RoutineCall b(o, *o.find_group("BWORK"), "bwork");
        FAIL() << "an exclusive call was made";
    } catch (const OverlayError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "exclusive call: bwork (segment B) called from a1work (segment A1), which is "
                  "not on its path and could be overlaid by it");
    }
    EXPECT_TRUE(o.resident(id(o, "A1"))); // nothing was loaded
}

TEST(OverlayTree,
     RO3TheGroupsCpuIsItsRoutinesOwnAndTheCheckingModeNamesARoutineThatChargesNothing) {
    // An area where every segment sits apart, each read in first, so that no call loads one.
    test::TestInstallation t{with(tree(), 2'048)};
    OverlaySupervisor& o = t.machine->overlays();
    Supervisor& s = t.machine->supervisor();
    const Model44CostModel& model = t.machine->cost_model();
    o.enter(id(o, "A"));
    o.enter(id(o, "B"));
    ASSERT_TRUE(o.resident(id(o, "A")));
    o.set_charge_check(true);
    {
        RoutineCall main(o, *o.find_group("MAIN"), "main");
        s.charge(Op::AR, 10);
        {
            RoutineCall work(o, *o.find_group("AWORK"), "awork");
            s.charge(Op::AR, 4);
        }
        { RoutineCall idle(o, *o.find_group("BWORK"), "idle"); }
    }
    EXPECT_EQ(o.group_stats(*o.find_group("AWORK")).cpu_ns, 4 * model.time_of(Op::AR));
    EXPECT_EQ(o.group_stats(*o.find_group("AWORK")).calls, 1U);
    // MAIN's own: its ten ARs, and its two calls' linkage and entries (charged before the
    // callee's count starts).
    EXPECT_EQ(o.group_stats(*o.find_group("MAIN")).cpu_ns,
              10 * model.time_of(Op::AR) + 2 * (model.cost_of(call_linkage_profile()) +
                                                model.cost_of(segment_entry_profile())));
    ASSERT_EQ(o.uncharged_returns().size(), 1U);
    EXPECT_EQ(o.uncharged_returns()[0].function, "idle");
    EXPECT_EQ(o.uncharged_returns()[0].count, 1U);
}

TEST(OverlayTree, ARoutineOfAMachineWithoutAStructureIsRefused) {
    test::TestInstallation t;
    try {
        RoutineCall r(t.machine->overlays(), GroupId{0}, "lonely");
        FAIL() << "a routine ran with no structure installed";
    } catch (const OverlayError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "lonely: routine group 0 is not declared (no overlay structure is installed)");
    }
}

TEST(OverlayTree, TheTreeAndWhatIsResidentSurviveASnapshot) {
    test::TestInstallation t{with(tree(), 1'024)};
    OverlaySupervisor& o = t.machine->overlays();
    o.enter(id(o, "A1"));
    StateArchive saved = StateArchive::for_save();
    o.serialize(saved);
    test::TestInstallation u{with(tree(), 1'024)};
    StateArchive loading = StateArchive::for_load(saved.bytes());
    u.machine->overlays().serialize(loading);
    OverlaySupervisor& p = u.machine->overlays();
    EXPECT_TRUE(p.resident(id(p, "A1")));
    EXPECT_FALSE(p.resident(id(p, "B")));
    EXPECT_EQ(p.place(id(p, "A2")).origin, o.place(id(o, "A2")).origin);
    EXPECT_EQ(p.stats(id(p, "A")).loads, 1U);
}

} // namespace
} // namespace emu
