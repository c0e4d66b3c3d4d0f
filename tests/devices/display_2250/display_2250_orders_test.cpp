// IBM 2250 Model 1 regeneration: orders decode and execute to golden stroke lists, and the
// beam timing of known order lists matches the GA27-2721 p.27 formula exactly (8 us to 16 RU,
// then 8 + 92 (N - 16) / 1007 us, rounded to the ns; 1 us per lit point; 2 us per byte pair).
#include "devices/display_2250/display_2250_font.h"
#include "tests/devices/display_2250/display_rig.h"

#include <gtest/gtest.h>

namespace {

using dev::Order;
using dev::RegenerationEnd;
using dev::Stroke;
using test::BufferImage;
using test::DisplayRig;

Stroke lit(std::uint16_t x0, std::uint16_t y0, std::uint16_t x1, std::uint16_t y1,
           std::uint16_t address, emu::Ticks at, bool detectable = false) {
    return Stroke{.x0 = x0,
                  .y0 = y0,
                  .x1 = x1,
                  .y1 = y1,
                  .intensity = 255,
                  .detectable = detectable,
                  .buffer_address = address,
                  .at_ns = at};
}

TEST(Display2250Orders, PositioningTimeFollowsTheFormula) {
    EXPECT_EQ(dev::positioning_ns(0), 8'000u);
    EXPECT_EQ(dev::positioning_ns(16), 8'000u);
    EXPECT_EQ(dev::positioning_ns(17), 8'091u);   // 8 + 92/1007 us = 8.09136 us
    EXPECT_EQ(dev::positioning_ns(100), 15'674u); // 8 + 92*84/1007 = 15.67428 us
    EXPECT_EQ(dev::positioning_ns(1023), 100'000u);
}

TEST(Display2250Orders, AbsoluteVectorsGiveTheGoldenStrokeList) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .move(100, 100)                  // at 4
        .draw(300, 100)                  // at 8
        .draw(300, 300)                  // at 12
        .order(Order::transfer, 0x0000); // at 16
    rig.load_and_start(image);
    rig.regenerations(1);
    const dev::Regeneration& r = rig.display.last_regeneration();
    // SRT 2 us, Set Mode 2 us, move N=100 15.674 us, two vectors N=200 24.810 us, transfer 4 us.
    const std::vector<Stroke> golden{lit(100, 100, 300, 100, 8, 19'674),
                                     lit(300, 100, 300, 300, 12, 44'484)};
    EXPECT_EQ(r.strokes, golden);
    EXPECT_EQ(r.report.bytes_executed, 20u);
    EXPECT_EQ(r.report.orders_executed, 3u);
    EXPECT_EQ(r.report.strokes, 2u);
    EXPECT_EQ(r.report.regeneration_ns, 73'294u);
    EXPECT_EQ(r.report.refresh_period_ns, 25'000'000u);
    EXPECT_EQ(r.report.refresh_millihertz, 40'000u);
    EXPECT_FALSE(r.report.flicker);
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::timer);
    EXPECT_FALSE(r.report.ended_by_timeout);
}

TEST(Display2250Orders, RegenerationRepeatsEveryTwentyFiveMilliseconds) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .draw(10, 10)
        .order(Order::transfer, 0x0000);
    rig.load_and_start(image);
    rig.regenerations(1);
    const emu::Ticks first = rig.display.last_regeneration().started_ns;
    rig.regenerations(3);
    EXPECT_EQ(rig.display.last_regeneration().started_ns, first + 3 * 25'000'000u);
    EXPECT_EQ(rig.display.regenerations(), 4u);
}

TEST(Display2250Orders, PointsAndIncrementalsAndTheTimeOfAKnownList) {
    DisplayRig rig;
    BufferImage image;
    image
        .order(Order::start_regeneration_timer) // 2 us
        .order(Order::absolute_point)           // 2 us
        .xy(1023, 1023, false)                  // N=1023: 100 us + 1 us lit, at 4
        .xy(1020, 1020, false)                  // N=3: 8 us + 1, at 8
        .xy(1000, 1020, true)                   // blank N=20: 8.365 us, at 12
        .order(Order::incremental_vector)       // 2 us, at 16
        .step(10, 0)                            // 8 us, at 18
        .step(0, -50)                           // N=50: 11.106 us, at 20
        .step(-63, 0, true)                     // blank N=63: 12.294 us, at 22
        .order(Order::incremental_point)        // 2 us, at 24
        .step(1, 1)                             // 8 us + 1, at 26
        .order(Order::transfer, 0x0000);        // 4 us, at 28
    rig.load_and_start(image);
    rig.regenerations(1);
    const dev::Regeneration& r = rig.display.last_regeneration();
    const std::vector<Stroke> golden{
        lit(1023, 1023, 1023, 1023, 4, 4'000),    lit(1020, 1020, 1020, 1020, 8, 105'000),
        lit(1000, 1020, 1010, 1020, 18, 124'365), lit(1010, 1020, 1010, 970, 20, 132'365),
        lit(948, 971, 948, 971, 26, 157'765),
    };
    EXPECT_EQ(r.strokes, golden);
    EXPECT_EQ(r.report.regeneration_ns, 2'000u + 2'000 + 101'000 + 9'000 + 8'365 + 2'000 + 8'000 +
                                            11'106 + 12'294 + 2'000 + 9'000 + 4'000);
    EXPECT_EQ(r.report.bytes_executed, 32u);
    EXPECT_EQ(r.report.orders_executed, 5u);
}

TEST(Display2250Orders, CharactersUseTheGeneratorAndSpacing) {
    DisplayRig rig;
    BufferImage image;
    // "L" at (100, 500): the beam position is the top left of the cell; basic strokes are 2 RU
    // a grid step, the pitch 14 RU and the line 20 RU.
    image.order(Order::absolute_vector)
        .move(100, 500)
        .order(Order::character_basic)
        .text({0xD3, 0x15, 0xD3}) // L, New Line, L
        .order(Order::end_order_sequence);
    rig.load_and_start(image);
    rig.regenerations(1);
    const dev::Regeneration& r = rig.display.last_regeneration();
    ASSERT_EQ(r.strokes.size(), 4u);
    // L: (0,5)-(0,0)-(4,0) on the grid.
    EXPECT_EQ(r.strokes[0].x0, 100);
    EXPECT_EQ(r.strokes[0].y0, 500);
    EXPECT_EQ(r.strokes[0].x1, 100);
    EXPECT_EQ(r.strokes[0].y1, 490);
    EXPECT_EQ(r.strokes[1].x1, 108);
    // After New Line: X=0, 20 RU lower.
    EXPECT_EQ(r.strokes[2].x0, 0);
    EXPECT_EQ(r.strokes[2].y0, 480);
    EXPECT_EQ(r.strokes[2].buffer_address, 10);
    EXPECT_EQ(r.report.characters, 2u);
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::end_order_sequence);
}

TEST(Display2250Orders, LargeCharactersAreHalfAsBigAgain) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector)
        .move(0, 600)
        .order(Order::character_large)
        .text({0xD3, 0xD3})
        .order(Order::end_order_sequence);
    rig.load_and_start(image);
    rig.regenerations(1);
    const auto& s = rig.display.last_regeneration().strokes;
    ASSERT_EQ(s.size(), 4u);
    EXPECT_EQ(s[0].y1, 600 - 15);
    EXPECT_EQ(s[1].x1, 12);
    EXPECT_EQ(s[2].x0, 21); // large pitch
}

TEST(Display2250Orders, TheCharacterSetHasSixtyTwoDrawableCodes) {
    EXPECT_EQ(dev::Font2250::drawable_count(), 62);
    int drawable = 0;
    for (int code = 0; code < 256; ++code) {
        drawable += dev::Font2250::drawable(static_cast<std::uint8_t>(code)) ? 1 : 0;
        for (const auto& g : dev::Font2250::glyph(static_cast<std::uint8_t>(code))) {
            EXPECT_LE(g.x0, 4);
            EXPECT_LE(g.x1, 4);
            EXPECT_LE(g.y0, 5);
            EXPECT_LE(g.y1, 5);
        }
    }
    EXPECT_EQ(drawable, 62);
    EXPECT_FALSE(dev::Font2250::drawable(0x40)); // Space advances only
    EXPECT_TRUE(dev::Font2250::drawable(0xC1));  // A
    EXPECT_TRUE(dev::Font2250::drawable(0xF9));  // 9
    EXPECT_TRUE(dev::Font2250::drawable(0x7C));  // @
}

TEST(Display2250Orders, AutomaticNewLineAtTheRightEdge) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector)
        .move(1004, 500)
        .order(Order::character_basic)
        .text({0xD3, 0xD3})
        .order(Order::end_order_sequence);
    rig.load_and_start(image);
    rig.regenerations(1);
    const auto& s = rig.display.last_regeneration().strokes;
    ASSERT_EQ(s.size(), 4u);
    EXPECT_EQ(s[0].x0, 1004); // centre 1009: still on the line
    EXPECT_EQ(s[2].x0, 0);    // centre 1023 would pass X=1009: a new line, 20 RU down
    EXPECT_EQ(s[2].y0, 480);
}

TEST(Display2250Orders, UndefinedOrderStopsWithDataCheck) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector).draw(5, 5).order(0x33).draw(9, 9);
    rig.load_and_start(image);
    rig.regenerations(1);
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::invalid_order);
    EXPECT_FALSE(rig.display.regenerating());
    ASSERT_EQ(rig.sub.unsolicited_status().size(), 1u);
    EXPECT_EQ(rig.sub.unsolicited_status()[0].bits,
              emu::UnitStatus::attention | emu::UnitStatus::unit_check);
    const auto sense = rig.sense();
    EXPECT_EQ(sense, (std::vector<std::uint8_t>{dev::Display2250::Sense0::data_check,
                                                dev::Sense1::invalid_order, 0x00, 0x06}));
}

TEST(Display2250Orders, CoordinateOutOfRangeStopsWithDataCheck) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector).draw(5, 5).half(0x1000).half(0x0000); // stray X bit
    rig.load_and_start(image);
    rig.regenerations(1);
    EXPECT_EQ(rig.display.last_regeneration().report.ended_by,
              RegenerationEnd::coordinate_out_of_range);
    const auto sense = rig.sense();
    EXPECT_EQ(sense[1], dev::Sense1::coordinate_out_of_range);
    EXPECT_EQ(sense[3], 0x06);

