// `m44 display --png` and `--window`; see cmd_display_view.h.
#include "frontend/cmd_display_view.h"

#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "emulator/text/ebcdic.h"
#include "frontend/image/image_file.h"
#include "frontend/raster/phosphor_raster.h"
#include "frontend/window/display_window.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <iostream>
#include <sstream>
#include <thread>

namespace front::cli {

namespace {

constexpr int face_pixels = 1024;
constexpr int bezel_pixels = 32;

front::FunctionKeyboardView keyboard_view(const dev::Display2250& display,
                                          const std::optional<Overlay>& overlay) {
    front::FunctionKeyboardView view;
    if (overlay) {
        view.labels = overlay->labels;
    }
    view.lamps = display.indicators();
    view.overlay_inserted = display.overlay() != 0;
    view.overlay_code = display.overlay();
    return view;
}

// The front end's half of the operator: pen, keys and function keys go to the device.
void deliver(const front::WindowInput& input, dev::Display2250& display) {
    for (const auto& pen : input.pen) {
        if (pen.action == front::PenAction::release) {
            display.light_pen_away();
        } else {
            display.light_pen_at(pen.x, pen.y);
        }
    }
    for (const auto& key : input.keys) {
        switch (key.kind) {
        case front::KeyKind::character:
            display.type_character(
                emu::ebcdic_from_latin1(static_cast<std::uint8_t>(key.character)));
            break;
        case front::KeyKind::end:
            display.press_end();
            break;
        case front::KeyKind::cancel:
            display.press_cancel();
            break;
        case front::KeyKind::advance:
            display.press_advance();
            break;
        case front::KeyKind::backspace:
            display.press_backspace();
            break;
        case front::KeyKind::jump:
            break; // not on the Model 1 as built (docs/display-2250.md)
        }
    }
    for (const int key : input.function_keys) {
        display.press_function_key(key);
    }
}

} // namespace

Overlay read_overlay(const std::string& path) {
    std::istringstream text(emu::read_host_file(path, "function-key overlay"));
    Overlay overlay;
    std::string line;
    int number = 0;
    auto where = [&] {
        return "function-key overlay '" + path + "', line " + std::to_string(number);
    };
    while (std::getline(text, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        if (number == 1) {
            unsigned code = 0;
            const auto [end, ec] =
                std::from_chars(line.data(), line.data() + line.size(), code, 16);
            if (ec != std::errc{} || end != line.data() + line.size() || code == 0 || code > 0xFF) {
                throw emu::InputError(where() + ": the overlay code is two hex digits, 01 to FF");
            }
            overlay.code = static_cast<std::uint8_t>(code);
            continue;
        }
        if (number - 2 >= static_cast<int>(overlay.labels.size())) {
            throw emu::InputError(where() + ": an overlay has labels for 32 keys");
        }
        std::replace(line.begin(), line.end(), '|', '\n');
        overlay.labels[static_cast<std::size_t>(number - 2)] = line;
    }
    if (number == 0) {
        throw emu::InputError("function-key overlay '" + path + "': empty");
    }
    return overlay;
}

std::string write_face_image(const dev::Display2250& display, const std::string& path) {
    const front::Image face = front::render(display.last_regeneration().strokes, face_pixels);
    const front::ImageFileResult written =
        front::write_image(path, front::frame_face(face, bezel_pixels));
    return written.ok() ? std::string() : path + ": " + written.error;
}

std::string run_display_window(dev::Display2250& display, emu::EventLoop& loop,
                               emu::Channel& channel, const std::optional<Overlay>& overlay,
                               std::optional<std::uint64_t> max_frames) {
    std::string error;
    const auto window = front::DisplayWindow::open(front::WindowOptions{}, error);
    if (!window) {
        return "cannot open the window: " + error;
    }
    // Emulated time follows the host's clock from here on; this is the front end's pacing,
    // outside the emulator.
    const auto real_start = std::chrono::steady_clock::now();
    const emu::Ticks emulated_start = loop.now();
    std::uint64_t shown = 0;
    std::uint64_t frames = 0;
    while (!max_frames || frames < *max_frames) {
        const front::WindowInput input = window->poll();
        if (input.close) {
            break;
        }
        deliver(input, display);
        const auto real_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now() - real_start)
                                 .count();
        loop.run_until(emulated_start + static_cast<emu::Ticks>(real_ns));
        while (channel.interruption_pending()) {
            const emu::Interruption i = channel.accept_interruption();
            std::cout << "interruption from " << i.device.text() << ": "
                      << emu::describe(i.csw.unit) << "\n";
        }
        if (display.regenerations() != shown || frames == 0) {
            shown = display.regenerations();
            window->show(display.last_regeneration(), keyboard_view(display, overlay));
        }
        ++frames;
        std::this_thread::sleep_for(std::chrono::milliseconds(8));
    }
    return "";
}

} // namespace front::cli
