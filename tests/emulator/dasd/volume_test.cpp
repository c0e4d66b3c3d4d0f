// The OS/360 volume operations over an image: init, list, allocate, put/get, extend (to 16
// extents with a Format-3), delete, PDS members, and every bad input refused with its place.
#include "emulator/core/error.h"
#include "emulator/dasd/pack_checker.h"
#include "pack_test_support.h"

namespace emu::dasd {
namespace {

using test::new_volume;
using test::pattern;
using test::ScratchDir;

std::vector<Bytes> blocks_of(std::size_t count, std::size_t size, std::uint8_t seed) {
    std::vector<Bytes> blocks;
    for (std::size_t i = 0; i < count; ++i) {
        blocks.push_back(pattern(size, static_cast<std::uint8_t>(seed + i)));
    }
    return blocks;
}

void expect_accepted(const dev::CkdImage& image) {
    const CheckReport report = check_pack(image);
    for (const Finding& finding : report.findings) {
        ADD_FAILURE() << finding.text();
    }
}

const DatasetAttributes fb80{dsorg_ps, recfm_f | recfm_blocked, 80, 3520};
const DatasetAttributes u7294{dsorg_ps, recfm_u, 0, 7294};

TEST(Volume, InitWritesLabelVtocAndFreeSpace) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314", "ANIM01");
    ImageVolumeStore store(image);
    Volume volume(store);
    EXPECT_EQ(volume.label().volser, "ANIM01");
    EXPECT_EQ(volume.label().vtoc, (Cchhr{0, 1, 1}));
    const Format4Dscb f4 = volume.format4();
    EXPECT_EQ(f4.vtoc_extent, Extent::of_tracks(1, 0, 1, 19));
    EXPECT_EQ(f4.format0_count, 19 * 25 - 2);
    EXPECT_EQ(f4.vtoc_indicators & vtoci_dos, 0);
    EXPECT_EQ(volume.free_space(), (std::vector<TrackRun>{{20, 3980}}));
    EXPECT_TRUE(volume.datasets().empty());
    const dev::CkdTrack track0 = image.read_track(0, 0);
    ASSERT_EQ(track0.records.size(), 4u);
    EXPECT_EQ(track0.records[1].count, (dev::CkdCount{0, 0, 1, 4, 24}));
    EXPECT_EQ(track0.records[2].count, (dev::CkdCount{0, 0, 2, 4, 144}));
    EXPECT_EQ(track0.records[3].count, (dev::CkdCount{0, 0, 3, 4, 80}));
    EXPECT_EQ(image.read_track(0, 19).records.size(), 26u);
    expect_accepted(image);
}

TEST(Volume, PutAndReadSequentialRoundTrip) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    volume.set_today({1972, 100});
    const std::vector<Bytes> blocks = blocks_of(9, 3520, 1); // 2 a track: 5 tracks
    const DatasetInfo info = volume.put_sequential("ANIM.FRAMES", fb80, {}, blocks);
    EXPECT_EQ(info.tracks(), 5u);
    EXPECT_EQ(info.f1.last_used, (Ttr{4, 1}));
    EXPECT_EQ(info.f1.created, (DasdDate{1972, 100}));
    EXPECT_EQ(info.f1.track_balance, 7294 - (101 + 3520 * 2137 / 2048));
    EXPECT_EQ(volume.read_sequential("ANIM.FRAMES"), blocks);
    EXPECT_EQ(volume.free_tracks(), 3980u - 5);
    // An empty dataset: just the EOF; DS1LSTAR 0.
    const DatasetInfo empty = volume.put_sequential("ANIM.EMPTY", fb80, {}, {});
    EXPECT_EQ(empty.f1.last_used, Ttr{});
    EXPECT_TRUE(volume.read_sequential("ANIM.EMPTY").empty());
    expect_accepted(image);
}

TEST(Volume, AllocateWithCylindersPutsExtentsOnCylinderBoundaries) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    volume.put_sequential("SMALL", fb80, {}, blocks_of(1, 80, 0)); // takes track 20
    const DatasetInfo big =
        volume.allocate("BIG.CYL", fb80, SpaceRequest{SpaceUnit::cylinders, 2, 1, 0});
    ASSERT_EQ(big.extents.size(), 1u);
    EXPECT_EQ(big.extents[0].type, Extent::type_cylinder_boundary);
    EXPECT_EQ(big.extents[0].begin_cylinder, 2);
    EXPECT_EQ(big.extents[0].begin_head, 0);
    EXPECT_EQ(big.extents[0].end_cylinder, 3);
    EXPECT_EQ(big.extents[0].end_head, 19);
    EXPECT_EQ(big.f1.secondary_units, scalo_cylinders);
    EXPECT_TRUE(volume.read_sequential("BIG.CYL").empty());
    expect_accepted(image);
}

