// Tests of the camera (animsys/scene/camera.h, mask.h): thesis chapter 3 section E (R-K1-R-K4)
// and fig 2.1 (R-D1-R-D3); docs/scenes.md, "The camera". Coordinates are read back from emulated
// core as short HFP images, and from the 2250's regeneration as raster points: a face inch v is
// the buffer unit U = floor(2046 + 341 v + 0.5) and the raster point floor(U / 4).
#include "animsys/display/film_output.h"
#include "animsys/display/picture_display.h"
#include "animsys/scene/camera.h"
#include "animsys/scene/mask.h"
#include "tests/animsys/scene/scene_fixture.h"

namespace anim {
namespace {

using namespace anim::test;
using scene::CameraFrames;
using scene::CameraView;
using scene::CameraWindow;
using scene::Lens;
namespace gfx = emu::graphics;

// The raster point of face inch v (exact where 341 v is).
int raster(double v) {
    return gfx::to_units(v) / 4;
}

class SceneCameraTest : public SceneTest {
protected:
    static CameraInstruction instruction(const std::string& name, std::uint16_t f0,
                                         std::uint16_t ff, Envelope e0, Envelope ef) {
        return {.name = name, .f0 = f0, .ff = ff, .e0 = e0, .ef = ef};
    }
    CameraTable cameras(const std::vector<CameraInstruction>& list) {
        CameraTable tab = CameraTable::create(area, "SCN1", 8);
        for (const CameraInstruction& c : list) {
            (void)tab.add(c);
        }
        return tab;
    }
    // The frame seen through the camera, its pictures left in core for the test to read.
    Picture seen(SceneFrames& s, CameraFrames& c, int f, Lens lens,
                 std::vector<PlacedPicture>& placed, bool fill = false) {
        placed = s.frame(f);
        const CameraView v = c.view(f, fill);
        return scene::view_pictures(area, placed, v, scene::lens_window(area, lens), "SCN1");
    }
    std::pair<std::uint32_t, std::uint32_t> row_of(ArrayHandle h, int row) {
        const UpicArray::PointE q = UpicArray(area, h).point_e(row);
        return {q.x.to_bits(), q.y.to_bits()};
    }
    std::vector<dev::Stroke> show(const Picture& picture) {
        (void)display.show(picture);
        return t.machine->display().last_regeneration().strokes;
    }
    std::string refusal(const ActivityTable& acts, const CameraTable& cams) {
        std::string message = "(nothing thrown)";
        SceneFrames s(area, lib, acts);
        const std::vector<std::string> before = live_blocks();
        try {
            CameraFrames c(area, lib, cams, s, Lens::tv);
        } catch (const emu::InputError& err) {
            message = err.what();
        }
        EXPECT_EQ(live_blocks(), before);
        return message;
    }

