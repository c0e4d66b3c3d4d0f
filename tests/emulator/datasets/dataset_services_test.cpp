// The supervisor's dataset services: datasets by name on a mounted 2314 pack, a block at a time,
// every transfer a channel program with the drive's timing.
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/pack_checker.h"
#include "emulator/datasets/dataset_services.h"
#include "tests/support/test_installation.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

namespace emu {
namespace {

class DatasetServicesTest : public ::testing::Test {
protected:
    DatasetServicesTest() {
        dir = std::filesystem::temp_directory_path() /
              ("m44-datasets-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        path = dir / "anim01.ckd";
        dev::CkdImage::create(path);
        {
            dev::CkdImage image = dev::CkdImage::open(path);
            emu::dasd::ImageVolumeStore store(image);
            emu::dasd::Volume::init(store, "ANIM01", "M44");
            image.sync();
        }
        t.machine->disk(0).mount(dev::CkdImage::open(path));
        services.mount(0);
    }
    ~DatasetServicesTest() override { std::filesystem::remove_all(dir); }

    std::filesystem::path dir;
    std::filesystem::path path;
    test::TestInstallation t;
    DatasetServices services{*t.machine};
};

std::vector<emu::dasd::Bytes> blocks_of(int n, std::uint16_t size) {
    std::vector<emu::dasd::Bytes> out;
    for (int b = 0; b < n; ++b) {
        out.emplace_back(size, static_cast<std::uint8_t>(0x40 + b));
    }
    return out;
}

TEST_F(DatasetServicesTest, MountReadsTheVolumeLabelThroughTheChannel) {
    EXPECT_EQ(services.volumes(), std::vector<std::string>{"ANIM01"});
    EXPECT_EQ(t.machine->supervisor().counters().io_requests, 6u); // the labels and the VTOC
}

TEST_F(DatasetServicesTest, BlocksAreReadOneChannelProgramEach) {
    // 800-byte blocks: 7 a 2314 track, so block 9 is the third record of the second track.
    const emu::dasd::DatasetAttributes fb{.dsorg = emu::dasd::dsorg_ps,
                                          .recfm = emu::dasd::recfm_f | emu::dasd::recfm_blocked,
                                          .lrecl = 80,
                                          .blksize = 800};
    services.put(0, "ANIM.SEQ.LIB", fb, {}, blocks_of(12, 800));
    const DatasetHandle h = services.open("ANIM.SEQ.LIB");
    EXPECT_EQ(services.blocks(h), 12u);
    const auto requests = t.machine->supervisor().counters().io_requests;
    const Ticks before = t.machine->supervisor().now();
    EXPECT_EQ(services.read_block(h, 9), emu::dasd::Bytes(800, 0x49));
    EXPECT_EQ(t.machine->supervisor().counters().io_requests, requests + 1);
    // A seek and some rotation: never more than the longest seek plus two turns.
    const Ticks took = t.machine->supervisor().now() - before;
    EXPECT_EQ(took, 35'503'785u);
    EXPECT_EQ(services.read_block(h, 0), emu::dasd::Bytes(800, 0x40));
    EXPECT_EQ(services.read_block(h, 11), emu::dasd::Bytes(800, 0x4B));
}

TEST_F(DatasetServicesTest, ABlockIsRewrittenInPlace) {
    services.put(0, "ANIM.ANGT.LIB", emu::dasd::DatasetAttributes{}, {}, blocks_of(3, 3'520));
    const DatasetHandle h = services.open("ANIM.ANGT.LIB");
    services.write_block(h, 1, emu::dasd::Bytes(3'520, 0xF1));
    EXPECT_EQ(services.read_block(h, 1), emu::dasd::Bytes(3'520, 0xF1));
    EXPECT_EQ(services.read_all("ANIM.ANGT.LIB")[2], emu::dasd::Bytes(3'520, 0x42));
    EXPECT_THROW(services.write_block(h, 1, emu::dasd::Bytes(100, 0)), InputError); // wrong length
    EXPECT_EQ(services.read_block(h, 1), emu::dasd::Bytes(3'520, 0xF1));
    services.close(h);
    t.machine->disk(0).unmount();
    EXPECT_TRUE(emu::dasd::check_pack(dev::CkdImage::open(path)).accepted());
}

TEST_F(DatasetServicesTest, ABlockPastTheEndIsAnErrorNamingIt) {
    services.put(0, "ANIM.FLM.LIB", emu::dasd::DatasetAttributes{}, {}, blocks_of(2, 3'520));
    const DatasetHandle h = services.open("ANIM.FLM.LIB");
    try {
        services.read_block(h, 2);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ANIM.FLM.LIB: block 2 is past its 2 blocks"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(DatasetServicesTest, AShortBlockOfAFixedBlockDatasetIsRefusedNamingItsLengths) {
    // RECFM FB, BLKSIZE 3520, and its second block only 800 bytes long (a truncated block, or
    // a damaged or foreign pack): the block's length comes from the pack, so it is checked
    // against the DSCB before anyone indexes into it.
    std::vector<emu::dasd::Bytes> blocks = blocks_of(3, 3'520);
    blocks[1].resize(800);
    services.put(0, "ANIM.UPIC.LIB", emu::dasd::DatasetAttributes{}, {}, blocks);
    const DatasetHandle h = services.open("ANIM.UPIC.LIB");
    EXPECT_EQ(services.read_block(h, 0), emu::dasd::Bytes(3'520, 0x40));
    try {
        services.read_block(h, 1);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "dataset ANIM.UPIC.LIB: block 1 has 800 bytes; its DSCB "
                                         "says RECFM FB, BLKSIZE 3520");
    }
    // Read into core: the short record ends the chain with incorrect length (no SLI on a
    // whole block; the first track's program reads blocks 0 and 1, two to a 2314 track), so
    // core is never left half read without a word.
    const std::uint32_t buffer = t.machine->supervisor().allocate_resident("TEST BUF", 3 * 3'520);
    try {
        services.read_into(h, 0, 3 * 3'520, buffer);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string text = e.what();
        EXPECT_EQ(text.rfind("dataset ANIM.UPIC.LIB: blocks 0-1 (RECFM FB, BLKSIZE 3520): ", 0), 0U)
            << text;
        EXPECT_NE(text.find("channel IL, residual 2720"), std::string::npos) << text; // 3520 - 800
    }
    // A block read in part still takes a record longer than the bytes asked (SLI).
    EXPECT_TRUE(services.read_into(h, 2, 80, buffer).ok());
}

TEST_F(DatasetServicesTest, AnOpenDatasetCannotBeDeleted) {
    services.put(0, "ANIM.SCN.LIB", emu::dasd::DatasetAttributes{}, {}, blocks_of(1, 3'520));
    const DatasetHandle h = services.open("ANIM.SCN.LIB");
    EXPECT_THROW(services.remove("ANIM.SCN.LIB"), InputError);
    services.close(h);
    services.remove("ANIM.SCN.LIB");
    EXPECT_THROW(services.open("ANIM.SCN.LIB"), InputError);
}

TEST_F(DatasetServicesTest, ExtendAddsAnExtent) {
    const emu::dasd::SpaceRequest space{
        .unit = emu::dasd::SpaceUnit::tracks, .primary = 1, .secondary = 2};
    const auto before =
        services.put(0, "ANIM.CIT.LIB", emu::dasd::DatasetAttributes{}, space, blocks_of(1, 3'520));
    const auto after = services.extend("ANIM.CIT.LIB");
    EXPECT_EQ(after.extents.size(), before.extents.size() + 1);
    EXPECT_EQ(after.tracks(), before.tracks() + 2);
}

TEST_F(DatasetServicesTest, AppendedBlocksFollowTheLastAndExtendTheDataset) {
    // One track holds two 3520-byte blocks; the EOF then needs the next track, so the second
    // block already takes the secondary extent.
    const emu::dasd::SpaceRequest space{
        .unit = emu::dasd::SpaceUnit::tracks, .primary = 1, .secondary = 2};
    const emu::dasd::DatasetAttributes f{.dsorg = emu::dasd::dsorg_ps,
                                         .recfm = emu::dasd::recfm_f,
                                         .lrecl = 3'520,
                                         .blksize = 3'520};
    services.allocate(0, "ANIM.UPIC.LIB", f, space);
    DatasetHandle h = services.open("ANIM.UPIC.LIB");
    EXPECT_EQ(services.blocks(h), 0u);
    EXPECT_EQ(services.append_block(h, emu::dasd::Bytes(3'520, 0xC1)), 0u);
    EXPECT_EQ(services.tracks(h), 1u);
    const auto requests = t.machine->supervisor().counters().io_requests;
    EXPECT_EQ(
        services.append_blocks(h, {emu::dasd::Bytes(3'520, 0xC2), emu::dasd::Bytes(3'520, 0xC3)}),
        1u);
    // Channel programs, the secondary extent's allocation through the VTOC included.
    EXPECT_EQ(t.machine->supervisor().counters().io_requests - requests, 376u);
    EXPECT_EQ(services.blocks(h), 3u);
    EXPECT_EQ(services.tracks(h), 3u); // the secondary extent of 2 tracks
    EXPECT_EQ(services.read_block(h, 2), emu::dasd::Bytes(3'520, 0xC3));
    services.close(h);
    // A new open finds them through DS1LSTAR.
    h = services.open("ANIM.UPIC.LIB");
    EXPECT_EQ(services.blocks(h), 3u);
    const auto all = services.read_all("ANIM.UPIC.LIB");
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0], emu::dasd::Bytes(3'520, 0xC1));
    EXPECT_EQ(all[1], emu::dasd::Bytes(3'520, 0xC2));
    services.close(h);
    t.machine->disk(0).unmount();
    dev::CkdImage image = dev::CkdImage::open(path);
    const emu::dasd::CheckReport report = emu::dasd::check_pack(image);
    std::string findings;
    for (const auto& finding : report.findings) {
        findings += finding.text() + "\n";
    }
    EXPECT_TRUE(report.accepted()) << findings;
    EXPECT_EQ(findings.find("DS1LSTAR"), std::string::npos) << findings;
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    const auto info = volume.find("ANIM.UPIC.LIB");
    ASSERT_TRUE(info.has_value());
    EXPECT_EQ(info->f1.last_used, (emu::dasd::Ttr{1, 1})); // block 2: relative track 1, R1
    EXPECT_EQ(info->f1.track_balance, 7'294 - 3'773);
    EXPECT_EQ(info->extents.size(), 2u);
}

TEST_F(DatasetServicesTest, AppendingToAnFbIndexKeepsTheChainWhole) {
    const emu::dasd::DatasetAttributes fb{.dsorg = emu::dasd::dsorg_ps,
                                          .recfm = emu::dasd::recfm_f | emu::dasd::recfm_blocked,
                                          .lrecl = 32,
                                          .blksize = 3'520};
    services.allocate(0, "ANIM.SEQ.INDEX", fb,
                      {.unit = emu::dasd::SpaceUnit::tracks, .primary = 2, .secondary = 1});
    const DatasetHandle h = services.open("ANIM.SEQ.INDEX");
    for (int i = 0; i < 5; ++i) {
        services.append_block(h, emu::dasd::Bytes(3'520, static_cast<std::uint8_t>(0xF0 + i)));
    }
    EXPECT_EQ(services.blocks(h), 5u);
    services.write_block(h, 3, emu::dasd::Bytes(3'520, 0x5C));
    const auto all = services.read_all("ANIM.SEQ.INDEX");
    ASSERT_EQ(all.size(), 5u);
    EXPECT_EQ(all[3], emu::dasd::Bytes(3'520, 0x5C));
    EXPECT_EQ(all[4], emu::dasd::Bytes(3'520, 0xF4));
    services.close(h);
    t.machine->disk(0).unmount();
    EXPECT_TRUE(emu::dasd::check_pack(dev::CkdImage::open(path)).accepted());
}

TEST_F(DatasetServicesTest, AFullDatasetWithoutSecondaryRefusesAnAppendAndKeepsItsBlocks) {
    services.allocate(0, "ANIM.CIT.LIB", emu::dasd::DatasetAttributes{.lrecl = 3'520},
                      {.unit = emu::dasd::SpaceUnit::tracks, .primary = 1, .secondary = 0});
    const DatasetHandle h = services.open("ANIM.CIT.LIB");
    services.append_block(h, emu::dasd::Bytes(3'520, 0x11));
    try {
        services.append_block(h, emu::dasd::Bytes(3'520, 0x22));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no secondary quantity"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(services.append_block(h, emu::dasd::Bytes(80, 0x22)), InputError); // not BLKSIZE
    EXPECT_EQ(services.blocks(h), 1u);
    EXPECT_EQ(services.read_all("ANIM.CIT.LIB"),
              std::vector<emu::dasd::Bytes>{emu::dasd::Bytes(3'520, 0x11)});
    services.close(h);
    t.machine->disk(0).unmount();
    EXPECT_TRUE(emu::dasd::check_pack(dev::CkdImage::open(path)).accepted());
}

} // namespace
} // namespace emu