TEST(Volume, ExtendsToSixteenExtentsWithAFormat3ThenRefuses) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    volume.allocate("GROW", u7294, SpaceRequest{SpaceUnit::tracks, 1, 1, 0});
    // Fragment the free space so that each extension is a separate extent.
    volume.allocate("FENCE0", u7294, SpaceRequest{SpaceUnit::tracks, 1, 0, 0});
    for (int i = 1; i < 16; ++i) {
        volume.extend("GROW");
        volume.allocate("FENCE" + std::to_string(i), u7294,
                        SpaceRequest{SpaceUnit::tracks, 1, 0, 0});
    }
    const DatasetInfo grow = *volume.find("GROW");
    EXPECT_EQ(grow.extents.size(), 16u);
    ASSERT_TRUE(grow.f3);
    EXPECT_EQ(grow.f1.extent_count, 16);
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_EQ(grow.extents[i].sequence, i);
    }
    EXPECT_THROW(volume.extend("GROW"), emu::InputError);
    // 16 one-track extents of full-track blocks hold 15 blocks + the EOF.
    const std::vector<Bytes> blocks = blocks_of(15, 7294, 9);
    volume.write_sequential("GROW", blocks);
    EXPECT_EQ(volume.read_sequential("GROW"), blocks);
    expect_accepted(image);
    // Deleting frees all 16 extents and the F3.
    const std::uint32_t before = volume.free_tracks();
    volume.remove("GROW");
    EXPECT_EQ(volume.free_tracks(), before + 16);
    EXPECT_FALSE(volume.find("GROW"));
    expect_accepted(image);
}

TEST(Volume, WriteSequentialExtendsBySecondary) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    volume.allocate("DATA", fb80, SpaceRequest{SpaceUnit::tracks, 1, 2, 0});
    const std::vector<Bytes> blocks = blocks_of(7, 3520, 3); // 4 tracks
    volume.write_sequential("DATA", blocks);
    const DatasetInfo info = *volume.find("DATA");
    EXPECT_EQ(info.extents.size(), 3u); // 1, then 2 and 2 by the secondary quantity
    EXPECT_EQ(info.tracks(), 5u);
    EXPECT_EQ(volume.read_sequential("DATA"), blocks);
    expect_accepted(image);
}

TEST(Volume, DeleteReturnsSpaceAndReusesTheSlot) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    volume.put_sequential("ONE", fb80, {}, blocks_of(4, 3520, 1));
    volume.put_sequential("TWO", fb80, {}, blocks_of(4, 3520, 2));
    const Cchhr one_at = volume.find("ONE")->dscb;
    volume.remove("ONE");
    EXPECT_EQ(volume.free_space().size(), 2u); // a hole and the rest
    expect_accepted(image);
    volume.put_sequential("THREE", fb80, {}, blocks_of(2, 3520, 3));
    EXPECT_EQ(volume.find("THREE")->dscb, one_at);
    EXPECT_EQ(volume.find("THREE")->extents[0].first_track(), 20u);
    EXPECT_EQ(volume.read_sequential("TWO"), blocks_of(4, 3520, 2));
    expect_accepted(image);
}

TEST(Volume, PartitionedMembersAddReplaceListRead) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    const DatasetAttributes po{dsorg_po, recfm_f | recfm_blocked, 80, 3120};
    volume.allocate("ANIM.LIB", po, SpaceRequest{SpaceUnit::tracks, 5, 5, 20});
    EXPECT_TRUE(volume.members("ANIM.LIB").empty());
    volume.put_member("ANIM.LIB", "ZETA", blocks_of(3, 3120, 1));
    volume.put_member("ANIM.LIB", "ALPHA", blocks_of(1, 880, 2));
    volume.put_member("ANIM.LIB", "MIDDLE", {});
    std::vector<std::string> names;
    for (const MemberInfo& member : volume.members("ANIM.LIB")) {
        names.push_back(member.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"ALPHA", "MIDDLE", "ZETA"}));
    EXPECT_EQ(volume.read_member("ANIM.LIB", "ZETA"), blocks_of(3, 3120, 1));
    EXPECT_TRUE(volume.read_member("ANIM.LIB", "MIDDLE").empty());
    volume.put_member("ANIM.LIB", "ZETA", blocks_of(2, 3120, 7));
    EXPECT_EQ(volume.read_member("ANIM.LIB", "ZETA"), blocks_of(2, 3120, 7));
    EXPECT_EQ(volume.read_member("ANIM.LIB", "ALPHA"), blocks_of(1, 880, 2));
    expect_accepted(image);
    // Many members: the directory spans blocks; data spills into secondary extents.
    for (int i = 0; i < 60; ++i) {
        volume.put_member("ANIM.LIB", "M" + std::to_string(100 + i), blocks_of(1, 800, 5));
    }
    EXPECT_EQ(volume.members("ANIM.LIB").size(), 63u);
    EXPECT_EQ(volume.find("ANIM.LIB")->extents.size(), 3u); // the primary and two secondaries
    EXPECT_EQ(volume.read_member("ANIM.LIB", "M159"), blocks_of(1, 800, 5));
    expect_accepted(image);
    EXPECT_THROW(volume.read_member("ANIM.LIB", "NOSUCH"), emu::InputError);
}

