// Tests of the phosphor rasteriser (frontend/raster/phosphor_raster.h) and the
// stroke-list text format: determinism, where a stroke lights, intensity, persistence, sizes.
#include "frontend/raster/phosphor_raster.h"
#include "frontend/raster/stroke_text.h"

#include <cmath>
#include <gtest/gtest.h>

namespace {

using front::Image;
using front::PhosphorScreen;
using front::render;

dev::Stroke line(int x0, int y0, int x1, int y1, int intensity = 255) {
    dev::Stroke s;
    s.x0 = static_cast<std::uint16_t>(x0);
    s.y0 = static_cast<std::uint16_t>(y0);
    s.x1 = static_cast<std::uint16_t>(x1);
    s.y1 = static_cast<std::uint16_t>(y1);
    s.intensity = static_cast<std::uint8_t>(intensity);
    return s;
}

int green(const Image& image, int x, int y) {
    return image.at(x, y)[1];
}

bool dark(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return p[0] == 0 && p[1] == 0 && p[2] == 0;
}

std::vector<dev::Stroke> picture() {
    return {line(100, 100, 900, 100), line(900, 100, 900, 900), line(900, 900, 100, 100),
            line(512, 700, 512, 700, 200), line(0, 1023, 1023, 0, 90)};
}

TEST(PhosphorRaster, SameStrokesGiveTheSameBytes) {
    const auto strokes = picture();
    const Image a = render(strokes, 1024);
    const Image b = render(strokes, 1024);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(a.width, 1024);
    EXPECT_EQ(a.height, 1024);
    EXPECT_EQ(a.channels, 3);
}

TEST(PhosphorRaster, AHorizontalVectorLightsItsRowAndNothingFarFromIt) {
    // y = 512 in raster units is image row 1023 - 512 = 511 at 1024 x 1024.
    const std::vector<dev::Stroke> strokes{line(100, 512, 900, 512)};
    const Image image = render(strokes, 1024);
    for (int x = 110; x <= 890; x += 20) {
        EXPECT_GT(green(image, x, 511), 200) << "x " << x;
    }
    EXPECT_GT(green(image, 500, 511), green(image, 500, 505)); // the core outshines the glow
    EXPECT_GT(green(image, 500, 505), 0);                      // and the glow is there
    // Beyond the glow's reach (a few sigma) the face is untouched.
    for (int y = 0; y < 1024; ++y) {
        for (int x = 0; x < 1024; ++x) {
            const bool near = x >= 100 - 20 && x <= 900 + 20 && std::abs(y - 511) <= 20;
            if (!near) {
                ASSERT_TRUE(dark(image, x, y)) << x << "," << y;
            }
        }
    }
}

TEST(PhosphorRaster, TheOriginIsTheLowerLeft) {
    const std::vector<dev::Stroke> strokes{line(0, 1023, 0, 1023), line(1023, 0, 1023, 0)};
    const Image image = render(strokes, 512);
    EXPECT_GT(green(image, 0, 0), 100);     // (0, 1023): top left
    EXPECT_GT(green(image, 511, 511), 100); // (1023, 0): bottom right
    EXPECT_TRUE(dark(image, 0, 511));
    EXPECT_TRUE(dark(image, 511, 0));
}

TEST(PhosphorRaster, BrighterIntensityGivesBrighterPixels) {
    int previous = -1;
    for (int intensity : {0, 60, 120, 180, 255}) {
        const std::vector<dev::Stroke> strokes{line(200, 300, 800, 300, intensity)};
        const Image image = render(strokes, 1024);
        const int g = green(image, 500, 1023 - 300);
        EXPECT_GT(g, previous) << "intensity " << intensity;
        EXPECT_GT(g, 0) << "intensity 0 is the lowest level, not off";
        previous = g;
    }
}

TEST(PhosphorRaster, APointIsARoundDot) {
    const std::vector<dev::Stroke> strokes{line(512, 512, 512, 512)};
    const Image image = render(strokes, 1024);
    EXPECT_GT(green(image, 512, 511), 200);
    EXPECT_NEAR(green(image, 522, 511), green(image, 512, 501), 2); // round
    EXPECT_TRUE(dark(image, 560, 511));
}

TEST(PhosphorRaster, LinesAreAntialiased) {
    // A shallow diagonal: between rows the core shades smoothly, no all-or-nothing steps.
    const std::vector<dev::Stroke> strokes{line(100, 500, 900, 540)};
    const Image image = render(strokes, 1024);
    int partial = 0;
    for (int y = 470; y < 560; ++y) {
        const int g = green(image, 500, 1023 - y);
        partial += g > 40 && g < 200 ? 1 : 0;
    }
    EXPECT_GE(partial, 2);
}

TEST(PhosphorRaster, OverlappingStrokesAddTheirLight) {
    const std::vector<dev::Stroke> one{line(200, 400, 800, 400, 60)};
    const std::vector<dev::Stroke> two{line(200, 400, 800, 400, 60), line(200, 400, 800, 400, 60)};
    EXPECT_GT(green(render(two, 1024), 500, 623), green(render(one, 1024), 500, 623));
}

TEST(PhosphorRaster, EverySquareSizeShowsTheSamePicture) {
    const std::vector<dev::Stroke> strokes{line(256, 768, 768, 768)};
    for (int size : {256, 512, 1024, 2048}) {
        const Image image = render(strokes, size);
        ASSERT_EQ(image.width, size);
        ASSERT_EQ(image.height, size);
        const int row = size / 4 - (size >= 1024 ? 1 : 0); // y 768 of 1024 at a quarter down
        int best = 0;
        for (int y = row - 1; y <= row + 1; ++y) {
            best = std::max(best, green(image, size / 2, y));
        }
        EXPECT_GT(best, 120) << "size " << size;
        EXPECT_TRUE(dark(image, size / 2, size * 3 / 4)) << "size " << size;
    }
}

TEST(PhosphorScreen, ASteadyPictureLooksLikeTheStatelessRender) {
    PhosphorScreen screen(512);
    dev::Regeneration regen;
    regen.strokes = picture();
    regen.report.refresh_period_ns = 25 * emu::ns_per_ms;
    for (int i = 0; i < 5; ++i) {
        regen.started_ns = static_cast<emu::Ticks>(i) * 25 * emu::ns_per_ms;
        screen.expose(regen);
    }
    EXPECT_EQ(screen.image().pixels, render(regen.strokes, 512).pixels);
}

TEST(PhosphorScreen, AVanishedPictureFadesWithTheRefreshPeriod) {
    PhosphorScreen screen(512);
    dev::Regeneration first;
    first.strokes = {line(100, 512, 900, 512)};
    screen.expose(first);
    const float lit = screen.energy()[255 * 512 + 256];
    ASSERT_GT(lit, 0.5f);

    dev::Regeneration empty;
    empty.started_ns = 25 * emu::ns_per_ms; // one 40 Hz frame later
    screen.expose(empty);
    const float after_one = screen.energy()[255 * 512 + 256];
    EXPECT_NEAR(after_one / lit, std::exp2(-25.0 / 20.0), 1e-4);
    EXPECT_GT(green(screen.image(), 256, 255), 0);

    empty.started_ns += 500 * emu::ns_per_ms; // half a second of nothing
    screen.expose(empty);
    EXPECT_LT(screen.energy()[255 * 512 + 256], lit * 1e-6f);
    EXPECT_TRUE(dark(screen.image(), 256, 255));
}

TEST(PhosphorScreen, WithoutStartTimesTheReportsRefreshPeriodIsUsed) {
    PhosphorScreen screen(256);
    dev::Regeneration regen;
    regen.strokes = {line(100, 512, 900, 512)};
    screen.expose(regen);
    const float lit = screen.energy()[127 * 256 + 128];
    dev::Regeneration next;
    next.report.refresh_period_ns = 40 * emu::ns_per_ms;
    screen.expose(next);
    EXPECT_NEAR(screen.energy()[127 * 256 + 128] / lit, 0.25, 1e-4);
}

TEST(PhosphorRaster, RgbaAndTheBezel) {
    const auto energy = front::expose_strokes(picture(), 128);
    const Image rgba = front::tone_map(energy, 128, {}, 4);
    EXPECT_EQ(rgba.channels, 4);
    EXPECT_EQ(rgba.at(5, 5)[3], 255);
    const Image framed = front::frame_face(render(picture(), 128), 16);
    EXPECT_EQ(framed.width, 160);
    EXPECT_EQ(framed.at(0, 0)[0], 70);
    EXPECT_EQ(framed.at(16, 16)[1], render(picture(), 128).at(0, 0)[1]);
}

TEST(StrokeText, RoundTrips) {
    auto strokes = picture();
    strokes[1].detectable = true;
    strokes[1].buffer_address = 0x1F2;
    strokes[1].at_ns = 123456;
    const std::string text = front::format_strokes(strokes);
    const auto read = front::parse_strokes(text);
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(read.strokes, strokes);
}

TEST(StrokeText, ReportsTheBadLine) {
    const auto read = front::parse_strokes("# c\n1 2 3 4 255 0 0 0\n\n1 2 3 2000 255 0 0 0\n");
    EXPECT_FALSE(read.ok());
    EXPECT_EQ(read.error, "line 4: coordinate off the face");
    EXPECT_FALSE(front::parse_strokes("1 2 3 4 255 0 0\n").ok());
    EXPECT_FALSE(front::parse_strokes("1 2 3 4 255 0 0 0 9\n").ok());
}

} // namespace
