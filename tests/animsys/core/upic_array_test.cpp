// Tests of the UPIC array in core (docs/layouts.md section 2; thesis section 3, l. 2063-2107 and
// 2447-2490): the header halfwords and point rows byte for byte, short HFP rounded, halfword
// access of misaligned rows, growth by copying (R-U4) that keeps hinge rows, and R-S8.
#include "animsys/core/upic_array.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace anim {
namespace {

struct Area {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    emu::CoreStorage& core() { return installation.machine->storage(); }
    std::vector<std::uint8_t> bytes(std::uint32_t address, std::uint32_t length) {
        const auto view = core().view(address, length);
        return {view.begin(), view.end()};
    }
};

using Bytes = std::vector<std::uint8_t>;

TEST(UpicArray, RU2HeaderAndPointRowsAreByteExact) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "LEG", 5, 2);
    const std::uint32_t base = t.area.address(upic.handle());
    EXPECT_EQ(t.area.capacity(upic.handle()), 80U); // NA x 10, rounded to 8
    // NA 8 (1 + HA 2 + 5), NU 3 (header, pivot, one free hinge slot), HA 2, HU 1, zero.
    EXPECT_EQ(t.bytes(base, 10), (Bytes{0, 8, 0, 3, 0, 2, 0, 1, 0, 0}));
    EXPECT_EQ(t.bytes(base + 10, 10), Bytes(10, 0)); // the pivot (0, 0), invisible
    EXPECT_EQ(upic.add_hinge({.x = 1.0, .y = 0.5, .intensity = 1}), 3);
    EXPECT_EQ(upic.add_point({.x = -2.5, .y = 1.0, .intensity = 1}), 4);
    // Row 3 (offset 20) is on a fullword boundary, row 4 (offset 30) on a halfword one.
    EXPECT_EQ(t.bytes(base + 20, 10),
              (Bytes{0x41, 0x10, 0x00, 0x00, 0x40, 0x80, 0x00, 0x00, 0x00, 0x01}));
    EXPECT_EQ(t.bytes(base + 30, 10),
              (Bytes{0xC1, 0x28, 0x00, 0x00, 0x41, 0x10, 0x00, 0x00, 0x00, 0x01}));
    EXPECT_EQ((base + 30) % 4, 2U);
    EXPECT_EQ(t.bytes(base, 10), (Bytes{0, 8, 0, 4, 0, 2, 0, 2, 0, 0}));
    const UpicPoint p = upic.point(4);
    EXPECT_EQ(p.x, -2.5);
    EXPECT_EQ(p.y, 1.0);
    EXPECT_EQ(p.intensity, 1);
}

TEST(UpicArray, RU2CoordinatesAreRoundedAsTypedInputIs) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "", "DOT", 2, 1);
    const int row = upic.add_point({.x = 0.1, .y = -0.1, .intensity = 1}); // row 3, aligned
    const int row2 = upic.add_point({.x = 0.1, .y = 6.0, .intensity = 0}); // row 4, halfword
    EXPECT_EQ(t.core().load_u32(upic.row_address(row)), 0x4019'999AU);     // truncation: ...99
    EXPECT_EQ(t.core().load_u32(upic.row_address(row) + 4), 0xC019'999AU);
    EXPECT_EQ(t.core().load_u16(upic.row_address(row2)), 0x4019U);
    EXPECT_EQ(t.core().load_u16(upic.row_address(row2) + 2), 0x999AU);
    EXPECT_EQ(t.core().load_u16(upic.row_address(row2) + 4), 0x4160U);
    EXPECT_FLOAT_EQ(static_cast<float>(upic.point(row2).x), 0.1F);
    EXPECT_EQ(upic.point(row2).y, 6.0);
}

TEST(UpicArray, RU2PointCountsFollowTheLayoutsFormula) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "ARM", 10, 3);
    EXPECT_EQ(upic.point_count(), 1); // the pivot
    EXPECT_EQ(upic.points_allowed(), 14 - 1 - 2);
    (void)upic.add_hinge({.x = 1.0, .y = 1.0});
    (void)upic.add_point({.x = 2.0, .y = 2.0, .intensity = 1});
    EXPECT_EQ(upic.hinges_used(), 2);
    EXPECT_EQ(upic.flesh_count(), 1);
    EXPECT_EQ(upic.point_count(),
              upic.rows_used() - 1 - (upic.hinges_allowed() - upic.hinges_used()));
    EXPECT_EQ(upic.point_count(), 3);
    EXPECT_EQ(upic.first_flesh_row(), 5);
}

TEST(UpicArray, RU2FreeHingeSlotsAndBadIntensitiesAreRefused) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "HAND", 4, 3);
    EXPECT_THROW((void)upic.point(3), ArrayError); // a free hinge slot
    EXPECT_THROW((void)upic.point(1), ArrayError); // the header
    EXPECT_THROW((void)upic.add_point({.x = 0, .y = 0, .intensity = -1}), ArrayError);
    EXPECT_THROW((void)upic.add_hinge({.x = 0, .y = 0, .intensity = 2}), ArrayError);
    EXPECT_EQ(upic.rows_used(), 4);
    EXPECT_EQ(upic.hinges_used(), 1);
}

