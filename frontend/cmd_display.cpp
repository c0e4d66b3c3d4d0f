// `m44 display`: a 2250 Model 1 on channel 2 (high-speed multiplexor), a buffer image loaded by
// a channel program in core, and the regeneration reports; see cmd_display.h and
// docs/display-2250.md. Unit address 200 as in docs/architecture.md, "Addresses".
#include "frontend/cmd_display.h"

#include "devices/display_2250/display_2250.h"
#include "emulator/channel/channel.h"
#include "emulator/core/hex_text.h"
#include "emulator/core/host_file.h"
#include "emulator/core/time_text.h"
#include "emulator/storage/core_storage.h"
#include "frontend/cmd_display_view.h"

#include <charconv>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

constexpr std::uint32_t ccw_at = 0x0100;
constexpr std::uint32_t address_at = 0x0800;
constexpr std::uint32_t image_at = 0x1000;
constexpr std::uint32_t storage_bytes = 65'536;

std::string microseconds(emu::Ticks ns) {
    return emu::us_text(ns) + " us";
}

std::string hertz(std::uint32_t millihertz) {
    std::ostringstream out;
    out << emu::decimal_text(millihertz, 3, 3) << " Hz";
    return out.str();
}

const char* end_text(dev::RegenerationEnd why) {
    switch (why) {
    case dev::RegenerationEnd::timer:
        return "next Start Regeneration Timer (a whole frame)";
    case dev::RegenerationEnd::returned_to_start:
        return "returned to the start address (no timer order)";
    case dev::RegenerationEnd::end_order_sequence:
        return "End Order Sequence: regeneration stopped, attention + unit check";
    case dev::RegenerationEnd::light_pen_detect:
        return "light-pen detect: regeneration stopped, attention + unit check";
    case dev::RegenerationEnd::invalid_order:
        return "undefined order: data check, regeneration stopped, attention + unit check";
    case dev::RegenerationEnd::coordinate_out_of_range:
        return "coordinate out of range: data check, regeneration stopped";
    case dev::RegenerationEnd::address_out_of_buffer:
        return "address past the buffer: data check, regeneration stopped";
    case dev::RegenerationEnd::timeout:
        return "TIMEOUT: no timer order or return to the start within the pass limit; the "
               "hardware goes on executing";
    case dev::RegenerationEnd::stopped:
        return "stopped by a command";
    }
    return "?";
}

void print_report(const dev::Regeneration& r, std::uint64_t number, bool strokes) {
    const dev::RegenerationReport& p = r.report;
    std::cout << "regeneration " << number << " at " << microseconds(r.started_ns) << "\n"
              << "  bytes executed    " << p.bytes_executed << " (from "
              << emu::hex_constant(p.start_address, 4) << " to "
              << emu::hex_constant(p.end_address, 4) << ")\n"
              << "  orders            " << p.orders_executed << "\n"
              << "  strokes           " << p.strokes << " (" << p.characters << " characters)\n"
              << "  regeneration time " << microseconds(p.regeneration_ns) << "\n"
              << "  refresh period    " << microseconds(p.refresh_period_ns) << "\n"
              << "  refresh rate      " << hertz(p.refresh_millihertz) << "\n"
              << "  flicker           " << (p.flicker ? "yes (slower than 30 Hz)" : "no") << "\n"
              << "  ended by          " << end_text(p.ended_by) << "\n";
    if (!strokes) {
        return;
    }
    for (const dev::Stroke& s : r.strokes) {
        std::cout << "    (" << s.x0 << "," << s.y0 << ")-(" << s.x1 << "," << s.y1 << ") at "
                  << microseconds(s.at_ns) << " order " << emu::hex_constant(s.buffer_address, 4)
                  << (s.detectable ? " detectable" : "") << "\n";
    }
}

// The image written to the buffer at 200 by Set Buffer Address, Write Buffer, Start
// Regeneration; false when the channel program did not start. Runs to its interruption.
bool write_buffer(emu::CoreStorage& storage, emu::EventLoop& loop, emu::Channel& channel,
                  const std::string& image) {
    for (std::size_t i = 0; i < image.size(); ++i) {
        storage.store_u8(static_cast<std::uint32_t>(image_at + i),
                         static_cast<std::uint8_t>(image[i]));
    }
    storage.store_u16(address_at, 0x0000);
    const auto count = static_cast<std::uint16_t>(image.size());
    storage.store_u64(ccw_at, emu::Ccw{.command = 0x07,
                                       .data_address = address_at,
                                       .flags = emu::Ccw::chain_command,
                                       .count = 2}
                                  .encode());
    storage.store_u64(ccw_at + 8, emu::Ccw{.command = 0x01,
                                           .data_address = image_at,
                                           .flags = emu::Ccw::chain_command,
                                           .count = count}
                                      .encode());
    storage.store_u64(
        ccw_at + 16,
        emu::Ccw{.command = 0x27, .data_address = address_at, .flags = 0, .count = 2}.encode());
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = ccw_at}.encode());
    const emu::DeviceAddress unit{0x200};
    if (channel.start_io(unit) != emu::ConditionCode::cc0) {
        return false;
    }
    while (!channel.interruption_pending() && loop.run_next()) {
    }
    return true;
}

