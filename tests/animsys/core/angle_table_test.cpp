// Tests of the angle table in core (docs/layouts.md section 4; thesis fig 3.11, l. 2645-2829):
// the header and rows byte for byte, RKIND from the reserved words, hinge states, growth by copy
// when a key frame widens every row (R-U4), the library form and its checks.
#include "animsys/core/angle_table.h"
#include "tests/support/animsys_area.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::Bytes;
using test::error_of;

// R-A1: names in column 1, one value per key frame, the hinge state.
TEST(AngleTable, RA1HeaderAndRowsAreByteExact) {
    Area t;
    AngleTable walk = AngleTable::create(t.area, "WALK", 3, 2);
    EXPECT_EQ(walk.add_row("LEG"), 1);
    EXPECT_EQ(walk.add_row("ARM", true), 2);
    EXPECT_EQ(walk.add_key_frame(), 1);
    EXPECT_EQ(walk.add_key_frame(), 2);
    walk.set_value(1, 1, 30.0);
    walk.set_value(1, 2, -30.0);
    walk.set_value(2, 1, 45.0);
    const std::uint32_t base = t.area.address(walk.handle());
    EXPECT_EQ(t.bytes(base, 8), (Bytes{0, 3, 0, 2, 0, 2, 0, 2})); // NA 3, NU 2, NKA 2, NKU 2
    EXPECT_EQ(t.bytes(base + 8, 16), (Bytes{0xD3, 0xC5, 0xC7, 0x40, 0x40, 0x40, 0x00, 0x00, 0x42,
                                            0x1E, 0x00, 0x00, 0xC2, 0x1E, 0x00, 0x00}));
    EXPECT_EQ(t.bytes(base + 24, 16), (Bytes{0xC1, 0xD9, 0xD4, 0x40, 0x40, 0x40, 0x80, 0x00, 0x42,
                                             0x2D, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}));
    EXPECT_EQ(t.bytes(base + 40, 16), Bytes(16, 0));                          // row 3 unused
    EXPECT_EQ(t.core().load_u16(t.area.block_origin(walk.handle()) + 6), 16); // WIDTH 8 + 4 NKA
    EXPECT_EQ(walk.value(1, 2), -30.0);
    EXPECT_TRUE(walk.free_hinges(2));
    EXPECT_FALSE(walk.free_hinges(1));
    EXPECT_EQ(walk.find("ARM"), 2);
    EXPECT_EQ(walk.find("HEAD"), 0);
}