    gfx::DisplayLibrary library{t.machine->supervisor(), t.machine->config().addresses.display,
                                t.machine->display()};
    PictureDisplay display{area, library};
};

// R-D3, R-I1: the lens's rest window, 12 in wide, of the aperture's aspect: TV 12 x 9, the
// picture area itself; 16 mm 6 x 0.295 / 0.404 = 4.3812 in half high (the 835's 16 mm mask,
// docs/plotter-835.md).
TEST_F(SceneCameraTest, RD3LensWindowsHaveTheAperturesAspect) {
    const scene::LensWindow tv = scene::lens_window(area, Lens::tv);
    EXPECT_EQ(tv.half_width.to_bits(), e(6));
    EXPECT_EQ(tv.half_height.to_bits(), e(4.5));
    const scene::LensWindow mm16 = scene::lens_window(area, Lens::mm16);
    EXPECT_EQ(mm16.half_width.to_bits(), e(6));
    EXPECT_NEAR(mm16.half_height.to_double(), 6 * 0.295 / 0.404, 2e-6);
    const scene::LensWindow mm35 = scene::lens_window(area, Lens::mm35);
    EXPECT_NEAR(mm35.half_height.to_double(), 6 * 0.630 / 0.864, 2e-6);
    EXPECT_EQ(scene::lens_viewport(tv).screen, gfx::picture_area);
    EXPECT_EQ(scene::lens_from_name("35mm"), Lens::mm35);
    EXPECT_EQ(scene::lens_from_name("8mm"), std::nullopt);
}

// R-K1, R-K4: a pan. BOX (x 1..3, y 0..1) at rest; the window from the origin at frame 1 to
// (2, 1) at frame 5, linearly: at frame 3 T = 0.5, the window's centre (1, 0.5), and the lens sees
// x - (1, 0.5): the box at x 0..2, y -0.5..0.5, the film moving the opposite way. On the 2250
// (TV lens, scale 1): x 0 is U 2046, raster 511; x 2 U 2728, 682; y -0.5 U 1876, 469; y 0.5 U
// 2217, 554.
TEST_F(SceneCameraTest, RK1RK4CameraPanMovesTheSceneTheOppositeWay) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 5, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("PAN", 1, 5, {0, 0, 0, 1}, {2, 1, 0, 1})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    const CameraView v = c.view(3, false);
    EXPECT_EQ(v.kind, scene::ViewKind::instruction);
    EXPECT_EQ(v.instruction, "PAN");
    EXPECT_EQ(v.row, 1);
    ASSERT_TRUE(v.window.has_value());
    EXPECT_EQ(v.window->dx.to_bits(), e(1));
    EXPECT_EQ(v.window->dy.to_bits(), e(0.5));
    EXPECT_TRUE(v.warning.empty());
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 3, Lens::tv, placed);
    ASSERT_EQ(p.upics.size(), 1U);
    EXPECT_FALSE(p.options.skeleton); // R-U3: invisible at scene level
    EXPECT_FALSE(p.options.hinge_markers);
    EXPECT_EQ(row_of(p.upics[0], 3), xy(0, -0.5));
    EXPECT_EQ(row_of(p.upics[0], 4), xy(2, -0.5));
    EXPECT_EQ(row_of(p.upics[0], 5), xy(2, 0.5));
    EXPECT_EQ(row_of(p.upics[0], 6), xy(0, 0.5));
    const std::vector<dev::Stroke> strokes = show(p);
    ASSERT_EQ(strokes.size(), 4U);
    EXPECT_EQ(raster(0), 511);
    EXPECT_EQ(raster(2), 682);
    EXPECT_EQ(raster(-0.5), 469);
    EXPECT_EQ(raster(0.5), 554);
    EXPECT_EQ(strokes[0].x0, 511);
    EXPECT_EQ(strokes[0].y0, 469);
    EXPECT_EQ(strokes[0].x1, 682);
    EXPECT_EQ(strokes[0].y1, 469);
    EXPECT_EQ(strokes[1].x1, 682);
    EXPECT_EQ(strokes[1].y1, 554);
    free_placed(area, placed);

    // R-K4 free viewing: the same window given by hand gives the same picture.
    placed = s.frame(3);
    const Picture q = scene::view_pictures(area, placed, scene::free_view(area, *v.window),
                                           scene::lens_window(area, Lens::tv), "FREE");
    EXPECT_EQ(row_of(q.upics[0], 4), xy(2, -0.5));
    free_placed(area, placed);
}

// R-K1: a zoom. The window from S 1 at frame 1 to S 2 at frame 3: "expanding to twice its normal
// size", the film halves: the box x 1..3 seen at x 0.5..1.5, y 0..0.5. On the 2250: x 0.5 U 2217
// (raster 554), x 1.5 U 2558 (639), y 0 511, y 0.5 554.
TEST_F(SceneCameraTest, RK1ZoomDoublingTheWindowHalvesThePicture) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 3, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("ZOOM", 1, 3, {0, 0, 0, 1}, {0, 0, 0, 2})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 3, Lens::tv, placed);
    EXPECT_EQ(row_of(p.upics[0], 3), xy(0.5, 0));
    EXPECT_EQ(row_of(p.upics[0], 5), xy(1.5, 0.5));
    const std::vector<dev::Stroke> strokes = show(p);
    ASSERT_EQ(strokes.size(), 4U);
    EXPECT_EQ(strokes[0].x0, 554);
    EXPECT_EQ(strokes[0].y0, 511);
    EXPECT_EQ(strokes[0].x1, 639);
    EXPECT_EQ(strokes[1].y1, 554);
    free_placed(area, placed);
}

