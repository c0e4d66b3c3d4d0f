// Hercules' own CKD engine reads a pack made here: the pack's IPL records hold a channel program
// (Seek, Search ID Equal with its TIC loop, Read Data) that Hercules runs when it IPLs from the
// pack, headless, with its panel commands from a script (docs/disk-2314.md, "What Hercules' tools
// check"). The record it reads lands in Hercules' storage, and its display of that storage is
// compared with the record. Hercules must be on PATH.
#include "emulator/text/ebcdic.h"
#include "tests/devices/disk_2314/disk_test_support.h"
#include "tests/support/host_tools.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace dev {
namespace {

using test::record;
using test::scratch_path;
using test::track_with;

std::string run(const std::string& command) {
    return emu::test::capture(command + " 2>&1");
}

void put_ccw(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint8_t command,
             std::uint32_t address, std::uint8_t flags, std::uint16_t count) {
    const std::array<std::uint8_t, 8> ccw{command,
                                          static_cast<std::uint8_t>(address >> 16),
                                          static_cast<std::uint8_t>(address >> 8),
                                          static_cast<std::uint8_t>(address),
                                          flags,
                                          0,
                                          static_cast<std::uint8_t>(count >> 8),
                                          static_cast<std::uint8_t>(count)};
    std::copy(ccw.begin(), ccw.end(), bytes.begin() + static_cast<std::ptrdiff_t>(at));
}

TEST(HerculesIpl, HerculesRunsAChannelProgramAgainstOurPack) {
    ASSERT_NE(run("command -v hercules"), "") << "hercules is not on PATH";
    const auto dir = scratch_path("ipl");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto pack_path = dir / "ipl.2314";
    CkdImage pack = CkdImage::create(pack_path);

    // IPL1: a disabled-wait PSW, then Read Data of IPL2 into X'200' and a TIC to it.
    std::vector<std::uint8_t> ipl1(24, 0);
    ipl1[1] = 0x02; // wait state bit: the machine stops when the IPL is done
    put_ccw(ipl1, 8, 0x06, 0x200, 0x40, 144);
    put_ccw(ipl1, 16, 0x08, 0x200, 0x00, 1);
    // IPL2 at X'200': Seek cylinder 0 head 9, Search ID Equal R1 with its TIC loop, Read Data
    // of 80 bytes into X'1000'; the seek argument at X'240', the search argument at X'246'.
    std::vector<std::uint8_t> ipl2(144, 0);
    put_ccw(ipl2, 0x00, 0x07, 0x240, 0x40, 6);
    put_ccw(ipl2, 0x08, 0x31, 0x246, 0x40, 5);
    put_ccw(ipl2, 0x10, 0x08, 0x208, 0x00, 1);
    put_ccw(ipl2, 0x18, 0x06, 0x1000, 0x20, 80);
    const std::array<std::uint8_t, 11> arguments{0, 0, 0, 0, 0, 9, 0, 0, 0, 9, 1};
    std::copy(arguments.begin(), arguments.end(), ipl2.begin() + 0x40);
    const auto text = emu::to_ebcdic_strict(
        "M44 PACK READ BY HERCULES: SEEK, SEARCH ID EQUAL, TIC, READ DATA              ");
    ASSERT_TRUE(text.ok());
    std::vector<std::uint8_t> data(text.bytes.begin(), text.bytes.end());
    data.resize(80, 0x40);
    pack.write_track(track_with(0, 0,
                                {record(0, 0, 1, emu::latin1_to_ebcdic("IPL1"), ipl1),
                                 record(0, 0, 2, emu::latin1_to_ebcdic("IPL2"), ipl2)}));
    pack.write_track(track_with(0, 9, {record(0, 9, 1, {}, data)}));
    pack.sync();

    const auto config = dir / "ipl.cnf";
    std::ofstream(config) << "CPUSERIAL 000044\nCPUMODEL 0044\nMAINSIZE 2\nNUMCPU 1\n"
                             "ARCHMODE S/370\nCNSLPORT "
                          << 20'000 + ::getpid() % 20'000 << "\n0190 2314 " << pack_path.string()
                          << "\n";
    const auto script = dir / "ipl.rc";
    // Storage is shown several times, so a slow start on a loaded machine still shows it.
    std::ofstream(script) << "ipl 0190\npause 2\nr 1000.20\npause 3\nr 1000.20\npause 5\n"
                             "r 1000.20\nquit\n";
    const std::string log = run("cd '" + dir.string() + "' && HERCULES_RC='" + script.string() +
                                "' timeout 60 hercules -d -f '" + config.string() + "' </dev/null");
    // The first 32 bytes of the record, as Hercules displays storage at X'1000' (its storage
    // key field varies): "M44 PACK READ BY HERCULES: SEEK,".
    EXPECT_NE(log.find("R:00001000:K:"), std::string::npos) << log;
    EXPECT_NE(log.find("=D4F4F440 D7C1C3D2 40D9C5C1 C440C2E8  M44 PACK READ BY"), std::string::npos)
        << log;
    EXPECT_NE(log.find("=40C8C5D9 C3E4D3C5 E27A40E2 C5C5D26B   HERCULES: SEEK,"), std::string::npos)
        << log;
    EXPECT_NE(log.find("Disabled wait state"), std::string::npos) << log;
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace dev
