// Tests of the UPIC operations (animsys/picture/upic_ops.h; thesis chapter 3 section A, R-U3,
// R-U5, R-U6, R-S8; FMT4; docs/layouts.md section 2) and the UpicArray primitives they rest on
// (insert_point, delete_point, copy, set_point rounding typed input): every byte read from core.
#include "animsys/picture/upic_ops.h"
#include "tests/support/animsys_area.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::Bytes;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A square outline: pivot (0, 0), one attachment hinge (2, 0), four flesh points.
UpicArray square(ArrayArea& area) {
    UpicArray u = UpicArray::create(area, "BOX", "SQUARE", 4, 2);
    u.add_hinge({.x = 2.0, .y = 0.0, .intensity = 0});
    u.add_point({.x = 1.0, .y = 1.0, .intensity = 0});
    u.add_point({.x = -1.0, .y = 1.0, .intensity = 1});
    u.add_point({.x = -1.0, .y = -1.0, .intensity = 1});
    u.add_point({.x = 1.0, .y = -1.0, .intensity = 1});
    return u;
}

// R-U5 (FMT4 button 5): the flesh rows below move up, the old last row is cleared, NU - 1.
TEST(PictureUpicOps, RU5DeleteFleshPointMovesRowsUp) {
    Area t;
    UpicArray u = square(t.area);
    const std::uint32_t base = t.area.address(u.handle());
    upic_ops::delete_flesh_point(u, 5);                                  // (-1, 1)
    EXPECT_EQ(t.bytes(base, 10), (Bytes{0, 7, 0, 6, 0, 2, 0, 2, 0, 0})); // NA 7, NU 6
    EXPECT_EQ(t.bytes(base + 40, 10), // row 5 is now (-1, -1), I 1
              (Bytes{0xC1, 0x10, 0, 0, 0xC1, 0x10, 0, 0, 0, 1}));
    EXPECT_EQ(t.bytes(base + 60, 10), Bytes(10, 0)); // the old row 7
    EXPECT_EQ(u.flesh_count(), 3);
}