// R-K1, R-D2: a rotation. The window turned 90 degrees clockwise (DTHETA -90) about the table's
// origin, held (E0 = Ef, R-K4): the film turns counterclockwise, p = R(90) x, so the box's corner
// (1, 0) is seen at (0, 1), (3, 0) at (0, 3), (3, 1) at (-1, 3). The library's COS 90 is not 0
// (a few units in the 7th digit), which the 2250's units round away: x 0 raster 511, x -1 U 1705
// (426), y 1 U 2387 (596), y 3 U 3069 (767).
TEST_F(SceneCameraTest, RK1RotatingTheWindowClockwiseTurnsTheFilmCounterclockwise) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 2, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("TURN", 1, 2, {0, 0, -90, 1}, {0, 0, -90, 1})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 2, Lens::tv, placed);
    const UpicArray u(area, p.upics[0]);
    EXPECT_NEAR(u.point_e(3).x.to_double(), 0.0, 1e-6);
    EXPECT_NEAR(u.point_e(3).y.to_double(), 1.0, 1e-6);
    EXPECT_NEAR(u.point_e(5).x.to_double(), -1.0, 1e-6);
    EXPECT_NEAR(u.point_e(5).y.to_double(), 3.0, 1e-6);
    const std::vector<dev::Stroke> strokes = show(p);
    ASSERT_EQ(strokes.size(), 4U);
    EXPECT_EQ(strokes[0].x0, 511); // (0, 1) to (0, 3)
    EXPECT_EQ(strokes[0].y0, 596);
    EXPECT_EQ(strokes[0].x1, 511);
    EXPECT_EQ(strokes[0].y1, 767);
    EXPECT_EQ(strokes[1].x1, 426); // to (-1, 3)
    EXPECT_EQ(strokes[1].y1, 767);
    free_placed(area, placed);
}

// R-K4: a hold. E0 = Ef = (1, 1, 0, 1) over frames 1-4: the same window, image for image, every
// frame, the box seen at x 0..2, y -1..0.
TEST_F(SceneCameraTest, RK4HoldKeepsTheWindowEveryFrame) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 4, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("HOLD", 1, 4, {1, 1, 0, 1}, {1, 1, 0, 1})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    for (int f = 1; f <= 4; ++f) {
        const CameraWindow w = c.window("HOLD", f);
        EXPECT_EQ(w.dx.to_bits(), e(1)) << f;
        EXPECT_EQ(w.dy.to_bits(), e(1)) << f;
        EXPECT_EQ(w.dtheta.to_bits(), 0U) << f;
        EXPECT_EQ(w.scale.to_bits(), e(1)) << f;
    }
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 4, Lens::tv, placed);
    EXPECT_EQ(row_of(p.upics[0], 3), xy(0, -1));
    EXPECT_EQ(row_of(p.upics[0], 5), xy(2, 0));
    free_placed(area, placed);
}

