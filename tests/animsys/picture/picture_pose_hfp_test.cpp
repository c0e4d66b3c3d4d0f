// A pose computed step by step by hand (R-A1-R-A4 in REAL*4): the two-limb arm posed by a
// column, then every statement of pose.cpp's node maps and the point loop of geometry_cost.cpp
// done again here, one emulated instruction at a time on a unit of the test's own, and every
// coordinate the frame stored in core compared with the hand's, image for image. Also: what
// the truncation does to the joint, and how far the images are from the exact values.
#include "animsys/picture/pose.h"
#include "animsys/picture/spic_ops.h"
#include "emulator/cpu/cost_model.h"
#include "emulator/hfp/fortran_library.h"
#include "emulator/hfp/real4.h"
#include "tests/support/animsys_area.h"
#include "tests/support/arm_figure.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

namespace anim {
namespace {

using emu::Operand;
using emu::Real4;
using test::Area;
using test::build_arm;
using test::part;

// The hand's unit: a bare account, so nothing the hand does reaches the machine.
struct Hand {
    emu::Model44CostModel model{emu::RegisterOption::high_speed};
    emu::CpuAccount account{model};
    emu::Fpu fpu{account};
    emu::FortranLibrary library{fpu};
    const Real4 radian = Real4::constant(std::numbers::pi / 180.0);

    Real4 sum(Real4 a, Real4 b) { return fpu.store(fpu.add(fpu.load(a), b, Operand::storage)); }
    // A node's map: A = D = S*C, C = S*SIN, B = -C, about (U, V), placed at (E, F).
    struct Map {
        Real4 a, b, c, d, u, v, e, f;
    };
    Map node(Real4 turn, Real4 s, Real4 u, Real4 v, Real4 e, Real4 f) {
        const Real4 arg =
            fpu.store(fpu.multiply(fpu.load(turn), radian, Operand::storage)); // DEG * RADIAN
        const Real4 sine = fpu.store(library.sin(arg));
        const Real4 cosine = fpu.store(library.cos(arg));
        const Real4 sc = fpu.store(fpu.multiply(fpu.load(s), cosine, Operand::storage));
        const Real4 ss = fpu.store(fpu.multiply(fpu.load(s), sine, Operand::storage));
        return {sc, fpu.store(fpu.negate(ss)), ss, sc, u, v, e, f};
    }
    // The general point loop's statements for one row.
    std::pair<Real4, Real4> apply(const Map& m, Real4 x, Real4 y) {
        const Real4 dx = fpu.subtract(fpu.load(x), m.u, Operand::storage);
        const Real4 dy = fpu.subtract(fpu.load(y), m.v, Operand::storage);
        const Real4 ax = fpu.multiply(fpu.load(dx, Operand::fpr), m.a, Operand::storage);
        const Real4 by = fpu.multiply(fpu.load(dy, Operand::fpr), m.b, Operand::storage);
        const Real4 nx = fpu.add(fpu.add(ax, by), m.e, Operand::storage);
        const Real4 cx = fpu.multiply(dx, m.c, Operand::storage);
        const Real4 dy2 = fpu.multiply(dy, m.d, Operand::storage);
        const Real4 ny = fpu.add(fpu.add(cx, dy2), m.f, Operand::storage);
        return {fpu.store(nx), fpu.store(ny)};
    }
};

Real4 card(double v) {
    return Real4::from_card(v);
}

// R-A1-R-A4: shoulder 30, elbow (locked) 15 more, the whole picture moved 0.5 along x, turned
// 10 degrees and scaled by 1.5 (the reserved rows). Every stored image is the hand's.
TEST(PicturePoseHfp, RA1RA4PoseComputedStepByStepByHand) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    AngleTable table = AngleTable::create(t.area, "TURN", 5, 1);
    table.add_key_frame();
    table.set_value(table.add_row("UPARM"), 1, 30.0);
    table.set_value(table.add_row("LOARM"), 1, 15.0);
    table.set_value(table.add_row("XAXIS"), 1, 0.5);
    table.set_value(table.add_row("ROTATE"), 1, 10.0);
    table.set_value(table.add_row("SCALE"), 1, 1.5);
    const FrameResult f = compute_frame(t.area, arm, table, 1, "TURNS");
    ASSERT_EQ(f.picture.parts.size(), 2U);

    Hand h;
    // The reserved rows' totals over key frame 1: 0 + 0.5, 0 + 10, 1 * 1.5.
    const Real4 dx = h.sum(Real4::from_bits(0), card(0.5));
    const Real4 dy = Real4::from_bits(0);
    const Real4 dtheta = h.sum(Real4::from_bits(0), card(10.0));
    const Real4 s =
        h.fpu.store(h.fpu.multiply(h.fpu.load(Real4::constant(1.0)), card(1.5), Operand::storage));
    // UPARM, the principal node: Q = P + (DX, DY); PHI = 0 + 30; T = PHI + DTHETA.
    const Real4 one = card(1.0);
    const Real4 phi_up = h.sum(Real4::from_bits(0), card(30.0));
    const Hand::Map up = h.node(h.sum(phi_up, dtheta), s, one, one, h.sum(one, dx), h.sum(one, dy));
    // LOARM: its pivot on the elbow as UPARM's map places it; PHI = PHI(UPARM) + 15 (locked).
    const auto [qx, qy] = h.apply(up, card(3.0), one);
    const Real4 phi_lo = h.sum(phi_up, card(15.0));
    const Real4 zero = Real4::from_bits(0);
    const Hand::Map lo = h.node(h.sum(phi_lo, dtheta), s, zero, zero, qx, qy);

