// The 2314's channel commands through a real emu::Channel with CCWs in emu::CoreStorage:
// seeks, searches with TIC loops, reads, writes, the file mask, and every unit check with its
// sense bytes (docs/disk-2314.md, "Commands").
#include "emulator/core/state_archive.h"
#include "tests/devices/disk_2314/disk_test_support.h"

#include <fstream>
#include <gtest/gtest.h>

namespace dev {
namespace {

using test::cc_flag;
using test::pattern;
using test::record;
using test::sli_flag;
using test::track_with;

constexpr std::uint8_t ce = emu::UnitStatus::channel_end;
constexpr std::uint8_t de = emu::UnitStatus::device_end;
constexpr std::uint8_t uc = emu::UnitStatus::unit_check;
constexpr std::uint8_t ux = emu::UnitStatus::unit_exception;

class Disk2314Ccw : public test::DiskChannel {
protected:
    void SetUp() override {
        DiskChannel::SetUp();
        pack().write_track(track_with(5, 3,
                                      {record(5, 3, 1, pattern(8, 0x11), pattern(800, 1)),
                                       record(5, 3, 2, pattern(8, 0x22), pattern(800, 2)),
                                       record(5, 3, 3, pattern(8, 0x33), pattern(800, 3)),
                                       record(5, 3, 4, {}, {})}));
    }
    // Seek to (cc, hh), then a Search ID Equal / TIC loop for R, then the CCW given at 0x118.
    void seek_search(std::uint16_t cc, std::uint16_t hh, std::uint8_t r) {
        seek_arg(0x500, cc, hh);
        id_arg(0x508, cc, hh, r);
        ccw(0x100, 0x07, 0x500, cc_flag, 6);
        ccw(0x108, 0x31, 0x508, cc_flag, 5);
        ccw(0x110, 0x08, 0x108, 0, 1);
    }
};

TEST_F(Disk2314Ccw, SeekSearchTicReadData) {
    seek_search(5, 3, 2);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, ce | de);
    EXPECT_TRUE(end.csw.channel.zero());
    EXPECT_EQ(end.csw.ccw_address, 0x120U);
    EXPECT_EQ(bytes(0x1000, 800), pattern(800, 2));
    EXPECT_EQ(disk.cylinder(), 5);
    EXPECT_EQ(disk.head(), 3);
}

TEST_F(Disk2314Ccw, SearchThatNeverMatchesEndsWithNoRecordFound) {
    seek_search(5, 3, 9);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, ce | de | uc);
    EXPECT_EQ(end.csw.ccw_address, 0x110U); // the search that failed
    EXPECT_EQ(sense(), (std::vector<std::uint8_t>{0x00, 0x08, 0x00, 0x40, 0x00, 0x00}));
    EXPECT_EQ(sense(), (std::vector<std::uint8_t>{0x00, 0x00, 0x00, 0x40, 0x00, 0x00}));
}

TEST_F(Disk2314Ccw, SearchKeyEqualThenReadData) {
    seek_arg(0x500, 5, 3);
    bytes_at(0x508, pattern(8, 0x33));
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x29, 0x508, cc_flag, 8);
    ccw(0x110, 0x08, 0x108, 0, 1);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    EXPECT_EQ(bytes(0x1000, 800), pattern(800, 3));
}

TEST_F(Disk2314Ccw, SearchIdHighFindsTheNextRecord) {
    seek_arg(0x500, 5, 3);
    id_arg(0x508, 5, 3, 1);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x51, 0x508, cc_flag, 5);
    ccw(0x110, 0x08, 0x108, 0, 1);
    ccw(0x118, 0x12, 0x1000, 0, 8);
    run_program(0x100);
    // Search ID High on R1 is satisfied by the first count higher than it. Which count passes
    // first depends on where the track is; every count above R1 qualifies. Read Count then
    // reads the record after it.
    const auto count = bytes(0x1000, 8);
    EXPECT_EQ(count[0] << 8 | count[1], 5);
    EXPECT_GE(count[4], 3);
}

TEST_F(Disk2314Ccw, ReadCountKeyDataAndEndOfFile) {
    seek_search(5, 3, 3);
    ccw(0x118, 0x0E, 0x1000, cc_flag, 808); // key and data of R3
    ccw(0x120, 0x1E, 0x2000, 0, 8);         // R4: the EOF record
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, ce | de | ux);
    std::vector<std::uint8_t> kd = pattern(8, 0x33);
    const auto data = pattern(800, 3);
    kd.insert(kd.end(), data.begin(), data.end());
    EXPECT_EQ(bytes(0x1000, 808), kd);
    EXPECT_EQ(bytes(0x2000, 8), (std::vector<std::uint8_t>{0, 5, 0, 3, 4, 0, 0, 0}));
}

