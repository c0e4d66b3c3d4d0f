// The IBM 2250 Model 1 behind a real channel: GAM's buffer-load chain (Set Buffer Address and
// Stop, Write Buffer, Set Buffer Address and Start: X'07' X'01' X'27'; docs/display-2250.md) from
// CCWs in core on a high-speed multiplexor, regeneration on the installation's event loop, and
// a light-pen attention taken as an interruption with its sense read by a channel program.
#include "tests/devices/display_2250/display_rig.h"
#include "tests/support/device_rig.h"

#include <gtest/gtest.h>

namespace {

using dev::Display2250;
using dev::Order;
using test::BufferImage;

// The 2250 at X'200' on 64 KiB of core (tests/support/device_rig.h).
class Display2250Channel : public ::testing::Test, public emu::test::DeviceRig<Display2250> {
protected:
    Display2250Channel() : DeviceRig(address, 65'536) {}

    // Regeneration never goes idle: a second of emulated time at most.
    emu::Interruption wait() { return next_interruption(loop.now() + emu::ns_per_s); }
    void load(const BufferImage& image) {
        bytes_at(0x4000, image.get());
        storage.store_u16(0x1000, 0x0000); // buffer address 0
        ccw(0x100, 0x07, 0x1000, emu::Ccw::chain_command, 2);
        ccw(0x108, 0x01, 0x4000, emu::Ccw::chain_command,
            static_cast<std::uint16_t>(image.get().size()));
        ccw(0x110, 0x27, 0x1000, 0, 2);
    }

    static constexpr emu::DeviceAddress address{0x200};
    Display2250& display = device;
};

TEST_F(Display2250Channel, BufferLoadChainStartsRegeneration) {
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::absolute_vector)
        .move(0, 0)
        .draw(1023, 1023)
        .order(Order::transfer, 0);
    load(image);
    ASSERT_EQ(start(0x100), emu::ConditionCode::cc0);
    const emu::Interruption done = wait();
    EXPECT_EQ(done.csw.unit, emu::ce_de);
    EXPECT_TRUE(done.csw.channel.zero());
    EXPECT_EQ(done.csw.ccw_address, 0x118u);
    // 07: 2 bytes at the channel's 0.5 us, 2 us to chain; 01: 16 bytes at 1 us (the buffer's
    // pace); 2 us to chain; 27: 1 us.
    EXPECT_EQ(done.when_ns, 1'000u + 2'000 + 16'000 + 2'000 + 1'000);
    EXPECT_TRUE(display.regenerating());
    loop.run_until(loop.now() + 80 * emu::ns_per_ms);
    EXPECT_EQ(display.regenerations(), 4u); // passes start every 25 ms
    const auto& r = display.last_regeneration();
    ASSERT_EQ(r.strokes.size(), 1u);
    EXPECT_EQ(r.report.refresh_millihertz, 40'000u);
}

TEST_F(Display2250Channel, FullBufferLoadTakesEightMilliseconds) {
    BufferImage image;
    image.order(Order::start_regeneration_timer).order(Order::absolute_vector);
    while (image.here() + 8 <= 8'192) {
        image.draw(static_cast<std::uint16_t>(image.here() % 1024), 512);
    }
    image.order(Order::transfer, 0);
    load(image);
    start(0x100);
    const emu::Interruption done = wait();
    EXPECT_EQ(done.csw.unit, emu::ce_de);
    EXPECT_EQ(done.when_ns, 1'000u + 2'000 + 8'192'000 + 2'000 + 1'000);
}

TEST_F(Display2250Channel, LightPenAttentionAndSenseThroughTheChannel) {
    BufferImage image;
    image.order(Order::start_regeneration_timer)
        .order(Order::enable_no_switch_detect)
        .order(Order::absolute_vector)
        .move(0, 0)     // at 6
        .draw(600, 600) // at 10
        .order(Order::transfer, 0);
    load(image);
    start(0x100);
    wait();
    display.light_pen_at(300, 300);
    const emu::Interruption pen = wait();
    EXPECT_EQ(pen.csw.unit.bits, emu::UnitStatus::attention | emu::UnitStatus::unit_check);
    ccw(0x200, 0x04, 0x3000, 0, 4);
    ASSERT_EQ(start(0x200), emu::ConditionCode::cc1); // sense ends within SIO
    EXPECT_EQ(storage.load_u32(0x3000), 0x0080000Au);
}

} // namespace
