// `m44 display --png` and `--window`: the 2250's face as an image file, or live in a window
// with the light pen, keyboards and function keys; see docs/display-rendering.md. Kept apart
// from the rest of the command line so that only m44 itself links OpenImageIO and GLFW.
#pragma once

#include "devices/display_2250/display_2250.h"
#include "emulator/channel/channel.h"
#include "emulator/core/scheduler.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace front::cli {

// A function-key overlay: the card with its 8-bit code punched along the top and a label for
// each of the 32 keys, as a program's author would have made it.
struct Overlay {
    std::uint8_t code = 0;
    std::array<std::string, 32> labels{};
};

// Reads an overlay file: the code in hex on the first line (01-FF), then one line a key, key 0
// first (at most 32; "|" in a label starts a second line). Throws InputError naming the file
// and line.
Overlay read_overlay(const std::string& path);

// Writes the last regeneration's face (1024 x 1024 with the bezel) to path (PNG, or TIFF by
// the extension); returns an error text, empty on success.
std::string write_face_image(const dev::Display2250& display, const std::string& path);

// Shows the display live, pacing emulated time to real time, until the window is closed (or,
// for tests, after max_frames frames). Attention interruptions from the pen and keys are taken
// off the channel and printed. Returns an error text, empty on success.
std::string run_display_window(dev::Display2250& display, emu::EventLoop& loop,
                               emu::Channel& channel, const std::optional<Overlay>& overlay,
                               std::optional<std::uint64_t> max_frames);

} // namespace front::cli