    const UpicArray fup(t.area, part(f, "UPARM").handle);
    const UpicArray flo(t.area, part(f, "LOARM").handle);
    const auto expect_row = [&](const UpicArray& got, int row, const Hand::Map& m, double x,
                                double y) {
        const auto [hx, hy] = h.apply(m, card(x), card(y));
        EXPECT_EQ(got.point_e(row).x.to_bits(), hx.to_bits()) << row;
        EXPECT_EQ(got.point_e(row).y.to_bits(), hy.to_bits()) << row;
    };
    expect_row(fup, 2, up, 1.0, 1.0);
    expect_row(fup, 3, up, 3.0, 1.0);
    expect_row(fup, 4, up, 1.0, 1.25);
    expect_row(fup, 5, up, 3.0, 1.25);
    expect_row(flo, 2, lo, 0.0, 0.0);
    expect_row(flo, 3, lo, 0.0, 0.125);
    expect_row(flo, 4, lo, 1.5, -0.125);

    // The joint is closed to the bit: LOARM's pivot is the elbow as UPARM's map put it.
    EXPECT_EQ(flo.point_e(2).x, fup.point_e(3).x);
    EXPECT_EQ(flo.point_e(2).y, fup.point_e(3).y);
    // The shoulder: (1.5, 1) exactly (0 * anything is a true zero; 1 + 0.5 is exact).
    EXPECT_EQ(fup.point_e(2).x.to_bits(), 0x4118'0000U);
    EXPECT_EQ(fup.point_e(2).y.to_bits(), 0x4110'0000U);
    // The elbow, 2 inches out at 40 degrees and scaled by 1.5, is (1.5 + 3 cos 40, 1 + 3 sin 40)
    // = (3.798133, 2.928363). Truncation at every step leaves the images a little under the
    // exact values: within 8 units of the sixth hex digit (8 * 16^-5 = 7.6e-6 at this size).
    const double ex = 1.5 + 3.0 * std::cos(40.0 * std::numbers::pi / 180.0);
    const double ey = 1.0 + 3.0 * std::sin(40.0 * std::numbers::pi / 180.0);
    const double ulp = std::pow(16.0, -5);
    EXPECT_LE(fup.point_e(3).x.to_double(), ex);
    EXPECT_GE(fup.point_e(3).x.to_double(), ex - 8 * ulp);
    EXPECT_LE(fup.point_e(3).y.to_double(), ey);
    EXPECT_GE(fup.point_e(3).y.to_double(), ey - 8 * ulp);
}

// The library's short SIN of 30 degrees (the argument 30 * X'3F477D1B' truncated) is not 0.5:
// the stored picture carries what the 360 computed.
TEST(PicturePoseHfp, RA1SinOfThirtyDegreesIsTheLibrarysShortValue) {
    Hand h;
    const Real4 arg = h.fpu.multiply(card(30.0), h.radian, Operand::storage);
    const Real4 sine = h.library.sin(arg);
    EXPECT_NE(sine, card(0.5));
    EXPECT_LT(std::fabs(sine.to_double() - 0.5), 4 * std::pow(16.0, -6));
}

} // namespace
} // namespace anim

namespace anim {
namespace {

// Issue 12: the pose's work values take core. While the frame is computed its work array
// (*POSE) stands beside the frame's arrays, and it is gone afterwards: the array area's high
// water is above what stays in use by exactly its block, 24 bytes of header and 4 SPIC rows of
// 36 bytes (rows 0-3: the map and PHI of each) plus 7 points of 8 bytes (UPARM's 4 rows in use,
// LOARM's 3), 200 bytes.
TEST(PicturePoseHfp, RA1ThePosesWorkArrayCountsAgainstCore) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    AngleTable table = AngleTable::create(t.area, "TURN", 1, 1);
    table.add_key_frame();
    table.set_value(table.add_row("UPARM"), 1, 30.0);
    const emu::CoreArea before = *t.area.supervisor().core_map().find("array area");
    const FrameResult f = compute_frame(t.area, arm, table, 1, "TURNS");
    const emu::CoreArea after = *t.area.supervisor().core_map().find("array area");
    ASSERT_EQ(f.picture.parts.size(), 2U);
    EXPECT_LT(before.high_water, after.high_water);
    EXPECT_EQ(after.high_water - after.used, 24U + 4U * 36U + 7U * 8U);
    for (const BlockInfo& b : t.area.blocks()) {
        EXPECT_NE(b.kind, ArrayKind::work_area) << b.name; // freed when the routine returned
    }
}

} // namespace
} // namespace anim
