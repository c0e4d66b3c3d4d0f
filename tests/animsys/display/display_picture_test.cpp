// Tests of pictures on the 2250 (animsys/display/picture_display.h): a UPIC in core becomes the
// expected list in the *G2250 block byte for byte and the expected strokes of the device's
// regeneration; skeletons (R-U3), hinge markers (FMT4), the FMT12 grid of 16 frames (R-V5), the
// buffer's limit, flicker (R-V4) and repeatability.
#include "animsys/core/upic_array.h"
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
using Bytes = std::vector<std::uint8_t>;

struct Rig {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    emu::Supervisor& supervisor = installation.machine->supervisor();
    dev::Display2250& device = installation.machine->display();
    ArrayArea area{supervisor};
    gfx::DisplayLibrary library{supervisor, installation.machine->config().addresses.display,
                                device};
    PictureDisplay display{area, library};

    Bytes buffer_bytes(std::uint32_t length) {
        const auto view =
            installation.machine->storage().view(area.address(display.buffer()), length);
        return {view.begin(), view.end()};
    }
    Bytes all_core() {
        const auto view =
            installation.machine->storage().view(0, installation.machine->storage().size());
        return {view.begin(), view.end()};
    }
    // A UPIC of one line from (x0, y0) to (x1, y1).
    ArrayHandle line(std::string_view b, double x0, double y0, double x1, double y1) {
        UpicArray upic = UpicArray::create(area, "", b, 2, 1);
        upic.add_point({.x = x0, .y = y0, .intensity = 0});
        upic.add_point({.x = x1, .y = y1, .intensity = 1});
        return upic.handle();
    }
    // A zigzag of n vectors across the picture area.
    ArrayHandle zigzag(std::string_view b, int n) {
        UpicArray upic = UpicArray::create(area, "", b, static_cast<std::uint16_t>(n + 1), 1);
        for (int k = 0; k <= n; ++k) {
            upic.add_point({.x = k % 2 == 0 ? -5.5 : 5.5, .y = -4.0 + 8.0 * k / n, .intensity = 1});
        }
        return upic.handle();
    }
};

std::uint16_t raster(double face_inches) {
    return static_cast<std::uint16_t>(gfx::to_units(face_inches) / 4);
}

