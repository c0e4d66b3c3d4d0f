// The 2314 pack image in Hercules' uncompressed CKD format: creating, opening and validating it
// (docs/disk-2314.md, "Pack image"), writing tracks back, and the 2314 capacity rule
// (Hercules capacity_calc formula -2, IBM's 2314 block tables; docs/disk-2314.md).
#include "devices/disk_2314/ckd_image.h"
#include "emulator/core/error.h"
#include "tests/devices/disk_2314/disk_test_support.h"

#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace dev {
namespace {

using test::pattern;
using test::record;
using test::scratch_path;
using test::track_with;

std::vector<std::uint8_t> file_bytes(const std::filesystem::path& path, std::uint64_t at,
                                     std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(at));
    std::vector<std::uint8_t> out(n);
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n));
    return out;
}

void poke(const std::filesystem::path& path, std::uint64_t at, std::vector<std::uint8_t> bytes) {
    std::fstream io(path, std::ios::binary | std::ios::in | std::ios::out);
    io.seekp(static_cast<std::streamoff>(at));
    io.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

std::uint64_t slot(std::uint16_t cc, std::uint16_t hh) {
    return 512 + (std::uint64_t{cc} * 20 + hh) * 7680;
}

// Expects fn to throw emu::InputError whose message contains every one of parts.
template <class Fn> void expect_input_error(Fn fn, std::vector<std::string> parts) {
    try {
        fn();
        ADD_FAILURE() << "no error";
    } catch (const emu::InputError& error) {
        const std::string text = error.what();
        for (const auto& part : parts) {
            EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
        }
    }
}

TEST(CkdFieldCodec, CountIsCchhrKlDlBigEndian) {
    const CkdCount count{
        .cylinder = 0x0102, .head = 0x0304, .record = 5, .key_length = 6, .data_length = 0x0708};
    const auto bytes = ckd::encode_count(count);
    EXPECT_EQ(bytes, (std::array<std::uint8_t, 8>{1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_EQ(ckd::decode_count(bytes), count);
    const std::array<std::uint8_t, 7> short_count{};
    EXPECT_THROW(ckd::decode_count(short_count), std::length_error);
}

TEST(CkdFieldCodec, HomeAddressIsFlagCchhBigEndian) {
    const CkdHomeAddress ha{.flag = 0, .cylinder = 0x00C7, .head = 0x0013};
    const auto bytes = ckd::encode_home_address(ha);
    EXPECT_EQ(bytes, (std::array<std::uint8_t, 5>{0, 0, 0xC7, 0, 0x13}));
    EXPECT_EQ(ckd::decode_home_address(bytes), ha);
    const std::array<std::uint8_t, 4> short_ha{};
    EXPECT_THROW(ckd::decode_home_address(short_ha), std::length_error);
}

TEST(CkdFieldCodec, TrackSlotUsesTheSameCodecs) {
    const CkdTrack track = track_with(7, 2, {record(7, 2, 1, pattern(4, 1), pattern(300, 2))});
    const auto slot = CkdImage::encode_track(track);
    EXPECT_EQ(ckd::decode_home_address(slot),
              (CkdHomeAddress{.flag = 0, .cylinder = 7, .head = 2}));
    EXPECT_EQ(ckd::decode_count(std::span(slot).subspan(5 + 8 + 8, 8)), track.records[1].count);
}

TEST(CkdImage, CreateWritesTheDasdinitLayout) {
    const auto path = scratch_path("new.2314");
    { CkdImage::create(path); }
    EXPECT_EQ(std::filesystem::file_size(path), 30'720'512U);
    EXPECT_EQ(file_bytes(path, 0, 20),
              (std::vector<std::uint8_t>{'C', 'K', 'D', '_',  'P', '3', '7',  '0', 0x14, 0,
                                         0,   0,   0,   0x1E, 0,   0,   0x14, 0,   0,    0}));
    // Cylinder 7 head 3: HA 00 0007 0003, R0 count 0007 0003 00 00 0008, 8 zeros, FF x 8.
    std::vector<std::uint8_t> expected(30, 0);
    const std::vector<std::uint8_t> counts{0, 0, 7, 0, 3, 0, 7, 0, 3, 0, 0, 0, 8};
    std::copy(counts.begin(), counts.end(), expected.begin());
    std::fill_n(expected.begin() + 21, 8, 0xFF);
    EXPECT_EQ(file_bytes(path, slot(7, 3), 30), expected);
    CkdImage image = CkdImage::open(path);
    EXPECT_EQ(image.cylinders(), 200);
    EXPECT_EQ(image.read_track(199, 19), track_with(199, 19, {}));
}

TEST(CkdImage, CreateWithAlternatesHas203Cylinders) {
    const auto path = scratch_path("alt.2314");
    CkdImage image = CkdImage::create(path, 203);
    EXPECT_EQ(std::filesystem::file_size(path), 31'181'312U);
    EXPECT_EQ(image.read_track(202, 19), track_with(202, 19, {}));
}

TEST(CkdImage, CreateRefusesAnExistingFileAndOddSizes) {
    const auto path = scratch_path("exists.2314");
    { std::ofstream(path) << "keep me"; }
    EXPECT_THROW(CkdImage::create(path), emu::ConfigError);
    EXPECT_EQ(std::filesystem::file_size(path), 7U);
    EXPECT_THROW(CkdImage::create(scratch_path("odd.2314"), 150), emu::ConfigError);
}

TEST(CkdImage, WriteTrackRoundTripsAndKeepsOtherSlots) {
    const auto path = scratch_path("rw.2314");
    CkdImage image = CkdImage::create(path);
    const CkdTrack track =
        track_with(12, 5,
                   {record(12, 5, 1, pattern(8, 1), pattern(100, 2)),
                    record(12, 5, 2, {}, pattern(3000, 3)), record(12, 5, 3, {}, {})});
    image.write_track(track);
    image.sync();
    EXPECT_EQ(image.read_track(12, 5), track);
    EXPECT_EQ(image.read_track(12, 4), track_with(12, 4, {}));
    EXPECT_EQ(image.read_track(12, 6), track_with(12, 6, {}));
    // Shorter contents zero the rest of the slot.
    image.write_track(track_with(12, 5, {}));
    const auto tail = file_bytes(path, slot(12, 5) + 29, 7680 - 29);
    EXPECT_TRUE(std::all_of(tail.begin(), tail.end(), [](std::uint8_t b) { return b == 0; }));
    { const CkdImage closed = std::move(image); } // the writer's lock goes with it
    CkdImage reopened = CkdImage::open(path, CkdImage::Access::read_only);
    EXPECT_EQ(reopened.read_track(12, 5), track_with(12, 5, {}));
    EXPECT_THROW(reopened.write_track(track), emu::ConfigError);
}

TEST(CkdImage, WriteTrackRefusesWhatItCouldNotReadBack) {
    CkdImage image = CkdImage::create(scratch_path("refuse.2314"));
    // Beyond the capacity rule although inside the slot: 7294 + 1 bytes after R0.
    EXPECT_THROW(image.write_track(track_with(0, 1, {record(0, 1, 1, {}, pattern(7295, 1))})),
                 emu::InputError);
    // Sizes that disagree with the count.
    CkdTrack bad = track_with(0, 1, {record(0, 1, 1, {}, pattern(10, 1))});
    bad.records[1].count.data_length = 11;
    EXPECT_THROW(image.write_track(bad), emu::InputError);
    EXPECT_EQ(image.read_track(0, 1), track_with(0, 1, {}));
}

TEST(CkdImage, SyncPolicyEveryTrackFlushes) {
    CkdImage image = CkdImage::create(scratch_path("sync.2314"));
    image.set_sync_policy(CkdImage::SyncPolicy::every_track);
    image.write_track(track_with(1, 1, {record(1, 1, 1, {}, pattern(80, 9))}));
    EXPECT_EQ(image.read_track(1, 1).records.size(), 2U);
}

TEST(CkdImageRead, TrackPastAShortenedFileIsAShortReadNotSuccess) {
    const auto path = scratch_path("short.2314");
    CkdImage pack = CkdImage::create(path);
    std::filesystem::resize_file(path, CkdImage::file_bytes(CkdImage::primary_cylinders) - 100);
    try {
        (void)pack.read_track(199, 19);
        ADD_FAILURE() << "the read of a cut-off track succeeded";
    } catch (const emu::InputError& error) {
        const std::string text = error.what();
        EXPECT_NE(text.find("cylinder 199 head 19: short read"), std::string::npos) << text;
        EXPECT_NE(text.find("7580 of the 7680 bytes"), std::string::npos) << text;
        EXPECT_EQ(text.find("read failed"), std::string::npos) << text;
    }
}

TEST(CkdImage, CreateLeftPartialByAKillSaysToRemoveIt) {
    const auto path = scratch_path("killed.2314");
    auto partial = path;
    partial += ".partial";
    std::filesystem::remove(partial);
    { std::ofstream(partial) << "half a pack"; }
    try {
        (void)CkdImage::create(path);
        ADD_FAILURE() << "create went on over a partial file";
    } catch (const emu::ConfigError& error) {
        const std::string text = error.what();
        EXPECT_NE(text.find(partial.string() + " exists"), std::string::npos) << text;
        EXPECT_NE(text.find("remove it"), std::string::npos) << text;
    }
    std::filesystem::remove(partial);
    EXPECT_NO_THROW((void)CkdImage::create(path));
}

TEST(CkdImageOpen, BadHeaderNamesFileAndField) {
    const auto path = scratch_path("hdr.2314");
    { CkdImage::create(path); }
    poke(path, 0, {'C', 'K', 'D', '_', 'C', '3', '7', '0'});
    expect_input_error([&] { CkdImage::open(path); }, {path.string(), "CKD_C370", "cckd2ckd"});
    poke(path, 0, {'X', 'K', 'D', '_', 'P', '3', '7', '0'});
    expect_input_error([&] { CkdImage::open(path); }, {path.string(), "bytes 0-7"});
    poke(path, 0, {'C', 'K', 'D', '_', 'P', '3', '7', '0', 19});
    expect_input_error([&] { CkdImage::open(path); }, {"heads", "19"});
    poke(path, 8, {20, 0, 0, 0, 0x00, 0x20});
    expect_input_error([&] { CkdImage::open(path); }, {"track size", "8192"});
    poke(path, 12, {0x00, 0x1E, 0, 0, 0x11});
    expect_input_error([&] { CkdImage::open(path); }, {"device type", "X'11'"});
    poke(path, 16, {0x14, 1});
    expect_input_error([&] { CkdImage::open(path); }, {"file sequence"});
    poke(path, 17, {0});
    EXPECT_NO_THROW(CkdImage::open(path));
}

TEST(CkdImageOpen, TruncatedImageIsRefused) {
    const auto path = scratch_path("short.2314");
    { CkdImage::create(path); }
    std::filesystem::resize_file(path, 512 + 150 * 20 * 7680 + 100);
    expect_input_error([&] { CkdImage::open(path); }, {path.string(), "truncated", "150 whole"});
    std::filesystem::resize_file(path, 100);
    expect_input_error([&] { CkdImage::open(path); }, {"truncated device header"});
    expect_input_error([&] { CkdImage::open(scratch_path("none.2314")); }, {"no such file"});
}

TEST(CkdImageRead, HomeAddressThatDisagreesWithItsSlot) {
    const auto path = scratch_path("ha.2314");
    { CkdImage::create(path); }
    poke(path, slot(0, 9) + 1, {0, 0, 0, 7});
    CkdImage image = CkdImage::open(path);
    expect_input_error([&] { image.read_track(0, 9); },
                       {path.string(), "cylinder 0 head 9", "home address says cylinder 0 head 7"});
    EXPECT_THROW(image.verify(), emu::InputError);
}

TEST(CkdImageRead, RecordOverrunningTheEndMarker) {
    const auto path = scratch_path("overrun.2314");
    CkdImage image = CkdImage::create(path);
    image.write_track(track_with(3, 4, {record(3, 4, 1, {}, pattern(240, 1))}));
    // R1's data length becomes 8000: it would run through the end-of-track marker.
    poke(path, slot(3, 4) + 5 + 16 + 6, {0x1F, 0x40});
    expect_input_error([&] { image.read_track(3, 4); },
                       {path.string(), "cylinder 3 head 4", "record 1 (R1)", "DL 8000",
                        "overruns the end-of-track marker"});
}

TEST(CkdImageRead, OtherDamageIsNamed) {
    const auto path = scratch_path("damage.2314");
    CkdImage image = CkdImage::create(path);
    // No end marker anywhere: records of zeros fill the slot.
    std::vector<std::uint8_t> zeros(7680 - 5, 0);
    poke(path, slot(2, 2) + 5, zeros);
    expect_input_error([&] { image.read_track(2, 2); },
                       {"cylinder 2 head 2", "record 958", "end-of-track marker"});
    // First record is not R0.
    image.write_track(track_with(2, 3, {}));
    poke(path, slot(2, 3) + 9, {5});
    expect_input_error([&] { image.read_track(2, 3); }, {"first record is R5"});
    // Records that fit the slot but not the 2314's capacity.
    CkdTrack big = track_with(2, 4, {});
    CkdRecord r1 = record(2, 4, 1, {}, pattern(7294, 1));
    big.records.push_back(r1);
    auto slot_bytes = CkdImage::encode_track(big);
    slot_bytes[5 + 16 + 6] = 0x1C; // DL 7294 -> 7300, bytes made up from the zero tail
    slot_bytes[5 + 16 + 7] = 0x84;
    std::fill_n(slot_bytes.begin() + 5 + 16 + 8 + 7300, 8, 0xFF);
    poke(path, slot(2, 4), slot_bytes);
    expect_input_error([&] { image.read_track(2, 4); }, {"capacity rule", "7300"});
}

TEST(Capacity2314, MaximumBlockSizesPerTrack) {
    const std::vector<std::uint32_t> unkeyed{7294, 3520, 2298, 1693, 1332,
                                             1092, 921,  793,  694,  615};
    for (std::uint32_t n = 1; n <= unkeyed.size(); ++n) {
        EXPECT_EQ(Capacity2314::max_block_bytes(n), unkeyed[n - 1]) << n << " a track";
    }
    EXPECT_EQ(Capacity2314::max_block_bytes(1, 8), 7241U);
    EXPECT_EQ(Capacity2314::max_block_bytes(2, 8), 3468U);
    EXPECT_EQ(Capacity2314::max_block_bytes(3, 8), 2246U);
}

TEST(Capacity2314, RecordsPerTrack) {
    EXPECT_EQ(Capacity2314::records_per_track(0, 80), 40U);
    EXPECT_EQ(Capacity2314::records_per_track(0, 800), 7U);
    EXPECT_EQ(Capacity2314::records_per_track(0, 3120), 2U);
    EXPECT_EQ(Capacity2314::records_per_track(44, 96), 25U); // DSCBs
    EXPECT_EQ(Capacity2314::records_per_track(8, 256), 17U); // PDS directory blocks
    EXPECT_EQ(Capacity2314::records_per_track(0, 512), 11U);
    EXPECT_EQ(Capacity2314::records_per_track(0, 7295), 0U);
}

TEST(Capacity2314, FitsCountsTheLastRecordShort) {
    const CkdCount r0{.cylinder = 0, .head = 0, .record = 0, .key_length = 0, .data_length = 8};
    auto block = [](std::uint8_t r, std::uint16_t dl) {
        return CkdCount{.cylinder = 0, .head = 0, .record = r, .key_length = 0, .data_length = dl};
    };
    EXPECT_TRUE(Capacity2314::fits(std::vector<CkdCount>{r0, block(1, 3520), block(2, 3520)}));
    EXPECT_FALSE(Capacity2314::fits(std::vector<CkdCount>{r0, block(1, 3521), block(2, 3520)}));
    // One 240-byte block and an EOF: 101 + 250 + 0 (the capacity rule of docs/disk-2314.md).
    EXPECT_EQ(Capacity2314::bytes_used(std::vector<CkdCount>{r0, block(1, 240), block(2, 0)}),
              351U);
}

} // namespace
} // namespace dev

namespace dev {
namespace {

// Issue 16: two writers on one pack image lost about half of each other's items. A writer now
// holds an exclusive lock for as long as the image is open, a reader a shared one.
TEST(CkdImageLock, ASecondWriterOrAReaderDuringAWriteIsRefusedNamingThePack) {
    const auto path = test::scratch_path("locked.2314");
    std::filesystem::remove(path);
    CkdImage writer = CkdImage::create(path);
    const std::string name = "2314 pack '" + path.string() + "'";
    try {
        (void)CkdImage::open(path);
        FAIL() << "a second writer was let in";
    } catch (const emu::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(name + ": in use: it is open elsewhere", 0), 0U)
            << e.what();
    }
    try {
        (void)CkdImage::open(path, CkdImage::Access::read_only);
        FAIL() << "a reader was let in during a write";
    } catch (const emu::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(name + ": being written elsewhere", 0), 0U)
            << e.what();
    }
    { const CkdImage closed = std::move(writer); }
    // Readers share; a writer waits for them all.
    CkdImage first = CkdImage::open(path, CkdImage::Access::read_only);
    CkdImage second = CkdImage::open(path, CkdImage::Access::read_only);
    EXPECT_EQ(first.read_track(0, 0), second.read_track(0, 0));
    EXPECT_THROW((void)CkdImage::open(path), emu::InputError);
}

// The same across processes, and a killed writer leaves no lock behind.
TEST(CkdImageLock, AnotherProcessHoldingThePackForWritingRefusesThisOne) {
    const auto path = test::scratch_path("two_processes.2314");
    std::filesystem::remove(path);
    { const CkdImage made = CkdImage::create(path); }
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_NE(child, -1) << "fork failed";
    if (child == 0) {
        ::close(ready[0]);
        CkdImage held = CkdImage::open(path);
        const char byte = 'k';
        (void)::write(ready[1], &byte, 1);
        ::pause(); // holds the lock until killed
        ::_exit(0);
    }
    ::close(ready[1]);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    EXPECT_THROW((void)CkdImage::open(path), emu::InputError);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    const CkdImage after = CkdImage::open(path); // the lock died with the writer
    EXPECT_FALSE(after.read_only());
}

} // namespace
} // namespace dev
