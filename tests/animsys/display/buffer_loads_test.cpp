// Completed frames kept on the pack as 2250 buffer loads and played from there
// (animsys/display/buffer_loads.h; R-V2, R-V3): the list read back is the list shown, byte for
// byte and stroke for stroke, and every frame is timed against 1/24 s; the directory of the
// loads is on the pack (docs/layouts.md section 17), so a later job finds a sequence's frames.
#include "animsys/core/upic_array.h"
#include "animsys/display/buffer_loads.h"
#include "animsys/display/picture_display.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace anim {
namespace {

struct Rig {
    Rig() {
        emu::test::init_volume(pack);
        installation.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
    }
    ArrayHandle line(std::string_view b, double x0, double y0, double x1, double y1) {
        UpicArray upic = UpicArray::create(area, "", b, 2, 1);
        upic.add_point({.x = x0, .y = y0, .intensity = 0});
        upic.add_point({.x = x1, .y = y1, .intensity = 1});
        return upic.handle();
    }
    emu::test::ScratchDir dir{"m44_bufloads_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation installation{anim::test::animation_config()};
    emu::Supervisor& supervisor = installation.machine->supervisor();
    dev::Display2250& device = installation.machine->display();
    emu::DatasetServices services{*installation.machine};
    ArrayArea area{supervisor};
    emu::graphics::DisplayLibrary library{supervisor,
                                          installation.machine->config().addresses.display, device};
    PictureDisplay display{area, library};
};

// R-V2, R-V3: two pictures shown and kept; played back, the 2250 shows the second exactly as
// it was shown, and each frame is timed against its 24th of a second.
TEST(BufferLoads, RV2RV3TheListsPlayedBackAreTheListsShown) {
    Rig t;
    BufferLoads loads(t.area, t.services, 0);
    const ArrayHandle a = t.line("A", -2.0, -2.0, 2.0, 2.0);
    const ArrayHandle b = t.line("B", -3.0, 1.0, 3.0, -1.0);
    const PictureReport ra = t.display.show(Picture{.name = "A", .upics = {a}});
    loads.record(t.supervisor, t.area.address(t.display.buffer()), ra.buffer_bytes, "A", 1);
    const PictureReport rb = t.display.show(Picture{.name = "B", .upics = {b}});
    const std::vector<dev::Stroke> shown = t.device.last_regeneration().strokes;
    loads.record(t.supervisor, t.area.address(t.display.buffer()), rb.buffer_bytes, "B", 1);
    ASSERT_EQ(loads.size(), 2U);
    // The buffer in core is overwritten by the playback's reads.
    const Playback p = loads.play(t.library, t.supervisor, t.area.address(t.display.buffer()));
    ASSERT_EQ(p.frames.size(), 2U);
    EXPECT_EQ(ra.buffer_bytes, 16U); // timer, mode, the positioning, one vector, the transfer
    EXPECT_EQ(p.frames[0].bytes, ra.buffer_bytes);
    EXPECT_EQ(p.frames[1].bytes, rb.buffer_bytes);
    // A's read finds the arm where the directory's read left it, on the track of A's block; B's
    // block is the next, but the rotation has passed it.
    EXPECT_EQ(p.frames[0].read_ns, 12'008'215);
    EXPECT_EQ(p.frames[1].read_ns, 33'249'084);
    // 16 bytes at the 2250 buffer's microsecond a byte, plus the 64.5 us every load takes.
    EXPECT_EQ(p.frames[0].load_ns, 80'500);
    EXPECT_EQ(p.frames[1].load_ns, 80'500);
    (void)t.library.measure();
    EXPECT_EQ(t.device.last_regeneration().strokes, shown);
    // Both are on the 2250 within their 24th of a second; the playback lasts its two 24ths
    // (2 x 41,666,666 ns), so 24 a second is achieved.
    EXPECT_EQ(p.frames[0].late_ns, 0);
    EXPECT_EQ(p.frames[1].late_ns, 0);
    EXPECT_EQ(p.on_time(), 2);
    EXPECT_EQ(p.elapsed_ns, 83'333'332);
    EXPECT_EQ(p.achieved_millihertz(), 24'000U);
    EXPECT_NE(p.text().find("2 BUFFER LOADS, 2 ON TIME"), std::string::npos) << p.text();
    EXPECT_NE(p.text().find("A FRAME 1 "), std::string::npos) << p.text();
}

// The directory on the pack: block 0 of ANIM.BUFLOADS, *BLDIR, the count, then an entry a frame
// (NAME, FRAME, BLOCK, BYTES), byte for byte; a second BufferLoads (a later job) reads it back.
TEST(BufferLoads, RV2TheDirectoryIsOnThePackByteForByte) {
    Rig t;
    const ArrayHandle a = t.line("A", -2.0, -2.0, 2.0, 2.0);
    {
        BufferLoads loads(t.area, t.services, 0);
        const PictureReport r = t.display.show(Picture{.name = "A", .upics = {a}});
        for (std::uint16_t k = 1; k <= 3; ++k) {
            loads.record(t.supervisor, t.area.address(t.display.buffer()), r.buffer_bytes,
                         k == 2 ? "WALK" : "RUN", k);
        }
    }
    const emu::DatasetHandle h = t.services.open(std::string(buffer_loads_dsname));
    EXPECT_EQ(t.services.blocks(h), 4U); // the directory and a block a list
    const emu::dasd::Bytes block = t.services.read_block(h, 0);
    t.services.close(h);
    const std::vector<std::uint8_t> header{0x5C, 0xC2, 0xD3, 0xC4, 0xC9, 0xD9, 0, 3,
                                           0,    0,    0,    0,    0,    0,    0, 0};
    EXPECT_TRUE(std::equal(header.begin(), header.end(), block.begin()));
    // RUN, frame 1, block 1, 16 bytes.
    const std::vector<std::uint8_t> first{0xD9, 0xE4, 0xD5, 0x40, 0x40, 0x40, 0, 1,
                                          0,    0,    0,    1,    0,    0,    0, 16};
    EXPECT_TRUE(std::equal(first.begin(), first.end(), block.begin() + 16));
    const std::vector<std::uint8_t> second{0xE6, 0xC1, 0xD3, 0xD2, 0x40, 0x40, 0, 2,
                                           0,    0,    0,    2,    0,    0,    0, 16};
    EXPECT_TRUE(std::equal(second.begin(), second.end(), block.begin() + 32));
    EXPECT_TRUE(
        std::all_of(block.begin() + 64, block.end(), [](std::uint8_t b) { return b == 0; }));

    BufferLoads later(t.area, t.services, 0, BufferLoadsOpen::existing);
    // size() reads the directory uncharged: what it costs is the I/O's own supervisor path.
    emu::Ticks before = t.supervisor.cpu().total_ns();
    EXPECT_EQ(later.size(), 3U);
    const emu::Ticks io_ns = t.supervisor.cpu().total_ns() - before;
    before = t.supervisor.cpu().total_ns();
    const std::vector<StoredLoad> run = later.loads_of(t.supervisor, "RUN");
    ASSERT_EQ(run.size(), 2U);
    EXPECT_EQ(run[0].label(), "RUN FRAME 1");
    EXPECT_EQ(run[1].label(), "RUN FRAME 3");
    EXPECT_EQ(run[1].first_block, 3U);
    // The header (C, 2 CH, 3 BC not taken, LH, L, LA: 1750 + 3500 + 3000 + 1750 + 1750 + 1250),
    // three entries read (3 L, 2 LH, BXLE: 10750 each), RUN's two names compared (C, CH, 2 BC
    // not taken: 5500) and WALK's (C, BC taken: 3000).
    // And loads_of's call from outside any routine: the linkage and the overlay supervisor's entry.
    EXPECT_EQ(t.supervisor.cpu().total_ns() - before - io_ns,
              13'000 + 3 * 10'750 + 2 * 5'500 + 3'000 +
                  t.installation.machine->cost_model().cost_of(emu::call_linkage_profile()) +
                  t.installation.machine->cost_model().cost_of(emu::segment_entry_profile()));
    EXPECT_TRUE(later.loads_of(t.supervisor, "JUMP").empty());
}

// A directory block holds 219 entries; the 220th goes into a second one, chained from the first.
TEST(BufferLoads, AFullDirectoryBlockIsChainedToTheNext) {
    Rig t;
    const ArrayHandle a = t.line("A", -2.0, -2.0, 2.0, 2.0);
    {
        BufferLoads loads(t.area, t.services, 0);
        const PictureReport r = t.display.show(Picture{.name = "A", .upics = {a}});
        for (std::uint16_t k = 1; k <= 221; ++k) {
            loads.record(t.supervisor, t.area.address(t.display.buffer()), r.buffer_bytes, "RUN",
                         k);
        }
        EXPECT_EQ(loads.directory_blocks(), 2U);
        // The buffer in core holds the new last block, as the pack has it.
        EXPECT_EQ(loads.last_directory_block(), 221U);
        const emu::DatasetHandle h = t.services.open(std::string(buffer_loads_dsname));
        const emu::dasd::Bytes last = t.services.read_block(h, 221);
        t.services.close(h);
        const auto core = t.area.storage().view(t.area.address(loads.directory_buffer()), 3520);
        EXPECT_TRUE(std::equal(last.begin(), last.end(), core.begin()));
        EXPECT_EQ(last[7], 2); // RUN frames 220 and 221
    }
    // One ANIM.BUFLOADS open at a time: the later job's, after this one's is closed.
    BufferLoads later(t.area, t.services, 0, BufferLoadsOpen::existing);
    const std::vector<StoredLoad> run = later.loads_of(t.supervisor, "RUN");
    ASSERT_EQ(run.size(), 221U);
    EXPECT_EQ(run[219].frame, 220);
    EXPECT_EQ(run[219].first_block, 220U); // its list first, then the new directory block 221
    EXPECT_EQ(run[220].first_block, 222U);
    const emu::DatasetHandle h = t.services.open(std::string(buffer_loads_dsname));
    const emu::dasd::Bytes first = t.services.read_block(h, 0);
    t.services.close(h);
    EXPECT_EQ(first[6] * 256 + first[7], 219);
    EXPECT_EQ(first[11], 221); // the chain: block 221
}

// Issue 12: the directory block being filled is a buffer in the array area (*BLDIR, KIND
// X'0E', 3520 bytes after its 24-byte header), not host bytes: after each entry its bytes are
// block 0 of ANIM.BUFLOADS as the pack holds it, and it counts in the core map's array area
// while the dataset is open; closing gives the core back.
TEST(BufferLoads, Issue12TheLastDirectoryBlockIsABufferInTheArrayArea) {
    Rig t;
    const ArrayHandle a = t.line("A", -2.0, -2.0, 2.0, 2.0);
    const PictureReport r = t.display.show(Picture{.name = "A", .upics = {a}});
    const AreaUsage before = t.area.usage();
    auto array_area_used = [&t] {
        for (const emu::CoreArea& c : t.supervisor.core_map().by_address()) {
            if (c.origin == t.area.origin()) {
                return c.used;
            }
        }
        return std::uint32_t{0};
    };
    EXPECT_EQ(array_area_used(), before.in_use);
    {
        BufferLoads loads(t.area, t.services, 0);
        const ArrayHandle buffer = loads.directory_buffer();
        ASSERT_TRUE(t.area.live(buffer));
        EXPECT_EQ(t.area.kind(buffer), ArrayKind::io_buffer);
        EXPECT_EQ(t.area.name(buffer), "*BLDIR");
        EXPECT_EQ(t.area.capacity(buffer), 3520U);
        EXPECT_EQ(t.area.usage().in_use, before.in_use + 3544);
        EXPECT_EQ(t.area.usage().arrays, before.arrays + 1);
        EXPECT_EQ(array_area_used(), before.in_use + 3544);
        EXPECT_NE(t.area.core_map_text().find("*BLDIR"), std::string::npos)
            << t.area.core_map_text();
        for (std::uint16_t k = 1; k <= 2; ++k) {
            loads.record(t.supervisor, t.area.address(t.display.buffer()), r.buffer_bytes, "RUN",
                         k);
            const emu::DatasetHandle h = t.services.open(std::string(buffer_loads_dsname));
            const emu::dasd::Bytes block = t.services.read_block(h, 0);
            t.services.close(h);
            const auto core = t.area.storage().view(t.area.address(buffer), 3520);
            EXPECT_TRUE(std::equal(block.begin(), block.end(), core.begin())) << "after " << k;
            EXPECT_EQ(core[7], k);                     // the count
            EXPECT_EQ(core[16 + 16 * (k - 1) + 7], k); // the entry's FRAME
        }
        EXPECT_EQ(loads.last_directory_block(), 0U);
    }
    EXPECT_EQ(t.area.usage().in_use, before.in_use);
    EXPECT_EQ(t.area.usage().arrays, before.arrays);
    EXPECT_EQ(array_area_used(), before.in_use);
    // A later job's open reads block 0 into its buffer by channel program.
    BufferLoads later(t.area, t.services, 0, BufferLoadsOpen::existing);
    const auto core = t.area.storage().view(t.area.address(later.directory_buffer()), 8);
    EXPECT_EQ(core[6] * 256 + core[7], 2);
    // Two open at once would share one buffer: the second is refused, naming it.
    try {
        BufferLoads second(t.area, t.services, 0, BufferLoadsOpen::existing);
        FAIL() << "opened twice";
    } catch (const ArrayError& e) {
        EXPECT_STREQ(e.what(), "array *BLDIR is already in core");
    }
}

// A pack without the dataset, or with a dataset whose block 0 is not a directory, is refused,
// naming what is missing.
TEST(BufferLoads, APackWithoutTheDirectoryIsRefused) {
    Rig t;
    try {
        BufferLoads none(t.area, t.services, 0, BufferLoadsOpen::existing);
        FAIL() << "opened";
    } catch (const emu::InputError& e) {
        EXPECT_STREQ(e.what(),
                     "the pack holds no ANIM.BUFLOADS: no buffer loads were stored on it");
    }
    t.services.allocate(0, std::string(buffer_loads_dsname),
                        emu::dasd::DatasetAttributes{.dsorg = emu::dasd::dsorg_ps,
                                                     .recfm = emu::dasd::recfm_f,
                                                     .lrecl = 3520,
                                                     .blksize = 3520},
                        emu::dasd::SpaceRequest{.unit = emu::dasd::SpaceUnit::tracks,
                                                .primary = 1,
                                                .secondary = 0,
                                                .directory_blocks = 0});
    const emu::DatasetHandle h = t.services.open(std::string(buffer_loads_dsname));
    t.services.append_block(h, emu::dasd::Bytes(3520, 0x11));
    t.services.close(h);
    try {
        BufferLoads old(t.area, t.services, 0);
        FAIL() << "opened";
    } catch (const emu::InputError& e) {
        EXPECT_STREQ(e.what(), "ANIM.BUFLOADS block 0: not a directory of stored buffer loads (its "
                               "first six bytes are not *BLDIR)");
    }
}

} // namespace
} // namespace anim
