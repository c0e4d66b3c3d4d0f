// Tests of the control curves driving activities (animsys/scene/control_paths.h, placement.h;
// thesis l. 3562-3714, R-C1-R-C3; docs/scenes.md "Resampling" and "The tie-down point"): a TCC
// resampled by point index, an RCC and an SCC, a car climbing over a hill by its TCC and a
// tie-down point, and an ACC steering the attitude.
#include "tests/animsys/scene/scene_fixture.h"

namespace anim {
namespace {

using namespace anim::test;

constexpr double degrees = 180.0 / std::numbers::pi;

// An activity with a continuation row naming these curves (blank: none) and a tie-down point.
Activity with_curves(Activity a, const std::string& tcc, const std::string& rcc,
                     const std::string& scc, const std::string& acc = {}, double td_x = 0,
                     double td_y = 0) {
    a.cont = curves(tcc, rcc, scc, acc, td_x, td_y);
    return a;
}

// The distance from (x, y) to the polyline through `points` (host arithmetic, to judge the
// 360's result).
double off_path(double x, double y, const Points& points) {
    double best = 1e9;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const auto [ax, ay] = points[i];
        const auto [bx, by] = points[i + 1];
        const double dx = bx - ax, dy = by - ay;
        const double s =
            std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        best = std::min(best, std::hypot(x - ax - s * dx, y - ay - s * dy));
    }
    return best;
}

// R-C1, R-C2: a TCC of 5 points, P1 and 4 differences, resampled to 9 frames by point index:
// U = 4i/8, so the frames fall on the points and half-way between them. The spacing of the
// points is the speed: the long last interval (2.5 inches) takes as many frames as the short
// first one (1 inch).
TEST_F(SceneTest, RC1RC2FivePointTccResampledToNineFrames) {
    const Points path{{0, 0}, {1, 0}, {1, 2}, {-1, 2}, {-1, -0.5}};
    std::vector<CurvePoint> points;
    for (const auto& [x, y] : path) {
        points.push_back({x, y});
    }
    ControlPathCurve tcc = ControlPathCurve::create(area, ArrayKind::tcc, "PATH", points);
    const std::array<std::pair<double, double>, 9> want{
        {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {1, 2}, {0, 2}, {-1, 2}, {-1, 0.75}, {-1, -0.5}}};
    geometry::ShortMath math(area.supervisor());
    for (int i = 0; i < 9; ++i) {
        const scene::PathPoint p = scene::path_point(area, tcc, math, i, 9);
        EXPECT_EQ(
            std::pair(p.x.to_bits(), p.y.to_bits()),
            xy(want[static_cast<std::size_t>(i)].first, want[static_cast<std::size_t>(i)].second))
            << i;
        EXPECT_EQ(p.place.k, std::min(i / 2, 3)) << i;
    }
    // Driving BOX from E0 (0, 0): the translation of frame i is the point less P1, the box's
    // corner (1, 0) moved with it; Ef's Dx and Dy are ignored (l. 3586-3590).
    store_box();
    ActivityTable tab = table(
        {with_curves(activity("GO", "BOX", 1, 9, {0, 0, 0, 1}, {50, 50, 0, 1}), "PATH", "", "")});
    SceneFrames scene(area, lib, tab);
    for (int f = 1; f <= 9; ++f) {
        std::vector<PlacedPicture> placed = scene.frame(f);
        ASSERT_EQ(placed.size(), 1U);
        const auto [x, y] = want[static_cast<std::size_t>(f - 1)];
        EXPECT_EQ(placed[0].placement.dx.to_bits(), e(x)) << f;
        EXPECT_EQ(placed[0].placement.dy.to_bits(), e(y)) << f;
        EXPECT_EQ(at(placed[0], 3), xy(1 + x, y)) << f;
        free_placed(area, placed);
    }
}

// R-C1, R-C2: an RCC's steps 10, 20 (theta 0, 10, 30 from theta(0)) and an SCC's SCALE 2, 0.5
// (SCALE(0) = 1) over 5 frames: U = 2i/4. theta(0) is E0's 45 and SIZE(0) E0's 2; Ef's Dtheta
// and S are ignored for the curves, its Dx goes on linearly.
TEST_F(SceneTest, RC1RC2RccAndSccResampledToTheActivity) {
    RotationScaleCurve spin = RotationScaleCurve::create(area, ArrayKind::rcc, "SPIN", 2);
    (void)spin.append(10);
    (void)spin.append(20);
    RotationScaleCurve grow = RotationScaleCurve::create(area, ArrayKind::scc, "GROW", 2);
    (void)grow.append(2);
    (void)grow.append(0.5);
    store_box();
    ActivityTable tab = table({with_curves(
        activity("TURN", "BOX", 1, 5, {0, 0, 45, 2}, {4, 0, 0, 9}), "", "SPIN", "GROW")});
    SceneFrames scene(area, lib, tab);
    const std::array<double, 5> theta{45, 50, 55, 65, 75};
    const std::array<double, 5> size{2, 3, 4, 2.5, 1};
    for (int f = 1; f <= 5; ++f) {
        const scene::Placement p = scene.placement("TURN", f);
        EXPECT_EQ(p.dtheta.to_bits(), e(theta[static_cast<std::size_t>(f - 1)])) << f;
        EXPECT_EQ(p.scale.to_bits(), e(size[static_cast<std::size_t>(f - 1)])) << f;
        EXPECT_EQ(p.dx.to_bits(), e(f - 1.0)) << f;
        EXPECT_FALSE(p.tied);
    }
    // The box's corner (3, 1) at frame 4: C + S R(65) ((3, 1) - C), C = (2, 0.5), within the
    // short format's precision of the exact map.
    std::vector<PlacedPicture> placed = scene.frame(4);
    const double c = std::cos(65 / degrees) * 2.5, s = std::sin(65 / degrees) * 2.5;
    const UpicArray::PointE corner = UpicArray(area, placed[0].picture.parts[0].handle).point_e(5);
    EXPECT_NEAR(corner.x.to_double(), 2 + 3 + c * 1 - s * 0.5, 2e-5);
    EXPECT_NEAR(corner.y.to_double(), 0.5 + s * 1 + c * 0.5, 2e-5);
    free_placed(area, placed);
}

// The car of fig 3.20 (a): a box of 1 by 0.5 inch standing on its rear corner (0, 0) and its
// front corner (1, 0), filed with the hill it climbs by a deck (the TCC from TCC.LIB through
// CC.INDEX, the scene's table from ACT.LIB). E0 puts the rear corner on the TCC's first point
// (-4, 0); the tie-down point is the front corner there, (-3, 0).
std::vector<std::string> car_deck(const char* td_x, const char* td_y) {
    auto point = [](const char* x, const char* y, const char* i) {
        return card({{1, x}, {11, y}, {25, i}});
    };
    return {
        statement("UPIC", "NAME=.CAR,POINTS=5"),
        point("0", "0", "0"),
        point("1", "0", "1"),
        point("1", "0.5", "1"),
        point("0", "0.5", "1"),
        point("0", "0", "1"),
        statement("SEQ", "NAME=CAR,CODE=SM,PIC=.CAR"),
        statement("TCC", "NAME=HILL"),
        card({{1, "-4"}, {11, "0"}}),
        card({{1, "-2"}, {11, "0"}}),
        card({{1, "0"}, {11, "1"}}),
        card({{1, "2"}, {11, "0"}}),
        card({{1, "4"}, {11, "0"}}),
        statement("ACT", "SCENE=HILLS"),
        card({{1, "CAR1"}, {10, "1"}, {12, "CAR"}, {23, "1"}, {29, "9"}, {31, "-4"}, {61, "1"}}),
        card({{8, "CC"}, {11, "HILL"}, {39, td_x}, {49, td_y}}),
        statement("SCENE", "NAME=HILLS"),
        card({{1, "END"}})};
}

// R-C3: "rotate E about the current point in the TCC so that the tie-down point, TD, remains on
// (or in practice very close to) the TCC". The rear corner follows the TCC by point index (9
// frames on 5 points), and each frame turns about it so that the front corner lies on the
// road: flat, then up the 1-in-2 slope (26.565 degrees), over the crest and down, flat again.
TEST_F(SceneTest, RC3CarOverAHillByTccAndTieDown) {
    load_deck(car_deck("-3", "0"));
    const SceneTables st = lib.fetch_scene("HILLS");
    ActivityTable tab = ActivityTable::load(area, "HILLS", st.activities);
    SceneFrames scene(area, lib, tab);
    const Points road{{-4, 0}, {-2, 0}, {0, 1}, {2, 0}, {4, 0}};
    const std::array<std::pair<double, double>, 9> rear{
        {{-4, 0}, {-3, 0}, {-2, 0}, {-1, 0.5}, {0, 1}, {1, 0.5}, {2, 0}, {3, 0}, {4, 0}}};
    const double slope = std::atan2(1.0, 2.0) * degrees;
    const std::array<double, 9> phi{0, 0, slope, slope, -slope, -slope, 0, 0, 0};
    for (int f = 1; f <= 9; ++f) {
        const std::size_t i = static_cast<std::size_t>(f - 1);
        std::vector<PlacedPicture> placed = scene.frame(f);
        ASSERT_EQ(placed.size(), 1U);
        const Placement& p = placed[0].placement;
        EXPECT_TRUE(p.tied);
        EXPECT_EQ(std::pair(p.qx.to_bits(), p.qy.to_bits()), xy(rear[i].first, rear[i].second))
            << f;
        EXPECT_NEAR(p.phi.to_double(), phi[i], 2e-4) << f;
        const UpicArray car(area, placed[0].picture.parts[0].handle);
        const UpicArray::PointE back = car.point_e(3);
        const UpicArray::PointE front = car.point_e(4);
        EXPECT_NEAR(back.x.to_double(), rear[i].first, 1e-5) << f;
        EXPECT_NEAR(back.y.to_double(), rear[i].second, 1e-5) << f;
        // The front corner is on the road (the last frame's on the road extended), one inch on.
        if (f < 9) {
            EXPECT_LT(off_path(front.x.to_double(), front.y.to_double(), road), 1e-5) << f;
        } else {
            EXPECT_NEAR(front.x.to_double(), 5, 1e-5);
            EXPECT_NEAR(front.y.to_double(), 0, 1e-5);
        }
        EXPECT_NEAR(std::hypot(front.x.to_double() - back.x.to_double(),
                               front.y.to_double() - back.y.to_double()),
                    1.0, 1e-5)
            << f;
        free_placed(area, placed);
    }
    // The 360's own figures for frame 4, half-way up the slope, as REAL*4 truncated them: the
    // turn, 26.56505 degrees (ATAN2(1, 2) is 26.565051), and the front corner, (-0.105573,
    // 0.947214) (Q + (2, 1) / SQRT(5)). Recorded from this run; the checks above hold them to
    // the geometry.
    std::vector<PlacedPicture> f4 = scene.frame(4);
    const UpicArray::PointE front = UpicArray(area, f4[0].picture.parts[0].handle).point_e(4);
    EXPECT_EQ(f4[0].placement.phi.to_bits(), 0x421A'90A7U);
    EXPECT_EQ(front.x.to_bits(), 0xC01B'06D2U);
    EXPECT_EQ(front.y.to_bits(), 0x40F2'7C94U);
    free_placed(area, f4);
}

// R-C3, fig 3.20 (b): an ACC steers the attitude on its own. The car runs along a flat TCC
// (5 frames, -4 to 4); the ACC's point of each frame, (-3 + 2i, 0.5i), is where the front
// corner points: PHI = ATAN2(0.5i, 1).
TEST_F(SceneTest, RC3AccSteersTheAttitude) {
    store_picture("CAR", {{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}, {0, 0}});
    const std::array<CurvePoint, 2> flat{{{-4, 0}, {4, 0}}};
    const std::array<CurvePoint, 2> aim{{{-3, 0}, {5, 2}}};
    (void)ControlPathCurve::create(area, ArrayKind::tcc, "FLAT", flat);
    (void)ControlPathCurve::create(area, ArrayKind::acc, "AIM", aim);
    ActivityTable tab = table({with_curves(
        activity("CAR1", "CAR", 1, 5, {-4, 0, 0, 1}, {0, 0, 0, 1}), "FLAT", "", "", "AIM", -3, 0)});
    SceneFrames scene(area, lib, tab);
    for (int f = 1; f <= 5; ++f) {
        const double i = f - 1;
        std::vector<PlacedPicture> placed = scene.frame(f);
        const Placement& p = placed[0].placement;
        EXPECT_EQ(std::pair(p.qx.to_bits(), p.qy.to_bits()), xy(-4 + 2 * i, 0)) << f;
        EXPECT_NEAR(p.phi.to_double(), std::atan2(0.5 * i, 1.0) * degrees, 2e-4) << f;
        const UpicArray::PointE front =
            UpicArray(area, placed[0].picture.parts[0].handle).point_e(4);
        const double len = std::hypot(1.0, 0.5 * i);
        EXPECT_NEAR(front.x.to_double(), -4 + 2 * i + 1 / len, 1e-5) << f;
        EXPECT_NEAR(front.y.to_double(), 0.5 * i / len, 1e-5) << f;
        free_placed(area, placed);
    }
}

} // namespace
} // namespace anim
