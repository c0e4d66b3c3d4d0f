// Channel program execution on the standard multiplexor channel: CCW fetch and its program
// checks, data and command chaining, TIC, SKIP, SLI, PCI, incorrect length, read backward,
// protection and unit check, following the System/360 Principles of Operation (A22-6821),
// "Input/Output Operations". Times use the default multiplexor timing: 20 us a byte, 2 us a CCW
// fetch on command chaining.
#include "emulator/channel/channel.h"
#include "tests/support/channel_terms.h"
#include "tests/support/scripted_device.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace emu {
namespace {

using test::Received;
using test::Reply;
using test::ScriptedDevice;

using namespace test::terms;

std::vector<std::uint8_t> counting(std::uint8_t first, std::uint8_t n) {
    std::vector<std::uint8_t> out;
    for (std::uint8_t i = 0; i < n; ++i) {
        out.push_back(static_cast<std::uint8_t>(first + i));
    }
    return out;
}

class CcwChain : public ::testing::Test {
protected:
    CcwChain() {
        channel.attach(0x0C, device);
        storage.fill(0x0F00, 0x3100, 0xEE);
    }

    void ccw(std::uint32_t at, std::uint8_t command, std::uint32_t data, std::uint8_t flags,
             std::uint16_t count) {
        storage.store_u64(
            at,
            Ccw{.command = command, .data_address = data, .flags = flags, .count = count}.encode());
    }
    void caw(std::uint32_t ccw_address, std::uint8_t key = 0) {
        storage.store_u32(caw_location, Caw{.key = key, .ccw_address = ccw_address}.encode());
    }
    void run() {
        while (loop.run_next()) {
        }
    }
    // Runs to idle and takes the one interruption the channel program ends with.
    Interruption finish() {
        run();
        EXPECT_TRUE(channel.interruption_pending());
        const Interruption taken = channel.accept_interruption();
        EXPECT_FALSE(channel.interruption_pending());
        EXPECT_EQ(Csw::decode(storage.load_u64(csw_location)), taken.csw);
        return taken;
    }
    std::vector<std::uint8_t> bytes(std::uint32_t at, std::uint32_t n) const {
        const auto view = storage.view(at, n);
        return {view.begin(), view.end()};
    }
    static Csw csw(std::uint32_t ccw_address, UnitStatus unit, ChannelStatus channel,
                   std::uint16_t count, std::uint8_t key = 0) {
        return Csw{.key = key,
                   .ccw_address = ccw_address,
                   .unit = unit,
                   .channel = channel,
                   .count = count};
    }

    CoreStorage storage{65'536};
    EventLoop loop;
    Channel channel{0, ChannelKind::multiplexor, storage, loop};
    ScriptedDevice device;
};

TEST_F(CcwChain, SingleReadEndsWithChannelEndAndDeviceEnd) {
    ccw(0x100, 0x02, 0x1000, 0, 8);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 8), .data_delay_ns = 5'000});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_TRUE(channel.working(0x0C));
    const Interruption end = finish();

    EXPECT_EQ(end.device, unit_c);
    EXPECT_EQ(end.when_ns, 5'000 + 8 * byte_ns);
    EXPECT_EQ(end.csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 9), (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 0xEE}));
    EXPECT_EQ(device.received(), (std::vector<Received>{{0x02, 0, {}, 8}}));
    EXPECT_FALSE(channel.working(0x0C));
}

// Program checks found in the CAW or the first CCW: SIO sets condition code 1 and stores a CSW
// with program check; the device is never selected.
class FirstCcwProgramCheck : public CcwChain {
protected:
    void expect_rejected(std::uint32_t csw_address) {
        Csw stored{};
        ASSERT_EQ(channel.start_io(unit_c, &stored), ConditionCode::cc1);
        EXPECT_EQ(stored, csw(csw_address, {}, prog, 0));
        EXPECT_EQ(Csw::decode(storage.load_u64(csw_location)), stored);
        EXPECT_TRUE(device.received().empty());
        EXPECT_FALSE(channel.working(0x0C));
        EXPECT_FALSE(channel.interruption_pending());
    }
};

TEST_F(FirstCcwProgramCheck, CawNotOnADoublewordBoundary) {
    ccw(0x100, 0x02, 0x1000, 0, 8);
    caw(0x104);
    expect_rejected(0x10C);
}

TEST_F(FirstCcwProgramCheck, CawAddressBeyondStorage) {
    caw(0x10000);
    expect_rejected(0x10008);
}