// R-S8: a hinge is never deleted, and a row past NU is no flesh point; core unchanged.
TEST(PictureUpicOps, RS8DeletingAHingeIsRefused) {
    Area t;
    UpicArray u = square(t.area);
    const Bytes before = t.snapshot();
    EXPECT_THROW(upic_ops::delete_flesh_point(u, 3), HingeDeletionRefused);
    EXPECT_THROW(upic_ops::delete_flesh_point(u, 2), HingeDeletionRefused);
    EXPECT_THROW(upic_ops::delete_flesh_point(u, 8), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
}

// R-U1, R-U5 (FMT4 buttons 4 and 6): an inserted point with the beam on is a line (I 1), with
// it off a move (I 0); the flesh from that row moves down, the array grows when full (R-U4).
TEST(PictureUpicOps, RU5InsertPointBeamOnIsALineBeamOffAMove) {
    Area t;
    UpicArray u = square(t.area);
    EXPECT_EQ(upic_ops::insert_point(u, 5, 0.0, 2.0, true), 5);  // grows: NA 7 -> 17
    EXPECT_EQ(upic_ops::insert_point(u, 9, 5.0, 5.0, false), 9); // after the last
    EXPECT_EQ(u.rows_allowed(), 17);
    EXPECT_EQ(u.rows_used(), 9);
    const std::uint32_t base = t.area.address(u.handle());
    EXPECT_EQ(t.bytes(base + 40, 10), (Bytes{0, 0, 0, 0, 0x41, 0x20, 0, 0, 0, 1}));
    EXPECT_EQ(t.bytes(base + 50, 10), // (-1, 1) moved down to row 6
              (Bytes{0xC1, 0x10, 0, 0, 0x41, 0x10, 0, 0, 0, 1}));
    EXPECT_EQ(t.bytes(base + 80, 10), (Bytes{0x41, 0x50, 0, 0, 0x41, 0x50, 0, 0, 0, 0}));
    EXPECT_EQ(u.point(3).x, 2.0); // the hinge kept its row
    EXPECT_THROW(upic_ops::insert_point(u, 3, 0.0, 0.0, true), ArrayError); // a hinge row
}

// R-U5: move point (FMT4 button 8) keeps row and intensity; add hinge (button 12) takes row
// HU + 2; hinges visible / invisible (buttons 13, 14) set I of every hinge row.
TEST(PictureUpicOps, RU3RU5MovePointAddHingeAndHingeVisibility) {
    Area t;
    UpicArray u = square(t.area);
    upic_ops::move_point(u, 5, -1.5, 1.5);
    EXPECT_EQ(u.point(5).x, -1.5);
    EXPECT_EQ(u.point(5).intensity, 1);
    EXPECT_EQ(upic_ops::add_hinge(u, 0.0, 3.0), 4); // HA 2 -> 6, the flesh moves down 4 rows
    EXPECT_EQ(u.hinges_used(), 3);
    upic_ops::set_hinges_visible(u, true);
    const std::uint32_t base = t.area.address(u.handle());
    for (int row = 2; row <= 4; ++row) {
        EXPECT_EQ(t.core().load_u16(base + static_cast<std::uint32_t>(row - 1) * 10 + 8), 1)
            << "row " << row;
    }
    EXPECT_EQ(t.bytes(base + 40, 10), Bytes(10, 0)); // a free hinge slot stays zero
    upic_ops::set_hinges_visible(u, false);
    for (int row = 2; row <= 4; ++row) {
        EXPECT_EQ(u.point(row).intensity, 0) << "row " << row;
    }
}

// R-U3: the skeleton, pivot -> each attachment hinge; an end limb's one vector to its first
// flesh point; its angle.
TEST(PictureUpicOps, RU3SkeletonIsPivotToEachAttachmentHinge) {
    Area t;
    UpicArray u = square(t.area);
    upic_ops::add_hinge(u, 0.0, 2.0);
    const std::vector<std::pair<int, int>> expected{{2, 3}, {2, 4}};
    EXPECT_EQ(upic_ops::skeleton(u), expected);
    EXPECT_DOUBLE_EQ(upic_ops::skeleton_angle(u), 0.0);
    UpicArray hand = UpicArray::create(t.area, "BOX", "HAND", 2, 1);
    EXPECT_TRUE(upic_ops::skeleton(hand).empty());
    EXPECT_THROW(upic_ops::skeleton_reference(hand), ArrayError);
    hand.add_point({.x = 0.0, .y = -1.0, .intensity = 0});
    EXPECT_EQ(upic_ops::skeleton(hand), (std::vector<std::pair<int, int>>{{2, 3}}));
    // ATAN2(-1, 0) is the library's short -pi/2, X'C11921FB', and times 180/pi (X'42394BB8')
    // truncated it is -89.99997 (X'C259FFFE'), not -90: what a 360 FORTRAN program measured.
    EXPECT_EQ(upic_ops::skeleton_angle(hand), emu::Real4::from_bits(0xC259'FFFE).to_double());
}

// A skeleton of no length has no angle (ATAN2(0, 0) is refused by the library): ArrayError
// naming the UPIC and the rows, never a crash.
TEST(PictureUpicOps, RU3SkeletonOfNoLengthIsRefused) {
    Area t;
    UpicArray hand = UpicArray::create(t.area, "BOX", "HAND", 2, 1);
    hand.add_point({.x = 0.0, .y = 0.0, .intensity = 0}); // on the pivot
    try {
        (void)upic_ops::skeleton_angle(hand);
        FAIL() << "an angle of no vector";
    } catch (const ArrayError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "UPIC BOX.HAND: its skeleton, row 2 to row 3, has no length, so it has no angle");
    }
}

// R-U6: a rotation about (1, 0) translates the centre to the origin, rotates, translates back:
// every row in use turns, hinges included.
TEST(PictureUpicOps, RU6RotationAboutACentre) {
    Area t;
    UpicArray u = square(t.area);
    upic_ops::rotate(u, 90.0, 1.0, 0.0);
    const auto near = [&](int row, double x, double y) {
        EXPECT_NEAR(u.point(row).x, x, 1e-5) << row;
        EXPECT_NEAR(u.point(row).y, y, 1e-5) << row;
    };
    near(2, 1.0, -1.0); // the pivot (0, 0)
    near(3, 1.0, 1.0);  // the hinge (2, 0)
    near(4, 0.0, 0.0);  // (1, 1)
    near(6, 2.0, -2.0); // (-1, -1)
    EXPECT_NE(t.area.flags(u.handle()) & flag_modified, 0);
}

// ERRATA 1 (layouts.md section 0): input is rounded, results of arithmetic truncate. The 0.1 of
// a translation is card input, X'4019999A'; 0 + it is exact, but 1 + it is X'41119999' (the
// sum's seventh digit, A, is dropped; rounded it would be X'4111999A'). A typed 0.3 (move_point)
// is stored rounded, X'404CCCCD' (truncated it would be X'404CCCCC').
TEST(PictureUpicOps, RU5TranslationTruncatesTypedInputRounds) {
    Area t;
    UpicArray u = square(t.area);
    const std::uint32_t pivot = t.area.address(u.handle()) + 10;
    const std::uint32_t row4 = t.area.address(u.handle()) + 30; // (1, 1)
    upic_ops::translate(u, 0.1, 0.1);
    EXPECT_EQ(t.bytes(pivot, 8), (Bytes{0x40, 0x19, 0x99, 0x9A, 0x40, 0x19, 0x99, 0x9A}));
    EXPECT_EQ(t.bytes(row4, 8), (Bytes{0x41, 0x11, 0x99, 0x99, 0x41, 0x11, 0x99, 0x99}));
    upic_ops::move_point(u, 2, 0.3, 0.3);
    EXPECT_EQ(t.bytes(pivot, 8), (Bytes{0x40, 0x4C, 0xCC, 0xCD, 0x40, 0x4C, 0xCC, 0xCD}));
    EXPECT_NEAR(u.point(4).x, 1.1, 1e-6);
}

// R-U5: a scale about the centre; a factor not above 0 refused, core unchanged.
TEST(PictureUpicOps, RU5ScaleAboutACentre) {
    Area t;
    UpicArray u = square(t.area);
    upic_ops::scale(u, 2.0, 1.0, 1.0);
    EXPECT_EQ(u.point(4).x, 1.0); // (1, 1) is the centre
    EXPECT_EQ(u.point(6).x, -3.0);
    EXPECT_EQ(u.point(6).y, -3.0);
    const Bytes before = t.snapshot();
    EXPECT_THROW(upic_ops::scale(u, 0.0, 0.0, 0.0), ArrayError);
    EXPECT_THROW(upic_ops::scale(u, -1.0, 0.0, 0.0), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
}

// A coordinate beyond short floating point is refused before anything is stored.
TEST(PictureUpicOps, RU6OverflowIsRefusedAndCoreUnchanged) {
    Area t;
    UpicArray u = square(t.area);
    const Bytes before = t.snapshot();
    // A factor with no short image is refused as input.
    EXPECT_THROW(upic_ops::scale(u, 1e76, 0.0, 0.0), ArrayError);
    // A short factor whose products overflow: the exponent overflow of the ME on row 3, the
    // hinge (2, 0), refused naming the row; nothing stored.
    try {
        upic_ops::scale(u, 5e75, 0.0, 0.0);
        FAIL() << "an exponent overflow was stored";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "UPIC BOX.SQUARE: row 3: the new X or Y is beyond short"))
            << e.what();
        EXPECT_TRUE(has(e.what(), "exponent overflow")) << e.what();
    }
    EXPECT_EQ(t.snapshot(), before);
}

// R-S7's COPY: rows 1..NU under a new name, NA = NU, the move charged.
TEST(PictureUpicOps, RS7CopyHoldsRowsOneToNu) {
    Area t;
    UpicArray u = square(t.area);
    const emu::Ticks before = t.area.supervisor().cpu().total_ns();
    const UpicArray c = UpicArray::copy(t.area, u, {.a = "BOX2", .b = "SQUARE", .frame = 3});
    // The copy, its call from outside (linkage and entry) and its call of allocate.
    EXPECT_EQ(t.area.supervisor().cpu().total_ns() - before,
              267'750 + 2 * t.linkage_ns() + t.entry_ns());
    EXPECT_EQ(t.area.name(c.handle()), "BOX2.SQUARE(3)");
    EXPECT_EQ(c.rows_allowed(), c.rows_used());
    EXPECT_EQ(t.bytes(t.area.address(c.handle()) + 2, 68),
              t.bytes(t.area.address(u.handle()) + 2, 68));
}

} // namespace
} // namespace anim