// R-K1, column 2: tracking. A1 (BOX) moves from (0, 0) to (4, 2) over frames 1-5; the camera
// tracks it. At frame 3 A1's DX, DY are (2, 1), its Ei centred on (4, 1.5): the window's centre.
// E is 2 x 1 against the TV window's 12 x 9: K = MAX(2/12, 1/9) = 2/12, the window's S (the
// unit's quotient, truncated: X'402AAAAA'). The box fills the lens's width: its bottom and top
// edges run from x -6 to +6 (raster 0 to 1023) at y -3 and 3 (0.5 / S; raster 255 and 767), the
// scissor holding their ends. Its sides lie just outside, at x = 1 / S = 6.0000004 (S truncated),
// and the scissor drops them: two strokes.
TEST_F(SceneCameraTest, RK1TrackingFollowsAMovingActivity) {
    store_box();
    ActivityTable acts = table({activity("A1", "BOX", 1, 5, {0, 0, 0, 1}, {4, 2, 0, 1})});
    CameraInstruction trk = instruction("TRK", 1, 5, unchanged_envelope, unchanged_envelope);
    trk.tracked = "A1";
    trk.flags = camera_tracked_fill;
    CameraTable cams = cameras({trk});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    const CameraView v = c.view(3, false);
    EXPECT_EQ(v.kind, scene::ViewKind::tracked);
    EXPECT_EQ(v.window->dx.to_bits(), e(4));
    EXPECT_EQ(v.window->dy.to_bits(), e(1.5));
    EXPECT_EQ(v.window->dtheta.to_bits(), 0U);
    EXPECT_EQ(v.window->scale.to_bits(), 0x402A'AAAAU);
    // At frame 5 the window is on the activity's last place, (2, 0.5) + (4, 2).
    const CameraView last = c.view(5, false);
    EXPECT_EQ(last.window->dx.to_bits(), e(6));
    EXPECT_EQ(last.window->dy.to_bits(), e(2.5));
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 3, Lens::tv, placed);
    const std::vector<dev::Stroke> strokes = show(p);
    ASSERT_EQ(strokes.size(), 2U);
    // The box's rows: (1,0) (3,0) (3,1) (1,1) (1,0) placed at (3,1) (5,1) (5,2) (3,2): seen at
    // (-6,-3) (6,-3) (6,3) (-6,3); the bottom edge left to right, the top right to left.
    EXPECT_EQ(strokes[0].x0, 0);
    EXPECT_EQ(strokes[0].y0, 255);
    EXPECT_EQ(strokes[0].x1, 1023);
    EXPECT_EQ(strokes[0].y1, raster(-3));
    EXPECT_EQ(strokes[1].x0, 1023);
    EXPECT_EQ(strokes[1].y0, raster(3));
    EXPECT_EQ(strokes[1].x1, 0);
    EXPECT_EQ(strokes[1].y1, 767);
    free_placed(area, placed);
}

// R-K1: a camera tracking an activity the scene does not have is refused, naming the
// instruction, its row and column 2; nothing is left in core.
TEST_F(SceneCameraTest, RK1TrackingAMissingActivityIsRefused) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 5, unchanged_envelope, unchanged_envelope)});
    CameraInstruction trk = instruction("TRK", 1, 5, unchanged_envelope, unchanged_envelope);
    trk.tracked = "GHOST";
    CameraTable cams = cameras({instruction("HOLD", 1, 2, unchanged_envelope, unchanged_envelope)});
    trk.f0 = 3;
    (void)cams.add(trk);
    EXPECT_EQ(refusal(acts, cams),
              "SCENE SCN1, CAMERA INSTRUCTION TRK (ROW 2, COLUMN 2, TRACKED ACTIVITY): ACTIVITY "
              "GHOST IS NOT IN THE SCENE'S ACTIVITY TABLE");
}

// R-K3: overlapping ranges are refused, naming both instructions.
TEST_F(SceneCameraTest, RK3OverlappingRangesAreRefusedNamingBoth) {
    CameraTable cams = cameras({instruction("PAN", 1, 10, unchanged_envelope, unchanged_envelope)});
    try {
        (void)cams.add(instruction("ZOOM", 8, 20, unchanged_envelope, unchanged_envelope));
        FAIL() << "the overlap was taken";
    } catch (const ArrayError& err) {
        EXPECT_EQ(std::string(err.what()),
                  "camera table SCN1: camera instruction ZOOM (frames 8-20) "
                  "overlaps PAN (frames 1-10)");
    }
    EXPECT_EQ(cams.instructions().size(), 1U);
}