TEST_F(FirstCcwProgramCheck, FirstCcwIsATransferInChannel) {
    ccw(0x100, 0x08, 0x200, 0, 1);
    ccw(0x200, 0x02, 0x1000, 0, 8);
    caw(0x100);
    expect_rejected(0x108);
}

TEST_F(FirstCcwProgramCheck, CountOfZero) {
    ccw(0x100, 0x02, 0x1000, 0, 0);
    caw(0x100);
    expect_rejected(0x108);
}

TEST_F(FirstCcwProgramCheck, ReservedFlagBitsSet) {
    for (const std::uint8_t flag : {0x01, 0x02, 0x04}) {
        ccw(0x100, 0x02, 0x1000, flag, 8);
        caw(0x100);
        expect_rejected(0x108);
    }
}

TEST_F(FirstCcwProgramCheck, CommandCodeWithFourLowOrderZeros) {
    for (const std::uint8_t command : {0x00, 0x10, 0xF0}) {
        ccw(0x100, command, 0x1000, 0, 8);
        caw(0x100);
        expect_rejected(0x108);
    }
}

TEST_F(CcwChain, TicToATicIsAProgramCheckAtTheSecondTic) {
    ccw(0x100, 0x03, 0, cc, 1); // no-operation, immediate
    ccw(0x108, 0x08, 0x200, 0, 1);
    ccw(0x200, 0x08, 0x300, 0, 1);
    ccw(0x300, 0x02, 0x1000, 0, 8);
    caw(0x100);
    device.add(Reply{.initial = ce_de});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    EXPECT_EQ(end.when_ns, fetch_ns);
    // The address is the second TIC + 8. The unit status and count are those the subchannel
    // holds from the no-operation (the PoO leaves the count unpredictable after program check).
    EXPECT_EQ(end.csw, csw(0x208, ce_de, prog, 1));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x03}));
}

TEST_F(CcwChain, TicToAnAddressNotOnADoublewordIsAProgramCheckAtTheTic) {
    ccw(0x100, 0x03, 0, cc, 1);
    ccw(0x108, 0x08, 0x204, 0, 1);
    caw(0x100);
    device.add(Reply{.initial = ce_de});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, prog, 1));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x03}));
}

TEST_F(CcwChain, DataChainingSplitsOneRecordOverThreeBuffers) {
    ccw(0x100, 0x02, 0x1000, cd, 10);
    ccw(0x108, 0x02, 0x2000, cd, 10);
    ccw(0x110, 0x02, 0x3000, 0, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 30)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    // 30 bytes, and two CCW fetches for the data chaining.
    EXPECT_EQ(end.when_ns, 30 * byte_ns + 2 * channel.timing().ccw_fetch_ns);
    EXPECT_EQ(end.csw, csw(0x118, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 11), [] {
        auto v = counting(1, 10);
        v.push_back(0xEE);
        return v;
    }());
    EXPECT_EQ(bytes(0x2000, 10), counting(11, 10));
    EXPECT_EQ(bytes(0x3000, 10), counting(21, 10));
    // The device saw one command and one record.
    EXPECT_EQ(device.received(), (std::vector<Received>{{0x02, 0, {}, 30}}));
}

TEST_F(CcwChain, DataChainingIgnoresTheCommandCodeOfTheNextCcw) {
    ccw(0x100, 0x02, 0x1000, cd, 2);
    ccw(0x108, 0x00, 0x2000, 0, 2); // would be invalid as a command
    caw(0x100);
    device.add(Reply{.offer = {1, 2, 3, 4}});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x2000, 2), (std::vector<std::uint8_t>{3, 4}));
}

TEST_F(CcwChain, DataChainingFollowsATicToTheNextBuffer) {
    ccw(0x100, 0x02, 0x1000, cd, 4);
    ccw(0x108, 0x08, 0x200, 0, 1);
    ccw(0x200, 0x02, 0x2000, 0, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 8)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x208, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 4), counting(1, 4));
    EXPECT_EQ(bytes(0x2000, 4), counting(5, 4));
}

TEST_F(CcwChain, DataChainingWritesOneRecordFromTwoBuffers) {
    storage.store_bytes(0x1000, counting(1, 3));
    storage.store_bytes(0x2000, counting(4, 3));
    ccw(0x100, 0x01, 0x1000, cd, 3);
    ccw(0x108, 0x01, 0x2000, 0, 3);
    caw(0x100);
    device.add(Reply{.ask = 6});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(device.written(), counting(1, 6));
}

