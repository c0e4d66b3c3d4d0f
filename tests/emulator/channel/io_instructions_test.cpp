// The I/O instructions on the Model 44's multiplexor channels: condition codes and stored CSWs of
// SIO, TIO, HIO and TCH, the interruption queue, burst mode on the high-speed multiplexor, system
// reset and snapshots, following the System/360 Principles of Operation (A22-6821),
// "Input/Output Operations".
#include "emulator/channel/channel.h"
#include "tests/support/channel_terms.h"
#include "tests/support/scripted_device.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <vector>

namespace emu {
namespace {

using test::Received;
using test::Reply;
using test::ScriptedDevice;

using namespace test::terms;
constexpr std::uint64_t sentinel = 0xDEAD'BEEF'0BAD'F00DULL;

// Storage, the event loop, the standard multiplexor (channel 0) and two scripted devices at
// X'00C' and X'00E', wired in the same order every time so that snapshots fit.
struct Rig {
    Rig() {
        channel.attach(0x0C, a);
        channel.attach(0x0E, b);
    }
    void ccw(std::uint32_t at, std::uint8_t command, std::uint32_t data, std::uint8_t flags,
             std::uint16_t count) {
        storage.store_u64(
            at,
            Ccw{.command = command, .data_address = data, .flags = flags, .count = count}.encode());
    }
    ConditionCode start(DeviceAddress device, std::uint32_t ccw_address, Csw* stored = nullptr) {
        storage.store_u32(caw_location, Caw{.key = 0, .ccw_address = ccw_address}.encode());
        return channel.start_io(device, stored);
    }
    void run() {
        while (loop.run_next()) {
        }
    }
    std::vector<Interruption> take_all() {
        std::vector<Interruption> out;
        while (channel.interruption_pending()) {
            out.push_back(channel.accept_interruption());
        }
        return out;
    }
    Csw stored_csw() const { return Csw::decode(storage.load_u64(csw_location)); }

    std::vector<std::uint8_t> save() {
        auto archive = StateArchive::for_save();
        storage.serialize(archive);
        loop.scheduler().serialize(archive);
        channel.serialize(archive);
        return archive.bytes();
    }
    void load(const std::vector<std::uint8_t>& bytes) {
        auto archive = StateArchive::for_load(bytes);
        storage.serialize(archive);
        loop.scheduler().serialize(archive);
        channel.serialize(archive);
        EXPECT_TRUE(archive.at_end());
    }

    CoreStorage storage{65'536};
    EventLoop loop;
    Channel channel{0, ChannelKind::multiplexor, storage, loop};
    ScriptedDevice a;
    ScriptedDevice b;
};

class IoInstructions : public ::testing::Test, protected Rig {
protected:
    IoInstructions() { storage.store_u64(csw_location, sentinel); }
};

TEST_F(IoInstructions, StartIoOfAnImmediateCommandStoresTheCswAtX40) {
    ccw(0x100, 0x03, 0, 0, 1); // no-operation
    a.add(Reply{.initial = ce_de});
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);

    // An immediate operation: no incorrect length although the count was not used.
    EXPECT_EQ(stored, csw(0x108, ce_de, no_check, 1));
    EXPECT_EQ(stored_csw(), stored);
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_FALSE(channel.working(0x0C));
    EXPECT_EQ(a.received(), (std::vector<Received>{{0x03, 0, ce_de, 0}}));
}

TEST_F(IoInstructions, StartIoOfAnImmediateCommandWithChannelEndAloneLeavesDeviceEndForLater) {
    ccw(0x100, 0x03, 0, 0, 1);
    a.add(Reply{.initial = ce, .later = de, .later_delay_ns = 70'000});
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);
    EXPECT_EQ(stored, csw(0x108, ce, no_check, 1));
    run();

    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken[0].when_ns, 70'000u);
    EXPECT_EQ(taken[0].csw, csw(0x108, de, no_check, 0)); // only the unit status counts
}

TEST_F(IoInstructions, StartIoToABusyDeviceStoresBusy) {
    ccw(0x100, 0x02, 0x1000, 0, 8);
    a.set_busy(true);
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);

    EXPECT_EQ(stored.unit, busy);
    EXPECT_EQ(stored, csw(0x108, busy, no_check, 8));
    EXPECT_EQ(stored_csw(), stored);
    EXPECT_FALSE(channel.working(0x0C));
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_EQ(loop.scheduler().pending(), 0u);
}

TEST_F(IoInstructions, StartIoToABusyDeviceWithPciLeavesNoInterruption) {
    ccw(0x100, 0x02, 0x1000, pci, 8);
    a.set_busy(true);
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);

