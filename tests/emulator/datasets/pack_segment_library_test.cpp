// Overlay segments on the system pack (emulator/datasets/pack_segment_library.h; R-O3): installed
// by channel program, read straight into the overlay area, each load timed by the 2314 and far
// shorter than the same segment fed as a binary deck through the 2540.
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/datasets/pack_segment_library.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

class PackSegmentLibraryTest : public ::testing::Test {
protected:
    PackSegmentLibraryTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
    }

    test::ScratchDir dir{"m44_segments_"};
    std::filesystem::path pack = dir / "anim01.2314";
    test::TestInstallation t;
    DatasetServices services{*t.machine};
};

// R-O3: the code in overlays, loaded from the pack. A 9,000-byte segment is three blocks on two
// tracks: two channel programs, straight into the overlay area.
TEST_F(PackSegmentLibraryTest, RO3SegmentsLoadFromThePackIntoTheOverlayArea) {
    OverlaySupervisor& overlays = t.machine->overlays();
    const SegmentId pose = overlays.declare("POSE", 9'000);
    const SegmentId graf = overlays.declare("GRAF", 3'000);
    PackSegmentLibrary::install(services, 0, {overlays.image(pose), overlays.image(graf)});
    PackSegmentLibrary library(services);
    ASSERT_EQ(library.directory().size(), 2U);
    EXPECT_EQ(library.directory()[0].name, "POSE");
    EXPECT_EQ(library.directory()[0].first_block, 1U);
    EXPECT_EQ(library.directory()[1].first_block, 4U); // POSE takes blocks 1-3
    overlays.use_library(library);

    const Ticks pose_ns = overlays.enter(pose);
    // Two tracks: within two revolutions of latency and two reads (25 ms a revolution).
    EXPECT_EQ(pose_ns, 37'080'715);
    // The overlay supervisor checks every byte it finds in the area against the segment.
    EXPECT_EQ(overlays.in_core(), pose);
    EXPECT_EQ(overlays.enter(pose), 0); // already in core
    const Ticks graf_ns = overlays.enter(graf);
    EXPECT_EQ(graf_ns, 12'884'035); // one block, read on from where POSE left the arm
    EXPECT_EQ(overlays.stats(graf).loads, 1U);
    // Leaving and re-entering reads the segment again.
    overlays.enter(pose);
    EXPECT_EQ(overlays.stats(pose).loads, 2U);
}

TEST_F(PackSegmentLibraryTest, ASegmentMissingOrOfAnotherSizeIsAClearError) {
    OverlaySupervisor& overlays = t.machine->overlays();
    const SegmentId a = overlays.declare("SEGA", 1'000);
    PackSegmentLibrary::install(services, 0, {make_segment_image("SEGA", 2'000)});
    PackSegmentLibrary library(services);
    overlays.use_library(library);
    try {
        overlays.enter(a);
        FAIL() << "loaded a segment of the wrong size";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("2000 bytes on the pack, 1000 declared"),
                  std::string::npos)
            << e.what();
    }
    const SegmentId b = overlays.declare("SEGB", 100);
    EXPECT_THROW(overlays.enter(b), InputError);
}

} // namespace
} // namespace emu