// Run until the regenerations are in, or regeneration stops, or 10 s of emulated time.
void print_regenerations(dev::Display2250& display, emu::EventLoop& loop, emu::Channel& channel,
                         std::uint64_t wanted, bool strokes) {
    const emu::Ticks limit = loop.now() + 10 * emu::ns_per_s;
    std::uint64_t printed = 0;
    while (printed < wanted && loop.now() < limit) {
        if (display.regenerations() > printed) {
            ++printed;
            print_report(display.last_regeneration(), printed, strokes);
            continue;
        }
        if (!display.regenerating() || !loop.run_next()) {
            break;
        }
    }
    if (channel.interruption_pending()) {
        const emu::Interruption i = channel.accept_interruption();
        std::cout << "interruption from 200: " << emu::describe(i.csw.unit) << "; sense";
        const auto& sense = display.sense_bytes();
        for (const std::uint8_t b : sense) {
            std::cout << ' ' << emu::hex(b, 2);
        }
        std::cout << "\n";
    }
    if (printed == 0) {
        std::cout << "no regeneration finished\n";
    }
}

// The face as an image (--png) and in the window (--window).
int show_face(dev::Display2250& display, emu::EventLoop& loop, emu::Channel& channel,
              const Options& options, std::optional<std::uint64_t> frames) {
    if (const auto png = options.value("--png")) {
        const std::string error = write_face_image(display, *png);
        if (!error.empty()) {
            std::cerr << "m44 display: " << error << "\n";
            return exit_failure;
        }
        std::cout << "face written to " << *png << "\n";
    }
    if (options.flag("--window")) {
        std::optional<Overlay> overlay;
        if (const auto path = options.value("--overlay")) {
            overlay = read_overlay(*path);
            display.insert_overlay(overlay->code);
        }
        const std::string error = run_display_window(display, loop, channel, overlay, frames);
        if (!error.empty()) {
            std::cerr << "m44 display: " << error << "\n";
            return exit_failure;
        }
    }
    return exit_ok;
}

int display(Args args) {
    const Options options(args, {"--png", "--regenerations", "--buffer", "--frames", "--overlay"},
                          {"--window", "--strokes"});
    options.words(1, "BUFFERFILE");
    std::optional<std::uint64_t> frames;
    if (const auto n = options.value("--frames")) {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(n->data(), n->data() + n->size(), value);
        if (ec != std::errc{} || end != n->data() + n->size() || value == 0) {
            throw UsageError("--frames " + *n + ": give a number of frames");
        }
        frames = value;
    }
    std::uint64_t wanted = 2;
    if (const auto n = options.value("--regenerations")) {
        const auto [end, ec] = std::from_chars(n->data(), n->data() + n->size(), wanted);
        if (ec != std::errc{} || end != n->data() + n->size() || wanted == 0 || wanted > 1'000) {
            throw UsageError("--regenerations " + *n + ": give 1 to 1000");
        }
    }
    dev::Display2250Config config;
    if (const auto size = options.value("--buffer")) {
        if (*size == "4K" || *size == "4096") {
            config.buffer_bytes = 4'096;
        } else if (*size != "8K" && *size != "8192") {
            throw UsageError("--buffer " + *size + ": give 4K or 8K");
        }
    }
    const std::string& path = options.words().front();
    const std::string image = emu::read_host_file(path, "2250 buffer image");
    if (image.empty() || image.size() > config.buffer_bytes ||
        image.size() > storage_bytes - image_at) {
        std::cerr << "m44 display: " << path << ": " << image.size()
                  << " bytes; a buffer image has 1 to " << config.buffer_bytes << " bytes\n";
        return exit_failure;
    }

    emu::CoreStorage storage(storage_bytes);
    emu::EventLoop loop;
    emu::Channel channel(2, emu::ChannelKind::high_speed_multiplexor, storage, loop);
    dev::Display2250 display(config);
    channel.attach(0x00, display);
    if (!write_buffer(storage, loop, channel, image)) {
        std::cerr << "m44 display: the 2250 did not start the channel program\n";
        return exit_failure;
    }
    const emu::Interruption loaded = channel.accept_interruption();
    std::cout << path << ": " << image.size() << " bytes written to the 2250-1 buffer ("
              << config.buffer_bytes << " bytes) at 200 in " << microseconds(loaded.when_ns)
              << "; CSW status " << emu::describe(loaded.csw.unit);
    if (!loaded.csw.channel.zero()) {
        std::cout << ", " << emu::describe(loaded.csw.channel);
    }
    std::cout << "\n";
    print_regenerations(display, loop, channel, wanted, options.flag("--strokes"));
    return show_face(display, loop, channel, options, frames);
}

constexpr Command command_line{
    .name = "display",
    .synopsis = "display BUFFERFILE [--regenerations N] [--buffer 4K|8K] [--strokes] [--png OUT]\n"
                "        [--window [--overlay FILE] [--frames N]]",
    .summary = "load a raw 2250 buffer image through a channel program, regenerate it, and report\n"
               "bytes, times, refresh rate and flicker",
    .run = display,
    .notes = "--regenerations N reports N regenerations (1 to 1000, default 2); --strokes lists\n"
             "every stroke; --png writes the face as an image; --window shows it live (the\n"
             "mouse is the light pen), with an overlay FILE on the function keyboard, for N\n"
             "frames or until closed.",
};

} // namespace

const Command& display_command_line() {
    return command_line;
}

int display_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
