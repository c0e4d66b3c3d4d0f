// Tests for the REAL*4 Liang-Barsky cut (emulator/hfp/short_clip.h): known cuts whose images
// are worked out by hand, the refusals, and the rule that an endpoint inside keeps its image.
#include "emulator/cpu/cost_model.h"
#include "emulator/hfp/short_clip.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

struct Rig {
    Model44CostModel model{RegisterOption::high_speed};
    CpuAccount account{model};
    Fpu fpu{account};
};

ShortPoint pt(double x, double y) {
    return ShortPoint{Real4::constant(x), Real4::constant(y)};
}

const ShortRect square = ShortRect::constant(-6.0, -4.5, 6.0, 4.5);

TEST(ShortClip, ASegmentAcrossTheRightEdgeIsCutAtIt) {
    Rig rig;
    // (0, 0) to (8, 2): t1 = (6 - 0) / 8 = 0.75 exactly; the end 0.75 * (8, 2) = (6, 1.5).
    ShortPoint a = pt(0.0, 0.0), b = pt(8.0, 2.0);
    ASSERT_TRUE(short_clip_segment(rig.fpu, square, a, b));
    EXPECT_EQ(a, pt(0.0, 0.0));             // t0 = 0: not recomputed
    EXPECT_EQ(b.x.to_bits(), 0x4160'0000U); // 6
    EXPECT_EQ(b.y.to_bits(), 0x4118'0000U); // 1.5
}

TEST(ShortClip, TheCutTruncatesAsTheUnitDoes) {
    Rig rig;
    // (0, 0) to (9, 1): t1 = 6 / 9 = .AAAAAA (hex) truncated, X'40AAAAAA'; X = t1 * 9 =
    // 5.FFFFFA (hex), the product's seventh digit dropped: X'415FFFFF', not 6. Y = t1 * 1.
    ShortPoint a = pt(0.0, 0.0), b = pt(9.0, 1.0);
    ASSERT_TRUE(short_clip_segment(rig.fpu, square, a, b));
    EXPECT_EQ(b.x.to_bits(), 0x415F'FFFFU);
    EXPECT_EQ(b.y.to_bits(), 0x40AA'AAAAU);
}

TEST(ShortClip, AnEndpointInsideKeepsItsImage) {
    Rig rig;
    // (0.1, 0.3) to (7, 0.3): the start is inside and is not recomputed as X0 + 0 * DX.
    ShortPoint a = pt(0.1, 0.3), b = pt(7.0, 0.3);
    const ShortPoint start = a;
    ASSERT_TRUE(short_clip_segment(rig.fpu, square, a, b));
    EXPECT_EQ(a, start);
    EXPECT_EQ(b.y, start.y); // DY = 0: Y + T * 0 is Y
}

TEST(ShortClip, OutsideSegmentsAreDropped) {
    Rig rig;
    ShortPoint a = pt(7.0, 0.0), b = pt(8.0, 1.0); // both right of the edge
    EXPECT_FALSE(short_clip_segment(rig.fpu, square, a, b));
    ShortPoint c = pt(-7.0, 5.0), d = pt(7.0, 5.0); // parallel to the top, above it
    EXPECT_FALSE(short_clip_segment(rig.fpu, square, c, d));
    ShortPoint e = pt(-8.0, 3.0), f = pt(-3.0, 8.0); // past the top left corner
    EXPECT_FALSE(short_clip_segment(rig.fpu, square, e, f));
}

TEST(ShortClip, InsideTestsTheFourEdgesWithCe) {
    Rig rig;
    EXPECT_TRUE(short_inside(rig.fpu, square, pt(6.0, -4.5))); // on the edges
    EXPECT_EQ(rig.account.count(Op::CE), 4U);
    EXPECT_FALSE(short_inside(rig.fpu, square, pt(-6.5, 0.0))); // the first test ends it
    EXPECT_EQ(rig.account.count(Op::CE), 5U);
    EXPECT_EQ(rig.account.count(Op::BC_taken), 1U);
    EXPECT_EQ(rig.account.count(Op::BC_not_taken), 4U);
}

} // namespace
} // namespace emu