TEST_F(Disk2314Ccw, ReadHomeAddressThenR0) {
    seek_arg(0x500, 5, 3);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1A, 0x1000, cc_flag, 5);
    ccw(0x110, 0x16, 0x1010, 0, 16);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    EXPECT_EQ(bytes(0x1000, 5), (std::vector<std::uint8_t>{0, 0, 5, 0, 3}));
    EXPECT_EQ(bytes(0x1010, 16),
              (std::vector<std::uint8_t>{0, 5, 0, 3, 0, 0, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0}));
}

TEST_F(Disk2314Ccw, MultitrackReadGoesToTheNextHeadAndStopsAtEndOfCylinder) {
    pack().write_track(track_with(5, 4, {record(5, 4, 1, {}, pattern(100, 9))}));
    seek_search(5, 3, 4);
    ccw(0x118, 0x9E, 0x1000, sli_flag, 200); // Read CKD MT: R1 of head 4
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, ce | de);
    EXPECT_EQ(bytes(0x1000, 8), (std::vector<std::uint8_t>{0, 5, 0, 4, 1, 0, 0, 100}));
    EXPECT_EQ(disk.head(), 4);

    seek_arg(0x500, 5, 19);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x92, 0x1000, cc_flag, 8); // Read Count MT: head 19 has only R0
    const auto eoc = run_program(0x100);
    EXPECT_EQ(eoc.csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense(), (std::vector<std::uint8_t>{0x00, 0x20, 0x00, 0x44, 0x00, 0x00}));
}

TEST_F(Disk2314Ccw, FormatATrackWithWriteR0AndWriteCkd) {
    // Seek, Set File Mask (allow all writes), Search HA Equal / TIC, Write R0, 2 x Write CKD.
    seek_arg(0x500, 9, 1);
    bytes_at(0x506, {0xC0});
    bytes_at(0x508, {0, 9, 0, 1});
    bytes_at(0x600, {0, 9, 0, 1, 0, 0, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0});
    std::vector<std::uint8_t> r1{0, 9, 0, 1, 1, 0, 0x0D, 0xC0};
    const auto d1 = pattern(3520, 5);
    r1.insert(r1.end(), d1.begin(), d1.end());
    bytes_at(0x1000, r1);
    std::vector<std::uint8_t> r2{0, 9, 0, 1, 2, 4, 0, 10, 'K', 'E', 'Y', '2'};
    const auto d2 = pattern(10, 6);
    r2.insert(r2.end(), d2.begin(), d2.end());
    bytes_at(0x2000, r2);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, cc_flag, 1);
    ccw(0x110, 0x39, 0x508, cc_flag, 4);
    ccw(0x118, 0x08, 0x110, 0, 1);
    ccw(0x120, 0x15, 0x600, cc_flag, 16);
    ccw(0x128, 0x1D, 0x1000, cc_flag, static_cast<std::uint16_t>(r1.size()));
    ccw(0x130, 0x1D, 0x2000, 0, static_cast<std::uint16_t>(r2.size()));
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    EXPECT_EQ(
        pack().read_track(9, 1),
        track_with(9, 1, {record(9, 1, 1, {}, d1), record(9, 1, 2, {'K', 'E', 'Y', '2'}, d2)}));
}

TEST_F(Disk2314Ccw, WriteDataUpdatesTheRecordInPlace) {
    seek_search(5, 3, 2);
    bytes_at(0x3000, pattern(800, 0x77));
    ccw(0x118, 0x05, 0x3000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    const CkdTrack track = pack().read_track(5, 3);
    EXPECT_EQ(track.records[2].data, pattern(800, 0x77));
    EXPECT_EQ(track.records[2].key, pattern(8, 0x22));
    EXPECT_EQ(track.records[3].data, pattern(800, 3));
}

TEST_F(Disk2314Ccw, EraseEndsTheTrackAfterTheRecordFound) {
    seek_search(5, 3, 1);
    ccw(0x118, 0x11, 0x3000, sli_flag, 8);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    EXPECT_EQ(pack().read_track(5, 3).records.size(), 2U);
}

TEST_F(Disk2314Ccw, WriteWithoutSearchIsInvalidSequence) {
    seek_arg(0x500, 5, 3);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x05, 0x3000, 0, 800);
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, uc);
    EXPECT_EQ(sense()[1], 0x10);
    EXPECT_EQ(pack().read_track(5, 3).records[1].data, pattern(800, 1));
}

