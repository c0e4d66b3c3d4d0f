// `m44 play PACK NAME [--window]`: a sequence's buffer loads, stored on the pack by an earlier
// job (R-V2), played from there at 24 a second (R-V3) with nothing computed again: the
// directory in ANIM.BUFLOADS (animsys/display/buffer_loads.h, docs/layouts.md section 17) says
// which blocks hold which frame. Each list is read into a buffer in the array area by channel
// program and loaded into the 2250; the playback's figures are printed, and with --window the
// 2250's face is shown live, a frame a 24th of a second of host time.
#include "animsys/display/buffer_loads.h"
#include "emulator/core/error.h"
#include "emulator/graphics/display_library.h"
#include "frontend/commands.h"
#include "frontend/window/display_window.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

namespace front::cli {

namespace {

int play(Args args) {
    const Options options(args, {"--storage"}, {"--window"});
    const std::vector<std::string>& words = options.words(2, "PACK and NAME");
    const std::string& pack_path = words[0];
    const std::string& name = words[1];
    const emu::InstallationConfig config = installation_config(options);
    const std::string where = pack_path + ": sequence " + name + ": ";
    if (!std::filesystem::exists(pack_path)) {
        std::cerr << "m44 play: " << pack_path << ": no such pack image\n";
        return exit_failure;
    }
    try {
        (void)anim::c6_name(name);
    } catch (const anim::ArrayError& e) {
        std::cerr << "m44 play: " << where << e.what() << "\n";
        return exit_failure;
    }

    std::ostringstream paper; // the job prints nothing on the 1403 or the 1052
    emu::Installation installation(config, emu::HostBindings{.printer_paper = &paper,
                                                             .console_paper = &paper,
                                                             .console_keyboard = {}});
    installation.disk(0).mount(dev::CkdImage::open(pack_path, dev::CkdImage::Access::read_only));
    emu::DatasetServices services(installation);
    // The array area holds the directory's buffer and then the buffer the lists are read into,
    // as in the main job; it outlives both.
    anim::ArrayArea area(installation.supervisor());
    std::vector<anim::StoredLoad> loads;
    std::optional<anim::BufferLoads> stored;
    try {
        services.mount(0);
        stored.emplace(area, services, 0, anim::BufferLoadsOpen::existing);
        loads = stored->loads_of(installation.supervisor(), name);
    } catch (const emu::InputError& e) {
        std::cerr << "m44 play: " << where << e.what() << "\n";
        return exit_failure;
    }
    if (loads.empty()) {
        std::cerr << "m44 play: " << where << "ANIM.BUFLOADS holds no buffer loads of it\n";
        return exit_failure;
    }

    std::unique_ptr<front::DisplayWindow> window;
    if (options.flag("--window")) {
        std::string error;
        window = front::DisplayWindow::open(front::WindowOptions{}, error);
        if (!window) {
            std::cerr << "m44 play: --window: " << error << "\n";
            return exit_failure;
        }
    }
    const std::uint32_t longest =
        std::max_element(loads.begin(), loads.end(), [](const auto& a, const auto& b) {
            return a.bytes < b.bytes;
        })->bytes;
    // The buffer the lists are read into: an array of the array area, as the main job's
    // display buffer is.
    const anim::ArrayHandle buffer = area.allocate(
        anim::ArrayKind::io_buffer, {.a = "*G2250", .b = "", .frame = 0}, (longest + 7) / 8 * 8, 2);
    emu::graphics::DisplayLibrary graphics(installation.supervisor(),
                                           installation.addresses().display,
                                           installation.display_instrument());
    auto next = std::chrono::steady_clock::now();
    bool closed = false;
    const anim::BufferLoads::FrameShown shown = [&](std::size_t) {
        if (!window || closed) {
            return;
        }
        window->show(installation.display_instrument().last_regeneration(),
                     front::FunctionKeyboardView{});
        // A person watching: a frame a 24th of a second of host time (R-V3).
        std::this_thread::sleep_until(next);
        next = std::chrono::steady_clock::now() + std::chrono::microseconds(41'667);
        closed = window->poll().close;
    };
    const anim::Playback playback =
        stored->play(graphics, installation.supervisor(), area.address(buffer), loads, 24, shown);
    std::cout << pack_path << ": " << name << ", " << loads.size()
              << " stored buffer loads, none computed\n"
              << playback.text();
    return exit_ok;
}

constexpr Command command_line{
    .name = "play",
    .synopsis = "play PACK NAME [--window] [--storage SIZE]",
    .summary = "play a sequence's buffer loads stored on the pack by the main job, at 24 a\n"
               "second, with nothing computed again: bytes, read and load times, on-time frames",
    .run = play,
    .notes = "NAME is a sequence whose frames an earlier job kept in ANIM.BUFLOADS (m44 run keeps\n"
             "RUN and WOMRUN); the directory in the dataset's block 0 says where each frame is.\n"
             "--window shows the 2250's face live, a frame a 24th of a second. The pack is only\n"
             "read.",
};

} // namespace

const Command& play_command_line() {
    return command_line;
}

} // namespace front::cli
