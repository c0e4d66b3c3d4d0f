// The animation system's overlay structure and its entry gate (animsys/core/routines.h,
// docs/overlays.md): the estimates, the tree as installed, a routine reloaded after its segment
// was overlaid, a routine refused whose code was stored over (R-O3, R-M1).
#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "animsys/picture/upic_ops.h"
#include "emulator/core/hex_text.h"
#include "tests/support/animsys_area.h"

#include <gtest/gtest.h>

namespace anim {
namespace {

using test::Area;

std::uint32_t bytes_of(const emu::OverlayStructure& s, std::string_view name) {
    if (s.root.name == name) {
        return s.root.bytes();
    }
    for (const emu::OverlaySegmentSpec& seg : s.segments) {
        if (seg.name == name) {
            return seg.bytes();
        }
    }
    return 0;
}

// R-M1: the resident control program 20K-30K; the whole program under 100K.
TEST(Routines, RM1TheEstimatesGiveARootOf20To30KAndAProgramUnder100K) {
    const emu::OverlayStructure s = overlay_structure();
    // 1,320 lines at 12 bytes and 36 routines at 160: 15,840 + 5,760.
    EXPECT_EQ(bytes_of(s, "ANIMROOT"), 21'600U);
    // LOAD: 820 lines, 24 routines (9,840 + 3,840), and 232 bytes of data areas.
    EXPECT_EQ(bytes_of(s, "LOAD"), 13'912U);
    EXPECT_EQ(bytes_of(s, "SEQ"), 16'080U); // 980 lines, 27 routines
    EXPECT_EQ(bytes_of(s, "PLAY"), 6'960U); // 420 lines, 12 routines
    // SCENE: 398 lines, 12 routines (4,776 + 1,920), below PLAY, so that SEQ > PLAY stays the
    // longest path and the link-edited overlay area is unchanged (docs/overlays.md).
    EXPECT_EQ(bytes_of(s, "SCENE"), 6'696U);
    std::uint32_t total = s.root.bytes();
    int routines = 0;
    for (const SegmentEstimate& e : segment_estimates()) {
        routines += e.routines;
    }
    for (const emu::OverlaySegmentSpec& seg : s.segments) {
        total += seg.bytes();
    }
    EXPECT_EQ(total, 81'608U);
    EXPECT_EQ(routines, 138);
    EXPECT_EQ(s.longest_path(), "SEQ > PLAY");
    EXPECT_EQ(s.longest_path_bytes(), 23'040U);
    EXPECT_LE(s.longest_path_bytes(), overlay_area_bytes);
}

TEST(Routines, RO3EveryGroupIsInstalledUnderItsOwnName) {
    Area t;
    emu::OverlaySupervisor& o = t.installation.machine->overlays();
    ASSERT_EQ(o.groups().size(), group_count);
    for (std::size_t g = 0; g < group_count; ++g) {
        EXPECT_EQ(o.group_name(static_cast<emu::GroupId>(g)), group_name(static_cast<Group>(g)));
    }
    EXPECT_EQ(o.place(o.group_segment(static_cast<emu::GroupId>(Group::pose))).name, "SEQ");
    EXPECT_EQ(o.place(o.group_segment(static_cast<emu::GroupId>(Group::display))).name, "PLAY");
}

// R-O3: a routine whose segment was overlaid is read in again when it is called, and counted.
TEST(Routines, RO3ARoutineOfAnOverlaidSegmentIsReadInAgain) {
    Area t;
    emu::OverlaySupervisor& o = t.installation.machine->overlays();
    const emu::SegmentId seq = *o.find("SEQ");
    UpicArray u = UpicArray::create(t.area, "BAR", "BAR", 4, 2);
    u.add_hinge({.x = 0.0, .y = 0.0, .intensity = 0});
    u.add_point({.x = 1.0, .y = 0.0, .intensity = 1});
    upic_ops::translate(u, 1.0, 0.0);
    EXPECT_EQ(o.stats(seq).loads, 1U);
    EXPECT_TRUE(o.resident(seq));
    o.enter(*o.find("LOAD")); // at the overlay area's origin, as SEQ
    EXPECT_FALSE(o.resident(seq));
    upic_ops::translate(u, 1.0, 0.0);
    EXPECT_EQ(o.stats(seq).loads, 2U);
    EXPECT_EQ(u.point(u.first_flesh_row()).x, 3.0); // translated twice, by 1 each time
}

// R-O3: a routine cannot run from code that is not its segment's: the next call finds it.
TEST(Routines, RO3ARoutineWhoseCodeWasStoredOverIsRefused) {
    Area t;
    emu::OverlaySupervisor& o = t.installation.machine->overlays();
    UpicArray u = UpicArray::create(t.area, "BAR", "BAR", 4, 2);
    u.add_hinge({.x = 0.0, .y = 0.0, .intensity = 0});
    upic_ops::translate(u, 1.0, 0.0);
    const emu::SegmentPlace seq = o.place(*o.find("SEQ"));
    const std::vector<std::uint8_t>& image = o.image(*o.find("SEQ")).bytes;
    t.core().store_u32(seq.origin + 4'000, 0x47F0'0000); // a stray store: BC 15,0
    std::uint32_t first = 4'000; // the first of the four bytes that differs from the image
    while (t.core().load_u8(seq.origin + first) == image[first]) {
        ++first;
    }
    try {
        upic_ops::translate(u, 1.0, 0.0);
        FAIL() << "translate ran from overwritten code";
    } catch (const emu::OverlayError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "overlay segment SEQ: its code in core differs from its image at X'" +
                      emu::hex(seq.origin + first, 6) + "' (offset " + std::to_string(first) +
                      "): something was stored over it since it was loaded");
    }
}

} // namespace
} // namespace anim
