// Tests of the 2250 graphics library (emulator/graphics/display_library.h): the mapping of the
// picture area onto the raster, the orders and data of a graphic data set byte for byte
// (docs/display-2250.md, "Orders"), the count pass, the buffer's end, scissoring, text, and
// the load and regeneration figures from the device.
#include "emulator/graphics/display_library.h"
#include "emulator/graphics/screen_pen.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace emu::graphics {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Rig {
    emu::test::TestInstallation installation;
    Supervisor& supervisor = installation.machine->supervisor();
    dev::Display2250& device = installation.machine->display();
    DisplayLibrary library{supervisor, installation.machine->config().addresses.display, device};
    std::uint32_t buffer = supervisor.allocate_resident("TEST GDS", 256);
    Bytes bytes(std::uint32_t length) {
        const auto view = installation.machine->storage().view(buffer, length);
        return {view.begin(), view.end()};
    }
};

TEST(DisplayLibrary, ThePictureAreaIsCentredOnTheFace) {
    // 341 buffer units an inch about 2046: -6 in is 0, +6 in is 4092 (raster unit 1023).
    EXPECT_EQ(to_units(-6.0), 0);
    EXPECT_EQ(to_units(6.0), 4092);
    EXPECT_EQ(to_units(6.0) / units_per_raster_unit, 1023);
    EXPECT_EQ(to_units(0.0), 2046);
    // The 4:3 area: y from -4.5 (raster 128) to +4.5 (raster 895).
    EXPECT_EQ(to_units(-4.5), 512);
    EXPECT_EQ(to_units(4.5), 3581);
    EXPECT_EQ(to_units(-4.5) / 4, 128);
    EXPECT_EQ(to_units(4.5) / 4, 895);
}

TEST(DisplayLibrary, TheConstantsAreTheCompilersImages) {
    EXPECT_EQ(units_per_inch_short, Real4::constant(341.0));
    EXPECT_EQ(centre_and_half_short, Real4::constant(2046.5));
    EXPECT_EQ(face_short.left, Real4::constant(-6.0));
    EXPECT_EQ(face_short.top, Real4::constant(6.0));
    const ViewportMap m = default_viewport_map();
    EXPECT_EQ(m.scale_x, Real4::constant(1.0));
    EXPECT_EQ(m.offset_y, Real4::constant(0.0));
    EXPECT_EQ(m.screen.bottom, Real4::constant(-4.5));
}