TEST(PictureDisplay, RU1AOneLineUpicIsTheExpectedBufferAndStroke) {
    Rig t;
    const ArrayHandle h = t.line("LINE", -1.0, 0.0, 1.0, 0.5);
    const PictureReport r = t.display.show({.name = "LINE", .upics = {h}});
    // In the *G2250 block: 2A82 (Start Regeneration Timer), 2A02 (Set Mode absolute vector),
    // the first flesh row as a blanked datum (X'4000' | 1705, 2046: x -1 in, y 0), the second as
    // a vector datum (2387, 2217: x +1 in, y 0.5 in), 2AFF 0000 (transfer to the timer).
    EXPECT_EQ(t.buffer_bytes(20),
              (Bytes{0x2A, 0x82, 0x2A, 0x02, 0x46, 0xA9, 0x07, 0xFE, 0x09, 0x53,
                     0x08, 0xA9, 0x2A, 0xFF, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}));
    EXPECT_EQ(r.buffer_bytes, 16U);
    EXPECT_EQ(r.buffer_capacity, 8'192U);
    EXPECT_EQ(r.orders, 3U);
    EXPECT_EQ(r.vectors, 1U);
    EXPECT_EQ(r.moves, 1U);
    // The device regenerated exactly that: one stroke, raster units 1705/4 ... 2217/4.
    EXPECT_EQ(r.strokes, 1U);
    const auto& strokes = t.device.last_regeneration().strokes;
    ASSERT_EQ(strokes.size(), 1U);
    EXPECT_EQ(strokes[0].x0, 426);
    EXPECT_EQ(strokes[0].y0, 511);
    EXPECT_EQ(strokes[0].x1, 596);
    EXPECT_EQ(strokes[0].y1, 554);
    // The 2250's buffer holds the same 16 bytes after the Write channel program.
    const auto device_buffer = t.device.buffer();
    EXPECT_EQ(Bytes(device_buffer.begin(), device_buffer.begin() + 16), Bytes(t.buffer_bytes(16)));
    // Reading core, the orders and data, and the package's REAL*4 arithmetic on the unit: SGDSL's
    // scale and offset (DER, MER, SER an axis), each point mapped (LE, ME, AE), tested (4 CE)
    // and converted (ME, AE, IFIX an axis); + the call.
    EXPECT_EQ(r.cpu_ns, 577'280 + test::Area::linkage_ns_of(*t.installation.machine));
    EXPECT_EQ(r.load_ns, 80'500); // 16 bytes at a microsecond a byte, and 64.5 us every load takes
    EXPECT_EQ(r.regeneration_ns, 52'140);
    EXPECT_EQ(r.refresh_period_ns, 25 * emu::ns_per_ms);
    EXPECT_EQ(r.refresh_millihertz, 40'000U);
    EXPECT_FALSE(r.flicker);
    EXPECT_NE(r.text().find("16 of 8192 bytes"), std::string::npos);
}

// R-S9: line thickness and texture are ignored. An intensity above 1 (kept in the halfword for
// line quality, layouts.md section 2) is stored as given and draws the very list a 1 draws.
TEST(PictureDisplay, RS9LineQualityIsKeptButTheBeamIsOnlyOnOrOff) {
    Rig t;
    UpicArray thick = UpicArray::create(t.area, "", "THICK", 2, 1);
    thick.add_point({.x = -1.0, .y = 0.0, .intensity = 0});
    const int end = thick.add_point({.x = 1.0, .y = 0.5, .intensity = 32'767});
    EXPECT_EQ(thick.point(end).intensity, 32'767);
    const PictureReport r = t.display.show({.name = "THICK", .upics = {thick.handle()}});
    // The bytes of the one-line UPIC of RU1AOneLineUpicIsTheExpectedBufferAndStroke.
    EXPECT_EQ(t.buffer_bytes(16), (Bytes{0x2A, 0x82, 0x2A, 0x02, 0x46, 0xA9, 0x07, 0xFE, 0x09, 0x53,
                                         0x08, 0xA9, 0x2A, 0xFF, 0x00, 0x00}));
    EXPECT_EQ(r.buffer_bytes, 16U);
    EXPECT_EQ(r.vectors, 1U);
    EXPECT_EQ(r.strokes, 1U);
}

TEST(PictureDisplay, TheBufferIsAnIoBufferBlockOfTheArrayArea) {
    Rig t;
    EXPECT_EQ(t.area.kind(t.display.buffer()), ArrayKind::io_buffer);
    EXPECT_EQ(t.area.name(t.display.buffer()), "*G2250");
    EXPECT_EQ(t.area.capacity(t.display.buffer()), 8'192U);
    EXPECT_NE(t.area.core_map_text().find("*G2250"), std::string::npos);
    EXPECT_EQ(t.area.flags(t.display.buffer()) & flag_pinned, 0); // pinned only while in use
}

TEST(PictureDisplay, RU3TheSkeletonAddsOneVectorForEachAttachmentHinge) {
    Rig t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "TORSO", 4, 4);
    upic.set_point(UpicArray::pivot_row, {.x = 0.0, .y = 0.0, .intensity = 0});
    upic.add_hinge({.x = 0.0, .y = 2.0, .intensity = 0});   // row 3
    upic.add_hinge({.x = 1.0, .y = -1.0, .intensity = 0});  // row 4
    upic.add_hinge({.x = -1.0, .y = -1.0, .intensity = 0}); // row 5
    upic.add_point({.x = -1.0, .y = 2.0, .intensity = 0});
    upic.add_point({.x = 1.0, .y = 2.0, .intensity = 1});
    upic.add_point({.x = 1.0, .y = -1.0, .intensity = 1});
    upic.add_point({.x = -1.0, .y = -1.0, .intensity = 1});
    Picture picture{.name = "TORSO", .upics = {upic.handle()}};
    picture.options.skeleton = false;
    const PictureReport off = t.display.show(picture);
    picture.options.skeleton = true;
    const PictureReport on = t.display.show(picture);
    EXPECT_EQ(off.vectors, 3U);
    EXPECT_EQ(on.vectors, off.vectors + 3U); // HU - 1 = 3 attachment points
    EXPECT_EQ(on.strokes, off.strokes + 3U);
    EXPECT_EQ(on.buffer_bytes, off.buffer_bytes + 3U * 8U); // a positioning and a vector each
    // The last skeleton vector: the pivot to row 5.
    const auto& s = t.device.last_regeneration().strokes.back();
    EXPECT_EQ(s.x0, raster(0.0));
    EXPECT_EQ(s.y0, raster(0.0));
    EXPECT_EQ(s.x1, raster(-1.0));
    EXPECT_EQ(s.y1, raster(-1.0));
}

TEST(PictureDisplay, FMT4HingesWithIntensityOneGetMarkers) {
    Rig t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "ARM", 2, 3);
    upic.set_point(UpicArray::pivot_row, {.x = 0.5, .y = 0.5, .intensity = 1});
    upic.add_hinge({.x = 2.0, .y = 0.5, .intensity = 1});
    upic.add_hinge({.x = 3.0, .y = 0.5, .intensity = 0}); // not shown
    upic.add_point({.x = 0.0, .y = 0.0, .intensity = 0});
    upic.add_point({.x = 3.0, .y = 0.0, .intensity = 1});
    Picture picture{.name = "ARM", .upics = {upic.handle()}};
    picture.options.skeleton = false;
    picture.options.hinge_markers = false;
    const PictureReport plain = t.display.show(picture);
    picture.options.hinge_markers = true;
    const PictureReport marked = t.display.show(picture);
    EXPECT_EQ(marked.markers, 2U);
    EXPECT_EQ(marked.vectors, plain.vectors + 4U); // two crossed vectors a marker
    EXPECT_EQ(marked.strokes, plain.strokes + 4U);
    // The pivot's cross: 4 raster units each way of (0.5, 0.5).
    const auto& strokes = t.device.last_regeneration().strokes;
    ASSERT_EQ(strokes.size(), 5U);
    const int u = gfx::to_units(0.5);
    EXPECT_EQ(strokes[1].x0, (u - 16) / 4);
    EXPECT_EQ(strokes[1].x1, (u + 16) / 4);
    EXPECT_EQ(strokes[1].y0, u / 4);
    EXPECT_EQ(strokes[2].y0, (u - 16) / 4);
    EXPECT_EQ(strokes[2].y1, (u + 16) / 4);
}

// R-V4, R-S6: a stick figure, the skeletons alone. A UPIC with attachment hinges shows its
// skeleton vectors; an end limb (only its pivot) its stick from the pivot to its first flesh
// point.
TEST(PictureDisplay, RV4StickFiguresDrawOnlyTheSkeletons) {
    Rig t;
    UpicArray arm = UpicArray::create(t.area, "MAN1", "ARM", 3, 2);
    arm.set_point(UpicArray::pivot_row, {.x = 0.0, .y = 0.0, .intensity = 0});
    arm.add_hinge({.x = 2.0, .y = 0.0, .intensity = 0});
    arm.add_point({.x = 0.0, .y = 0.25, .intensity = 0});
    arm.add_point({.x = 2.0, .y = 0.25, .intensity = 1});
    arm.add_point({.x = 2.0, .y = -0.25, .intensity = 1});
    UpicArray hand = UpicArray::create(t.area, "MAN1", "HAND", 2, 1);
    hand.set_point(UpicArray::pivot_row, {.x = 2.0, .y = 0.0, .intensity = 0});
    hand.add_point({.x = 2.5, .y = 0.0, .intensity = 0});
    hand.add_point({.x = 2.5, .y = 0.5, .intensity = 1});
    Picture picture{.name = "STICK", .upics = {arm.handle(), hand.handle()}};
    picture.options.hinge_markers = false;
    const PictureReport full = t.display.show(picture);
    picture.options.flesh = false;
    const PictureReport stick = t.display.show(picture);
    EXPECT_EQ(full.vectors, 2U + 1U + 1U); // the arm's flesh, its skeleton, the hand's flesh
    EXPECT_EQ(stick.vectors, 2U);          // the arm's skeleton, the hand's stick
    EXPECT_LT(stick.buffer_bytes, full.buffer_bytes);
    const auto& s = t.device.last_regeneration().strokes.back();
    EXPECT_EQ(s.x0, raster(2.0));
    EXPECT_EQ(s.x1, raster(2.5));
    EXPECT_EQ(s.y1, raster(0.0));
}

TEST(PictureDisplay, RV5SixteenFramesFillTheFmt12Grid) {
    Rig t;
    const ArrayHandle h = t.line("DASH", -4.0, 0.0, 4.0, 0.0);
    std::vector<Picture> frames;
    for (int k = 0; k < 16; ++k) {
        frames.push_back(Picture{.name = "F" + std::to_string(k + 1), .upics = {h}});
    }
    FrameGrid grid;
    grid.labels = false;
    const PictureReport r = t.display.show_frames("DASH16", frames, grid);
    EXPECT_EQ(r.vectors, 16U);
    const auto& strokes = t.device.last_regeneration().strokes;
    ASSERT_EQ(strokes.size(), 16U);
    emu::CpuAccount account(t.supervisor.model());
    emu::Fpu fpu(account);
    for (int k = 0; k < 16; ++k) {
        // FMT12 cell k: 3 x 2.25 in, F1-F4 across the top row; the frame at a quarter scale
        // about the cell's centre, so the line from -4 to +4 in runs from 0.5 to 2.5 in into it.
        const double left = -6.0 + 3.0 * (k % 4);
        const double top = 4.5 - 2.25 * (k / 4);
        EXPECT_EQ(frame_cell(fpu, k), (gfx::Rect{left, top - 2.25, left + 3.0, top}));
        EXPECT_EQ(strokes[k].x0, raster(left + 0.5)) << "F" << k + 1;
        EXPECT_EQ(strokes[k].x1, raster(left + 2.5)) << "F" << k + 1;
        EXPECT_EQ(strokes[k].y0, raster(top - 1.125)) << "F" << k + 1;
        EXPECT_EQ(strokes[k].y1, raster(top - 1.125)) << "F" << k + 1;
    }
    // With the labels F1 ... F16: 9 x 2 + 7 x 3 = 39 characters.
    const PictureReport labelled = t.display.show_frames("DASH16", frames);
    EXPECT_EQ(labelled.characters, 39U);
    EXPECT_EQ(labelled.vectors, 16U);
    frames.push_back(frames.front());
    EXPECT_THROW(t.display.show_frames("DASH17", frames), ArrayError);
    EXPECT_THROW(frame_cell(fpu, 16), ArrayError);
}

TEST(PictureDisplay, RV5AFrameIsCutToItsCell) {
    Rig t;
    const ArrayHandle h = t.line("WIDE", -8.0, 0.0, 8.0, 0.0); // wider than the picture area
    const std::vector<Picture> frames{Picture{.name = "W", .upics = {h}}};
    FrameGrid grid;
    grid.labels = false;
    const PictureReport r = t.display.show_frames("WIDE", frames, grid);
    EXPECT_EQ(r.clipped, 1U);
    const auto& s = t.device.last_regeneration().strokes.at(0);
    EXPECT_EQ(s.x0, raster(-6.0));
    EXPECT_EQ(s.x1, raster(-3.0));
}

TEST(PictureDisplay, RV5AGridWhoseCornerIsNoShortValueIsRefused) {
    Rig t;
    emu::CpuAccount account(t.supervisor.model());
    emu::Fpu fpu(account);
    FrameGrid grid;
    grid.area.left = -5.9; // no exact short image: the cells would be computed from a rounding
    EXPECT_THROW(frame_cell(fpu, 0, grid), ArrayError);
    // A grid of short values: cells a quarter of it, computed on the unit (FLOAT, MER, AE).
    grid.area = gfx::Rect{-4.0, -3.0, 4.0, 3.0};
    EXPECT_EQ(frame_cell(fpu, 5, grid), (gfx::Rect{-2.0, 0.0, 0.0, 1.5}));
}

TEST(PictureDisplay, APictureTooBigForTheBufferIsRefusedAndCoreIsUnchanged) {
    Rig t;
    const ArrayHandle h = t.zigzag("BIG", 2'100); // 2 + 2 + 4 + 8,400 + 4 bytes
    const Bytes before = t.all_core();
    try {
        t.display.show({.name = "BIG", .upics = {h}});
        FAIL() << "no error";
    } catch (const DisplayBufferFull& e) {
        EXPECT_EQ(e.bytes(), 8'412U);
        EXPECT_EQ(e.capacity(), 8'192U);
        const std::string text = e.what();
        EXPECT_NE(text.find("PICTURE BIG"), std::string::npos) << text;
        EXPECT_NE(text.find("8412 BYTES"), std::string::npos) << text;
    }
    EXPECT_EQ(t.all_core(), before);
    EXPECT_EQ(t.device.regenerations(), 0U);
}

TEST(PictureDisplay, RV4TwoThousandLongVectorsFlickerAndTwentyDoNot) {
    Rig t;
    const ArrayHandle big = t.zigzag("BIG", 2'000);
    const ArrayHandle small = t.zigzag("SMALL", 20);
    const PictureReport r20 = t.display.show({.name = "SMALL", .upics = {small}});
    EXPECT_EQ(r20.vectors, 20U);
    EXPECT_FALSE(r20.flicker);
    EXPECT_EQ(r20.refresh_millihertz, 40'000U);
    const PictureReport r2000 = t.display.show({.name = "BIG", .upics = {big}});
    EXPECT_EQ(r2000.vectors, 2'000U);
    EXPECT_EQ(r2000.buffer_bytes, 8'012U); // the thesis's 8K buffer for a 2,000-point frame
    EXPECT_EQ(r2000.strokes, 2'000U);
    EXPECT_TRUE(r2000.flicker);
    // The device's rule: flicker when the refresh period exceeds its flicker period.
    for (const PictureReport* r : {&r20, &r2000}) {
        EXPECT_EQ(r->flicker, r->refresh_period_ns > t.device.config().flicker_period_ns);
        EXPECT_EQ(r->refresh_period_ns, std::max(r->regeneration_ns, 25 * emu::ns_per_ms));
    }
    // A hundred times the vectors: 96 times the regeneration, 89 times the CPU time; the loads
    // are 92 and 8,012 bytes at a microsecond a byte, and 64.5 us each.
    EXPECT_EQ(r20.regeneration_ns, 1'921'526);
    EXPECT_EQ(r2000.regeneration_ns, 184'544'846);
    EXPECT_EQ(r20.load_ns, 156'500);
    EXPECT_EQ(r2000.load_ns, 8'076'500);
    // Each with its one call of trace_picture.
    const emu::Ticks call = test::Area::linkage_ns_of(*t.installation.machine);
    EXPECT_EQ(r20.cpu_ns, 3'675'520 + call);
    EXPECT_EQ(r2000.cpu_ns, 327'326'320 + call);
}

TEST(PictureDisplay, APictureShownTwiceGivesTheSameBytesAndTimes) {
    Rig t;
    const ArrayHandle a = t.line("A", -3.0, -2.0, 3.0, 2.0);
    const ArrayHandle b = t.zigzag("B", 30);
    const Picture picture{.name = "TWICE", .upics = {a, b}, .options = {.title = "TWICE 1"}};
    const PictureReport first = t.display.show(picture);
    const Bytes bytes = t.buffer_bytes(first.buffer_bytes);
    const PictureReport second = t.display.show(picture);
    EXPECT_EQ(t.buffer_bytes(second.buffer_bytes), bytes);
    EXPECT_EQ(second.text(), first.text());
    EXPECT_EQ(second.cpu_ns, first.cpu_ns);
    EXPECT_EQ(second.load_ns, first.load_ns);
    EXPECT_EQ(second.regeneration_ns, first.regeneration_ns);
    EXPECT_EQ(second.strokes, first.strokes);
    EXPECT_EQ(first.characters, 7U);
}

TEST(PictureDisplay, TheTitleIsCentredAboveThePictureArea) {
    Rig t;
    const Picture picture{.name = "T", .upics = {}, .options = {.title = "AB"}};
    const PictureReport r = t.display.show(picture);
    // Two characters of 14 RU: the first cell's top left at -14/85.25 in, y +5.5 in.
    const int x = gfx::to_units(-gfx::character_pitch_inches());
    const int y = gfx::to_units(5.5);
    EXPECT_EQ(t.buffer_bytes(14),
              (Bytes{0x2A, 0x82, 0x2A, 0x02, static_cast<std::uint8_t>(0x40 | (x >> 8)),
                     static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y >> 8),
                     static_cast<std::uint8_t>(y), 0x2A, 0x40, 0xC1, 0xC2, 0x2A, 0xFF}));
    EXPECT_EQ(r.characters, 2U);
    EXPECT_EQ(r.strokes, 14U); // the strokes of A and B
    for (const auto& s : t.device.last_regeneration().strokes) {
        EXPECT_GT(s.y0, 895); // above the picture area
    }
    EXPECT_THROW(t.display.show({.name = "T", .upics = {}, .options = {.title = "lower"}}),
                 ArrayError);
    EXPECT_THROW(
        t.display.show({.name = "T", .upics = {}, .options = {.title = std::string(65, 'A')}}),
        ArrayError);
}

TEST(PictureDisplay, AListOfArraysThatAreNotUpicsIsRefused) {
    Rig t;
    const ArrayHandle h = t.line("GONE", 0, 0, 1, 1);
    t.area.free(h);
    try {
        t.display.show({.name = "MAN1", .upics = {h}});
        FAIL() << "no error";
    } catch (const ArrayError& e) {
        EXPECT_NE(std::string(e.what()).find("picture MAN1: array 1"), std::string::npos);
    }
    const ArrayHandle w = t.area.reserve_work_area(64);
    EXPECT_THROW(t.display.show({.name = "MAN1", .upics = {w}}), ArrayError);
    EXPECT_EQ(t.device.regenerations(), 0U);
}

} // namespace
} // namespace anim
