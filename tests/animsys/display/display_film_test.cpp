// Tests of pictures on film (animsys/display/film_output.h): the CalComp 835 frame of a picture has
// the strokes of the 2250 picture on the 1,024-point raster, point for point, one film frame per
// picture, the FMT12 grid on film (R-V5), and the skeleton option (R-U3) on both.
#include "animsys/core/upic_array.h"
#include "animsys/display/film_output.h"
#include "animsys/display/picture_display.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

namespace gfx = emu::graphics;

emu::InstallationConfig tv_lens() {
    emu::InstallationConfig config;
    config.plotter.lens = dev::Lens::tv; // 4:3, the picture area's aspect
    return config;
}

struct Rig {
    emu::test::TestInstallation installation{anim::test::animation_config(tv_lens())};
    emu::Supervisor& supervisor = installation.machine->supervisor();
    ArrayArea area{supervisor};
    gfx::DisplayLibrary library{supervisor, installation.machine->config().addresses.display,
                                installation.machine->display()};
    PictureDisplay display{area, library};
    emu::plotting::CalCompPlotter plotter{supervisor};
    FilmOutput film{area, plotter, installation.machine->config().addresses.plotter};

    // A little figure: a square body, a leg past the picture area's edge, hinges.
    ArrayHandle figure() {
        UpicArray upic = UpicArray::create(area, "MAN1", "BODY", 8, 3);
        upic.set_point(UpicArray::pivot_row, {.x = 0.0, .y = -1.0, .intensity = 1});
        upic.add_hinge({.x = 0.0, .y = 1.0, .intensity = 1});
        upic.add_hinge({.x = 1.0, .y = -1.0, .intensity = 0});
        const double square[][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
        for (const auto& p : square) {
            upic.add_point({.x = p[0], .y = p[1], .intensity = 1});
        }
        upic.add_point({.x = 0.3, .y = -1.0, .intensity = 0});
        upic.add_point({.x = 0.7, .y = -5.5, .intensity = 1});  // cut at y = -4.5
        upic.add_point({.x = 5.0, .y = 3.333, .intensity = 2}); // line quality 2: drawn as 1
        return upic.handle();
    }
};

// The same raster point: the 835 quantises the 2250's units as the 2250 does.
bool same(int a, int b) {
    return a == b;
}

TEST(FilmOutput, TheFilmFrameHasTheStrokesOfThe2250Picture) {
    Rig t;
    const Picture picture{.name = "BODY", .upics = {t.figure()}};
    const PictureReport shown = t.display.show(picture);
    const std::vector<dev::Stroke> screen =
        t.installation.machine->display().last_regeneration().strokes;
    const FilmReport plotted = t.film.plot(picture);
    t.film.finish();
    const std::vector<dev::FilmFrame> frames = t.installation.machine->plotter().take_frames();
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(plotted.frame, 1U);
    EXPECT_EQ(plotted.draws, shown.vectors);
    EXPECT_EQ(plotted.clipped, shown.clipped);
    // The tracing and its one call (trace_picture, from FILM down to SEQ's routine).
    // The 2250's REAL*4 map, scissor and units for every point, FLOAT(U) / 400. for each PLOT
    // argument, and the CalComp library's own arithmetic (plot_library_test's listing).
    EXPECT_EQ(plotted.cpu_ns, 7'109'840 + test::Area::linkage_ns_of(*t.installation.machine));
    const auto& film = frames[0].strokes;
    ASSERT_EQ(film.size(), screen.size());
    ASSERT_EQ(screen.size(), shown.strokes);
    for (std::size_t k = 0; k < film.size(); ++k) {
        EXPECT_TRUE(same(film[k].x0, screen[k].x0) && same(film[k].y0, screen[k].y0) &&
                    same(film[k].x1, screen[k].x1) && same(film[k].y1, screen[k].y1))
            << "stroke " << k << ": film (" << film[k].x0 << "," << film[k].y0 << ")-("
            << film[k].x1 << "," << film[k].y1 << "), 2250 (" << screen[k].x0 << "," << screen[k].y0
            << ")-(" << screen[k].x1 << "," << screen[k].y1 << ")";
    }
}

TEST(FilmOutput, RU3OneFilmFramePerPictureWithTheSkeletonOption) {
    Rig t;
    const ArrayHandle body = t.figure();
    Picture picture{.name = "BODY", .upics = {body}};
    picture.options.skeleton = false;
    picture.options.hinge_markers = false;
    const FilmReport plain = t.film.plot(picture);
    picture.options.skeleton = true;
    const FilmReport skeleton = t.film.plot(picture);
    t.film.finish();
    const std::vector<dev::FilmFrame> frames = t.installation.machine->plotter().take_frames();
    ASSERT_EQ(frames.size(), 2U);
    EXPECT_EQ(skeleton.frame, 2U);
    EXPECT_EQ(skeleton.draws, plain.draws + 2U); // two attachment points
    EXPECT_EQ(frames[1].strokes.size(), frames[0].strokes.size() + 2U);
}

TEST(FilmOutput, RV5TheFmt12GridOnFilm) {
    Rig t;
    UpicArray dash = UpicArray::create(t.area, "", "DASH", 2, 1);
    dash.add_point({.x = -4.0, .y = 0.0, .intensity = 0});
    dash.add_point({.x = 4.0, .y = 0.0, .intensity = 1});
    std::vector<Picture> frames(16, Picture{.name = "D", .upics = {dash.handle()}});
    FrameGrid grid;
    grid.labels = false;
    const PictureReport shown = t.display.show_frames("DASH16", frames, grid);
    const auto screen = t.installation.machine->display().last_regeneration().strokes;
    const FilmReport plotted = t.film.plot_frames("DASH16", frames, grid);
    t.film.finish();
    const auto film = t.installation.machine->plotter().take_frames();
    ASSERT_EQ(film.size(), 1U);
    EXPECT_EQ(plotted.draws, 16U);
    ASSERT_EQ(film[0].strokes.size(), 16U);
    ASSERT_EQ(screen.size(), shown.strokes);
    for (std::size_t k = 0; k < 16; ++k) {
        EXPECT_TRUE(same(film[0].strokes[k].x0, screen[k].x0) &&
                    same(film[0].strokes[k].y1, screen[k].y1))
            << "F" << k + 1;
    }
}

} // namespace
} // namespace anim
