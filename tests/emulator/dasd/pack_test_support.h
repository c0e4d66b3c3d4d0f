// Shared pieces of the pack tests: a scratch directory per test, a fresh OS/360 volume, host
// file helpers and a runner for the Hercules tools (which must be on PATH: CI installs the
// Debian package hercules; a missing tool fails its test).
#pragma once

#include "devices/disk_2314/ckd_image.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/volume.h"
#include "tests/support/host_tools.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace emu::dasd::test {

// A fresh directory for the test's packs, removed at the end.
class ScratchDir : public emu::test::ScratchDir {
public:
    ScratchDir() : emu::test::ScratchDir("m44_pack_") {}
};

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline Bytes pattern(std::size_t n, std::uint8_t seed) {
    Bytes out(n);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<std::uint8_t>(seed + i * 7 + i / 251);
    }
    return out;
}

// A new image with an OS/360 volume on it.
inline dev::CkdImage new_volume(const std::filesystem::path& path,
                                const std::string& volser = "M44001",
                                std::uint16_t vtoc_tracks = Volume::default_vtoc_tracks) {
    dev::CkdImage image = dev::CkdImage::create(path);
    ImageVolumeStore store(image);
    Volume::init(store, volser, "M44 TESTS", vtoc_tracks);
    return image;
}

inline std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

// Runs a tool (stdout captured, stderr dropped); the tool must exist.
inline std::string run_tool(const std::string& tool, const std::string& arguments,
                            const std::filesystem::path& cwd = {}) {
    const std::string which = "command -v " + tool + " >/dev/null 2>&1";
    if (std::system(which.c_str()) != 0) {
        ADD_FAILURE() << tool << " is not on PATH (install the Debian package hercules)";
        return {};
    }
    std::string command = tool + " " + arguments + " 2>/dev/null";
    if (!cwd.empty()) {
        command = "cd " + quoted(cwd) + " && " + command;
    }
    return emu::test::capture(command);
}

} // namespace emu::dasd::test
