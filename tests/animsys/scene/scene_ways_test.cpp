// Tests of R-T3's three ways of giving an activity's Ei (animsys/scene/scene_frames.h,
// resolve_activity; thesis l. 3454-3471, docs/scenes.md "The three ways"): a bouncing ball whose
// Dy row is the sequence's own (way 2), NC cycles (way 3), and what resolving refuses.
#include "tests/animsys/scene/scene_fixture.h"

namespace anim {
namespace {

using namespace anim::test;
using scene::ActivityRequest;
using scene::EnvelopeWay;

// The ball of R-A2: a SPIC of one UPIC (a diamond about its pivot at the origin) and an angle
// table of XAXIS and YAXIS rows, each value a change since the key before: the ball at
// (0, 0), (0.5, 2), (1, 0), (1.5, 1), (2, 0), a bounce of falling height.
std::vector<std::string> ball_deck() {
    auto point = [](const char* x, const char* y, const char* i) {
        return card({{1, x}, {11, y}, {25, i}});
    };
    return {statement("UPIC", "NAME=BALL.BALL,POINTS=5"),
            point("-0.5", "0", "0"),
            point("0", "0.5", "1"),
            point("0.5", "0", "1"),
            point("0", "-0.5", "1"),
            point("-0.5", "0", "1"),
            statement("SPIC", "NAME=BALL"),
            card({{1, "BALL"}}),
            statement("ANGT", "NAME=BOUNCE,KEYS=5"),
            card({{1, "XAXIS"}, {9, "0"}, {17, "0.5"}, {25, "0.5"}, {33, "0.5"}, {41, "0.5"}}),
            card({{1, "YAXIS"}, {9, "0"}, {17, "2"}, {25, "-2"}, {33, "1"}, {41, "-1"}}),
            statement("SEQ", "NAME=BOUNCE,CODE=SPST,SPIC=BALL,ANGT=BOUNCE"),
            card({{1, "END"}})};
}

// R-T3 way (2), R-A2: "E0 = Ef unless the sequence contains built in values of Dtheta, Dx, Dy,
// S": the ball's Dy row bounces it in its own frames, so the activity's map stays E0 (Ef is
// resolved to E0) and the bounce shows through. E of BOUNCE holds every frame: x -0.5..2.5, y
// -0.5..2.5, centre (1, 1); E0 moves it by (-3, -1), so a point (x, y) of frame k is placed at
// (x - 3, y - 1).
TEST_F(SceneTest, RT3WayTwoBouncingBallByADyRow) {
    load_deck(ball_deck());
    const Activity bounce = scene::resolve_activity(
        area, lib,
        {.activity = activity("HOP", "BOUNCE", 1, 5, {-3, -1, 0, 1}, {9, 9, 9, 9}),
         .way = EnvelopeWay::initial_only,
         .cycles = 1});
    EXPECT_EQ(bounce.ef, bounce.e0);
    ActivityTable tab = table({bounce});
    SceneFrames scene(area, lib, tab);
    const Rectangle r = scene.envelope("HOP");
    EXPECT_EQ(r.xmin.to_bits(), e(-0.5));
    EXPECT_EQ(r.xmax.to_bits(), e(2.5));
    EXPECT_EQ(r.ymin.to_bits(), e(-0.5));
    EXPECT_EQ(r.ymax.to_bits(), e(2.5));
    // The ball's top (row 4, (0, 0.5) at rest) frame by frame: up 2, down, up 1, down.
    const std::array<std::pair<double, double>, 5> top{
        {{-3, -0.5}, {-2.5, 1.5}, {-2, -0.5}, {-1.5, 0.5}, {-1, -0.5}}};
    for (int f = 1; f <= 5; ++f) {
        std::vector<scene::PlacedPicture> p = scene.frame(f);
        ASSERT_EQ(p.size(), 1U);
        ASSERT_EQ(p[0].picture.parts.size(), 1U);
        EXPECT_EQ(p[0].picture.parts[0].b, "BALL");
        EXPECT_EQ(p[0].placement.dx.to_bits(), e(-3)) << f;
        EXPECT_EQ(p[0].placement.dy.to_bits(), e(-1)) << f;
        const auto [x, y] = top[static_cast<std::size_t>(f - 1)];
        EXPECT_EQ(at(p[0], 4), xy(x, y)) << f;
        // The bottom (row 6, (0, -0.5)) one inch lower.
        EXPECT_EQ(at(p[0], 6), xy(x, y - 1)) << f;
        free_placed(area, p);
    }
}

// R-T3 way (3): E0, f0 and NC: ff = f0 + NC n - 1, Ef = E0. BLINK (3 frames) three times from
// frame 10 ends at 18; declared cyclic, frame 18 shows BLINK's frame 3.
TEST_F(SceneTest, RT3WayThreeRunsTheSequenceNcTimes) {
    store_blink();
    (void)lib.declare_cyclic("BLINK", true);
    const Activity a = scene::resolve_activity(
        area, lib,
        {.activity = activity("B3", "BLINK", 10, 1, {1, 0, 0, 1}, {5, 5, 5, 5}),
         .way = EnvelopeWay::cycles,
         .cycles = 3});
    EXPECT_EQ(a.f0, 10);
    EXPECT_EQ(a.ff, 18);
    EXPECT_EQ(a.ef, a.e0);
    ActivityTable tab = table({a});
    SceneFrames scene(area, lib, tab);
    EXPECT_EQ(scene.last_frame(), 18);
    std::vector<scene::PlacedPicture> p = scene.frame(18);
    ASSERT_EQ(p.size(), 1U);
    EXPECT_EQ(p[0].sequence_frame, 3);
    EXPECT_EQ(at(p[0], 3), xy(1, 3));
    free_placed(area, p);
    // Way (1) keeps what it is given.
    const Activity one = scene::resolve_activity(
        area, lib, {.activity = activity("B1", "BLINK", 2, 4, {1, 0, 0, 1}, {5, 5, 5, 5})});
    EXPECT_EQ(one.ff, 4);
    EXPECT_EQ(one.ef, (Envelope{5, 5, 5, 5}));
}

// R-T3: what resolving refuses, naming the activity and the column.
TEST_F(SceneTest, RT3ResolvingRefusesFramesOutOfOrderAndNoCycles) {
    store_blink();
    EXPECT_EQ(error_of<ArrayError>([&] {
                  (void)scene::resolve_activity(
                      area, lib,
                      {.activity = activity("B1", "BLINK", 5, 2, {0, 0, 0, 1}, {0, 0, 0, 1})});
              }),
              "ACTIVITY B1 (COLUMN 4, F0): F0 5 IS AFTER FF 2");
    EXPECT_EQ(error_of<ArrayError>([&] {
                  (void)scene::resolve_activity(
                      area, lib,
                      {.activity = activity("B1", "BLINK", 5, 2, {0, 0, 0, 1}, {0, 0, 0, 1}),
                       .way = EnvelopeWay::cycles,
                       .cycles = 0});
              }),
              "ACTIVITY B1 (COLUMN 14, FF): NC 0 CYCLES; AN ACTIVITY RUNS ITS SEQUENCE 1 OR "
              "MORE TIMES");
    EXPECT_EQ(error_of<ArrayError>([&] {
                  (void)scene::resolve_activity(
                      area, lib,
                      {.activity = activity("B1", "BLINK", 32'000, 2, {0, 0, 0, 1}, {0, 0, 0, 1}),
                       .way = EnvelopeWay::cycles,
                       .cycles = 300});
              }),
              "ACTIVITY B1 (COLUMN 14, FF): F0 32000 + 300 CYCLES OF 3 FRAMES ENDS AT FRAME "
              "32899; FRAMES ARE 1 TO 32767");
    EXPECT_NE(error_of<emu::InputError>([&] {
                  (void)scene::resolve_activity(
                      area, lib,
                      {.activity = activity("B1", "NOSEQ", 1, 2, {0, 0, 0, 1}, {0, 0, 0, 1}),
                       .way = EnvelopeWay::cycles,
                       .cycles = 2});
              }).find("SEQUENCE NOSEQ IS NOT IN THE LIBRARY"),
              std::string::npos);
}

} // namespace
} // namespace anim