// R-K3: a gap. STILL holds frames 1-2 at rest, BIG frames 6-7 at (4, 2, 0, 3): frames 3-5 have
// no instruction, the table two vacant rows (2 and 3). Without the user's override the frame has
// no window and a warning naming the gap; with it, from Ef(STILL) = (0, 0, 0, 1) to E0(BIG):
// T = (F - 2) / 4, so frame 3 (T 0.25) (1, 0.5, 0, 1.5), frame 4 (2, 1, 0, 2), frame 5 (3, 1.5,
// 0, 2.5), every value exact.
TEST_F(SceneCameraTest, RK3GapIsWarnedThenFilledByLinearInterpolation) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 7, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("STILL", 1, 2, unchanged_envelope, unchanged_envelope),
                                instruction("BIG", 6, 7, {4, 2, 0, 3}, {4, 2, 0, 3})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    ASSERT_EQ(c.gaps().size(), 1U);
    EXPECT_EQ(c.gaps()[0].f0, 3);
    EXPECT_EQ(c.gaps()[0].ff, 5);
    EXPECT_EQ(c.gaps()[0].row, 2);
    EXPECT_EQ(c.gap_warning(),
              "SCENE SCN1: THE CAMERA TABLE HAS 1 GAP: FRAMES 3-5 (VACANT ROWS 2-3, BETWEEN STILL "
              "AND BIG). GOING ON FILLS THEM BY LINEAR INTERPOLATION");
    const CameraView warned = c.view(4, false);
    EXPECT_EQ(warned.kind, scene::ViewKind::gap);
    EXPECT_FALSE(warned.window.has_value());
    EXPECT_EQ(warned.row, 2);
    EXPECT_EQ(warned.warning, "SCENE SCN1: FRAMES 3-5 HAVE NO CAMERA INSTRUCTION (VACANT ROWS "
                              "2-3, BETWEEN STILL AND BIG)");
    std::vector<PlacedPicture> placed = s.frame(4);
    EXPECT_THROW((void)scene::view_pictures(area, placed, warned,
                                            scene::lens_window(area, Lens::tv), "SCN1"),
                 ArrayError);
    free_placed(area, placed);
    const std::array<std::array<double, 4>, 3> want{
        {{1, 0.5, 0, 1.5}, {2, 1, 0, 2}, {3, 1.5, 0, 2.5}}};
    for (int f = 3; f <= 5; ++f) {
        const CameraView v = c.view(f, true);
        ASSERT_TRUE(v.window.has_value()) << f;
        EXPECT_FALSE(v.warning.empty());
        const auto& w = want[static_cast<std::size_t>(f - 3)];
        EXPECT_EQ(v.window->dx.to_bits(), e(w[0])) << f;
        EXPECT_EQ(v.window->dy.to_bits(), e(w[1])) << f;
        EXPECT_EQ(v.window->dtheta.to_bits(), 0U) << f;
        EXPECT_EQ(v.window->scale.to_bits(), e(w[3])) << f;
    }
    // Frame 4 seen: (x - (2, 1)) / 2, the box's corner (3, 1) at (0.5, 0).
    placed = s.frame(4);
    const Picture p = scene::view_pictures(area, placed, c.view(4, true),
                                           scene::lens_window(area, Lens::tv), "SCN1");
    EXPECT_EQ(row_of(p.upics[0], 5), xy(0.5, 0));
    free_placed(area, placed);
}

// R-K2: a mask. clip_segment against the square (-2, -2)..(2, 2): the line y = 0 from x -4 to 4
// is cut at T 0.25 and 0.75, at (-2, 0) and (2, 0); a line from the centre to (4, 1) leaves at x
// 2, T 0.5, (2, 0.5). Against a U (a concave mask, the notch x -1..1 above y 0) the line y = 1
// from x -4 to 4 is two pieces, (-3, 1)-(-1, 1) and (1, 1)-(3, 1), T 1/8 to 3/8 and 5/8 to 7/8.
TEST_F(SceneCameraTest, RK2MaskClipsALineAtItsEdges) {
    const UpicArray square = upic("", "SQR", {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}, {-2, -2}});
    scene::check_mask(area, square.handle(), "");
    const scene::MaskOutline sq = scene::read_mask(area, square.handle());
    using P = UpicArray::PointE;
    auto pt = [](double x, double y) {
        return P{emu::Real4::from_card(x), emu::Real4::from_card(y)};
    };
    auto bits = [](P p) { return std::pair{p.x.to_bits(), p.y.to_bits()}; };
    std::vector<scene::MaskPiece> cut = scene::clip_segment(area, sq, pt(-4, 0), pt(4, 0));
    ASSERT_EQ(cut.size(), 1U);
    EXPECT_EQ(cut[0].t0.to_bits(), e(0.25));
    EXPECT_EQ(cut[0].t1.to_bits(), e(0.75));
    EXPECT_EQ(bits(cut[0].from), xy(-2, 0));
    EXPECT_EQ(bits(cut[0].to), xy(2, 0));
    cut = scene::clip_segment(area, sq, pt(0, 0), pt(4, 1));
    ASSERT_EQ(cut.size(), 1U);
    EXPECT_EQ(bits(cut[0].from), xy(0, 0));
    EXPECT_EQ(bits(cut[0].to), xy(2, 0.5));
    EXPECT_TRUE(scene::clip_segment(area, sq, pt(3, 3), pt(4, 1)).empty());

    const UpicArray u = upic(
        "", "U", {{-3, -2}, {3, -2}, {3, 2}, {1, 2}, {1, 0}, {-1, 0}, {-1, 2}, {-3, 2}, {-3, -2}});
    const scene::MaskOutline notch = scene::read_mask(area, u.handle());
    cut = scene::clip_segment(area, notch, pt(-4, 1), pt(4, 1));
    ASSERT_EQ(cut.size(), 2U);
    EXPECT_EQ(cut[0].t0.to_bits(), e(0.125));
    EXPECT_EQ(cut[0].t1.to_bits(), e(0.375));
    EXPECT_EQ(bits(cut[0].from), xy(-3, 1));
    EXPECT_EQ(bits(cut[0].to), xy(-1, 1));
    EXPECT_EQ(bits(cut[1].from), xy(1, 1));
    EXPECT_EQ(bits(cut[1].to), xy(3, 1));
}

