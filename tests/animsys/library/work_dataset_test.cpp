// The work area of last resort (docs/layouts.md section 13, step 3; R-U4): when core holds neither
// room for an array and its grown copy nor a work area, the array goes to ANIM.WORK on the pack
// and comes back into its larger array after compaction. Every byte goes by channel program.
#include "animsys/core/array_area.h"
#include "animsys/library/libraries.h"
#include "animsys/library/work_dataset.h"
#include "emulator/dasd/image_volume_store.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace anim {
namespace {

class WorkDatasetTest : public ::testing::Test {
protected:
    WorkDatasetTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format(LibrarySpace{});
        area.set_work_spill(&work);
    }

    void fill(ArrayHandle h, std::uint32_t bytes, std::uint8_t seed) {
        const std::uint32_t base = area.address(h);
        for (std::uint32_t i = 0; i < bytes; ++i) {
            area.storage().store_u8(base + i, static_cast<std::uint8_t>(seed + i * 7));
        }
    }
    bool holds(ArrayHandle h, std::uint32_t bytes, std::uint8_t seed) const {
        const std::uint32_t base = area.address(h);
        for (std::uint32_t i = 0; i < bytes; ++i) {
            if (area.storage().load_u8(base + i) != static_cast<std::uint8_t>(seed + i * 7)) {
                return false;
            }
        }
        return true;
    }

    emu::test::ScratchDir dir{"m44_work_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
    WorkDataset work{services};
};

// R-U4: "requires a work area for the copy operation" (l. 2453). The 256K machine's array area
// is filled so that a 60,000-byte array cannot grow to 100,000 beside itself; with no work area in
// core it goes through ANIM.WORK, and nothing else moves but by compaction.
TEST_F(WorkDatasetTest, RU4AGrowWithNoRoomInCoreGoesThroughANIMWORK) {
    const ArrayHandle x = area.allocate(ArrayKind::activity_table, {.a = "X"}, 60'000, 52);
    fill(x, 60'000, 77);
    const std::uint32_t left = area.usage().largest_free;
    const std::uint32_t filler_bytes = left - 50'000 - 24;
    const ArrayHandle filler =
        area.allocate(ArrayKind::activity_table, {.a = "FILL"}, filler_bytes, 52);
    fill(filler, filler_bytes, 5);
    ASSERT_EQ(area.usage().largest_free, 50'000U);
    const emu::Ticks before = t.machine->loop().now();

    area.grow(x, 100'000);

    EXPECT_EQ(area.spills(), 1U);
    EXPECT_EQ(area.capacity(x), 100'000U);
    EXPECT_TRUE(holds(x, 60'000, 77));
    EXPECT_TRUE(holds(filler, filler_bytes, 5));
    // The rest of the grown array is zero.
    EXPECT_EQ(area.storage().load_u32(area.address(x) + 60'000), 0U);
    EXPECT_EQ(area.storage().load_u32(area.address(x) + 99'996), 0U);
    // 60,024 bytes and the length word: 18 blocks of 3520 written, and read back.
    EXPECT_EQ(work.blocks_written(), 18U);
    EXPECT_EQ(work.blocks_read(), 18U);
    // The channel programs' time for the 18 blocks out and back.
    EXPECT_EQ(t.machine->loop().now() - before, 39'186'869'190);
}

TEST_F(WorkDatasetTest, ASecondSpillRewritesTheBlocksInPlace) {
    const std::vector<std::uint8_t> first(5'000, 0x11);
    const std::vector<std::uint8_t> second(9'000, 0x22);
    work.save(first);
    EXPECT_EQ(work.restore(), first);
    work.save(second);
    EXPECT_EQ(work.restore(), second);
    const emu::DatasetHandle h = services.open("ANIM.WORK");
    EXPECT_EQ(services.blocks(h), 3U); // 9,004 bytes: three blocks, the first two reused
    services.close(h);
}

} // namespace
} // namespace anim
