// A Model 44 installation with a CalComp 835 on channel 2 (unit X'70', the wiring proposed in
// docs/plotter-835.md) and a scratch plot tape on the first 2401, and the known plot program
// the golden frames and the timing tests use.
#pragma once

#include "devices/plotter_835/calcomp_835.h"
#include "emulator/machine/installation.h"
#include "emulator/plotting/calcomp_library.h"
#include "emulator/supervisor/channel_program.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>

namespace plot_test {

inline std::filesystem::path scratch_dir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("m44_plot_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::filesystem::path data_dir() {
    return std::filesystem::path(M44_PLOT_TEST_DATA);
}

struct PlotRig {
    explicit PlotRig(dev::Plotter835Config config = {})
        : machine(make_machine(config, paper, typewriter)), plotter(machine->plotter()) {}

    static std::unique_ptr<emu::Installation> make_machine(const dev::Plotter835Config& config,
                                                           std::ostringstream& paper,
                                                           std::ostringstream& typewriter) {
        emu::InstallationConfig installation;
        installation.plotter = config;
        return std::make_unique<emu::Installation>(
            installation, emu::HostBindings{.printer_paper = &paper, .console_paper = &typewriter});
    }

    emu::Supervisor& supervisor() { return machine->supervisor(); }

    std::ostringstream paper;
    std::ostringstream typewriter;
    std::unique_ptr<emu::Installation> machine;
    dev::CalComp835& plotter;
    emu::DeviceAddress address{0x270};
};

// The known plot: lines, origin moves, factors, symbols, numbers, pens and frame advances.
inline void known_plot(emu::plotting::CalCompPlotter& p) {
    using emu::plotting::continue_text;
    // Frame 1: a border, a diagonal, a new origin, a factor, text and numbers.
    p.plot(0.5, 2.0, 3);
    p.plot(9.7, 2.0, 2);
    p.plot(9.7, 8.2, 2);
    p.plot(0.5, 8.2, 2);
    p.plot(0.5, 2.0, 2);
    p.plot(9.7, 8.2, 2);
    p.plot(2.0, 3.0, -3); // origin moves to (2, 3)
    p.plot(2.0, 0.0, 2);
    p.plot(2.0, 2.0, 2);
    p.plot(0.0, 2.0, 2);
    p.plot(0.0, 0.0, 2);
    p.factor(0.5);
    p.plot(2.0, 0.0, 2); // half size: to (1, 0) inches from the origin
    p.plot(2.0, 2.0, 2);
    p.factor(1.0);
    p.symbol(-1.0, 4.0, 0.30, "M44 CALCOMP 835", 0.0);
    p.symbol(continue_text, continue_text, 0.30, "/FILM", 0.0);
    for (int code = 0; code < 6; ++code) {
        p.symbol(-1.0 + code * 0.7, -0.6, 0.25, code, 0.0, code == 0 ? -1 : -2);
    }
    p.newpen(3);
    p.number(4.0, 1.0, 0.25, 3.14159, 30.0, 2);
    p.number(4.0, 0.3, 0.25, -42.0, 0.0, -1);
    p.newpen(1);
    p.frame();
    // Frame 2: a 36-sided circle, a rotated label, advanced by PLOT(..., -999).
    p.plot(5.12 + 3.0, 5.12, 3);
    for (int i = 1; i <= 36; ++i) {
        const double a = 2 * std::numbers::pi * i / 36;
        p.plot(5.12 + 3.0 * std::cos(a), 5.12 + 3.0 * std::sin(a), 2);
    }
    p.symbol(3.5, 4.0, 0.4, "FRAME 2", 45.0);
    p.plot(0.0, 0.0, -999);
    // Frame 3: lines far off the frame, clipped by the 835; a dim pen; the end.
    p.newpen(4);
    p.plot(-30.0, -30.0, 3);
    p.plot(40.0, 40.0, 2);
    p.plot(5.12, -25.0, 3);
    p.plot(5.12, 35.0, 2);
    p.newpen(1);
    p.symbol(1.0, 5.5, 0.5, "CLIP", 0.0);
    p.plot(0.0, 0.0, 999);
}

} // namespace plot_test
