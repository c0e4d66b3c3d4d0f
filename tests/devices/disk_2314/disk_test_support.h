// Shared set-up for the 2314 tests: a scratch directory for pack images, a 2314 drive on a
// high-speed multiplexor channel (channel 1, unit X'90', so address X'190') in the shared device
// rig, the 2314's own channel-program steps, and helpers to build tracks. The channel and storage
// are the real ones (emulator/channel), so every CCW runs as it will in the installation.
#pragma once

#include "devices/disk_2314/ckd_image.h"
#include "devices/disk_2314/disk_2314.h"
#include "emulator/channel/channel.h"
#include "tests/support/device_rig.h"

#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace dev::test {

inline std::filesystem::path scratch_path(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "disk_2314_tests";
    std::filesystem::create_directories(dir);
    std::string stem = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
    for (char& c : stem) {
        if (c == '/') {
            c = '_';
        }
    }
    std::filesystem::path path = dir / stem;
    std::filesystem::remove(path);
    return path;
}

inline std::vector<std::uint8_t> pattern(std::size_t n, std::uint8_t seed) {
    std::vector<std::uint8_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<std::uint8_t>(seed + i * 7);
    }
    return out;
}

inline CkdRecord record(std::uint16_t cc, std::uint16_t hh, std::uint8_t r,
                        std::vector<std::uint8_t> key, std::vector<std::uint8_t> data) {
    return CkdRecord{.count = CkdCount{.cylinder = cc,
                                       .head = hh,
                                       .record = r,
                                       .key_length = static_cast<std::uint8_t>(key.size()),
                                       .data_length = static_cast<std::uint16_t>(data.size())},
                     .key = std::move(key),
                     .data = std::move(data)};
}

// HA + standard R0 + the given records.
inline CkdTrack track_with(std::uint16_t cc, std::uint16_t hh, std::vector<CkdRecord> records) {
    CkdTrack track{.flag = 0, .cylinder = cc, .head = hh, .records = {}};
    track.records.push_back(record(cc, hh, 0, {}, std::vector<std::uint8_t>(8, 0)));
    for (auto& r : records) {
        track.records.push_back(std::move(r));
    }
    return track;
}

inline constexpr emu::DeviceAddress disk_address{0x190};
inline constexpr std::uint8_t cc_flag = emu::Ccw::chain_command;
inline constexpr std::uint8_t sli_flag = emu::Ccw::suppress_length;
inline constexpr emu::Ticks byte_ns = Timing2314::byte_ns;

// The 2314 at X'190' on 64 KiB of core (tests/support/device_rig.h).
class DiskChannel : public ::testing::Test, public emu::test::DeviceRig<Disk2314> {
protected:
    DiskChannel() : DeviceRig(disk_address, 65'536) {}

    void SetUp() override {
        pack_path = scratch_path("pack.2314");
        disk.mount(CkdImage::create(pack_path));
    }

    CkdImage& pack() { return *disk.pack(); }

    // Seek argument BBCCHH at address.
    void seek_arg(std::uint32_t at, std::uint16_t cc, std::uint16_t hh) {
        bytes_at(at, {0, 0, static_cast<std::uint8_t>(cc >> 8), static_cast<std::uint8_t>(cc),
                      static_cast<std::uint8_t>(hh >> 8), static_cast<std::uint8_t>(hh)});
    }
    void id_arg(std::uint32_t at, std::uint16_t cc, std::uint16_t hh, std::uint8_t r) {
        bytes_at(at, {static_cast<std::uint8_t>(cc >> 8), static_cast<std::uint8_t>(cc),
                      static_cast<std::uint8_t>(hh >> 8), static_cast<std::uint8_t>(hh), r});
    }
    // SIO of the program at ccw_address; runs to idle and returns the last interruption (the
    // one that ends the program). A CSW stored by SIO itself is returned the same way.
    emu::Interruption run_program(std::uint32_t ccw_address) {
        emu::Csw stored{};
        const emu::ConditionCode cc = start(ccw_address, &stored);
        if (cc == emu::ConditionCode::cc1) {
            sio_csw = stored;
        }
        EXPECT_TRUE(cc == emu::ConditionCode::cc0 || cc == emu::ConditionCode::cc1);
        settle();
        emu::Interruption last{
            .device = disk_address, .csw = stored, .when_ns = loop.now(), .seq = 0};
        while (channel.interruption_pending()) {
            last = channel.accept_interruption();
        }
        return last;
    }
    // Runs a Sense CCW and returns the six bytes.
    std::vector<std::uint8_t> sense() {
        ccw(0x7F0, 0x04, 0x7E0, 0, 6);
        run_program(0x7F0);
        return bytes(0x7E0, 6);
    }

    Disk2314& disk = device;
    std::filesystem::path pack_path;
    emu::Csw sio_csw{};
};

} // namespace dev::test