// R-K2 through the camera: the mask .SQR (x and y -2..2, lens inches) named in the camera's
// continuation row (column 6), the camera at rest. BOX (x 1..3, y 0..1) is cut at x 2: its bottom
// edge keeps (1, 0)-(2, 0) (T 0 to 0.5), its right edge x 3 is dropped, its top edge (3, 1)-(1, 1)
// keeps (2, 1)-(1, 1) (T 0.5 to 1), its left edge stays whole. The UPIC's flesh rows become a move
// to (1, 0), a line to (2, 0), a move to (2, 1), lines to (1, 1) and (1, 0): five rows as before,
// three of its four lines cut or dropped.
TEST_F(SceneCameraTest, RK2MaskInTheContinuationRowClipsWhatIsSeen) {
    store_box();
    const UpicArray square = upic("", "SQR", {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}, {-2, -2}});
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 2, unchanged_envelope, unchanged_envelope)});
    CameraInstruction hold = instruction("MASKED", 1, 2, unchanged_envelope, unchanged_envelope);
    hold.cont = Continuation{.mask = {"", "SQR"}};
    CameraTable cams = cameras({hold});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    const CameraView v = c.view(1, false);
    ASSERT_TRUE(v.mask.has_value());
    EXPECT_EQ(*v.mask, square.handle());
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 1, Lens::tv, placed);
    const UpicArray u(area, p.upics[0]);
    ASSERT_EQ(u.rows_used(), 7);
    const std::vector<std::pair<double, double>> want{{1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 0}};
    const std::vector<int> lines{0, 1, 0, 1, 1};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(row_of(p.upics[0], 3 + k), xy(want[k].first, want[k].second)) << k;
        EXPECT_EQ(u.point(3 + k).intensity, lines[k]) << k;
    }
    const PictureReport r = display.show(p);
    EXPECT_EQ(r.vectors, 3U);
    EXPECT_EQ(r.moves, 2U);
    free_placed(area, placed);
}

// R-K2: a mask that is not closed is refused, naming the scene, the instruction, its
// continuation row and column 6, the UPIC and its row.
TEST_F(SceneCameraTest, RK2MaskNotClosedIsRefused) {
    store_box();
    (void)upic("", "OPEN", {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}});
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 2, unchanged_envelope, unchanged_envelope)});
    CameraInstruction hold = instruction("MASKED", 1, 2, unchanged_envelope, unchanged_envelope);
    hold.cont = Continuation{.mask = {"", "OPEN"}};
    CameraTable cams = cameras({hold});
    EXPECT_EQ(refusal(acts, cams),
              "SCENE SCN1, CAMERA INSTRUCTION MASKED (ROW 2, COLUMN 6, MASK): MASK .OPEN, ROW 6: "
              "NOT CLOSED: ITS LAST POINT (-2, 2) IS NOT ITS FIRST (-2, -2) (ROW 3)");
}

