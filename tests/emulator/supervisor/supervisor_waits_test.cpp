// The supervisor's waiting rules: a busy device or a pending interruption is waited on, not
// hammered with SIO; the sense after a unit check goes ahead of queued requests; long timer
// intervals do not overflow.
#include "emulator/supervisor/channel_program.h"
#include "emulator/supervisor/supervisor.h"
#include "tests/support/scripted_device.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

struct Rig {
    Rig() : model(default_register_option, LongPrecision::bits56) {
        channel.attach(0x10, device);
        supervisor = std::make_unique<Supervisor>(storage, loop, std::vector<Channel*>{&channel},
                                                  model, SupervisorConfig{});
        ccws = supervisor->allocate_resident("test CCWs", 16);
    }
    std::uint32_t nop() {
        ChannelProgramWriter program(storage, ccws, 16);
        return program.add(0x03, 0, Ccw::suppress_length, 1);
    }

    CoreStorage storage;
    EventLoop loop;
    Channel channel{0, ChannelKind::multiplexor, storage, loop};
    test::ScriptedDevice device;
    Model44CostModel model;
    std::unique_ptr<Supervisor> supervisor;
    std::uint32_t ccws = 0;
};

constexpr DeviceAddress unit{0x010};

TEST(SupervisorWaits, APendingInterruptionIsTakenBeforeTheSioIsTriedAgain) {
    Rig rig;
    // Every command ends at once with CE DE, and a stray device end follows 1 ms later.
    rig.device.set_default(test::Reply{.initial = ce_de,
                                       .later = UnitStatus{UnitStatus::device_end},
                                       .later_delay_ns = 1'000'000});
    ASSERT_TRUE(rig.supervisor->execute(unit, rig.nop()).ok());
    const Ticks first_done = rig.loop.now();
    const IoRequestId second = rig.supervisor->start_io(unit, rig.nop());
    const IoResult r = rig.supervisor->wait(second);
    EXPECT_TRUE(r.ok()) << r.describe();
    // It waited for the stray device end (taken as unsolicited status), then started.
    EXPECT_EQ(rig.loop.now(), first_done + 1'000'000 + 99'250);
    EXPECT_TRUE(rig.supervisor->take_unsolicited().has_value());
    EXPECT_EQ(rig.supervisor->counters().busy_retries, 1u); // the one SIO that found it pending
}

TEST(SupervisorWaits, SenseGoesAheadOfARequestQueuedForTheDevice) {
    Rig rig;
    rig.device.add(test::Reply{.ending = ce_de | UnitStatus{UnitStatus::unit_check},
                               .end_delay_ns = 5'000,
                               .sense = {0x40, 0x01}});
    rig.device.add(test::Reply{.offer_sense = true});                    // the supervisor's sense
    rig.device.add(test::Reply{.ending = ce_de, .end_delay_ns = 5'000}); // the queued request
    const IoRequestId first = rig.supervisor->start_io(unit, rig.nop());
    const IoRequestId queued = rig.supervisor->start_io(unit, rig.nop());
    const IoResult r = rig.supervisor->wait(first);
    EXPECT_TRUE(r.unit_check());
    ASSERT_GE(r.sense.size(), 2u);
    EXPECT_EQ(r.sense[0], 0x40);
    EXPECT_EQ(r.sense[1], 0x01);
    const IoResult later = rig.supervisor->wait(queued);
    EXPECT_TRUE(later.ok()) << later.describe();
    const auto& commands = rig.device.received();
    ASSERT_EQ(commands.size(), 3u);
    EXPECT_EQ(commands[1].command, 0x04); // sense came second
}

TEST(SupervisorWaits, AWaitThatCanNeverEndIsAClearError) {
    Rig rig;
    // The device accepts the command and never presents its ending.
    rig.device.add(test::Reply{.ending = {}});
    const IoRequestId id = rig.supervisor->start_io(unit, rig.nop());
    try {
        rig.supervisor->wait(id);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("device 010 cannot end"), std::string::npos)
            << e.what();
    }
}

TEST(SupervisorWaits, TheLongestTimerIntervalDoesNotOverflow) {
    Rig rig;
    rig.supervisor->set_timer(240'192'468'313'874); // 66.7 hours
    EXPECT_EQ(rig.supervisor->timer_word(), 0x7FFFFFFF);
}

} // namespace
} // namespace emu
