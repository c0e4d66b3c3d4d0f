// IBM 2250 Display Unit Model 1 as a channel device: command codes (GAM's table), status and
// sense (docs/display-2250.md), the buffer and its address register, the 4K option, the light
// pen, the programmed function keyboard with overlay code and lamps, the alphameric keyboard
// with cursor, END and CANCEL, and the snapshot.
#include "emulator/core/error.h"
#include "tests/devices/display_2250/display_rig.h"

#include <gtest/gtest.h>
#include <string>

namespace {

using dev::Display2250;
using dev::Order;
using dev::RegenerationEnd;
using test::BufferImage;
using test::DisplayRig;
using C = Display2250::Command;

constexpr std::uint8_t attention_uc = emu::UnitStatus::attention | emu::UnitStatus::unit_check;

TEST(Display2250, WriteAndReadBufferAtTheBufferAddress) {
    DisplayRig rig;
    EXPECT_EQ(rig.command(C::set_address_stop, DisplayRig::address(0x0100)), emu::ce_de);
    EXPECT_EQ(rig.command(C::write_buffer, {1, 2, 3, 4, 5}), emu::ce_de);
    EXPECT_EQ(rig.display.buffer_address(), 0x0105);
    EXPECT_EQ(rig.display.buffer()[0x0102], 3);
    rig.command(C::set_address_stop, DisplayRig::address(0x0101));
    EXPECT_EQ(rig.command(C::read_buffer, {}, 3), emu::ce_de);
    EXPECT_EQ(rig.sub.stored(), (std::vector<std::uint8_t>{2, 3, 4}));
}

TEST(Display2250, WriteTakesOneMicrosecondAByteAtMost) {
    DisplayRig rig;
    rig.sub.set_ns_per_byte(500); // the high-speed multiplexor's burst rate
    rig.command(C::set_address_stop, DisplayRig::address(0));
    const emu::Ticks before = rig.sub.now();
    rig.command(C::write_buffer, std::vector<std::uint8_t>(8'192, 0));
    EXPECT_EQ(rig.sub.now() - before, 8'192'000u);
    EXPECT_EQ(rig.display.data_rate_bytes_per_s(), 1'000'000u);
}

TEST(Display2250, WritePastTheEndOfTheBufferIsUnitCheck) {
    DisplayRig rig;
    rig.command(C::set_address_stop, DisplayRig::address(8'190));
    const emu::UnitStatus status = rig.command(C::write_buffer, {9, 8, 7, 6});
    EXPECT_EQ(status.bits, emu::UnitStatus::channel_end | emu::UnitStatus::device_end |
                               emu::UnitStatus::unit_check);
    EXPECT_EQ(rig.sub.bytes_moved(), 2u); // the two that fit
    EXPECT_TRUE(rig.sub.incorrect_length());
    EXPECT_EQ(rig.display.buffer()[8'191], 8);
    const auto sense = rig.sense();
    EXPECT_EQ(sense, (std::vector<std::uint8_t>{Display2250::Sense0::buffer_address_check, 0, 0x20,
                                                0x00}));
}

TEST(Display2250, FourKilobyteOptionRefusesAddressesPastFourK) {
    DisplayRig rig(dev::Display2250Config{.buffer_bytes = 4'096});
    EXPECT_EQ(rig.display.buffer().size(), 4'096u);
    EXPECT_EQ(rig.command(C::set_address_stop, DisplayRig::address(4'096)).bits,
              emu::UnitStatus::channel_end | emu::UnitStatus::device_end |
                  emu::UnitStatus::unit_check);
    EXPECT_EQ(rig.sense()[0], Display2250::Sense0::buffer_address_check);
    rig.command(C::set_address_stop, DisplayRig::address(4'094));
    EXPECT_TRUE(rig.command(C::write_buffer, {1, 2, 3}).any(emu::UnitStatus::unit_check));
    EXPECT_THROW(Display2250(dev::Display2250Config{.buffer_bytes = 2'048}), emu::ConfigError);
}

TEST(Display2250, ZeroBeamTimesAreRefusedNamingTheField) {
    auto refused = [](const dev::Display2250Config& config, const std::string& field) {
        try {
            Display2250 display(config);
        } catch (const emu::ConfigError& error) {
            EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
            return;
        }
        ADD_FAILURE() << field << " = 0 was accepted";
    };
    dev::Display2250Config config;
    config.timing.byte_pair_ns = 0;
    refused(config, "timing.byte_pair_ns");
    config = {};
    config.timing.intensify_ns = 0;
    refused(config, "timing.intensify_ns");
    config = {};
    config.timing.character_stroke_ns = 0;
    refused(config, "timing.character_stroke_ns");
    config = {};
    config.timing.buffer_store_ns = 0;
    refused(config, "timing.buffer_store_ns");
    config = {};
    config.buffer_ns_per_byte = 0;
    refused(config, "buffer_ns_per_byte");
    config = {};
    config.flicker_period_ns = 0;
    refused(config, "flicker_period_ns");
    config = {};
    config.timer_period_ns = 0;
    refused(config, "timer_period_ns");
    config = {};
    config.pass_limit_ns = 0;
    refused(config, "pass_limit_ns");
}

TEST(Display2250, UnknownCommandIsRejected) {
    DisplayRig rig;
    EXPECT_EQ(rig.command(static_cast<C>(0x16)).bits, emu::UnitStatus::unit_check);
    EXPECT_EQ(rig.sense()[0], Display2250::Sense0::command_reject);
    EXPECT_EQ(rig.command(C::no_operation), emu::ce_de);
}

TEST(Display2250, SetAddressAndStopStopsRegeneration) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .draw(1023, 0)
        .draw(0, 0)
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    EXPECT_TRUE(rig.display.regenerating());
    rig.run_for(50'000); // inside the first pass, before the first vector ends (104 us)
    rig.command(C::set_address_stop, DisplayRig::address(0));
    EXPECT_FALSE(rig.display.regenerating());
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::stopped);
    EXPECT_EQ(r.report.strokes, 0u); // the first vector ends at 104 us
    rig.run_for(100'000'000);
    EXPECT_EQ(rig.display.regenerations(), 1u);
}

TEST(Display2250, LightPenDetectGivesTheBufferAddressOfTheElement) {
    DisplayRig rig;
    BufferImage image;
    // Detect modes persist from pass to pass: the list disables detects at its head.
    image.order(Order::start_regeneration_timer)
        .order(Order::disable_detects)
        .order(Order::absolute_vector)
        .move(100, 100)
        .draw(200, 100) // at 10: not detectable
        .order(Order::enable_no_switch_detect)
        .move(100, 300)
        .draw(200, 300) // at 20: detectable
        .draw(200, 400) // at 24
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.regenerations(1);
    EXPECT_FALSE(rig.display.last_regeneration().strokes[0].detectable);
    EXPECT_TRUE(rig.display.last_regeneration().strokes[1].detectable);
    rig.display.light_pen_at(150, 102); // near the vector at 10: not detectable
    rig.regenerations(1);
    EXPECT_TRUE(rig.display.regenerating());
    rig.display.light_pen_at(152, 302); // within 4 RU of the vector at 20
    rig.regenerations(2);               // one already computed, then the detect
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::light_pen_detect);
    EXPECT_EQ(r.strokes.size(), 2u); // stopped at the detected vector
    EXPECT_FALSE(rig.display.regenerating());
    ASSERT_FALSE(rig.sub.unsolicited_status().empty());
    EXPECT_EQ(rig.sub.unsolicited_status().back().bits, attention_uc);
    EXPECT_EQ(rig.sense(), (std::vector<std::uint8_t>{0, dev::Sense1::light_pen_detect, 0, 20}));
    // The X-Y registers hold the end of the detected vector.
    rig.command(C::read_xy, {}, 4);
    EXPECT_EQ(rig.sub.stored(), (std::vector<std::uint8_t>{0x03, 0x20, 0x04, 0xB0}));
}

TEST(Display2250, SwitchDetectNeedsTheTipSwitch) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::enable_switch_detect)
        .order(Order::absolute_vector)
        .move(0, 0)
        .draw(500, 500)
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.display.light_pen_at(250, 250);
    rig.regenerations(3);
    EXPECT_TRUE(rig.display.regenerating());
    rig.display.light_pen_switch(true);
    rig.regenerations(2);
    EXPECT_EQ(rig.display.last_regeneration().report.ended_by, RegenerationEnd::light_pen_detect);
}

TEST(Display2250, DeferredDetectWaitsForPermitAndTransferOnDetect) {
    DisplayRig rig;
    BufferImage image;
    image
        .order(Order::start_regeneration_timer) // 0
        .order(Order::enable_no_switch_detect)  // 2
        .order(Order::defer_detects)            // 4
        .order(Order::absolute_vector)          // 6
        .move(0, 0)                             // 8
        .draw(500, 0)                           // 12: the pen sees this
        .draw(500, 500)                         // 16
        .order(Order::permit_detect_interrupts) // 20
        .order(Order::transfer, 0);             // 22
    rig.load_and_start(image);
    rig.display.light_pen_at(250, 1);
    rig.regenerations(2);
    const auto& r = rig.display.last_regeneration();
    EXPECT_EQ(r.report.ended_by, RegenerationEnd::light_pen_detect);
    EXPECT_EQ(r.strokes.size(), 2u); // the deferred detect let the second vector be drawn
    EXPECT_EQ(rig.sense(), (std::vector<std::uint8_t>{0, dev::Sense1::light_pen_detect, 0, 12}));

    DisplayRig branch;
    BufferImage b;
    b.order(Order::start_regeneration_timer)   // 0
        .order(Order::enable_no_switch_detect) // 2
        .order(Order::defer_detects)           // 4
        .order(Order::absolute_vector)         // 6
        .move(0, 0)                            // 8
        .draw(500, 0)                          // 12
        .order(Order::transfer_on_detect, 24)  // 16
        .order(Order::transfer, 0)             // 20
        .order(Order::end_order_sequence);     // 24
    branch.load_and_start(b);
    branch.regenerations(2);
    EXPECT_TRUE(branch.display.regenerating()); // no detect: the loop goes on
    branch.display.light_pen_at(250, 0);
    branch.regenerations(2);
    EXPECT_EQ(branch.display.last_regeneration().report.ended_by,
              RegenerationEnd::end_order_sequence);
    EXPECT_EQ(branch.sense(),
              (std::vector<std::uint8_t>{0, dev::Sense1::end_order_sequence, 0, 26}));
}

TEST(Display2250, FunctionKeyGivesAttentionAndManualInputWithOverlay) {
    DisplayRig rig;
    EXPECT_TRUE(rig.display.keyboard_locked()); // until the first Read Manual Input
    EXPECT_FALSE(rig.display.press_function_key(3));
    EXPECT_EQ(rig.manual_input(), (std::vector<std::uint8_t>{0, 0, 0}));
    EXPECT_FALSE(rig.display.keyboard_locked());
    rig.display.insert_overlay(0xA5);
    EXPECT_TRUE(rig.display.press_function_key(31));
    ASSERT_EQ(rig.sub.unsolicited_status().size(), 1u);
    EXPECT_EQ(rig.sub.unsolicited_status()[0].bits, emu::UnitStatus::attention); // no UC
    EXPECT_FALSE(rig.display.press_function_key(4)); // locked until read
    EXPECT_EQ(rig.manual_input(),
              (std::vector<std::uint8_t>{Display2250::ManualInput::function_key, 31, 0xA5}));
    EXPECT_FALSE(rig.display.press_function_key(32));
    EXPECT_FALSE(rig.display.press_function_key(-1));
}

TEST(Display2250, IndicatorLampsFollowTheProgram) {
    DisplayRig rig;
    EXPECT_EQ(rig.command(C::set_indicators, {0x80, 0x00, 0x00, 0x01}), emu::ce_de);
    EXPECT_TRUE(rig.display.indicator(0));
    EXPECT_FALSE(rig.display.indicator(1));
    EXPECT_TRUE(rig.display.indicator(31));
    EXPECT_EQ(rig.display.indicators(), 0x80000001u);
}

TEST(Display2250, EndAndCancelGiveAttention) {
    DisplayRig rig;
    rig.manual_input();
    EXPECT_TRUE(rig.display.press_end());
    EXPECT_EQ(rig.manual_input(),
              (std::vector<std::uint8_t>{
                  Display2250::ManualInput::alphameric | Display2250::ManualInput::end, 0, 0}));
    EXPECT_TRUE(rig.display.press_cancel());
    EXPECT_EQ(rig.manual_input(),
              (std::vector<std::uint8_t>{
                  Display2250::ManualInput::alphameric | Display2250::ManualInput::cancel, 0, 0}));
    EXPECT_EQ(rig.sub.unsolicited_status().size(), 2u);
}

TEST(Display2250, TypingGoesIntoUnprotectedTextAtTheCursor) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .move(0, 1000)
        .order(Order::character_basic)  // 8
        .text({0x40, 0x40, 0x40, 0x40}) // 10-13: unprotected blanks
        .order(Order::character_basic_protected)
        .text({0xC1, 0xC2}) // 16-17: protected "AB"
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.manual_input();
    rig.command(C::insert_cursor, DisplayRig::address(10));
    rig.regenerations(2);
    EXPECT_EQ(rig.display.type_text("HI"), 2u);
    EXPECT_EQ(rig.display.buffer()[10], 0xC8);
    EXPECT_EQ(rig.display.buffer()[11], 0xC9);
    EXPECT_EQ(rig.display.cursor(), std::optional<std::uint16_t>{12});
    // The cursor is drawn as a bar under its cell.
    rig.regenerations(1);
    rig.command(C::read_cursor, {}, 20); // from the buffer address to the cursor
    rig.command(C::insert_cursor, DisplayRig::address(16));
    rig.regenerations(2);
    EXPECT_FALSE(rig.display.type_character(0xC3)); // protected
    EXPECT_EQ(rig.display.buffer()[16], 0xC1);
    EXPECT_TRUE(rig.display.press_backspace());
    rig.command(C::remove_cursor, {0, 0});
    EXPECT_FALSE(rig.display.cursor());
    EXPECT_TRUE(rig.display.press_end());
}

TEST(Display2250, ReadCursorEndsAtTheCursor) {
    DisplayRig rig;
    rig.command(C::insert_cursor, DisplayRig::address(0x40));
    rig.command(C::set_address_stop, DisplayRig::address(0x10));
    rig.command(C::read_cursor, {}, 0x100);
    EXPECT_EQ(rig.sub.bytes_moved(), 0x30u);
    EXPECT_EQ(rig.sub.residual_count(), 0xD0u);
}

TEST(Display2250, AlarmCounts) {
    DisplayRig rig;
    rig.command(C::sound_alarm, {0, 0});
    EXPECT_EQ(rig.display.alarms(), 1u);
}

TEST(Display2250, KeptRegenerationsAreDrainedInOrder) {
    DisplayRig rig;
    rig.display.keep_regenerations(2);
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .draw(1, 1)
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.regenerations(3);
    EXPECT_EQ(rig.display.regenerations_dropped(), 1u);
    const auto a = rig.display.take_regeneration();
    const auto b = rig.display.take_regeneration();
    ASSERT_TRUE(a && b);
    EXPECT_LT(a->started_ns, b->started_ns);
    EXPECT_FALSE(rig.display.take_regeneration());
}

TEST(Display2250, SaveLoadSaveGivesIdenticalBytes) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::enable_no_switch_detect)
        .order(Order::absolute_vector)
        .draw(700, 300)
        .order(Order::character_large)
        .text({0xC1, 0xC2, 0xC3})
        .order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.manual_input();
    rig.command(C::set_indicators, {1, 2, 3, 4});
    rig.command(C::insert_cursor, DisplayRig::address(14));
    rig.display.insert_overlay(7);
    rig.display.light_pen_at(10, 10);
    rig.regenerations(2);
    rig.run_for(1'000);

    auto save = emu::StateArchive::for_save();
    rig.display.serialize(save);
    Display2250 other;
    auto load = emu::StateArchive::for_load(save.bytes());
    other.serialize(load);
    EXPECT_TRUE(load.at_end());
    auto again = emu::StateArchive::for_save();
    other.serialize(again);
    EXPECT_EQ(save.bytes(), again.bytes());
    EXPECT_EQ(other.last_regeneration().strokes, rig.display.last_regeneration().strokes);
    EXPECT_EQ(other.indicators(), 0x01020304u);

    Display2250 small(dev::Display2250Config{.buffer_bytes = 4'096});
    auto wrong = emu::StateArchive::for_load(save.bytes());
    EXPECT_THROW(small.serialize(wrong), emu::StateError);
}

TEST(Display2250, SystemResetStopsEverything) {
    DisplayRig rig;
    BufferImage image;
    image.order(Order::start_regeneration_timer).order(Order::transfer, 0);
    rig.load_and_start(image);
    rig.display.system_reset();
    EXPECT_FALSE(rig.display.regenerating());
    EXPECT_TRUE(rig.display.keyboard_locked());
    const auto before = rig.display.regenerations();
    rig.run_for(100'000'000);
    EXPECT_EQ(rig.display.regenerations(), before);
}

} // namespace