TEST_F(Disk2314Ccw, WriteR0RightAfterWriteHaIsAccepted) {
    // Seek, Set File Mask X'C0', Write HA, Write R0: the normal formatting sequence.
    seek_arg(0x500, 9, 2);
    bytes_at(0x506, {0xC0});
    bytes_at(0x508, {0, 0, 9, 0, 2});
    bytes_at(0x600, {0, 9, 0, 2, 0, 0, 0, 8, 1, 2, 3, 4, 5, 6, 7, 8});
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, cc_flag, 1);
    ccw(0x110, 0x19, 0x508, cc_flag, 5);
    ccw(0x118, 0x15, 0x600, 0, 16);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    const CkdTrack expected{.flag = 0,
                            .cylinder = 9,
                            .head = 2,
                            .records = {record(9, 2, 0, {}, {1, 2, 3, 4, 5, 6, 7, 8})}};
    EXPECT_EQ(pack().read_track(9, 2), expected);
}

TEST_F(Disk2314Ccw, WriteOutOfSequenceIsCommandRejectAndInvalidSequence) {
    seek_arg(0x500, 5, 3);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x05, 0x3000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    const auto bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x10);
}

TEST_F(Disk2314Ccw, FileMaskViolationIsCommandRejectAndFileProtected) {
    // A write under mask X'40' (inhibit all writes).
    seek_arg(0x500, 5, 3);
    id_arg(0x508, 5, 3, 2);
    bytes_at(0x506, {0x40});
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, cc_flag, 1);
    ccw(0x110, 0x31, 0x508, cc_flag, 5);
    ccw(0x118, 0x08, 0x110, 0, 1);
    ccw(0x120, 0x05, 0x3000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    auto bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x04);
    // A seek and a recalibrate under mask X'18' (no seeks).
    bytes_at(0x506, {0x18});
    ccw(0x100, 0x1F, 0x506, cc_flag, 1);
    ccw(0x108, 0x07, 0x500, 0, 6);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x04);
    ccw(0x108, 0x13, 0, sli_flag, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x04);
}

TEST_F(Disk2314Ccw, MultitrackHeadSwitchUnderNoSeekMaskIsOnlyFileProtected) {
    seek_arg(0x500, 5, 19);
    bytes_at(0x506, {0x18});
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, cc_flag, 1);
    ccw(0x110, 0x92, 0x1000, 0, 8); // Read Count MT: head 19 has only R0
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    const auto bytes = sense();
    EXPECT_EQ(bytes[0], 0x00);
    EXPECT_EQ(bytes[1], 0x04);
}

TEST_F(Disk2314Ccw, WriteDataInANewProgramAfterASearchIsInvalidSequence) {
    // Program 1 ends with a satisfied Search ID Equal on R0 (the only record of the track).
    seek_arg(0x500, 7, 2);
    id_arg(0x508, 7, 2, 0);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x31, 0x508, 0, 5);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | emu::UnitStatus::status_modifier);
    // Program 2: Write Data alone must not chain from that search.
    bytes_at(0x3000, pattern(8, 0x55));
    ccw(0x100, 0x05, 0x3000, 0, 8);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    const auto bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x10);
    EXPECT_EQ(pack().read_track(7, 2).records[0].data, std::vector<std::uint8_t>(8, 0));
}

TEST_F(Disk2314Ccw, WriteCkdInANewProgramAfterAWriteCkdIsInvalidSequence) {
    // Program 1: search R3, Write CKD R4 (keyless, 10 bytes).
    seek_search(5, 3, 3);
    std::vector<std::uint8_t> r4{0, 5, 0, 3, 4, 0, 0, 10};
    r4.resize(18, 0x44);
    bytes_at(0x4000, r4);
    ccw(0x118, 0x1D, 0x4000, 0, static_cast<std::uint16_t>(r4.size()));
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    // Program 2: Write CKD R5 alone.
    std::vector<std::uint8_t> r5{0, 5, 0, 3, 5, 0, 0, 10};
    r5.resize(18, 0x55);
    bytes_at(0x4000, r5);
    ccw(0x100, 0x1D, 0x4000, 0, static_cast<std::uint16_t>(r5.size()));
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    const auto bytes = sense();
    EXPECT_EQ(bytes[0], 0x80);
    EXPECT_EQ(bytes[1], 0x10);
    EXPECT_EQ(pack().read_track(5, 3).records.size(), 5U);
}