TEST(Volume, FullDirectoryIsRefusedBeforeAnyWrite) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    const DatasetAttributes po{dsorg_po, recfm_f | recfm_blocked, 80, 800};
    volume.allocate("SMALL.LIB", po, SpaceRequest{SpaceUnit::tracks, 10, 0, 1});
    int added = 0;
    try {
        for (; added < 40; ++added) {
            volume.put_member("SMALL.LIB", "M" + std::to_string(added), blocks_of(1, 80, 1));
        }
    } catch (const emu::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("directory"), std::string::npos) << error.what();
    }
    EXPECT_EQ(added, 20); // (254 - 12) / 12 entries in one block
    EXPECT_EQ(volume.members("SMALL.LIB").size(), 20u);
    expect_accepted(image);
}

TEST(Volume, BadInputsAreRefusedWithNothingLost) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    const std::vector<Bytes> keep = blocks_of(3, 3520, 4);
    volume.put_sequential("KEEP", fb80, {}, keep);
    auto refused = [&](auto&& action, const std::string& words) {
        try {
            action();
            ADD_FAILURE() << "not refused: " << words;
        } catch (const emu::InputError& error) {
            EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
        }
    };
    refused([&] { volume.put_sequential("KEEP", fb80, {}, keep); }, "already");
    refused([&] { volume.put_sequential("1BAD", fb80, {}, keep); }, "1BAD");
    refused([&] { volume.put_sequential("A.TOOLONGNAME", fb80, {}, keep); }, "longer than 8");
    refused(
        [&] {
            volume.put_sequential(
                "X", DatasetAttributes{dsorg_ps, recfm_f | recfm_blocked, 80, 3500}, {}, keep);
        },
        "multiple of LRECL");
    refused([&] { volume.put_sequential("X", fb80, {}, {Bytes(4000, 1)}); }, "exceeds BLKSIZE");
    // A full pack: nothing is written, the others stay.
    refused([&] { volume.put_sequential("HUGE", u7294, {}, blocks_of(4000, 7294, 1)); },
            "no space");
    refused(
        [&] {
            volume.allocate("HUGE", u7294, SpaceRequest{SpaceUnit::cylinders, 199, 0, 0});
        },
        "no space");
    EXPECT_EQ(volume.read_sequential("KEEP"), keep);
    EXPECT_EQ(volume.datasets().size(), 1u);
    expect_accepted(image);
}

TEST(Volume, VtocFullIsRefused) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314", "SMALLV", 1);
    ImageVolumeStore store(image);
    Volume volume(store);
    for (int i = 0; i < 23; ++i) {
        volume.put_sequential("D" + std::to_string(i), fb80, {}, blocks_of(1, 80, 1));
    }
    EXPECT_THROW(volume.put_sequential("ONEMORE", fb80, {}, blocks_of(1, 80, 1)), emu::InputError);
    EXPECT_EQ(volume.datasets().size(), 23u);
    expect_accepted(image);
}

TEST(Volume, ManyFreeExtentsChainFormat5Dscbs) {
    ScratchDir dir;
    dev::CkdImage image = new_volume(dir / "a.2314");
    ImageVolumeStore store(image);
    Volume volume(store);
    for (int i = 0; i < 80; ++i) {
        volume.put_sequential("D" + std::to_string(i), fb80, {}, blocks_of(1, 80, 1));
    }
    for (int i = 0; i < 80; i += 2) {
        volume.remove("D" + std::to_string(i));
    }
    EXPECT_EQ(volume.free_space().size(), 41u); // 40 holes + the rest: two F5 DSCBs
    expect_accepted(image);
    EXPECT_EQ(volume.free_tracks(), 3980u - 40);
}

TEST(Volume, ABlankPackIsNotAVolume) {
    ScratchDir dir;
    dev::CkdImage image = dev::CkdImage::create(dir / "raw.2314");
    ImageVolumeStore store(image);
    try {
        Volume volume(store);
        FAIL() << "opened";
    } catch (const emu::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("cyl 0 head 0 rec 3"), std::string::npos);
    }
}

} // namespace
} // namespace emu::dasd
