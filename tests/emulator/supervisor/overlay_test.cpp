// The overlay supervisor: segments read into the overlay area on entry, through a real channel
// program with the system device's timing (docs/requirements.md R-O3, R-M1).
#include "emulator/core/error.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

TEST(Overlay, RO3SegmentIsReadIntoTheOverlayAreaOnFirstEntry) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    OverlaySupervisor& o = m.overlays();
    const SegmentId upic = o.declare("UPICOPS", 800); // ten cards
    const Ticks took = o.enter(upic);
    // Ten 60 ms card cycles, command-chained.
    EXPECT_EQ(took, 600 * ns_per_ms + 117'250); // and the supervisor's instructions
    const SegmentImage image = make_segment_image("UPICOPS", 800);
    const auto core = m.storage().view(o.overlay_origin(), 800);
    EXPECT_TRUE(std::equal(core.begin(), core.end(), image.bytes.begin()));
    EXPECT_EQ(o.stats(upic).loads, 1u);
    EXPECT_EQ(o.stats(upic).load_ns, took);
    EXPECT_EQ(m.reader().cards_read(), 10u);
}

TEST(Overlay, EnteringTheSegmentInCoreCostsNoLoad) {
    test::TestInstallation t;
    OverlaySupervisor& o = t.machine->overlays();
    const SegmentId seg = o.declare("SEQOPS", 160);
    o.enter(seg);
    EXPECT_EQ(o.enter(seg), 0u);
    EXPECT_EQ(o.stats(seg).entries, 2u);
    EXPECT_EQ(o.stats(seg).loads, 1u);
}

TEST(Overlay, AnotherSegmentOverlaysTheFirst) {
    test::TestInstallation t;
    OverlaySupervisor& o = t.machine->overlays();
    const SegmentId a = o.declare("SEGA", 160);
    const SegmentId b = o.declare("SEGB", 240);
    o.enter(a);
    o.enter(b);
    EXPECT_EQ(o.in_core(), b);
    o.enter(a);
    EXPECT_EQ(o.stats(a).loads, 2u);
    EXPECT_EQ(o.stats(b).loads, 1u);
    EXPECT_EQ(o.total_loads(), 3u);
    EXPECT_EQ(o.total_load_ns(), o.stats(a).load_ns + o.stats(b).load_ns);
}

TEST(Overlay, LoadTimeGrowsByOneCardCycle) {
    test::TestInstallation t;
    OverlaySupervisor& o = t.machine->overlays();
    const Ticks one = o.enter(o.declare("ONE", 80));
    const Ticks two = o.enter(o.declare("TWO", 81));
    EXPECT_EQ(two - one, 60 * ns_per_ms + 2'000); // a card cycle and one more CCW chained
}

TEST(Overlay, SegmentLargerThanTheAreaIsRefused) {
    test::TestInstallation t;
    EXPECT_THROW(t.machine->overlays().declare("BIG", 20'000), ConfigError);
}

TEST(Overlay, DuplicateAndBadNamesAreRefused) {
    test::TestInstallation t;
    OverlaySupervisor& o = t.machine->overlays();
    o.declare("SEG", 100);
    EXPECT_THROW(o.declare("SEG", 100), ConfigError);
    EXPECT_THROW(o.declare("NINECHARS", 100), ConfigError);
    EXPECT_THROW(o.declare("", 100), ConfigError);
}

TEST(Overlay, LoadIsRefusedWhileTheHopperHoldsCards) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.reader().load_cards(dev::parse_deck("DATA CARD", "test"));
    const SegmentId seg = m.overlays().declare("SEG", 100);
    try {
        m.overlays().enter(seg);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("hopper"), std::string::npos);
    }
    EXPECT_EQ(m.reader().cards_in_hopper(), 1u); // the data card is still there
}

} // namespace
} // namespace emu