    DisplayRig off_face;
    BufferImage steps;
    steps.order(Order::incremental_vector).step(-5, 0); // from X=0: off the raster
    off_face.load_and_start(steps);
    off_face.regenerations(1);
    EXPECT_EQ(off_face.display.last_regeneration().report.ended_by,
              RegenerationEnd::coordinate_out_of_range);
}

TEST(Display2250Orders, BranchLoopWithoutTimerEndsByTimeoutAndGoesOn) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector).draw(50, 50).order(Order::transfer, 0x0006);
    rig.load_and_start(image);
    rig.regenerations(2);
    const auto& r = rig.display.last_regeneration();
    EXPECT_TRUE(r.report.ended_by_timeout);
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::timeout);
    EXPECT_EQ(r.report.regeneration_ns, rig.display.config().pass_limit_ns); // cut off at the limit
    EXPECT_TRUE(r.report.flicker);
    EXPECT_TRUE(rig.display.regenerating()); // the hardware keeps looping
}

TEST(Display2250Orders, ListWithoutTimerEndsWhenItReturnsToItsStart) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::absolute_vector).draw(16, 0).order(Order::transfer, 0x0000);
    rig.load_and_start(image);
    rig.regenerations(2);
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::returned_to_start);
    // 2 + 8 + 4 us after the first pass (which began at X=0 as well).
    EXPECT_EQ(r.report.regeneration_ns, 14'000u);
    EXPECT_EQ(r.report.refresh_period_ns, 14'000u);
}

TEST(Display2250Orders, FullBufferOfVectorsLowersTheRateAndFlickers) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer).order(Order::absolute_vector);
    int n = 0;
    while (image.here() + 4 + 4 <= 8'192) {
        if (n++ % 2 == 0) {
            image.draw(1023, 1023);
        } else {
            image.draw(0, 0);
        }
    }
    image.order(Order::transfer, 0x0000);
    ASSERT_EQ(image.here(), 8'192);
    rig.load_and_start(image);
    rig.regenerations(2);
    const auto& r = rig.display.last_regeneration();
    const emu::Ticks expected = 2'000 + 2'000 + 2'046 * emu::Ticks{100'000} + 4'000;
    EXPECT_EQ(r.report.regeneration_ns, expected);
    EXPECT_EQ(r.report.refresh_period_ns, expected);
    EXPECT_EQ(r.report.bytes_executed, 8'192u);
    EXPECT_EQ(r.report.strokes, 2'046u);
    EXPECT_EQ(r.report.refresh_millihertz, 4'887u); // 1e12 / 204.608 ms
    EXPECT_TRUE(r.report.flicker);
}

TEST(Display2250Orders, FlickerThresholdIsThirtyHertz) {
    // 300 full-scale vectors: 30.0 ms a pass, 33.3 Hz: slower than 40 but no flicker.
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer).order(Order::absolute_vector);
    for (int i = 0; i < 300; ++i) {
        image.draw(i % 2 == 0 ? 1023 : 0, i % 2 == 0 ? 1023 : 0);
    }
    image.order(Order::transfer, 0x0000);
    rig.load_and_start(image);
    rig.regenerations(2);
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.refresh_period_ns, 30'008'000u);
    EXPECT_FALSE(r.report.flicker);
}