TEST_F(Disk2314Ccw, FileMaskProtectsWritesAndSeeks) {
    // Mask X'40': inhibit all writes.
    seek_arg(0x500, 5, 3);
    id_arg(0x508, 5, 3, 2);
    bytes_at(0x506, {0x40});
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, cc_flag, 1);
    ccw(0x110, 0x31, 0x508, cc_flag, 5);
    ccw(0x118, 0x08, 0x110, 0, 1);
    ccw(0x120, 0x05, 0x3000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    EXPECT_EQ(sense()[1], 0x04);
    // Mask X'18': no seeks at all.
    bytes_at(0x506, {0x18});
    ccw(0x100, 0x1F, 0x506, cc_flag, 1);
    ccw(0x108, 0x07, 0x500, 0, 6);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[1], 0x04);
    // Reserved mask bits: command reject.
    bytes_at(0x506, {0x01});
    ccw(0x100, 0x1F, 0x506, 0, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[0], 0x80);
}

TEST_F(Disk2314Ccw, FileMaskLastsOnlyForItsChannelProgram) {
    // A program that inhibits writes, then a new program that writes without a mask.
    seek_arg(0x500, 5, 3);
    id_arg(0x508, 5, 3, 2);
    bytes_at(0x506, {0x40});
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x1F, 0x506, 0, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x31, 0x508, cc_flag, 5);
    ccw(0x110, 0x08, 0x108, 0, 1);
    ccw(0x118, 0x05, 0x3000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
}

TEST_F(Disk2314Ccw, SecondSetFileMaskInAChannelProgramIsRejected) {
    bytes_at(0x506, {0x00});
    ccw(0x100, 0x1F, 0x506, cc_flag, 1);
    ccw(0x108, 0x1F, 0x506, 0, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[0], 0x80); // command reject
}

TEST_F(Disk2314Ccw, WriteCkdThatOverrunsTheTrack) {
    seek_search(5, 3, 4);
    bytes_at(0x508, {0, 5, 0, 3, 3});
    std::vector<std::uint8_t> big{0, 5, 0, 3, 4, 0, 0x1C, 0x00};
    big.resize(8 + 0x1C00);
    bytes_at(0x4000, big);
    ccw(0x118, 0x1D, 0x4000, 0, static_cast<std::uint16_t>(big.size()));
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[1], 0x40);
    EXPECT_EQ(pack().read_track(5, 3).records.size(), 5U); // nothing written
}

TEST_F(Disk2314Ccw, InvalidSeekAddressIsSeekCheck) {
    seek_arg(0x500, 200, 0);
    ccw(0x100, 0x07, 0x500, 0, 6);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[0], 0x01);
    seek_arg(0x500, 0, 20);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de | uc);
    EXPECT_EQ(sense()[0], 0x01);
}

TEST_F(Disk2314Ccw, CommandsThe2314DoesNotHaveAreRejected) {
    for (const std::uint8_t command : {0x01, 0x09, 0x85, 0xB4, 0x94, 0xE4, 0x87}) {
        ccw(0x100, command, 0x3000, 0, 8);
        EXPECT_EQ(run_program(0x100).csw.unit.bits, uc) << int{command};
        EXPECT_EQ(sense()[0], 0x80) << int{command};
    }
}

TEST_F(Disk2314Ccw, NoPackIsInterventionRequired) {
    disk.unmount();
    ccw(0x100, 0x06, 0x3000, 0, 8);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    EXPECT_EQ(sense(), (std::vector<std::uint8_t>{0x40, 0, 0, 0, 0, 0}));
}

TEST_F(Disk2314Ccw, NoOperationAndRecalibrate) {
    ccw(0x100, 0x03, 0, 0, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, ce | de);
    seek_arg(0x500, 5, 3);
    ccw(0x100, 0x07, 0x500, cc_flag, 6);
    ccw(0x108, 0x13, 0, sli_flag, 1);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, de);
    EXPECT_EQ(disk.cylinder(), 0);
}

TEST_F(Disk2314Ccw, BadTrackInTheImageIsADataCheck) {
    disk.unmount();
    {
        std::fstream io(pack_path, std::ios::binary | std::ios::in | std::ios::out);
        io.seekp(512 + (5 * 20 + 3) * 7680 + 4);
        io.put(7);
    }
    disk.mount(CkdImage::open(pack_path));
    seek_search(5, 3, 2);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    EXPECT_EQ(run_program(0x100).csw.unit.bits, uc);
    EXPECT_NE(disk.last_error().find("cylinder 5 head 3"), std::string::npos);
    EXPECT_EQ(sense()[0], 0x08);
}