    // The operation was not initiated, so there is nothing to interrupt for.
    EXPECT_TRUE(stored.unit.has(UnitStatus::busy));
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc0);
}

TEST_F(IoInstructions, StartIoOfAnImmediateCommandWithPciPutsPciInTheStoredCsw) {
    ccw(0x100, 0x03, 0, pci, 1);
    a.add(Reply{.initial = ce_de});
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);

    EXPECT_EQ(stored, csw(0x108, ce_de, pci_status, 1));
    EXPECT_FALSE(channel.interruption_pending());
}

TEST_F(IoInstructions, StartIoRejectedWithUnitCheckStoresTheCsw) {
    ccw(0x100, 0x02, 0x1000, 0, 8);
    a.add(Reply{.initial = uc, .sense = {0x80}}); // command reject
    Csw stored{};

    ASSERT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);

    EXPECT_EQ(stored, csw(0x108, uc, no_check, 8));
    EXPECT_EQ(a.sense_bytes(), (std::vector<std::uint8_t>{0x80}));
    EXPECT_FALSE(channel.working(0x0C));
    EXPECT_FALSE(channel.interruption_pending());
}

TEST_F(IoInstructions, StartIoToAWorkingSubchannelIsCc2) {
    ccw(0x100, 0x02, 0x1000, 0, 4);
    a.add(Reply{.offer = {1, 2, 3, 4}, .data_delay_ns = 100'000});

    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    loop.run_until(50'000);
    EXPECT_EQ(start(unit_c, 0x100), ConditionCode::cc2);

    EXPECT_EQ(storage.load_u64(csw_location), sentinel);
    EXPECT_EQ(a.received().size(), 1u);
}

TEST_F(IoInstructions, StartIoWithAnInterruptionPendingIsCc2UntilItIsTaken) {
    ccw(0x100, 0x02, 0x1000, 0, 1);
    a.add(Reply{.offer = {1}});
    a.add(Reply{.offer = {2}});

    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    run();
    ASSERT_TRUE(channel.interruption_pending());
    EXPECT_EQ(start(unit_c, 0x100), ConditionCode::cc2);

    channel.accept_interruption();
    EXPECT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    EXPECT_EQ(a.received().size(), 2u);
}

TEST_F(IoInstructions, StartIoToAnUnattachedAddressIsCc3) {
    ccw(0x100, 0x02, 0x1000, 0, 1);
    EXPECT_EQ(start(DeviceAddress{0x00D}, 0x100), ConditionCode::cc3);
    EXPECT_EQ(start(DeviceAddress{0x10C}, 0x100), ConditionCode::cc3); // channel 1
    EXPECT_EQ(channel.test_io(DeviceAddress{0x00D}), ConditionCode::cc3);
    EXPECT_EQ(channel.halt_io(DeviceAddress{0x00D}), ConditionCode::cc3);
    EXPECT_EQ(storage.load_u64(csw_location), sentinel);
    EXPECT_TRUE(a.received().empty());
}

TEST_F(IoInstructions, TestIoTakesAPendingInterruptionWithCc1) {
    ccw(0x100, 0x02, 0x1000, 0, 2);
    a.add(Reply{.offer = {1, 2}});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    run();
    Csw stored{};

    ASSERT_EQ(channel.test_io(unit_c, &stored), ConditionCode::cc1);

    EXPECT_EQ(stored, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(stored_csw(), stored);
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_EQ(channel.test_io(unit_c), ConditionCode::cc0);
}

TEST_F(IoInstructions, TestIoOfAWorkingSubchannelIsCc2) {
    ccw(0x100, 0x02, 0x1000, 0, 2);
    a.add(Reply{.offer = {1, 2}, .data_delay_ns = 10'000});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);

    EXPECT_EQ(channel.test_io(unit_c), ConditionCode::cc2);
    EXPECT_EQ(storage.load_u64(csw_location), sentinel);
}

TEST_F(IoInstructions, TestIoOfAnAvailableDeviceIsCc0AndStoresNothing) {
    EXPECT_EQ(channel.test_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(storage.load_u64(csw_location), sentinel);
}

TEST_F(IoInstructions, BetweenChannelEndAndDeviceEndTheDeviceIsBusy) {
    ccw(0x100, 0x01, 0x1000, 0, 2);
    a.add(Reply{.ask = 2, .ending = ce, .later = de, .later_delay_ns = 300'000});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    loop.run_until(2 * byte_ns);
    ASSERT_TRUE(channel.interruption_pending());
    EXPECT_EQ(channel.accept_interruption().csw, csw(0x108, ce, no_check, 0));

    Csw stored{};
    EXPECT_EQ(channel.test_io(unit_c, &stored), ConditionCode::cc1);
    EXPECT_EQ(stored, Csw{.unit = busy});
    EXPECT_EQ(start(unit_c, 0x100, &stored), ConditionCode::cc1);
    EXPECT_EQ(stored.unit, busy);

    run();
    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken[0].when_ns, 2 * byte_ns + 300'000);
    EXPECT_EQ(taken[0].csw.unit, de);
    EXPECT_EQ(channel.test_io(unit_c), ConditionCode::cc0);
}

TEST_F(IoInstructions, HaltIoStopsAWorkingOperation) {
    ccw(0x100, 0x02, 0x1000, 0, 8);
    storage.fill(0x1000, 8, 0xEE);
    a.add(Reply{.offer = {1, 2, 3, 4, 5, 6, 7, 8}, .data_delay_ns = 100'000});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    loop.run_until(50'000);
    Csw stored{};

    ASSERT_EQ(channel.halt_io(unit_c, &stored), ConditionCode::cc1);

    EXPECT_EQ(stored, csw(0x108, {}, no_check, 8));
    EXPECT_EQ(stored_csw(), stored);
    EXPECT_EQ(a.halts(), 1u);
    EXPECT_FALSE(channel.working(0x0C));
    EXPECT_EQ(loop.scheduler().pending(), 0u);
    run();
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_EQ(storage.view(0x1000, 8)[0], 0xEE);
    EXPECT_EQ(channel.test_io(unit_c), ConditionCode::cc0);
}

TEST_F(IoInstructions, HaltIoWhileCommandChainingStopsTheChain) {
    ccw(0x100, 0x02, 0x1000, cc, 1);
    ccw(0x108, 0x02, 0x1001, 0, 1);
    a.add(Reply{.offer = {1}});
    a.add(Reply{.offer = {2}});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    loop.run_until(byte_ns + fetch_ns / 2); // the device has ended; the next CCW is due

    ASSERT_EQ(channel.halt_io(unit_c), ConditionCode::cc1);
    run();

    EXPECT_EQ(a.commands(), (std::vector<std::uint8_t>{0x02}));
    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_FALSE(channel.working(0x0C));
}

TEST_F(IoInstructions, HaltIoOfAnIdleDeviceIsCc0) {
    EXPECT_EQ(channel.halt_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(storage.load_u64(csw_location), sentinel);
    EXPECT_EQ(a.halts(), 0u);
}

TEST_F(IoInstructions, TestChannelReportsPendingInterruptions) {
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc0);
    ccw(0x100, 0x02, 0x1000, 0, 1);
    a.add(Reply{.offer = {1}});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    // The standard multiplexor works in byte mode: never busy for TCH.
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc0);
    run();
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc1);
    channel.accept_interruption();
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc0);
}

TEST_F(IoInstructions, InterruptionsQueueInTheOrderTheOperationsEnd) {
    ccw(0x100, 0x02, 0x1000, 0, 4);
    ccw(0x200, 0x02, 0x2000, 0, 2);
    a.add(Reply{.offer = {1, 2, 3, 4}, .data_delay_ns = 100'000});
    b.add(Reply{.offer = {5, 6}, .data_delay_ns = 10'000});

    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_EQ(start(unit_e, 0x200), ConditionCode::cc0); // byte mode: both run at once
    run();

    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 2u);
    EXPECT_EQ(taken[0].device, unit_e);
    EXPECT_EQ(taken[0].when_ns, 10'000 + 2 * byte_ns);
    EXPECT_EQ(taken[0].csw, csw(0x208, ce_de, no_check, 0));
    EXPECT_EQ(taken[1].device, unit_c);
    EXPECT_EQ(taken[1].when_ns, 100'000 + 4 * byte_ns);
    EXPECT_EQ(taken[1].csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_LT(taken[0].seq, taken[1].seq);
}

TEST_F(IoInstructions, InterruptionsAtTheSameInstantKeepTheEventOrder) {
    ccw(0x100, 0x02, 0x1000, 0, 5);
    ccw(0x200, 0x02, 0x2000, 0, 2);
    a.add(Reply{.offer = {1, 2, 3, 4, 5}});
    b.add(Reply{.offer = {6, 7}, .data_delay_ns = 3 * byte_ns});

    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_EQ(start(unit_e, 0x200), ConditionCode::cc0);
    run();

    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 2u);
    EXPECT_EQ(taken[0].when_ns, 5 * byte_ns);
    EXPECT_EQ(taken[1].when_ns, 5 * byte_ns);
    EXPECT_EQ(taken[0].device, unit_c); // its ending was scheduled first
    EXPECT_EQ(taken[1].device, unit_e);
}

TEST_F(IoInstructions, TestIoTakesOnlyTheAddressedDevicesInterruption) {
    ccw(0x100, 0x02, 0x1000, 0, 1);
    ccw(0x200, 0x02, 0x2000, 0, 1);
    a.add(Reply{.offer = {1}});
    b.add(Reply{.offer = {2}, .data_delay_ns = 1'000});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_EQ(start(unit_e, 0x200), ConditionCode::cc0);
    run();

    Csw stored{};
    ASSERT_EQ(channel.test_io(unit_e, &stored), ConditionCode::cc1);
    EXPECT_EQ(stored, csw(0x208, ce_de, no_check, 0));
    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken[0].device, unit_c);
}

TEST_F(IoInstructions, SystemResetClearsInterruptionsAndStopsOperations) {
    ccw(0x100, 0x02, 0x1000, 0, 1);
    ccw(0x200, 0x02, 0x2000, 0, 2);
    a.add(Reply{.offer = {1}});
    b.add(Reply{.offer = {2, 3}, .data_delay_ns = 500'000});
    b.add(Reply{.offer = {4, 5}});
    ASSERT_EQ(start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_EQ(start(unit_e, 0x200), ConditionCode::cc0);
    loop.run_until(100'000);
    ASSERT_TRUE(channel.interruption_pending());
    ASSERT_TRUE(channel.working(0x0E));

    channel.system_reset();

    EXPECT_FALSE(channel.interruption_pending());
    EXPECT_FALSE(channel.working(0x0C));
    EXPECT_FALSE(channel.working(0x0E));
    EXPECT_EQ(a.resets(), 1u);
    EXPECT_EQ(b.resets(), 1u);
    run(); // b's old events fire and are ignored
    EXPECT_FALSE(channel.interruption_pending());

    ASSERT_EQ(start(unit_e, 0x200), ConditionCode::cc0);
    run();
    const auto taken = take_all();
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken[0].csw, csw(0x208, ce_de, no_check, 0));
    EXPECT_EQ(storage.view(0x2000, 2)[0], 4);
}

TEST(HighSpeedMultiplexor, BurstHoldsTheChannelForOneDevice) {
    CoreStorage storage(65'536);
    EventLoop loop;
    Channel channel(1, ChannelKind::high_speed_multiplexor, storage, loop);
    ScriptedDevice tape;
    ScriptedDevice disk;
    channel.attach(0x80, tape);
    channel.attach(0x90, disk);
    storage.store_u64(
        0x100, Ccw{.command = 0x02, .data_address = 0x1000, .flags = 0, .count = 1000}.encode());
    storage.store_u64(
        0x200, Ccw{.command = 0x02, .data_address = 0x3000, .flags = 0, .count = 1}.encode());
    tape.add(Reply{.offer = std::vector<std::uint8_t>(1000, 0x5A)});
    disk.add(Reply{.offer = {1}});
    const DeviceAddress tape_address{0x180};
    const DeviceAddress disk_address{0x190};
    const Ticks burst_ns = 1000 * channel.timing().ns_per_byte;
    ASSERT_EQ(burst_ns, 500'000u);

    storage.store_u32(caw_location, Caw{.key = 0, .ccw_address = 0x100}.encode());
    ASSERT_EQ(channel.start_io(tape_address), ConditionCode::cc0);
    ASSERT_TRUE(loop.run_next()); // the tape sends its record: the burst begins

    storage.store_u32(caw_location, Caw{.key = 0, .ccw_address = 0x200}.encode());
    EXPECT_EQ(channel.start_io(disk_address), ConditionCode::cc2);
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc2);
    loop.run_until(burst_ns / 2);
    EXPECT_EQ(channel.start_io(disk_address), ConditionCode::cc2);
    EXPECT_TRUE(disk.received().empty());

    loop.run_until(burst_ns);
    ASSERT_TRUE(channel.interruption_pending());
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc1);
    const Interruption end = channel.accept_interruption();
    EXPECT_EQ(end.device, tape_address);
    EXPECT_EQ(end.when_ns, burst_ns);
    EXPECT_EQ(end.csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(channel.test_channel(), ConditionCode::cc0);
    EXPECT_EQ(channel.start_io(disk_address), ConditionCode::cc0);
}

TEST(StandardMultiplexor, ByteModeLetsASecondDeviceStartDuringATransfer) {
    Rig rig;
    rig.ccw(0x100, 0x02, 0x1000, 0, 1000);
    rig.ccw(0x200, 0x02, 0x3000, 0, 1);
    rig.a.add(Reply{.offer = std::vector<std::uint8_t>(1000, 0x5A)});
    rig.b.add(Reply{.offer = {1}});
    ASSERT_EQ(rig.start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_TRUE(rig.loop.run_next());

    EXPECT_EQ(rig.start(unit_e, 0x200), ConditionCode::cc0);
    EXPECT_EQ(rig.channel.test_channel(), ConditionCode::cc0);
    rig.run();
    const auto taken = rig.take_all();
    ASSERT_EQ(taken.size(), 2u);
    EXPECT_EQ(taken[0].device, unit_e);
    EXPECT_EQ(taken[1].when_ns, 1000 * byte_ns);
}

// A mixed workload for the snapshot tests: a command chain with data chaining, PCI and a late
// device end on X'00C', and a short record read in pieces on X'00E'.
void load_workload(Rig& rig) {
    rig.storage.store_bytes(0x1000, std::vector<std::uint8_t>{1, 2, 3, 4});
    rig.ccw(0x100, 0x01, 0x1000, cc, 4);
    rig.ccw(0x108, 0x02, 0x2000, cd, 3);
    rig.ccw(0x110, 0x02, 0x2100, cc | pci, 5);
    rig.ccw(0x118, 0x03, 0, sli, 1);
    rig.ccw(0x200, 0x02, 0x3000, sli, 8);
    rig.a.add(Reply{.ask = 4, .piece = 2, .piece_gap_ns = 3'000});
    rig.a.add(Reply{.offer = {9, 8, 7, 6, 5, 4, 3, 2}, .piece = 3, .data_delay_ns = 7'000});
    rig.a.add(Reply{.ending = ce, .end_delay_ns = 1'000, .later = de, .later_delay_ns = 90'000});
    rig.b.add(Reply{.offer = {0x11, 0x22, 0x33, 0x44, 0x55},
                    .piece = 1,
                    .data_delay_ns = 4'000,
                    .piece_gap_ns = 5'000});
    ASSERT_EQ(rig.start(unit_c, 0x100), ConditionCode::cc0);
    ASSERT_EQ(rig.start(unit_e, 0x200), ConditionCode::cc0);
}

struct Outcome {
    std::vector<Interruption> interruptions;
    std::vector<Received> a_received;
    std::vector<Received> b_received;
    std::vector<std::uint8_t> data;
    Ticks end_ns = 0;
};

Outcome finish(Rig& rig) {
    rig.run();
    Outcome out;
    out.interruptions = rig.take_all();
    out.a_received = rig.a.received();
    out.b_received = rig.b.received();
    const auto view = rig.storage.view(0x1000, 0x2200);
    out.data.assign(view.begin(), view.end());
    out.end_ns = rig.loop.now();
    return out;
}

void expect_same(const Outcome& got, const Outcome& want) {
    ASSERT_EQ(got.interruptions.size(), want.interruptions.size());
    for (std::size_t i = 0; i < want.interruptions.size(); ++i) {
        EXPECT_EQ(got.interruptions[i].device, want.interruptions[i].device) << i;
        EXPECT_EQ(got.interruptions[i].csw, want.interruptions[i].csw) << i;
        EXPECT_EQ(got.interruptions[i].when_ns, want.interruptions[i].when_ns) << i;
        EXPECT_EQ(got.interruptions[i].seq, want.interruptions[i].seq) << i;
    }
    EXPECT_EQ(got.a_received, want.a_received);
    EXPECT_EQ(got.b_received, want.b_received);
    EXPECT_EQ(got.data, want.data);
    EXPECT_EQ(got.end_ns, want.end_ns);
}

TEST(ChannelSnapshot, WorkloadEndsAsExpected) {
    Rig rig;
    load_workload(rig);
    const Outcome out = finish(rig);

    ASSERT_EQ(out.interruptions.size(), 4u);
    // The PCI CCW is fetched as soon as the count of the CCW before it runs out, so its
    // interruption comes before unit E's ending.
    EXPECT_EQ(out.interruptions[0].device, unit_c);
    EXPECT_EQ(out.interruptions[0].csw, csw(0x118, {}, pci_status, 5));
    EXPECT_EQ(out.interruptions[1].device, unit_e);
    EXPECT_EQ(out.interruptions[1].csw, csw(0x208, ce_de, no_check, 3));
    EXPECT_EQ(out.interruptions[2].csw, csw(0x120, ce, no_check, 1));
    // A device end after the channel end carries only its unit status.
    EXPECT_EQ(out.interruptions[3].csw, csw(0x120, de, no_check, 0));
    EXPECT_EQ(out.a_received.size(), 3u);
    EXPECT_EQ(rig.a.written(), (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(ChannelSnapshot, SaveLoadSaveGivesIdenticalBytes) {
    Rig first;
    load_workload(first);
    for (int i = 0; i < 6; ++i) {
        ASSERT_TRUE(first.loop.run_next());
    }
    const std::vector<std::uint8_t> saved = first.save();

    Rig second;
    second.load(saved);

    EXPECT_EQ(second.save(), saved);
    EXPECT_EQ(second.loop.now(), first.loop.now());
    EXPECT_EQ(second.loop.scheduler().pending(), first.loop.scheduler().pending());
    EXPECT_EQ(second.channel.working(0x0C), first.channel.working(0x0C));
}

TEST(ChannelSnapshot, RestoringMidRunGivesTheSameCswsAndTimesAsAStraightRun) {
    Rig straight;
    load_workload(straight);
    const Outcome want = finish(straight);
    const std::uint64_t events = straight.loop.events_fired();
    ASSERT_EQ(events, 17u); // the workload's events, each a point to restore at

    for (std::uint64_t n = 0; n <= events; ++n) {
        SCOPED_TRACE(n);
        auto before = std::make_unique<Rig>();
        load_workload(*before);
        for (std::uint64_t i = 0; i < n; ++i) {
            ASSERT_TRUE(before->loop.run_next());
        }
        const std::vector<std::uint8_t> saved = before->save();
        before.reset();

        Rig after;
        after.load(saved);
        expect_same(finish(after), want);
    }
}

TEST(ChannelSnapshot, LoadingIntoADifferentStorageSizeIsRefused) {
    Rig first;
    const std::vector<std::uint8_t> saved = first.save();
    CoreStorage small(32'768);
    auto archive = StateArchive::for_load(saved);
    EXPECT_THROW(small.serialize(archive), StateError);
}

} // namespace
} // namespace emu
