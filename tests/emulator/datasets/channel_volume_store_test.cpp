// The OS/360 volume code run online (every operation a channel program to a 2314 drive) gives
// the same pack, byte for byte, as the same code run offline on the image, and takes the drive's
// emulated time.
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/pack_checker.h"
#include "emulator/dasd/volume.h"
#include "emulator/datasets/channel_volume_store.h"
#include "tests/support/test_installation.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

namespace emu {
namespace {

class ChannelVolumeStoreTest : public ::testing::Test {
protected:
    ChannelVolumeStoreTest() {
        dir = std::filesystem::temp_directory_path() /
              ("m44-online-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    ~ChannelVolumeStoreTest() override { std::filesystem::remove_all(dir); }

    std::filesystem::path pack(const char* name) {
        const auto path = dir / name;
        dev::CkdImage::create(path);
        return path;
    }

    std::filesystem::path dir;
};

std::vector<emu::dasd::Bytes> blocks_of(int n, std::uint8_t seed) {
    std::vector<emu::dasd::Bytes> out;
    for (int b = 0; b < n; ++b) {
        emu::dasd::Bytes block(3'520);
        for (std::size_t i = 0; i < block.size(); ++i) {
            block[i] = static_cast<std::uint8_t>(seed + b * 7 + i);
        }
        out.push_back(block);
    }
    return out;
}

// Builds the same volume and dataset on a pack, through the given store.
void build(emu::dasd::VolumeStore& store) {
    emu::dasd::Volume::init(store, "ANIM01", "M44");
    emu::dasd::Volume volume(store);
    volume.set_today(emu::dasd::DasdDate{.year = 1972, .day = 100});
    volume.put_sequential("ANIM.UPIC.LIB", emu::dasd::DatasetAttributes{},
                          emu::dasd::SpaceRequest{}, blocks_of(5, 3));
}

// The same, offline on the pack image.
void build_offline(const std::filesystem::path& path) {
    dev::CkdImage image = dev::CkdImage::open(path);
    emu::dasd::ImageVolumeStore store(image);
    build(store);
    image.sync();
}

TEST_F(ChannelVolumeStoreTest, OnlineAndOfflineBuildTheSamePack) {
    const auto offline_path = pack("offline.ckd");
    const auto online_path = pack("online.ckd");
    build_offline(offline_path);
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.disk(0).mount(dev::CkdImage::open(online_path));
    ChannelVolumeStore online(m.supervisor(), m.disk_address(0), m.disk(0));
    const Ticks before = m.supervisor().now();
    build(online);
    online.sync();
    const Ticks took = m.supervisor().now() - before;
    EXPECT_EQ(online.programs(), 400u);
    // Every program waits for the disk, a seek or a part of a revolution: 44.6 ms each.
    EXPECT_EQ(took, 17'849'733'795u);
    m.disk(0).unmount();

    dev::CkdImage a = dev::CkdImage::open(offline_path, dev::CkdImage::Access::read_only);
    dev::CkdImage b = dev::CkdImage::open(online_path, dev::CkdImage::Access::read_only);
    for (std::uint16_t cylinder = 0; cylinder < 3; ++cylinder) {
        for (std::uint16_t head = 0; head < 20; ++head) {
            EXPECT_EQ(a.read_track(cylinder, head), b.read_track(cylinder, head))
                << "cylinder " << cylinder << " head " << head;
        }
    }
    EXPECT_TRUE(emu::dasd::check_pack(b).accepted());
}

TEST_F(ChannelVolumeStoreTest, OnlineReadsWhatOfflineWrote) {
    const auto path = pack("shared.ckd");
    build_offline(path);
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.disk(0).mount(dev::CkdImage::open(path));
    ChannelVolumeStore online(m.supervisor(), m.disk_address(0), m.disk(0));
    emu::dasd::Volume volume(online);
    EXPECT_EQ(volume.label().volser, "ANIM01");
    const auto found = volume.find("ANIM.UPIC.LIB");
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(volume.read_sequential("ANIM.UPIC.LIB"), blocks_of(5, 3));
    EXPECT_FALSE(volume.find("ANIM.NOT.THERE").has_value());
}

TEST_F(ChannelVolumeStoreTest, SearchKeyFindsTheFirstAndTheLastRecordOfATrack) {
    const auto path = pack("keys.ckd");
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.disk(0).mount(dev::CkdImage::open(path));
    ChannelVolumeStore online(m.supervisor(), m.disk_address(0), m.disk(0));
    std::vector<dev::CkdRecord> records;
    for (std::uint8_t r = 1; r <= 3; ++r) {
        records.push_back(dev::CkdRecord{
            .count = {.cylinder = 4, .head = 7, .record = r, .key_length = 4, .data_length = 16},
            .key = std::vector<std::uint8_t>(4, static_cast<std::uint8_t>(0xC0 + r)),
            .data = std::vector<std::uint8_t>(16, r)});
    }
    online.write_records(4, 7, 1, records);
    for (std::uint8_t r = 1; r <= 3; ++r) {
        const std::vector<std::uint8_t> key(4, static_cast<std::uint8_t>(0xC0 + r));
        const auto found = online.search_key(4 * 20, 4 * 20 + 19, key);
        ASSERT_TRUE(found.has_value()) << "record " << int(r);
        EXPECT_EQ(found->count.record, r);
        EXPECT_EQ(found->count.head, 7);
        EXPECT_EQ(found->data, std::vector<std::uint8_t>(16, r));
    }
    // A key on a track past the range is not found; one that is nowhere neither.
    EXPECT_FALSE(online.search_key(4 * 20, 4 * 20 + 6, std::vector<std::uint8_t>(4, 0xC1)));
    EXPECT_FALSE(online.search_key(4 * 20, 4 * 20 + 19, std::vector<std::uint8_t>(4, 0xAA)));
}

TEST_F(ChannelVolumeStoreTest, ABlockLongerThanAskedIsAnError) {
    const auto path = pack("long.ckd");
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.disk(0).mount(dev::CkdImage::open(path));
    ChannelVolumeStore online(m.supervisor(), m.disk_address(0), m.disk(0));
    online.write_records(
        6, 0, 1,
        std::vector<dev::CkdRecord>{dev::CkdRecord{
            .count = {.cylinder = 6, .head = 0, .record = 1, .key_length = 0, .data_length = 900},
            .key = {},
            .data = std::vector<std::uint8_t>(900, 0x5A)}});
    EXPECT_EQ(online.read_data(6, 0, 1, 900), std::vector<std::uint8_t>(900, 0x5A));
    EXPECT_THROW(online.read_data(6, 0, 1, 800), InputError);
}

TEST_F(ChannelVolumeStoreTest, AWriteOfTheWrongLengthIsRefusedAndWritesNothing) {
    const auto path = pack("refuse.ckd");
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.disk(0).mount(dev::CkdImage::open(path));
    ChannelVolumeStore online(m.supervisor(), m.disk_address(0), m.disk(0));
    const dev::CkdTrack before = online.read_track(5, 3);
    const std::vector<std::uint8_t> data(10, 0xAB);
    EXPECT_THROW(online.write_key_data(5, 3, 1, {}, data), InputError); // no R1 on a new track
    EXPECT_EQ(online.read_track(5, 3), before);
}

} // namespace
} // namespace emu