TEST_F(Disk2314Ccw, ControlUnitBusyForTheOtherDrive) {
    Facility2314 facility;
    emu::Channel second{2, emu::ChannelKind::high_speed_multiplexor, storage, loop};
    facility.attach(second, 0x30);
    // A copy: the fixture's drive holds the pack itself for writing (and its lock).
    const auto copy = test::scratch_path("busy_copy.2314");
    std::filesystem::copy_file(pack_path, copy, std::filesystem::copy_options::overwrite_existing);
    facility.drive(0).mount(CkdImage::open(copy, CkdImage::Access::read_only));
    facility.drive(1).mount(CkdImage::create(test::scratch_path("second.2314")));
    ccw(0x100, 0x1A, 0x1000, 0, 5); // Read HA: holds the control unit until the index point
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
    loop.run_until(1'000'000);
    ASSERT_EQ(second.start_io(emu::DeviceAddress{0x230}), emu::ConditionCode::cc0);
    emu::Csw busy{};
    EXPECT_EQ(second.start_io(emu::DeviceAddress{0x231}, &busy), emu::ConditionCode::cc1);
    EXPECT_EQ(busy.unit.bits, emu::UnitStatus::busy | emu::UnitStatus::status_modifier);
    while (loop.run_next()) {
    }
    EXPECT_EQ(second.accept_interruption().csw.unit.bits, ce | de);
    EXPECT_EQ(second.start_io(emu::DeviceAddress{0x231}), emu::ConditionCode::cc0);
}

TEST_F(Disk2314Ccw, SnapshotRoundTrip) {
    seek_search(5, 3, 2);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
    ASSERT_EQ(channel.start_io(test::disk_address), emu::ConditionCode::cc0);
    loop.run_until(loop.now() + 30'000'000); // mid-program: the arm has arrived, searching
    auto saved = emu::StateArchive::for_save();
    disk.serialize(saved);
    auto loaded = emu::StateArchive::for_load(saved.bytes());
    disk.serialize(loaded);
    EXPECT_TRUE(loaded.at_end());
    auto again = emu::StateArchive::for_save();
    disk.serialize(again);
    EXPECT_EQ(again.bytes(), saved.bytes());
    while (loop.run_next()) {
    }
    EXPECT_EQ(bytes(0x1000, 800), pattern(800, 2));
}

TEST_F(Disk2314Ccw, SnapshotWithAnotherPackMountedIsRefused) {
    auto saved = emu::StateArchive::for_save();
    disk.serialize(saved);
    disk.unmount();
    auto none = emu::StateArchive::for_load(saved.bytes());
    EXPECT_THROW(disk.serialize(none), emu::StateError);
    disk.mount(CkdImage::create(test::scratch_path("other.2314")));
    auto other = emu::StateArchive::for_load(saved.bytes());
    EXPECT_THROW(disk.serialize(other), emu::StateError);
    disk.mount(CkdImage::open(pack_path));
    auto same = emu::StateArchive::for_load(saved.bytes());
    EXPECT_NO_THROW(disk.serialize(same));
}

TEST_F(Disk2314Ccw, SnapshotLoadedOverAShorterTrackEndsWithNoRecordFound) {
    seek_search(5, 3, 4);
    ccw(0x118, 0x06, 0x1000, 0, 800);
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
    ASSERT_EQ(channel.start_io(test::disk_address), emu::ConditionCode::cc0);
    loop.run_until(loop.now() + 30'000'000); // searching: a record after R0 is planned
    auto saved = emu::StateArchive::for_save();
    disk.serialize(saved);
    pack().write_track(track_with(5, 3, {})); // the track now holds R0 only
    auto loaded = emu::StateArchive::for_load(saved.bytes());
    disk.serialize(loaded);
    while (loop.run_next()) {
    }
    emu::Interruption last{};
    while (channel.interruption_pending()) {
        last = channel.accept_interruption();
    }
    EXPECT_EQ(last.csw.unit.bits, ce | de | uc);
    // At the planned record, in the revolution the snapshot was taken in: not two index passes
    // later, after a search of whatever lay past the end of the shorter track.
    EXPECT_LT(last.when_ns, 2 * Timing2314::revolution_ns);
    EXPECT_EQ(sense()[1], 0x08);
}

} // namespace
} // namespace dev
