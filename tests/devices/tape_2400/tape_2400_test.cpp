// The 2401-6 tape unit through a real emu::Channel (high-speed multiplexor) with its channel
// programs in emu::CoreStorage: every tape CCW, unit exception at a tape mark, load point and
// end-of-tape behaviour, intervention required, file protect, sense bytes, and the timing of
// blocks at 800 and 1600 bpi exact to the nanosecond of the formulas in tape_2400.h.
#include "devices/tape_2400/tape_2400.h"
#include "emulator/core/error.h"
#include "tests/devices/tape_2400/tape_test_support.h"

#include <gtest/gtest.h>

namespace dev {
namespace {

using namespace tape2401;
using test::block;
using test::pattern;
using test::read_file;
using test::ScratchDir;
using test::tape_mark;
using test::TapeMachine;
using test::write_file;

constexpr std::uint8_t cc = emu::Ccw::chain_command;
constexpr std::uint8_t sli = emu::Ccw::suppress_length;
constexpr emu::UnitStatus ux = emu::ce_de | emu::UnitStatus{emu::UnitStatus::unit_exception};
constexpr emu::UnitStatus uc{emu::UnitStatus::unit_check};
constexpr emu::ChannelStatus il{emu::ChannelStatus::incorrect_length};

class Tape2400Test : public ::testing::Test {
protected:
    void mount(const std::vector<AwsRecord>& records, bool ring = true) {
        write_file(image, AwsTape::encode(records));
        m.drive.mount(image, ring);
    }
    std::vector<AwsRecord> sample() const {
        return {block(pattern(800, 1)),
                block(pattern(100, 2)),
                tape_mark(),
                block(pattern(40, 3)),
                tape_mark(),
                tape_mark()};
    }
    ScratchDir dir;
    std::filesystem::path image = dir / "t.aws";
    TapeMachine m;
};

TEST_F(Tape2400Test, ModelAndDataRate) {
    EXPECT_EQ(m.drive.model(), "2401-6");
    EXPECT_EQ(m.drive.data_rate_bytes_per_s(), 180'000u); // 112.5 in/s x 1600 bpi
}

TEST_F(Tape2400Test, ReadABlockAt1600And800BpiExactToTheNanosecond) {
    mount(sample());
    // From rest: start (half a gap plus half the acceleration), then the bytes at speed x
    // density. 800 bytes at 180,000 B/s = 4,444,444 ns.
    const auto first = m.command(0x02, 0x2000, 800, 0);
    EXPECT_EQ(first.csw.unit, emu::ce_de);
    EXPECT_EQ(first.csw.count, 0);
    EXPECT_EQ(first.when_ns - m.started_ns, 3'416'667u + 4'444'444u);
    EXPECT_EQ(start_ns, 3'416'667u);
    EXPECT_EQ(data_ns(800, TapeDensity::pe_1600), 4'444'444u);
    EXPECT_EQ(m.bytes(0x2000, 800), pattern(800, 1));
    // Mode set CB: 800 bpi NRZI; 100 bytes at 90,000 B/s = 1,111,111 ns. Long after the last
    // block the tape is at rest again.
    m.loop.run_until(m.loop.now() + 100 * emu::ns_per_ms);
    EXPECT_EQ(m.command(0xCB).csw.unit, emu::ce_de);
    EXPECT_EQ(m.drive.density(), TapeDensity::nrzi_800);
    const auto second = m.command(0x02, 0x2000, 100, 0);
    EXPECT_EQ(second.when_ns - m.started_ns, start_ns + 1'111'111u);
    EXPECT_EQ(data_ns(100, TapeDensity::nrzi_800), 1'111'111u);
}

TEST_F(Tape2400Test, ChainedReadsPassTheGapAtFullSpeed) {
    mount(sample());
    m.ccw(0x100, 0x02, 0x2000, cc, 800);
    m.ccw(0x108, 0x02, 0x3000, 0, 100);
    const auto end = m.run();
    EXPECT_EQ(end.csw.unit, emu::ce_de);
    EXPECT_EQ(end.csw.ccw_address, 0x110u);
    // The second block ends one gap (0.6 in at 112.5 in/s = 5,333,333 ns) and its data after
    // the first: the chained command arrives within the stop time.
    EXPECT_EQ(gap_ns, 5'333'333u);
    EXPECT_EQ(end.when_ns - m.started_ns, start_ns + data_ns(800, TapeDensity::pe_1600) + gap_ns +
                                              data_ns(100, TapeDensity::pe_1600));
    EXPECT_EQ(m.bytes(0x3000, 100), pattern(100, 2));
}

TEST_F(Tape2400Test, ShortCountGivesIncorrectLengthUnlessSuppressed) {
    mount(sample());
    const auto read = m.command(0x02, 0x2000, 10, 0);
    EXPECT_EQ(read.csw.unit, emu::ce_de);
    EXPECT_EQ(read.csw.channel, il);
    const auto first = pattern(800, 1);
    EXPECT_EQ(m.bytes(0x2000, 10), std::vector<std::uint8_t>(first.begin(), first.begin() + 10));
    const auto suppressed = m.command(0x02, 0x2000, 1000, sli);
    EXPECT_EQ(suppressed.csw.channel, emu::ChannelStatus{});
    EXPECT_EQ(suppressed.csw.count, 900);
}

TEST_F(Tape2400Test, ReadingATapeMarkGivesUnitException) {
    mount(sample());
    m.command(0x37);
    m.command(0x37);
    const auto mark = m.command(0x02, 0x2000, 100, sli);
    EXPECT_EQ(mark.csw.unit, ux);
    EXPECT_EQ(m.drive.position(), 3u);
    const auto next = m.command(0x02, 0x2000, 40, 0);
    EXPECT_EQ(next.csw.unit, emu::ce_de);
    EXPECT_EQ(m.bytes(0x2000, 40), pattern(40, 3));
}

TEST_F(Tape2400Test, ReadBackwardStoresTheBlockDownwards) {
    mount(sample());
    m.command(0x37);
    // The data address names the last byte of the area; the block comes last byte first.
    const auto back = m.command(0x0C, 0x2000 + 799, 800, 0);
    EXPECT_EQ(back.csw.unit, emu::ce_de);
    EXPECT_EQ(m.bytes(0x2000, 800), pattern(800, 1));
    EXPECT_TRUE(m.drive.at_load_point());
    EXPECT_EQ(m.sense()[3] & Tape2400::SenseBit::backward, Tape2400::SenseBit::backward);
}

TEST_F(Tape2400Test, ReadBackwardOverATapeMark) {
    mount(sample());
    m.command(0x3F); // forward space file: past the first tape mark
    EXPECT_EQ(m.drive.position(), 3u);
    EXPECT_EQ(m.command(0x0C, 0x2000, 1, sli).csw.unit, ux);
    EXPECT_EQ(m.drive.position(), 2u);
}

TEST_F(Tape2400Test, BackwardCommandsAtLoadPointAreRejected) {
    mount(sample());
    for (const std::uint8_t code : {0x0C, 0x27, 0x2F}) {
        const auto taken = m.command(code, 0x2000, 1, sli);
        EXPECT_EQ(taken.csw.unit, uc) << int(code);
        const auto sense = m.sense();
        EXPECT_EQ(sense[0], Tape2400::SenseBit::command_reject);
        EXPECT_EQ(sense[1] & Tape2400::SenseBit::load_point, Tape2400::SenseBit::load_point);
        EXPECT_EQ(m.sense()[0], 0); // reported once
    }
}

TEST_F(Tape2400Test, SpacingBlocksAndFiles) {
    mount(sample());
    EXPECT_EQ(m.command(0x37).csw.unit, emu::ce_de);
    EXPECT_EQ(m.command(0x37).csw.unit, emu::ce_de);
    EXPECT_EQ(m.command(0x37).csw.unit, ux); // over the tape mark
    EXPECT_EQ(m.command(0x27).csw.unit, ux); // back over it
    EXPECT_EQ(m.command(0x27).csw.unit, emu::ce_de);
    EXPECT_EQ(m.drive.position(), 1u);
    EXPECT_EQ(m.command(0x3F).csw.unit, emu::ce_de); // forward space file stops past the mark
    EXPECT_EQ(m.drive.position(), 3u);
    EXPECT_EQ(m.command(0x3F).csw.unit, emu::ce_de);
    EXPECT_EQ(m.drive.position(), 5u);
    EXPECT_EQ(m.command(0x2F).csw.unit, emu::ce_de); // backspace file: before the mark
    EXPECT_EQ(m.drive.position(), 4u);
    EXPECT_EQ(m.command(0x2F).csw.unit, emu::ce_de);
    EXPECT_EQ(m.drive.position(), 2u);
    EXPECT_EQ(m.command(0x2F).csw.unit, emu::ce_de); // no mark before it: stops at load point
    EXPECT_TRUE(m.drive.at_load_point());
}

TEST_F(Tape2400Test, ForwardSpaceFileTimeIsTheBlocksAndGapsAtSpeed) {
    mount(sample());
    const auto taken = m.command(0x3F);
    const auto d = TapeDensity::pe_1600;
    EXPECT_EQ(taken.when_ns - m.started_ns, start_ns + data_ns(800, d) + gap_ns + data_ns(100, d) +
                                                gap_ns + data_ns(tape_mark_bytes, d));
}

TEST_F(Tape2400Test, ReadingBeyondTheRecordedPartIsADataCheck) {
    mount({block(pattern(10, 1))});
    m.command(0x37);
    EXPECT_EQ(m.command(0x02, 0x2000, 10, sli).csw.unit, emu::ce_de | uc);
    EXPECT_EQ(m.sense()[0], Tape2400::SenseBit::data_check);
    EXPECT_EQ(m.command(0x37).csw.unit, emu::ce_de | uc);
    EXPECT_EQ(m.command(0x3F).csw.unit, emu::ce_de | uc);
}

TEST_F(Tape2400Test, WriteAndWriteTapeMarkGoToTheImage) {
    mount({});
    m.storage.store_bytes(0x2000, pattern(500, 4));
    m.ccw(0x100, 0x01, 0x2000, cc, 500);
    m.ccw(0x108, 0x1F, 0, cc, 1);
    m.ccw(0x110, 0x01, 0x2000, cc, 20);
    m.ccw(0x118, 0x1F, 0, 0, 1);
    const auto end = m.run();
    EXPECT_EQ(end.csw.unit, emu::ce_de);
    m.drive.unmount();
    const auto chunk = pattern(500, 4);
    EXPECT_EQ(
        read_file(image),
        AwsTape::encode(std::vector<AwsRecord>{
            block(chunk), tape_mark(),
            block(std::vector<std::uint8_t>(chunk.begin(), chunk.begin() + 20)), tape_mark()}));
}

TEST_F(Tape2400Test, WriteTimeAt800Bpi) {
    mount({});
    EXPECT_EQ(m.command(0xCB).csw.unit, emu::ce_de);
    m.storage.store_bytes(0x2000, pattern(1000, 4));
    const auto taken = m.command(0x01, 0x2000, 1000, 0);
    EXPECT_EQ(taken.csw.unit, emu::ce_de);
    EXPECT_EQ(taken.when_ns - m.started_ns, start_ns + 11'111'111u); // 1000 B / 90,000 B/s
}

TEST_F(Tape2400Test, WritingInTheMiddleTruncatesTheRest) {
    mount(sample());
    m.command(0x37);
    m.storage.store_bytes(0x2000, pattern(30, 9));
    EXPECT_EQ(m.command(0x01, 0x2000, 30, 0).csw.unit, emu::ce_de);
    ASSERT_NE(m.drive.tape(), nullptr);
    EXPECT_EQ(m.drive.tape()->block_count(), 2u);
}

TEST_F(Tape2400Test, WriteWithoutTheRingIsRejectedAsFileProtected) {
    mount(sample(), false);
    for (const std::uint8_t code : {0x01, 0x1F, 0x17}) {
        EXPECT_EQ(m.command(code, 0x2000, 1, 0).csw.unit, uc) << int(code);
        const auto sense = m.sense();
        EXPECT_EQ(sense[0], Tape2400::SenseBit::command_reject);
        EXPECT_EQ(sense[1] & Tape2400::SenseBit::file_protect, Tape2400::SenseBit::file_protect);
    }
    EXPECT_EQ(read_file(image), AwsTape::encode(sample()));
}

TEST_F(Tape2400Test, NoTapeMountedIsInterventionRequired) {
    for (const std::uint8_t code : {0x02, 0x01, 0x07, 0x0F, 0x37, 0x3F, 0x1F}) {
        EXPECT_EQ(m.command(code, 0x2000, 1, sli).csw.unit, uc) << int(code);
        const auto sense = m.sense();
        EXPECT_EQ(sense[0], Tape2400::SenseBit::intervention_required);
        EXPECT_EQ(sense[1] & Tape2400::SenseBit::tu_status_a, 0);
    }
    EXPECT_EQ(m.command(0x03).csw.unit, emu::ce_de); // no-op needs no tape
}

TEST_F(Tape2400Test, UnknownCommandsAndOtherModeSetsAreRejected) {
    mount(sample());
    for (const std::uint8_t code : {0x13, 0x23, 0xD3, 0x0B, 0x47}) {
        EXPECT_EQ(m.command(code).csw.unit, uc) << int(code);
        EXPECT_EQ(m.sense()[0], Tape2400::SenseBit::command_reject);
    }
    EXPECT_EQ(m.command(0xC3).csw.unit, emu::ce_de);
    EXPECT_EQ(m.drive.density(), TapeDensity::pe_1600);
    EXPECT_EQ(m.sense()[3] & Tape2400::SenseBit::phase_encoded, Tape2400::SenseBit::phase_encoded);
}

TEST_F(Tape2400Test, SenseBytesDescribeTheUnit) {
    mount(sample());
    const auto sense = m.sense();
    EXPECT_EQ(sense[0], 0);
    EXPECT_EQ(sense[1], Tape2400::SenseBit::tu_status_a | Tape2400::SenseBit::load_point);
    EXPECT_EQ(sense[3], Tape2400::SenseBit::phase_encoded);
    // A one-byte sense CCW gets incorrect length: the 2803 sends six bytes.
    EXPECT_EQ(m.command(0x04, 0x3000, 1, 0).csw.channel, il);
}

TEST_F(Tape2400Test, RewindEndsAtOnceAndTheUnitIsBusyUntilTheTapeIsBack) {
    mount(sample());
    m.command(0x3F);
    const std::uint64_t thou = m.drive.position_thou();
    const auto d = TapeDensity::pe_1600;
    EXPECT_EQ(thou, block_thou(800, d) + block_thou(100, d) + block_thou(tape_mark_bytes, d));
    const auto rewind = m.command(0x07);
    EXPECT_EQ(rewind.csw.unit, emu::ce_de);
    EXPECT_EQ(rewind.when_ns, m.started_ns);
    EXPECT_TRUE(m.drive.busy());
    // A command now finds the unit busy; device end follows when the rewind is done.
    m.ccw(0x100, 0x02, 0x2000, sli, 10);
    m.storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
    emu::Csw busy{};
    EXPECT_EQ(m.channel.start_io(TapeMachine::address, &busy), emu::ConditionCode::cc1);
    EXPECT_EQ(busy.unit, emu::UnitStatus{emu::UnitStatus::busy});
    m.settle();
    ASSERT_TRUE(m.channel.interruption_pending());
    const auto device_end = m.channel.accept_interruption();
    EXPECT_EQ(device_end.csw.unit, emu::UnitStatus{emu::UnitStatus::device_end});
    EXPECT_EQ(device_end.when_ns, rewind.when_ns + rewind_ns(thou));
    EXPECT_TRUE(m.drive.at_load_point());
    EXPECT_FALSE(m.drive.busy());
    // Rewind at load point does nothing and ends at once.
    EXPECT_EQ(m.command(0x07).csw.unit, emu::ce_de);
    EXPECT_FALSE(m.drive.busy());
}

TEST_F(Tape2400Test, RewindTimeOfAFullReel) {
    // 2,376 ft at 500 in/s average, plus starting and stopping: 57.024 s + 3 ms.
    EXPECT_EQ(rewind_ns(TapeReel{}.eot_marker_thou), 57'027'000'000u);
}

TEST_F(Tape2400Test, RewindUnloadTakesTheReelOff) {
    mount(sample());
    m.command(0x37);
    EXPECT_EQ(m.command(0x0F).csw.unit, emu::ce_de);
    EXPECT_TRUE(m.drive.busy());
    m.settle();
    EXPECT_FALSE(m.drive.mounted());
    EXPECT_EQ(m.command(0x02, 0x2000, 1, sli).csw.unit, uc);
    EXPECT_EQ(m.sense()[0], Tape2400::SenseBit::intervention_required);
}

TEST_F(Tape2400Test, EraseGapErasesWhatFollowsAndMovesTheTape) {
    mount(sample());
    m.command(0x37);
    const auto before = m.drive.position_thou();
    const auto erase = m.command(0x17);
    EXPECT_EQ(erase.csw.unit, emu::ce_de);
    // Issued as the space ended: the tape is still in the gap and runs on without stopping.
    EXPECT_EQ(erase.when_ns - m.started_ns, gap_ns + tape_ns(erase_gap_thou));
    EXPECT_EQ(m.drive.position_thou(), before + erase_gap_thou);
    EXPECT_EQ(m.drive.tape()->block_count(), 1u);
}

TEST_F(Tape2400Test, WritingPastTheEndOfTapeMarkerGivesUnitException) {
    // A reel whose end-of-tape marker is 2 in after the load point: a 1600-byte block takes
    // 1 in plus the 0.6 in gap.
    TapeMachine short_reel(TapeReel{.eot_marker_thou = 2'000});
    write_file(image, {});
    short_reel.drive.mount(image, true);
    short_reel.storage.store_bytes(0x2000, pattern(1600, 1));
    EXPECT_EQ(short_reel.command(0x01, 0x2000, 1600, 0).csw.unit, emu::ce_de);
    EXPECT_FALSE(short_reel.drive.past_eot_marker());
    // The block is written, and the program told it is past the marker.
    EXPECT_EQ(short_reel.command(0x01, 0x2000, 1600, 0).csw.unit, ux);
    EXPECT_TRUE(short_reel.drive.past_eot_marker());
    EXPECT_EQ(short_reel.command(0x1F).csw.unit, ux);
    EXPECT_EQ(short_reel.drive.tape()->block_count(), 3u);
    // Reading is not affected by the marker.
    EXPECT_EQ(short_reel.command(0x27).csw.unit, ux);
    EXPECT_EQ(short_reel.command(0x0C, 0x5000 + 1599, 1600, 0).csw.unit, emu::ce_de);
}

TEST_F(Tape2400Test, HaltStopsAMovementBeforeTheBlock) {
    mount(sample());
    m.ccw(0x100, 0x02, 0x2000, 0, 800);
    m.storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
    ASSERT_EQ(m.channel.start_io(TapeMachine::address), emu::ConditionCode::cc0);
    EXPECT_EQ(m.channel.halt_io(TapeMachine::address), emu::ConditionCode::cc1);
    m.settle();
    EXPECT_FALSE(m.drive.busy());
    EXPECT_TRUE(m.drive.at_load_point());
}

TEST_F(Tape2400Test, BadImageIsNotMountedAndNotChanged) {
    std::vector<std::uint8_t> bad{5, 0, 0, 0, 0xA0, 0, 1, 2};
    write_file(image, bad);
    EXPECT_THROW(m.drive.mount(image, true), emu::InputError);
    EXPECT_FALSE(m.drive.mounted());
    EXPECT_EQ(read_file(image), bad);
}

TEST_F(Tape2400Test, SnapshotKeepsPositionDensityAndSense) {
    mount(sample());
    m.command(0xCB);
    m.command(0x37);
    m.command(0x13); // rejected: sense byte 0 command reject pending
    auto saved = emu::StateArchive::for_save();
    m.drive.serialize(saved);

    const auto thou = m.drive.position_thou();
    const auto sense = m.drive.sense();
    m.drive.unmount(); // the reel moves to the other drive: one writer at a time (its lock)

    TapeMachine other;
    other.drive.mount(image, true);
    auto load = emu::StateArchive::for_load(saved.bytes());
    other.drive.serialize(load);
    EXPECT_TRUE(load.at_end());
    EXPECT_EQ(other.drive.position(), 1u);
    EXPECT_EQ(other.drive.density(), TapeDensity::nrzi_800);
    EXPECT_EQ(other.drive.position_thou(), thou);
    EXPECT_EQ(other.drive.sense(), sense);
    auto again = emu::StateArchive::for_save();
    other.drive.serialize(again);
    EXPECT_EQ(again.bytes(), saved.bytes());

    TapeMachine empty;
    auto refused = emu::StateArchive::for_load(saved.bytes());
    EXPECT_THROW(empty.drive.serialize(refused), emu::StateError);
}

TEST_F(Tape2400Test, SystemResetFinishesARewind) {
    mount(sample());
    m.command(0x3F);
    m.command(0x07);
    EXPECT_TRUE(m.drive.busy());
    m.channel.system_reset();
    EXPECT_FALSE(m.drive.busy());
    EXPECT_TRUE(m.drive.at_load_point());
    m.settle(); // the stale rewind event does nothing
    EXPECT_FALSE(m.channel.interruption_pending());
}

} // namespace
} // namespace dev