// R-A2: XAXIS, YAXIS, ROTATE, SCALE are reserved; RKIND is set from the name.
TEST(AngleTable, RA2ReservedWordsSetTheRowKind) {
    Area t;
    AngleTable ball = AngleTable::create(t.area, "BOUNCE", 5, 2);
    (void)ball.add_key_frame();
    EXPECT_EQ(ball.add_row("XAXIS"), 1);
    EXPECT_EQ(ball.add_row("YAXIS"), 2);
    EXPECT_EQ(ball.add_row("ROTATE"), 3);
    EXPECT_EQ(ball.add_row("SCALE"), 4);
    EXPECT_EQ(ball.add_row("BALL"), 5);
    (void)ball.add_key_frame();
    for (int r = 1; r <= 5; ++r) {
        EXPECT_EQ(t.core().load_u8(ball.row_address(r) + 7), r % 5); // 1, 2, 3, 4, then 0
    }
    EXPECT_EQ(ball.row_kind(4), AngleRowKind::scale);
    // A new row and a new key frame leave a SCALE row at 1.0 (no change), the others at 0.
    EXPECT_EQ(t.core().load_u32(ball.row_address(4) + 8), 0x4110'0000U);
    EXPECT_EQ(t.core().load_u32(ball.row_address(4) + 12), 0x4110'0000U);
    EXPECT_EQ(t.core().load_u32(ball.row_address(2) + 12), 0U);
    EXPECT_EQ(angle_row_kind("ROTATE"), AngleRowKind::rotate);
    EXPECT_EQ(angle_row_kind("LEG"), AngleRowKind::segment);
    // A reserved row has no hinge state.
    EXPECT_THROW(ball.set_free_hinges(1, true), ArrayError);
    EXPECT_EQ(t.core().load_u8(ball.row_address(1) + 6), 0);
}

// R-U4: a key frame past NKA copies the table; every row is re-laid at the new width.
TEST(AngleTable, RU4AKeyFramePastTheEstimateReLaysEveryRow) {
    Area t;
    AngleTable run = AngleTable::create(t.area, "RUN", 2, 1);
    const ArrayHandle before = run.handle();
    const std::uint32_t old_block = t.area.block_origin(run.handle());
    (void)run.add_row("THIGH");
    (void)run.add_row("YAXIS");
    (void)run.add_key_frame();
    run.set_value(1, 1, 10.0);
    run.set_value(2, 1, -1.0);
    EXPECT_EQ(run.add_key_frame(), 2); // NKA 1 -> 1 + max(0, 4) = 5
    EXPECT_EQ(run.handle(), before);
    EXPECT_NE(t.area.block_origin(run.handle()), old_block);
    EXPECT_EQ(run.key_frames_allowed(), 5);
    EXPECT_EQ(run.key_frames_used(), 2);
    EXPECT_EQ(run.row_width(), 28U);
    const std::uint32_t base = t.area.address(run.handle());
    EXPECT_EQ(t.bytes(base, 8), (Bytes{0, 2, 0, 2, 0, 5, 0, 2}));
    // Row 2 now begins at 8 + 28 = 36, not 8 + 12.
    EXPECT_EQ(t.bytes(base + 36, 16), (Bytes{0xE8, 0xC1, 0xE7, 0xC9, 0xE2, 0x40, 0x00, 0x02, 0xC1,
                                             0x10, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}));
    EXPECT_EQ(t.core().load_u32(base + 8 + 8), 0x41A0'0000U); // THIGH V(1) = 10.0
    EXPECT_EQ(t.core().load_u16(t.area.block_origin(run.handle()) + 6), 28);
    EXPECT_EQ(run.value(1, 1), 10.0);
    EXPECT_EQ(run.value(2, 1), -1.0);
    run.set_value(2, 2, 0.5);
    EXPECT_EQ(run.value(2, 2), 0.5);
    // More rows than NA: NA + max(NA / 2, 4).
    (void)run.add_row("SHIN");
    EXPECT_EQ(run.rows_allowed(), 6);
    EXPECT_EQ(run.value(1, 1), 10.0);
    EXPECT_EQ(run.name(3), "SHIN");
}

TEST(AngleTable, DuplicatedAndLongNamesAreRefusedAndCoreIsUnchanged) {
    Area t;
    AngleTable walk = AngleTable::create(t.area, "WALK", 2, 2);
    (void)walk.add_row("LEG");
    const Bytes before = t.bytes(t.area.address(walk.handle()), 8 + 2 * 16);
    EXPECT_EQ(error_of<ArrayError>([&] { (void)walk.add_row("LEG"); }),
              "angle table WALK: NAME LEG is already in row 1");
    EXPECT_EQ(error_of<ArrayError>([&] { (void)walk.add_row("LOWERARM"); }),
              "angle table WALK: NAME: NAME LOWERARM IS LONGER THAN 6 CHARACTERS");
    EXPECT_THROW((void)walk.add_row("SCALE", true), ArrayError);
    EXPECT_THROW(walk.set_value(1, 1, 1.0), ArrayError); // no key frame yet
    EXPECT_THROW(walk.set_value(1, 1, 1e80), ArrayError);
    EXPECT_EQ(t.bytes(t.area.address(walk.handle()), 8 + 2 * 16), before);
}

TEST(AngleTable, LibraryFormRoundTrips) {
    Area t;
    AngleTable walk = AngleTable::create(t.area, "WALK", 4, 3);
    (void)walk.add_row("LEG", true);
    (void)walk.add_row("SCALE");
    (void)walk.add_key_frame();
    (void)walk.add_key_frame();
    walk.set_value(1, 2, 12.5);
    walk.set_value(2, 1, 1.5);
    const Bytes item = walk.item_bytes();
    EXPECT_EQ(item.size(), 8U + 2U * 20U); // the header and NU rows of 8 + 4 NKA
    AngleTable copy = AngleTable::load(t.area, "WALK2", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.rows_allowed(), 4);
    EXPECT_EQ(copy.value(1, 2), 12.5);
    EXPECT_EQ(copy.value(2, 1), 1.5);
    EXPECT_EQ(t.area.flags(copy.handle()), flag_library_copy);
}

TEST(AngleTable, LoadRefusesBadItemsNamingRowAndField) {
    Area t;
    AngleTable walk = AngleTable::create(t.area, "WALK", 3, 2);
    (void)walk.add_row("LEG");
    (void)walk.add_row("XAXIS");
    (void)walk.add_key_frame();
    walk.set_value(1, 1, 5.0);
    const Bytes good = walk.item_bytes();
    const std::size_t blocks = t.area.blocks().size();
    const auto load_error = [&](Bytes item) {
        return error_of<emu::InputError>([&] { (void)AngleTable::load(t.area, "BAD", item); });
    };
    Bytes b = good;
    b[8 + 16 + 7] = 0; // XAXIS row with RKIND 0
    EXPECT_EQ(load_error(b), "angle table BAD: row 2, RKIND: 0 where NAME XAXIS says 1");
    b = good;
    b[8 + 6] = 0x40;
    EXPECT_EQ(load_error(b),
              "angle table BAD: row 1, STATE: 64 is neither X'00' (locked) nor X'80' (free)");
    b = good;
    b[8 + 16 + 6] = 0x80;
    EXPECT_EQ(load_error(b), "angle table BAD: row 2, STATE: 128 where a reserved row has 0");
    b = good;
    b[3] = 4; // NU 4 > NA 3
    EXPECT_EQ(load_error(b), "angle table BAD: header, NU: 4 rows used is more than NA 3");
    b = good;
    b.pop_back();
    EXPECT_EQ(load_error(b),
              "angle table BAD: header, NU: 2 rows of 16 bytes need 40 bytes; the item is 39");
    b = good;
    b[7] = 3; // NKU 3 > NKA 2
    EXPECT_EQ(load_error(b), "angle table BAD: header, NKU: 3 key frames used is more than NKA 2");
    b = good;
    std::copy_n(good.begin() + 8, 6, b.begin() + 24); // LEG twice
    b[24 + 7] = 0;
    EXPECT_EQ(load_error(b), "angle table BAD: row 2, NAME: LEG is in the table twice");
    b = good;
    b[8] = 0x5C; // '*LG'
    EXPECT_EQ(load_error(b), "angle table BAD: row 1, NAME: *EG is not a name");
    b = good;
    b[8 + 8] = 0x41;
    b[8 + 9] = 0x05; // unnormalised
    EXPECT_EQ(load_error(b),
              "angle table BAD: row 1, V(1): not a normalised short floating-point number");
    b = good;
    b[8 + 12] = 0x41; // V(2), past NKU
    EXPECT_EQ(load_error(b), "angle table BAD: row 1, V(2): past NKU 1 and not zero");
    EXPECT_EQ(t.area.blocks().size(), blocks); // nothing was allocated
}

} // namespace
} // namespace anim