TEST(Display2250Orders, MoveImmediateStoresIntoTheBuffer) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::move_immediate_data)
        .half(0x0100)
        .half(0xBEEF)
        .order(Order::end_order_sequence);
    rig.load_and_start(image);
    rig.regenerations(1);
    EXPECT_EQ(rig.display.buffer()[0x100], 0xBE);
    EXPECT_EQ(rig.display.buffer()[0x101], 0xEF);
}

TEST(Display2250Orders, TransferPastTheBufferIsAnAddressFault) {
    DisplayRig rig(dev::Display2250Config{.buffer_bytes = 4'096});
    BufferImage image;
    image.order(Order::transfer, 0x1000); // 4096: past a 4K buffer
    rig.load_and_start(image);
    rig.regenerations(1);
    EXPECT_EQ(rig.display.last_regeneration().report.ended_by,
              RegenerationEnd::address_out_of_buffer);
    EXPECT_EQ(rig.sense()[1], dev::Sense1::address_out_of_buffer);
}

TEST(Display2250Orders, OddStartSkipsForwardToAnOrder) {
    DisplayRig rig;
    BufferImage image;
    image.bytes({0x11, 0x22, 0x33, 0x44})
        .order(Order::absolute_vector)
        .draw(40, 0)
        .order(Order::end_order_sequence);
    rig.load_and_start(image, 1);
    rig.regenerations(1);
    const auto& r = rig.display.last_regeneration();
    ASSERT_EQ(r.strokes.size(), 1u);
    EXPECT_EQ(r.report.start_address, 2);
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::end_order_sequence);
    EXPECT_EQ(rig.sense()[1], dev::Sense1::end_order_sequence);
}

} // namespace