TEST(DisplayLibrary, UnitsAreConvertedOnTheUnitAndTruncateTowardZero) {
    emu::test::TestInstallation installation;
    Fpu fpu(installation.machine->supervisor());
    // Exact wherever 341 v is: every positive face coordinate (the truncated product keeps 12
    // bits of fraction, and 0.5 is among them, so the rounding by + 0.5 sees the same half).
    EXPECT_EQ(to_units(fpu, Real4::constant(0.5)), 2217);
    EXPECT_EQ(to_units(fpu, Real4::constant(6.0)), 4092);
    EXPECT_EQ(to_units(fpu, Real4::constant(-6.0)), 0);
    // A negative one: V = X'C1101205' = -1.01205 (hex) = -1.004399...; 341 V = -342.500160...
    // exactly, so floor(2046.5 + 341 V) = floor(1703.99984) = 1703. ME keeps six digits of the
    // magnitude, X'156.800' (the fraction .500160... is .800A9 in hex): -342.5, and 2046.5 -
    // 342.5 = 1704.0, IFIX 1704: one buffer unit above the exact value.
    const Real4 v = Real4::from_bits(0xC110'1205);
    EXPECT_EQ(to_units(v.to_double()), 1703);
    EXPECT_EQ(to_units(fpu, v), 1704);
}

TEST(DisplayLibrary, AViewportCornerThatIsNoShortValueIsRefused) {
    Rig t;
    t.library.begin(t.buffer, 256);
    // 0.1 has no exact short image: a corner computed on the host, not by the program.
    EXPECT_THROW(
        t.library.set_viewport(Viewport{.window = {-6.0, -4.5, 0.1, 4.5}, .screen = picture_area}),
        GraphicsError);
    EXPECT_EQ(t.library.viewport(), Viewport{}); // the old one stands
}

TEST(DisplayLibrary, APolylineIsOnePositioningAndOneAbsoluteVectorAPoint) {
    Rig t;
    t.library.begin(t.buffer, 256);
    t.library.move(-1.0, 0.0);
    t.library.draw(1.0, 0.5);
    t.library.draw(1.0, -0.5);
    EXPECT_EQ(t.library.end(), 20U);
    // 2A82 timer, 2A02 absolute vector mode, the blanked datum X'4000' | 1705, 2046, two
    // vectors (2387, 2217) and (2387, 1876), the transfer back to 0.
    EXPECT_EQ(t.bytes(20), (Bytes{0x2A, 0x82, 0x2A, 0x02, 0x46, 0xA9, 0x07, 0xFE, 0x09, 0x53,
                                  0x08, 0xA9, 0x09, 0x53, 0x07, 0x54, 0x2A, 0xFF, 0x00, 0x00}));
    const GdsCounts& c = t.library.counts();
    EXPECT_EQ(c.orders, 3U);
    EXPECT_EQ(c.vectors, 2U);
    EXPECT_EQ(c.moves, 1U);
    const Ticks load = t.library.execute();
    EXPECT_EQ(load, 84'500); // 20 bytes at a microsecond a byte, and 64.5 us every load takes
    const RegenerationFigures f = t.library.measure();
    EXPECT_EQ(f.strokes, 2U);
    EXPECT_EQ(f.refresh_period_ns, 25 * ns_per_ms); // the timer order: 40 a second
    EXPECT_EQ(f.refresh_millihertz, 40'000U);
    EXPECT_FALSE(f.flicker);
    const auto& strokes = t.device.last_regeneration().strokes;
    ASSERT_EQ(strokes.size(), 2U);
    EXPECT_EQ(strokes[0], (dev::Stroke{.x0 = 426,
                                       .y0 = 511,
                                       .x1 = 596,
                                       .y1 = 554,
                                       .buffer_address = 8,
                                       .at_ns = strokes[0].at_ns}));
    EXPECT_EQ(strokes[1].x1, 596);
    EXPECT_EQ(strokes[1].y1, 469);
}

TEST(DisplayLibrary, PointsAndTextChangeTheMode) {
    Rig t;
    t.library.begin(t.buffer, 256);
    t.library.point(0.0, 0.0);
    t.library.text(-1.0, 0.0, "A1");
    t.library.text(1.0, 0.0, "B");
    t.library.move(0.0, 0.0);
    t.library.draw(0.0, 1.0);
    t.library.end();
    EXPECT_EQ(t.bytes(40), (Bytes{0x2A, 0x82,                         // timer
                                  0x2A, 0x00, 0x07, 0xFE, 0x07, 0xFE, // point mode, (2046, 2046)
                                  0x46, 0xA9, 0x07, 0xFE,             // blanked to (1705, 2046)
                                  0x2A, 0x40, 0xC1, 0xF1,             // character mode, "A1"
                                  0x2A, 0x02, 0x49, 0x53, 0x07, 0xFE, // vector mode, blanked
                                  0x2A, 0x40, 0xC2, 0x00,             // "B", padded with a null
                                  0x2A, 0x02, 0x47, 0xFE, 0x07, 0xFE, // blanked to the centre
                                  0x07, 0xFE, 0x09, 0x53,             // the vector up 1 in
                                  0x2A, 0xFF, 0x00, 0x00}));          // transfer to 0
    EXPECT_EQ(t.library.counts().characters, 3U);
    EXPECT_EQ(t.library.counts().points, 1U);
    t.library.execute();
    const RegenerationFigures f = t.library.measure();
    EXPECT_EQ(f.characters, 3U);
    EXPECT_EQ(f.strokes, 19U); // a point, the glyphs' strokes, a vector
}

TEST(DisplayLibrary, ACountPassStoresAndChargesNothing) {
    Rig t;
    const Bytes before = t.bytes(256);
    const Ticks cpu = t.supervisor.cpu().total_ns();
    t.library.begin(t.buffer, 256, GdsPass::count);
    for (int k = 0; k < 100; ++k) {
        t.library.move(-5.0, 0.0);
        t.library.draw(5.0, 0.01 * k);
    }
    EXPECT_EQ(t.library.end(), 2U + 2U + 100U * 8U + 4U); // past 256: counted, not refused
    EXPECT_EQ(t.bytes(256), before);
    EXPECT_EQ(t.supervisor.cpu().total_ns(), cpu);
    EXPECT_THROW(t.library.execute(), GraphicsError); // nothing stored to load
}

TEST(DisplayLibrary, TheBufferEndIsAClearError) {
    Rig t;
    const Bytes before = t.bytes(32);
    t.library.begin(t.buffer, 16);
    t.library.move(-1.0, 0.0);
    t.library.draw(1.0, 0.0); // 12 bytes so far
    t.library.draw(1.0, 1.0); // 16: the buffer is full
    try {
        t.library.end(); // the transfer order does not fit
        FAIL() << "no overflow";
    } catch (const BufferOverflow& e) {
        EXPECT_EQ(e.bytes_needed(), 20U);
        EXPECT_EQ(e.capacity(), 16U);
        EXPECT_NE(std::string(e.what()).find("NEEDS 20 BYTES"), std::string::npos);
    }
    const Bytes after = t.bytes(32);
    EXPECT_EQ(Bytes(after.begin() + 16, after.end()), Bytes(before.begin() + 16, before.end()));
    EXPECT_TRUE(t.library.open());
    EXPECT_THROW(t.library.begin(t.buffer + 1, 16), GraphicsError);
    EXPECT_THROW(t.library.begin(t.buffer, 6), GraphicsError);
}

TEST(DisplayLibrary, VectorsAreCutToTheViewport) {
    Rig t;
    t.library.begin(t.buffer, 256);
    t.library.move(-8.0, 0.0);
    t.library.draw(0.0, 0.0); // cut at x = -6
    t.library.move(0.0, 5.0);
    t.library.draw(1.0, 5.0); // wholly above the picture area: dropped
    t.library.end();
    EXPECT_EQ(t.bytes(16), (Bytes{0x2A, 0x82, 0x2A, 0x02, 0x40, 0x00, 0x07, 0xFE, 0x07, 0xFE, 0x07,
                                  0xFE, 0x2A, 0xFF, 0x00, 0x00}));
    EXPECT_EQ(t.library.counts().clipped, 2U);
    EXPECT_EQ(t.library.counts().vectors, 1U);
}

TEST(DisplayLibrary, AViewportScalesAboutItsScreen) {
    Rig t;
    t.library.begin(t.buffer, 256);
    // The picture area into the top left quarter-scale cell (FMT12's F1).
    t.library.set_viewport({.window = picture_area, .screen = {-6.0, 2.25, -3.0, 4.5}});
    t.library.move(-6.0, 0.0);
    t.library.draw(6.0, 0.0);
    t.library.end();
    // From (-6, 3.375) to (-3, 3.375): units 0 and 1023, 2046 + 1150.875 + 0.5 = 3197.
    EXPECT_EQ(t.bytes(12),
              (Bytes{0x2A, 0x82, 0x2A, 0x02, 0x40, 0x00, 0x0C, 0x7D, 0x03, 0xFF, 0x0C, 0x7D}));
    EXPECT_THROW(t.library.set_viewport({.window = picture_area, .screen = {-7, 0, 0, 1}}),
                 GraphicsError);
}

TEST(DisplayLibrary, TextOutsideTheCharacterSetIsRefused) {
    Rig t;
    t.library.begin(t.buffer, 256);
    EXPECT_THROW(t.library.text(0.0, 0.0, "MAN1 walks"), GraphicsError);
    EXPECT_THROW(t.library.text(0.0, 7.0, "MAN1"), GraphicsError);
    EXPECT_EQ(t.library.counts().bytes, 2U); // only the timer order
}

} // namespace
} // namespace emu::graphics
