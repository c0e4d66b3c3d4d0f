// Completed frames kept on the pack as 2250 buffer loads and played from there
// (animsys/display/buffer_loads.h; R-V2, R-V3): the list read back is the list shown, byte for
// byte and stroke for stroke, and every frame is timed against 1/24 s.
#include "animsys/core/upic_array.h"
#include "animsys/display/buffer_loads.h"
#include "animsys/display/picture_display.h"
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
    emu::test::TestInstallation installation;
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
    BufferLoads loads(t.services, 0);
    const ArrayHandle a = t.line("A", -2.0, -2.0, 2.0, 2.0);
    const ArrayHandle b = t.line("B", -3.0, 1.0, 3.0, -1.0);
    const PictureReport ra = t.display.show(Picture{.name = "A", .upics = {a}});
    loads.record(t.area.storage(), t.area.address(t.display.buffer()), ra.buffer_bytes, "A");
    const PictureReport rb = t.display.show(Picture{.name = "B", .upics = {b}});
    const std::vector<dev::Stroke> shown = t.device.last_regeneration().strokes;
    loads.record(t.area.storage(), t.area.address(t.display.buffer()), rb.buffer_bytes, "B");
    ASSERT_EQ(loads.size(), 2U);
    // The buffer in core is overwritten by the playback's reads.
    const Playback p = loads.play(t.library, t.supervisor, t.area.address(t.display.buffer()));
    ASSERT_EQ(p.frames.size(), 2U);
    EXPECT_EQ(ra.buffer_bytes, 16U); // timer, mode, the positioning, one vector, the transfer
    EXPECT_EQ(p.frames[0].bytes, ra.buffer_bytes);
    EXPECT_EQ(p.frames[1].bytes, rb.buffer_bytes);
    // A's read finds the arm where the recording left it and takes longer than a 24th of a
    // second; B's block follows at once.
    EXPECT_EQ(p.frames[0].read_ns, 58'816'955);
    EXPECT_EQ(p.frames[1].read_ns, 11'911'965);
    // 16 bytes at the 2250 buffer's microsecond a byte, plus the 64.5 us every load takes.
    EXPECT_EQ(p.frames[0].load_ns, 80'500);
    EXPECT_EQ(p.frames[1].load_ns, 80'500);
    (void)t.library.measure();
    EXPECT_EQ(t.device.last_regeneration().strokes, shown);
    // A is on the 2250 17.3 ms after its 24th of a second is over, B in time for its own: one
    // frame on time. The playback still lasts its two 24ths (2 x 41,666,666 ns), so 24 a second
    // is achieved.
    EXPECT_EQ(p.frames[0].late_ns, 17'330'789);
    EXPECT_EQ(p.frames[1].late_ns, 0);
    EXPECT_EQ(p.on_time(), 1);
    EXPECT_EQ(p.elapsed_ns, 83'333'332);
    EXPECT_EQ(p.achieved_millihertz(), 24'000U);
    EXPECT_NE(p.text().find("2 BUFFER LOADS, 1 ON TIME"), std::string::npos) << p.text();
}

} // namespace
} // namespace anim