TEST_F(CcwChain, CommandChainingRunsThreeCommandsInOrder) {
    storage.store_bytes(0x1000, counting(0x41, 6)); // seek argument
    storage.store_bytes(0x1010, counting(0x61, 4)); // record to write
    ccw(0x100, 0x07, 0x1000, cc, 6);                // control (seek) with data
    ccw(0x108, 0x01, 0x1010, cc, 4);                // write
    ccw(0x110, 0x02, 0x1020, 0, 4);                 // read
    caw(0x100);
    device.add(Reply{.ask = 6, .end_delay_ns = 30'000});
    device.add(Reply{.ask = 4});
    device.add(Reply{.offer = {9, 8, 7, 6}, .data_delay_ns = 10'000});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    const Ticks seek_end = 6 * byte_ns + 30'000;
    const Ticks write_start = seek_end + fetch_ns;
    const Ticks read_start = write_start + 4 * byte_ns + fetch_ns;
    EXPECT_EQ(device.received(),
              (std::vector<Received>{
                  {0x07, 0, {}, 6}, {0x01, write_start, {}, 4}, {0x02, read_start, {}, 4}}));
    EXPECT_EQ(end.when_ns, read_start + 10'000 + 4 * byte_ns);
    EXPECT_EQ(end.csw, csw(0x118, ce_de, no_check, 0));
    std::vector<std::uint8_t> expected_written = counting(0x41, 6);
    for (const std::uint8_t b : counting(0x61, 4)) {
        expected_written.push_back(b);
    }
    EXPECT_EQ(device.written(), expected_written);
    EXPECT_EQ(bytes(0x1020, 4), (std::vector<std::uint8_t>{9, 8, 7, 6}));
}

TEST_F(CcwChain, ImmediateCommandWithCommandChainingGivesCc0AndGoesOn) {
    storage.store_u64(csw_location, 0x0123'4567'89AB'CDEFULL);
    ccw(0x100, 0x03, 0, cc, 1); // no-operation: the count is not checked
    ccw(0x108, 0x02, 0x1000, 0, 2);
    caw(0x100);
    device.add(Reply{.initial = ce_de});
    device.add(Reply{.offer = {5, 6}});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(storage.load_u64(csw_location), 0x0123'4567'89AB'CDEFULL);
    const Interruption end = finish();

    EXPECT_EQ(end.when_ns, fetch_ns + 2 * byte_ns);
    EXPECT_EQ(end.csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(device.received(),
              (std::vector<Received>{{0x03, 0, ce_de, 0}, {0x02, fetch_ns, {}, 2}}));
}

TEST_F(CcwChain, StatusModifierSkipsOneCcwAndEndsASearchLoop) {
    storage.store_bytes(0x1000, std::vector<std::uint8_t>{0x12, 0x34});
    ccw(0x100, 0x39, 0x1000, cc, 2); // search: a write-type command that sends its argument
    ccw(0x108, 0x08, 0x100, 0, 1);   // TIC back to the search
    ccw(0x110, 0x06, 0x2000, 0, 3);  // read data
    caw(0x100);
    device.add(Reply{.ask = 2});                       // no match
    device.add(Reply{.ask = 2, .ending = ce_de | sm}); // match
    device.add(Reply{.offer = {7, 8, 9}});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    const Ticks second = 2 * byte_ns + fetch_ns;
    const Ticks read = second + 2 * byte_ns + fetch_ns;
    EXPECT_EQ(
        device.received(),
        (std::vector<Received>{{0x39, 0, {}, 2}, {0x39, second, {}, 2}, {0x06, read, {}, 3}}));
    EXPECT_EQ(end.when_ns, read + 3 * byte_ns);
    EXPECT_EQ(end.csw, csw(0x118, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x2000, 3), (std::vector<std::uint8_t>{7, 8, 9}));
}

TEST_F(CcwChain, StatusModifierWithoutCommandChainingIsReportedInTheCsw) {
    ccw(0x100, 0x39, 0x1000, 0, 2);
    caw(0x100);
    device.add(Reply{.ask = 2, .ending = ce_de | sm});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de | sm, no_check, 0));
}

TEST_F(CcwChain, SkipStoresNothingButTheCountRuns) {
    ccw(0x100, 0x02, 0x1000, skip, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 10)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    EXPECT_EQ(end.csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(end.when_ns, 10 * byte_ns);
    EXPECT_EQ(bytes(0x1000, 10), std::vector<std::uint8_t>(10, 0xEE));
    EXPECT_EQ(device.received().at(0).moved, 10u);
}

TEST_F(CcwChain, SkipWithDataChainingDropsTheFrontOfARecord) {
    ccw(0x100, 0x02, 0x1000, skip | cd, 4);
    ccw(0x108, 0x02, 0x2000, 0, 6);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 10)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 4), std::vector<std::uint8_t>(4, 0xEE));
    EXPECT_EQ(bytes(0x2000, 6), counting(5, 6));
}

TEST_F(CcwChain, ShortRecordWithoutSliIsIncorrectLength) {
    ccw(0x100, 0x02, 0x1000, 0, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, il, 4));
    EXPECT_EQ(bytes(0x1000, 7), [] {
        auto v = counting(1, 6);
        v.push_back(0xEE);
        return v;
    }());
}

TEST_F(CcwChain, LongRecordWithoutSliIsIncorrectLengthAndTheRestIsNotStored) {
    ccw(0x100, 0x02, 0x1000, 0, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 10)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    EXPECT_EQ(end.csw, csw(0x108, ce_de, il, 0));
    EXPECT_EQ(end.when_ns, 4 * byte_ns);
    EXPECT_EQ(bytes(0x1000, 5), (std::vector<std::uint8_t>{1, 2, 3, 4, 0xEE}));
    EXPECT_EQ(device.received().at(0).moved, 4u);
}

TEST_F(CcwChain, SliSuppressesIncorrectLengthForShortAndLongRecords) {
    ccw(0x100, 0x02, 0x1000, sli, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, no_check, 4));

    ccw(0x200, 0x02, 0x2000, sli, 4);
    caw(0x200);
    device.add(Reply{.offer = counting(1, 10)});
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x208, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x2000, 5), (std::vector<std::uint8_t>{1, 2, 3, 4, 0xEE}));
}

