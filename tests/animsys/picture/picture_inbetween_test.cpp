// Tests of in-betweening, R-A5 (animsys/picture/inbetween.h; thesis chapter 3, l. 2684-2690):
// n pictures between two completed pictures by linear interpolation of every point (midpoints
// exact), the angle-column way, and the two compared on a pure rotation, where linear point
// interpolation shrinks the turning limb.
#include "animsys/picture/inbetween.h"
#include "animsys/picture/spic_ops.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Area {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    Bytes snapshot() {
        const auto view = installation.machine->storage().view(area.origin(), area.length());
        return {view.begin(), view.end()};
    }
};

// One limb, BAR: pivot (1, 1), hinge (3, 1), flesh (1, 1.2) and (3, 1.2) beam on.
SpicArray build_bar(ArrayArea& area) {
    UpicArray u = UpicArray::create(area, "BAR", "BAR", 2, 2);
    u.set_point(2, {.x = 1.0, .y = 1.0, .intensity = 0});
    u.add_hinge({.x = 3.0, .y = 1.0, .intensity = 0});
    u.add_point({.x = 1.0, .y = 1.2, .intensity = 0});
    u.add_point({.x = 3.0, .y = 1.2, .intensity = 1});
    SpicArray s = SpicArray::create(area, "BAR", 2);
    s.set_principal("BAR");
    return s;
}

// Key frame 1: the bar at rest; key frame 2: turned 90 about its pivot and moved 2 inches right.
AngleTable build_table(ArrayArea& area, double turn, double dx) {
    AngleTable t = AngleTable::create(area, "SWING", 2, 2);
    t.add_key_frame();
    t.add_key_frame();
    const int bar = t.add_row("BAR");
    t.set_value(bar, 2, turn);
    const int x = t.add_row("XAXIS");
    t.set_value(x, 2, dx);
    return t;
}

UpicPoint point(ArrayArea& area, const CompletedPicture& p, int row) {
    return UpicArray(area, p.parts.at(0).handle).point(row);
}

// R-A5: three in-betweens of a translation; the middle one is the exact midpoint of every
// point (p = pa + 0.5 (pb - pa), truncated), the others at a quarter and three quarters.
TEST(PictureInbetween, RA5ThreeInbetweensMidpointsExact) {
    Area t;
    const SpicArray bar = build_bar(t.area);
    const AngleTable table = build_table(t.area, 0.0, 2.0);
    const FrameResult k1 = compute_frame(t.area, bar, table, 1, "SWING");
    const FrameResult k2 = compute_frame(t.area, bar, table, 2, "SWING");
    const std::vector<CompletedPicture> mids =
        inbetween_points(t.area, k1.picture, k2.picture, 3, "SWINGI", 1);
    ASSERT_EQ(mids.size(), 3U);
    EXPECT_EQ(mids[1].frame, 2);
    EXPECT_EQ(t.area.name(mids[1].parts[0].handle), "SWINGI.BAR(2)");
    for (const int row : {2, 3, 4, 5}) {
        const UpicPoint a = point(t.area, k1.picture, row);
        const UpicPoint b = point(t.area, k2.picture, row);
        const UpicPoint m = point(t.area, mids[1], row);
        EXPECT_EQ(m.x, (a.x + b.x) / 2.0) << row;
        EXPECT_EQ(m.y, a.y) << row;
        EXPECT_EQ(m.intensity, a.intensity) << row;
        EXPECT_NEAR(point(t.area, mids[0], row).x, a.x + 0.5, 1e-6) << row;
        EXPECT_NEAR(point(t.area, mids[2], row).x, a.x + 1.5, 1e-6) << row;
    }
}

// R-A5: the two ways compared on a pure rotation of 90 degrees, one in-between. Linear
// interpolation of points cuts the arc: the hinge, 2 inches from the pivot, comes to sqrt(2)
// from it; the angle-column way keeps it at 2. max_point_distance measures the difference.
TEST(PictureInbetween, RA5PointInterpolationShrinksARotatingLimb) {
    Area t;
    const SpicArray bar = build_bar(t.area);
    const AngleTable table = build_table(t.area, 90.0, 0.0);
    const FrameResult k1 = compute_frame(t.area, bar, table, 1, "SWING");
    const FrameResult k2 = compute_frame(t.area, bar, table, 2, "SWING");
    const std::vector<CompletedPicture> lin =
        inbetween_points(t.area, k1.picture, k2.picture, 1, "SWINGL", 1);
    const std::vector<CompletedPicture> ang =
        inbetween_angles(t.area, bar, table, 1, 2, 1, "SWINGA", 1);
    ASSERT_EQ(lin.size(), 1U);
    ASSERT_EQ(ang.size(), 1U);
    const auto reach = [&](const CompletedPicture& p) {
        const UpicPoint pivot = point(t.area, p, 2);
        const UpicPoint hinge = point(t.area, p, 3);
        return std::hypot(hinge.x - pivot.x, hinge.y - pivot.y);
    };
    EXPECT_NEAR(reach(lin[0]), std::sqrt(2.0), 1e-5); // shrunk
    EXPECT_LT(reach(lin[0]), 0.75 * 2.0);
    EXPECT_NEAR(reach(ang[0]), 2.0, 1e-5); // kept
    const UpicPoint h = point(t.area, ang[0], 3);
    EXPECT_NEAR(h.x, 1.0 + std::sqrt(2.0), 1e-5); // turned 45 degrees
    EXPECT_NEAR(h.y, 1.0 + std::sqrt(2.0), 1e-5);
    const PointDistance d = max_point_distance(t.area, lin[0], ang[0]);
    EXPECT_EQ(d.row, 5); // the far flesh point
    EXPECT_NEAR(d.distance, std::hypot(2.0, 0.2) * (1.0 - std::sqrt(0.5)), 1e-5);
    EXPECT_GT(d.distance, 0.5);
}

// Pictures of different structure, or frames already in core, are refused; core unchanged.
TEST(PictureInbetween, RA5DifferentStructuresAreRefused) {
    Area t;
    const SpicArray bar = build_bar(t.area);
    const AngleTable table = build_table(t.area, 90.0, 0.0);
    const FrameResult k1 = compute_frame(t.area, bar, table, 1, "SWING");
    const FrameResult k2 = compute_frame(t.area, bar, table, 2, "SWING");
    CompletedPicture empty{.name = "NONE", .frame = 1, .parts = {}};
    const Bytes before = t.snapshot();
    EXPECT_THROW(inbetween_points(t.area, k1.picture, empty, 1, "SWINGL", 1), ArrayError);
    EXPECT_THROW(inbetween_points(t.area, k1.picture, k2.picture, 2, "SWING", 1), ArrayError);
    EXPECT_THROW(inbetween_angles(t.area, bar, table, 2, 1, 1, "SWINGA", 1), ArrayError);
    EXPECT_THROW(inbetween_angles(t.area, bar, table, 1, 3, 1, "SWINGA", 1), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
}

} // namespace
} // namespace anim