TEST(UpicArray, RU4GrowsByCopyingIntoALargerArray) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "LEG", 2, 1); // NA 4
    const ArrayHandle neighbour =
        t.area.allocate(ArrayKind::upic, {.a = "MAN1", .b = "FOOT"}, 40, 10);
    const std::uint32_t old_block = t.area.block_origin(upic.handle());
    upic.set_point(2, {.x = 0.25, .y = -0.25, .intensity = 1});
    EXPECT_EQ(upic.add_point({.x = 1.0, .y = 1.0, .intensity = 0}), 3);
    EXPECT_EQ(upic.add_point({.x = 2.0, .y = 1.0, .intensity = 1}), 4);
    EXPECT_EQ(t.area.block_origin(upic.handle()), old_block);
    const ArrayHandle h = upic.handle();
    EXPECT_EQ(upic.add_point({.x = 3.0, .y = 1.0, .intensity = 1}), 5);
    EXPECT_EQ(upic.handle(), h);
    EXPECT_NE(t.area.block_origin(h), old_block);
    EXPECT_EQ(upic.rows_allowed(), 4 + 10); // NA + max(NA / 2, 10)
    EXPECT_EQ(upic.rows_used(), 5);
    EXPECT_EQ(upic.point(2).x, 0.25);
    EXPECT_EQ(upic.point(3).x, 1.0);
    EXPECT_EQ(upic.point(4).x, 2.0);
    EXPECT_EQ(upic.point(5).x, 3.0);
    EXPECT_EQ(t.bytes(upic.row_address(6), 90), Bytes(90, 0));
    EXPECT_EQ(t.core().load_u8(old_block + 4), 0x00); // the old block is free
    EXPECT_TRUE(t.area.live(neighbour));
}

TEST(UpicArray, RU4AddingAHingePastTheEstimateKeepsEveryHingeAtItsRow) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "BODY", 3, 2); // NA 6, HA 2
    upic.set_point(2, {.x = 0.5, .y = 0.5, .intensity = 0});
    EXPECT_EQ(upic.add_hinge({.x = 1.5, .y = 0.0, .intensity = 1}), 3);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(upic.add_point({.x = 1.0 * i, .y = -1.0, .intensity = 1}), 4 + i);
    }
    const Bytes pivot = t.bytes(upic.row_address(2), 10);
    const Bytes hinge = t.bytes(upic.row_address(3), 10);
    const std::uint64_t halfword_moves =
        t.installation.machine->supervisor().cpu().count(emu::Op::LH);
    EXPECT_EQ(upic.add_hinge({.x = -1.5, .y = 0.0, .intensity = 0}), 4); // the slow case
    EXPECT_EQ(upic.hinges_allowed(), 6);
    EXPECT_EQ(upic.hinges_used(), 3);
    EXPECT_EQ(upic.rows_allowed(), 10);
    EXPECT_EQ(upic.rows_used(), 10);
    EXPECT_EQ(t.bytes(upic.row_address(2), 10), pivot);
    EXPECT_EQ(t.bytes(upic.row_address(3), 10), hinge);
    EXPECT_EQ(upic.point(4).x, -1.5);
    EXPECT_EQ(t.bytes(upic.row_address(5), 30), Bytes(30, 0)); // free hinge slots 5-7
    EXPECT_EQ(upic.first_flesh_row(), 8);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(upic.point(8 + i).x, 1.0 * i);
        EXPECT_EQ(upic.point(8 + i).y, -1.0);
    }
    EXPECT_EQ(t.bytes(t.area.address(upic.handle()), 10), (Bytes{0, 10, 0, 10, 0, 6, 0, 3, 0, 0}));
    // The flesh went from offset 30 to offset 70 (both 2 mod 4): halfword and then fullword
    // moves; the add is charged two LH, and the check of the header's counts four.
    EXPECT_EQ(t.installation.machine->supervisor().cpu().count(emu::Op::LH) - halfword_moves, 6U);
}

TEST(UpicArray, RS8DeletingAHingeIsRefused) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "ARM", 4, 3);
    (void)upic.add_hinge({.x = 1.0, .y = 2.0, .intensity = 1});
    const Bytes before = t.bytes(t.area.address(upic.handle()), 80);
    try {
        upic.delete_hinge(3);
        FAIL() << "a hinge was deleted";
    } catch (const HingeDeletionRefused& e) {
        EXPECT_STREQ(e.what(), "HINGES ARE NEVER DELETED");
    }
    EXPECT_THROW(upic.delete_hinge(2), HingeDeletionRefused);
    EXPECT_EQ(t.bytes(t.area.address(upic.handle()), 80), before);
    EXPECT_EQ(upic.hinges_used(), 2);
}

TEST(UpicArray, SurvivesCompactionThroughItsHandle) {
    Area t;
    const ArrayHandle first = t.area.allocate(ArrayKind::upic, {.a = "X", .b = "Y"}, 500, 10);
    UpicArray upic = UpicArray::create(t.area, "MAN1", "HEAD", 4, 1);
    (void)upic.add_point({.x = 4.0, .y = -4.5, .intensity = 1});
    t.area.free(first);
    t.area.compact();
    EXPECT_EQ(t.area.block_origin(upic.handle()), 0x10000U);
    EXPECT_EQ(upic.point(3).x, 4.0);
    EXPECT_EQ(upic.point(3).y, -4.5);
    UpicArray again(t.area, upic.handle());
    EXPECT_EQ(again.rows_used(), 3);
}

} // namespace
} // namespace anim
