// Interoperation with Hercules 3.13's DASD tools at the CKD layer (docs/disk-2314.md, "What
// Hercules' tools check"): a pack made by dasdinit opens here and its tracks read; a pack made here
// is read track by track by ckd2cckd (Hercules' own track reader, which rejects a home address
// that disagrees with its slot) and its records are listed by cckddiag. The tools must be on
// PATH (CI installs the hercules package): a missing tool fails the test. Exit codes of these
// tools are unreliable (section 6), so the tests compare their output text.
#include "emulator/core/error.h"
#include "tests/devices/disk_2314/disk_test_support.h"
#include "tests/support/host_tools.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>

namespace dev {
namespace {

using test::pattern;
using test::record;
using test::scratch_path;
using test::track_with;

// Runs a shell command and returns stdout and stderr together.
std::string run(const std::string& command) {
    return emu::test::capture(command + " 2>&1");
}

void require_tool(const std::string& name) {
    ASSERT_NE(run("command -v " + name), "")
        << name << " (Hercules) is not on PATH: install the hercules package";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(HerculesInterop, DasdinitRawPackOpensAndEveryTrackReads) {
    require_tool("dasdinit");
    const auto path = scratch_path("raw.2314");
    const std::string out = run("dasdinit -r '" + path.string() + "' 2314");
    ASSERT_TRUE(contains(out, "DASD initialization successfully completed")) << out;
    CkdImage image = CkdImage::open(path, CkdImage::Access::read_only);
    EXPECT_EQ(image.cylinders(), 200);
    EXPECT_NO_THROW(image.verify());
    EXPECT_EQ(image.read_track(123, 17), track_with(123, 17, {}));
}

TEST(HerculesInterop, DasdinitVolumeHasIplRecordsAndVol1) {
    require_tool("dasdinit");
    const auto path = scratch_path("vol.2314");
    const std::string out = run("dasdinit -a '" + path.string() + "' 2314 ANIM01");
    ASSERT_TRUE(contains(out, "successfully completed")) << out;
    CkdImage image = CkdImage::open(path, CkdImage::Access::read_only);
    EXPECT_EQ(image.cylinders(), 203);
    const CkdTrack track = image.read_track(0, 0);
    ASSERT_EQ(track.records.size(), 4U);
    const std::vector<std::uint8_t> ipl1{0xC9, 0xD7, 0xD3, 0xF1};
    const std::vector<std::uint8_t> vol1{0xE5, 0xD6, 0xD3, 0xF1};
    EXPECT_EQ(track.records[1].key, ipl1);
    EXPECT_EQ(track.records[1].count.data_length, 24);
    EXPECT_EQ(track.records[2].count.data_length, 144);
    EXPECT_EQ(track.records[3].key, vol1);
    // "VOL1ANIM01" in EBCDIC, then the VTOC pointer CCHHR 0000 0001 01.
    const std::vector<std::uint8_t> label{0xE5, 0xD6, 0xD3, 0xF1, 0xC1,
                                          0xD5, 0xC9, 0xD4, 0xF0, 0xF1};
    EXPECT_EQ(std::vector<std::uint8_t>(track.records[3].data.begin(),
                                        track.records[3].data.begin() + 10),
              label);
    EXPECT_EQ(std::vector<std::uint8_t>(track.records[3].data.begin() + 11,
                                        track.records[3].data.begin() + 16),
              (std::vector<std::uint8_t>{0, 0, 0, 1, 1}));
}

TEST(HerculesInterop, OurPackIsReadTrackByTrackByCkd2cckdAndListedByCckddiag) {
    require_tool("ckd2cckd");
    require_tool("cckddiag");
    const auto path = scratch_path("ours.2314");
    {
        CkdImage image = CkdImage::create(path);
        image.write_track(
            track_with(5, 3,
                       {record(5, 3, 1, pattern(8, 1), pattern(800, 1)),
                        record(5, 3, 2, {}, pattern(3000, 2)), record(5, 3, 3, {}, {})}));
        image.sync();
    }
    const auto cckd = scratch_path("ours.cckd");
    const std::string converted =
        run("ckd2cckd -q '" + path.string() + "' '" + cckd.string() + "'");
    EXPECT_TRUE(contains(converted, "ckd2cckd successfully completed")) << converted;
    EXPECT_FALSE(contains(converted, "read error")) << converted;
    const std::string listing = run("cckddiag -a 5 3 -t '" + cckd.string() + "'");
    EXPECT_TRUE(contains(listing, "Track 103 COUNT CC=5 HH=3 R=0 KL=0 DL=8")) << listing;
    EXPECT_TRUE(contains(listing, "Track 103 COUNT CC=5 HH=3 R=1 KL=8 DL=800")) << listing;
    EXPECT_TRUE(contains(listing, "Track 103 COUNT CC=5 HH=3 R=2 KL=0 DL=3000")) << listing;
    EXPECT_TRUE(contains(listing, "Track 103 COUNT CC=5 HH=3 R=3 KL=0 DL=0")) << listing;
    // And back: cckd2ckd gives a CKD image that opens here with the same track.
    require_tool("cckd2ckd");
    const auto back = scratch_path("back.2314");
    run("cckd2ckd -q '" + cckd.string() + "' '" + back.string() + "'");
    CkdImage reread = CkdImage::open(back, CkdImage::Access::read_only);
    EXPECT_EQ(reread.read_track(5, 3).records.size(), 4U);
    EXPECT_EQ(reread.read_track(5, 3).records[2].data, pattern(3000, 2));
}

TEST(HerculesInterop, BothReadersRejectAHomeAddressThatIsNotItsSlot) {
    require_tool("ckd2cckd");
    const auto path = scratch_path("badha.2314");
    { CkdImage::create(path); }
    {
        std::fstream io(path, std::ios::binary | std::ios::in | std::ios::out);
        io.seekp(512 + 103 * 7680 + 4);
        io.put(9); // cylinder 5 head 3 says head 9
    }
    EXPECT_THROW(CkdImage::open(path).read_track(5, 3), emu::InputError);
    const auto cckd = scratch_path("badha.cckd");
    const std::string converted =
        run("ckd2cckd -q '" + path.string() + "' '" + cckd.string() + "'");
    // Hercules substitutes a null track and still reports success: it checks, but repairs.
    EXPECT_TRUE(contains(converted, "read error track 103")) << converted;
    EXPECT_TRUE(contains(converted, "null track substituted")) << converted;
}

} // namespace
} // namespace dev
