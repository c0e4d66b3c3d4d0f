// Shared pieces of the 2400 tape tests: a scratch directory per test, host file helpers, and a
// 2401 at X'180' on one high-speed multiplexor channel in the shared device rig, as the
// installation wires it, with the 2400's own way of ending a motion command.
#pragma once

#include "devices/tape_2400/aws_tape.h"
#include "devices/tape_2400/tape_2400.h"
#include "emulator/channel/channel.h"
#include "tests/support/device_rig.h"
#include "tests/support/host_tools.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace dev::test {

// A fresh directory for the test's tapes, removed at the end.
class ScratchDir : public emu::test::ScratchDir {
public:
    ScratchDir() : emu::test::ScratchDir("m44_tape_") {}
};

inline void write_file(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

inline std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<std::uint8_t> pattern(std::size_t n, std::uint8_t seed) {
    std::vector<std::uint8_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<std::uint8_t>(seed + i * 7 + i / 251);
    }
    return out;
}

inline AwsRecord block(std::vector<std::uint8_t> data) {
    return AwsRecord{.data = std::move(data), .tape_mark = false};
}
inline AwsRecord tape_mark() {
    return AwsRecord{.data = {}, .tape_mark = true};
}

// One high-speed multiplexor channel (burst mode, 0.5 us a byte) with the tape unit at X'180' on
// 256 KiB of core (tests/support/device_rig.h).
class TapeMachine : public emu::test::DeviceRig<Tape2400> {
public:
    static constexpr emu::DeviceAddress address{0x180};
    static constexpr std::uint32_t ccw_area = 0x100;

    explicit TapeMachine(TapeReel reel = {}) : DeviceRig(address, 262'144, reel) {}

    // Starts the channel program at ccw_address and runs the clock until its ending
    // interruption. A channel program that ends with a tape motion control command ends with
    // channel end (at initial selection) and then a device end interruption when the tape has
    // moved: the two are reported as one, at the device end's time.
    emu::Interruption run(std::uint32_t ccw_address = ccw_area) {
        started_ns = loop.now();
        emu::Csw stored{};
        const emu::ConditionCode cc = start(ccw_address, &stored);
        emu::Interruption taken{.device = address, .csw = stored, .when_ns = loop.now()};
        if (cc != emu::ConditionCode::cc1) {
            EXPECT_EQ(cc, emu::ConditionCode::cc0);
            taken = next_interruption();
        }
        const emu::UnitStatus unit = taken.csw.unit;
        if (!unit.any(emu::UnitStatus::channel_end) ||
            unit.any(emu::UnitStatus::device_end | emu::UnitStatus::busy |
                     emu::UnitStatus::unit_check)) {
            return taken;
        }
        emu::Interruption end = next_interruption();
        end.csw.unit = end.csw.unit | unit;
        end.csw.channel = taken.csw.channel;
        end.csw.count = taken.csw.count;
        return end;
    }
    // One command (no chaining).
    emu::Interruption command(std::uint8_t code, std::uint32_t data = 0x2000,
                              std::uint16_t count = 1, std::uint8_t flags = 0x20) {
        ccw(ccw_area, code, data, flags, count);
        return run();
    }
    std::array<std::uint8_t, 6> sense() {
        const auto taken = command(0x04, 0x3000, 6, 0);
        EXPECT_EQ(taken.csw.unit, emu::ce_de);
        std::array<std::uint8_t, 6> out{};
        const auto got = bytes(0x3000, 6);
        std::copy(got.begin(), got.end(), out.begin());
        return out;
    }

    Tape2400& drive = device;
    emu::Ticks started_ns = 0;
};

} // namespace dev::test