TEST_F(CcwChain, SliDoesNotSuppressIncorrectLengthWhenChainDataIsOn) {
    ccw(0x100, 0x02, 0x1000, sli | cd, 10);
    ccw(0x108, 0x02, 0x2000, sli, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, il, 4));
}

TEST_F(CcwChain, SliOfTheLastDataChainedCcwSuppressesIncorrectLength) {
    ccw(0x100, 0x02, 0x1000, cd, 4);
    ccw(0x108, 0x02, 0x2000, sli, 10);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, no_check, 8));
}

TEST_F(CcwChain, WriteShortAndLongRecordsAreIncorrectLength) {
    storage.store_bytes(0x1000, counting(1, 10));
    ccw(0x100, 0x01, 0x1000, 0, 10);
    caw(0x100);
    device.add(Reply{.ask = 4});
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, il, 6));
    EXPECT_EQ(device.written(), counting(1, 4));

    device.add(Reply{.ask = 12});
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, il, 0));
    EXPECT_EQ(device.received().at(1).moved, 10u);
}

TEST_F(CcwChain, IncorrectLengthSuppressesCommandChaining) {
    ccw(0x100, 0x02, 0x1000, cc, 10);
    ccw(0x108, 0x02, 0x2000, 0, 2);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, il, 4));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02}));
}

TEST_F(CcwChain, SliLetsCommandChainingGoOnAfterAShortRecord) {
    ccw(0x100, 0x02, 0x1000, cc | sli, 10);
    ccw(0x108, 0x02, 0x2000, 0, 2);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});
    device.add(Reply{.offer = {7, 8}});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    EXPECT_EQ(end.csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(end.when_ns, 6 * byte_ns + fetch_ns + 2 * byte_ns);
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02, 0x02}));
}

TEST_F(CcwChain, DataChainingFetchesTheNextCcwWhenTheCountRunsOut) {
    // The device sends exactly the first CCW's count: the channel has already fetched the
    // chained CCW (raising its PCI), so the record is short for the chain.
    ccw(0x100, 0x02, 0x1000, cd, 4);
    ccw(0x108, 0x02, 0x2000, pci, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 4)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    run();

    ASSERT_TRUE(channel.interruption_pending());
    const Interruption first = channel.accept_interruption();
    EXPECT_EQ(first.csw, csw(0x110, {}, pci_status, 4));
    ASSERT_TRUE(channel.interruption_pending());
    const Interruption last = channel.accept_interruption();
    EXPECT_EQ(last.csw, csw(0x110, ce_de, il, 4));
    EXPECT_EQ(last.when_ns, 4 * byte_ns + fetch_ns);
}