// R-T1, R-D1: two activities on one sequence in one frame, drawn back to front: A2 (cel 2)
// first, A1 (cel 1, the foreground) last, though the table has A1 first. Eight vectors, each box
// a move and four lines.
TEST_F(SceneCameraTest, RD1TwoActivitiesOnOneSequenceDrawnInOneFrameInCelOrder) {
    store_box();
    ActivityTable acts = table({activity("A1", "BOX", 1, 2, {-4, 0, 0, 1}, {-4, 0, 0, 1}, 1),
                                activity("A2", "BOX", 1, 2, {0, -2, 0, 1}, {0, -2, 0, 1}, 2)});
    CameraTable cams = cameras({});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::tv);
    EXPECT_EQ(c.view(1, false).kind, scene::ViewKind::rest);
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 1, Lens::tv, placed);
    ASSERT_EQ(p.upics.size(), 2U);
    EXPECT_EQ(area.name(p.upics[0]), "A2(1)");
    EXPECT_EQ(area.name(p.upics[1]), "A1(1)");
    EXPECT_EQ(row_of(p.upics[0], 3), xy(1, -2));
    EXPECT_EQ(row_of(p.upics[1], 3), xy(-3, 0));
    const PictureReport r = display.show(p);
    EXPECT_EQ(r.vectors, 8U);
    EXPECT_EQ(r.moves, 2U);
    const auto& strokes = t.machine->display().last_regeneration().strokes;
    ASSERT_EQ(strokes.size(), 8U);
    EXPECT_EQ(strokes[0].x0, raster(1)); // A2's first corner, (1, -2)
    EXPECT_EQ(strokes[0].y0, raster(-2));
    EXPECT_EQ(strokes[4].x0, raster(-3)); // A1's, (-3, 0)
    EXPECT_EQ(strokes[4].y0, raster(0));
    free_placed(area, placed);
}

// R-K1, R-D3 on film: the frame seen through the panning camera (16 mm lens) plotted on the 835
// has the 2250's strokes, point for point (animsys/display/film_output.h: the same trace, the
// same lens viewport and scissor): the box at x 0..2, y -0.5..0.5 inside the 16 mm mask.
TEST_F(SceneCameraTest, RK1TheSceneFrameOnFilmHasThe2250sStrokes) {
    store_box();
    ActivityTable acts =
        table({activity("A1", "BOX", 1, 5, unchanged_envelope, unchanged_envelope)});
    CameraTable cams = cameras({instruction("PAN", 1, 5, {0, 0, 0, 1}, {2, 1, 0, 1})});
    SceneFrames s(area, lib, acts);
    CameraFrames c(area, lib, cams, s, Lens::mm16);
    std::vector<PlacedPicture> placed;
    const Picture p = seen(s, c, 3, Lens::mm16, placed);
    EXPECT_EQ(p.options.viewport, scene::lens_viewport(scene::lens_window(area, Lens::mm16)));
    const std::vector<dev::Stroke> screen = show(p);
    emu::plotting::CalCompPlotter plotter{t.machine->supervisor()};
    FilmOutput film{area, plotter, t.machine->config().addresses.plotter};
    const FilmReport plotted = film.plot(p);
    film.finish();
    EXPECT_EQ(plotted.draws, 4U);
    EXPECT_EQ(plotted.clipped, 0U);
    const std::vector<dev::FilmFrame> frames = t.machine->plotter().take_frames();
    ASSERT_EQ(frames.size(), 1U);
    ASSERT_EQ(frames[0].strokes.size(), screen.size());
    ASSERT_EQ(screen.size(), 4U);
    for (std::size_t k = 0; k < screen.size(); ++k) {
        EXPECT_EQ(frames[0].strokes[k].x0, screen[k].x0) << k;
        EXPECT_EQ(frames[0].strokes[k].y0, screen[k].y0) << k;
        EXPECT_EQ(frames[0].strokes[k].x1, screen[k].x1) << k;
        EXPECT_EQ(frames[0].strokes[k].y1, screen[k].y1) << k;
    }
    EXPECT_EQ(frames[0].strokes[0].x0, 511);
    EXPECT_EQ(frames[0].strokes[0].y0, 469);
    free_placed(area, placed);
}

} // namespace
} // namespace anim