TEST_F(CcwChain, PciInterruptionComesBeforeTheFinalOneWithThePciCcwAddress) {
    ccw(0x100, 0x02, 0x1000, cc, 4);
    ccw(0x108, 0x02, 0x2000, pci, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 4)});
    device.add(Reply{.offer = counting(5, 4)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    run();

    const Ticks second = 4 * byte_ns + fetch_ns;
    ASSERT_TRUE(channel.interruption_pending());
    const Interruption first = channel.accept_interruption();
    EXPECT_EQ(first.device, unit_c);
    EXPECT_EQ(first.when_ns, second);
    // The count field is the PCI CCW's count when the interruption was raised.
    EXPECT_EQ(first.csw, csw(0x110, {}, pci_status, 4));
    ASSERT_TRUE(channel.interruption_pending());
    const Interruption last = channel.accept_interruption();
    EXPECT_EQ(last.when_ns, second + 4 * byte_ns);
    EXPECT_EQ(last.csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_LT(first.seq, last.seq);
    EXPECT_FALSE(channel.interruption_pending());
}

TEST_F(CcwChain, PciInTheFirstCcwInterruptsWhileTheOperationRuns) {
    ccw(0x100, 0x02, 0x1000, pci, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 4), .data_delay_ns = 1'000});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    ASSERT_TRUE(channel.interruption_pending());
    const Interruption first = channel.accept_interruption();
    EXPECT_EQ(first.when_ns, 0u);
    EXPECT_EQ(first.csw, csw(0x108, {}, pci_status, 4));
    EXPECT_TRUE(channel.working(0x0C));

    const Interruption last = finish();
    EXPECT_EQ(last.when_ns, 1'000 + 4 * byte_ns);
    EXPECT_EQ(last.csw, csw(0x108, ce_de, no_check, 0));
}

TEST_F(CcwChain, ReadBackwardStoresInDescendingAddresses) {
    ccw(0x100, 0x0C, 0x1007, 0, 8);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 8)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 9), (std::vector<std::uint8_t>{8, 7, 6, 5, 4, 3, 2, 1, 0xEE}));
    EXPECT_EQ(storage.load_u8(0x0FFF), 0xEE);
}

TEST_F(CcwChain, ReadBackwardWithDataChainingFillsEachBufferFromItsTop) {
    ccw(0x100, 0x0C, 0x1003, cd, 4);
    ccw(0x108, 0x0C, 0x2001, 0, 2);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x110, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 4), (std::vector<std::uint8_t>{4, 3, 2, 1}));
    EXPECT_EQ(bytes(0x2000, 2), (std::vector<std::uint8_t>{6, 5}));
}

TEST_F(CcwChain, ProtectionCheckWhenTheCawKeyDiffersFromTheStorageKey) {
    storage.set_protection(true);
    storage.set_key(0x1000, 3);
    ccw(0x100, 0x02, 0x1000, cc | sli, 4);
    ccw(0x108, 0x02, 0x2000, 0, 4);
    caw(0x100, 5);
    device.add(Reply{.offer = counting(1, 4)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    // Nothing stored; the key goes into the CSW; command chaining is suppressed.
    EXPECT_EQ(end.csw, csw(0x108, ce_de, prot, 4, 5));
    EXPECT_EQ(bytes(0x1000, 4), std::vector<std::uint8_t>(4, 0xEE));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02}));
    EXPECT_EQ(device.received().at(0).moved, 0u);
}

TEST_F(CcwChain, StoresWhenTheKeysMatchOrTheKeyIsZeroOrProtectionIsOff) {
    storage.set_protection(true);
    storage.set_key(0x1000, 3);
    ccw(0x100, 0x02, 0x1000, 0, 2);
    for (const std::uint8_t key : {3, 0}) {
        caw(0x100, key);
        device.add(Reply{.offer = {key, 0x55}});
        ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
        EXPECT_EQ(finish().csw, csw(0x108, ce_de, no_check, 0, key));
        EXPECT_EQ(bytes(0x1000, 2), (std::vector<std::uint8_t>{key, 0x55}));
    }
    storage.set_protection(false);
    caw(0x100, 9);
    device.add(Reply{.offer = {9, 0x66}});
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, no_check, 0, 9));
    EXPECT_EQ(bytes(0x1000, 2), (std::vector<std::uint8_t>{9, 0x66}));
}

TEST_F(CcwChain, DataAddressBeyondStorageIsAProgramCheck) {
    ccw(0x100, 0x02, 0xFFFE, cc | sli, 4);
    ccw(0x108, 0x02, 0x2000, 0, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 4)});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    // The two bytes that fit are stored; the third finds no storage.
    EXPECT_EQ(end.csw, csw(0x108, ce_de, prog, 2));
    EXPECT_EQ(bytes(0xFFFE, 2), (std::vector<std::uint8_t>{1, 2}));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02}));
}

TEST_F(CcwChain, WriteFromBeyondStorageIsAProgramCheck) {
    ccw(0x100, 0x01, 0x10000, sli, 4);
    caw(0x100);
    device.add(Reply{.ask = 4});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de, prog, 4));
    EXPECT_TRUE(device.written().empty());
}

TEST_F(CcwChain, UnitCheckEndsTheChainAndSenseReadsTheSenseBytes) {
    ccw(0x100, 0x02, 0x1000, cc, 4);
    ccw(0x108, 0x02, 0x2000, 0, 4);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 4), .ending = ce_de | uc, .sense = {0x40, 0x01}});
    device.add(Reply{.offer_sense = true});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x108, ce_de | uc, no_check, 0));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02}));

    ccw(0x200, 0x04, 0x3000, 0, 2);
    caw(0x200);
    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    EXPECT_EQ(finish().csw, csw(0x208, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x3000, 2), (std::vector<std::uint8_t>{0x40, 0x01}));
    EXPECT_EQ(device.commands(), (std::vector<std::uint8_t>{0x02, 0x04}));
}

TEST_F(CcwChain, ChannelEndThenDeviceEndAreTwoInterruptions) {
    ccw(0x100, 0x01, 0x1000, 0, 4);
    caw(0x100);
    device.add(Reply{.ask = 4, .ending = ce, .later = de, .later_delay_ns = 500'000});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    run();

    ASSERT_TRUE(channel.interruption_pending());
    const Interruption first = channel.accept_interruption();
    EXPECT_EQ(first.when_ns, 4 * byte_ns);
    EXPECT_EQ(first.csw, csw(0x108, ce, no_check, 0));
    ASSERT_TRUE(channel.interruption_pending());
    const Interruption second = channel.accept_interruption();
    EXPECT_EQ(second.when_ns, 4 * byte_ns + 500'000);
    EXPECT_EQ(second.csw, csw(0x108, de, no_check, 0));
    EXPECT_FALSE(channel.interruption_pending());
}

TEST_F(CcwChain, CommandChainingWaitsForTheLaterDeviceEnd) {
    ccw(0x100, 0x01, 0x1000, cc, 4);
    ccw(0x108, 0x02, 0x2000, 0, 1);
    caw(0x100);
    device.add(Reply{.ask = 4, .ending = ce, .later = de, .later_delay_ns = 100'000});
    device.add(Reply{.offer = {0x77}});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    const Ticks read_start = 4 * byte_ns + 100'000 + fetch_ns;
    EXPECT_EQ(device.received(),
              (std::vector<Received>{{0x01, 0, {}, 4}, {0x02, read_start, {}, 1}}));
    EXPECT_EQ(end.when_ns, read_start + byte_ns);
    EXPECT_EQ(end.csw, csw(0x110, ce_de, no_check, 0));
}

TEST_F(CcwChain, DataArrivingInPiecesIsStoredInOrder) {
    ccw(0x100, 0x02, 0x1000, 0, 6);
    caw(0x100);
    device.add(Reply{.offer = counting(1, 6), .piece = 2, .piece_gap_ns = 1'000});

    ASSERT_EQ(channel.start_io(unit_c), ConditionCode::cc0);
    const Interruption end = finish();

    EXPECT_EQ(end.when_ns, 6 * byte_ns + 2 * 1'000);
    EXPECT_EQ(end.csw, csw(0x108, ce_de, no_check, 0));
    EXPECT_EQ(bytes(0x1000, 6), counting(1, 6));
    EXPECT_EQ(channel.counters().bytes_moved, 6u);
    EXPECT_EQ(channel.counters().ccws_executed, 1u);
    EXPECT_EQ(channel.counters().interruptions, 1u);
}

} // namespace
} // namespace emu
