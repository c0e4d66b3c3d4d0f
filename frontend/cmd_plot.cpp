// `m44 plot`: a plot tape through the 835's off-line controller onto film; see cmd_plot.h and
// docs/plotter-835.md ("For people"). Frames are written as they are exposed, so a bad record
// or a tape without an end keeps every frame before it.
#include "frontend/cmd_plot.h"

#include "devices/plotter_835/plot_controller.h"
#include "emulator/core/time_text.h"
#include "frontend/film/film_writer.h"

#include <charconv>
#include <iostream>

namespace emu::cli {

namespace {

constexpr std::string_view usage =
    "usage: m44 plot TAPE OUTDIR [--tiff] [--fine N] [--lens 16mm|35mm|TV|full] "
    "[--raster 1024|4096] [--negative] [--contact-sheet] [--mp4]";

std::optional<int> parse_int(std::string_view text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

std::string ms(Ticks ns) {
    return emu::ms_text(ns) + " ms";
}

// The plot tape through the off-line controller onto film, and what it took.
int run_plot(const std::string& tape, const dev::Plotter835Config& config,
             front::FilmWriterOptions film) {
    dev::PlotController controller(tape, config);
    film.expected_frames = controller.count_frames();
    front::FilmWriter writer(film);
    bool more = true;
    while (more) {
        more = controller.step();
        for (const auto& frame : controller.take_frames()) {
            writer.write(frame);
        }
    }
    const front::FilmSummary summary = writer.finish();
    const dev::PlotEngine& engine = controller.engine();
    std::cout << "plot tape     " << tape << "\n"
              << "835           raster " << config.raster << " x " << config.raster << ", lens "
              << dev::lens_name(config.lens) << ", " << (film.fine * config.raster)
              << " image pixels across\n"
              << "blocks read   " << controller.blocks_read() << "\n"
              << "records       " << engine.records_executed() << "\n"
              << "frames        " << summary.frames;
    if (summary.partial_frames > 0) {
        std::cout << " (" << summary.partial_frames << " partial)";
    }
    std::cout << " in " << film.folder.string() << "\n"
              << "tape time     " << ms(controller.tape_ns()) << "\n"
              << "plotting time " << ms(engine.plotting_ns()) << "\n"
              << "whole run     " << ms(controller.elapsed_ns()) << " (emulated)\n";
    if (summary.contact_sheet) {
        std::cout << "contact sheet " << summary.contact_sheet->string() << "\n";
    }
    if (summary.mp4) {
        std::cout << "film          " << summary.mp4->string() << "\n";
    }
    for (const auto& note : summary.notes) {
        std::cout << "note: " << note << "\n";
    }
    if (controller.error()) {
        std::cerr << "m44 plot: " << *controller.error() << "; the " << summary.frames
                  << " frames exposed are kept in " << film.folder.string() << "\n";
        return exit_failure;
    }
    return exit_ok;
}

} // namespace

int plot_command(Args args) {
    const Options options(args, {"--fine", "--lens", "--raster"},
                          {"--tiff", "--negative", "--contact-sheet", "--mp4"});
    if (!options.error().empty()) {
        std::cerr << "m44 plot: " << options.error() << "\n" << usage << "\n";
        return exit_usage;
    }
    if (options.words().size() != 2) {
        std::cerr << usage << "\n";
        return exit_usage;
    }
    dev::Plotter835Config config;
    if (const auto lens = options.value("--lens")) {
        const auto chosen = dev::lens_from_name(*lens);
        if (!chosen) {
            std::cerr << "m44 plot: --lens " << *lens << ": give 16mm, 35mm, TV or full\n";
            return exit_usage;
        }
        config.lens = *chosen;
    }
    if (const auto raster = options.value("--raster")) {
        const auto n = parse_int(*raster);
        if (!n || (*n != 1'024 && *n != 4'096)) {
            std::cerr << "m44 plot: --raster " << *raster << ": give 1024 or 4096\n";
            return exit_usage;
        }
        config.raster = static_cast<std::uint16_t>(*n);
    }
    front::FilmWriterOptions film;
    film.folder = options.words()[1];
    film.format = options.flag("--tiff") ? front::ImageFormat::tiff : front::ImageFormat::png;
    film.look = options.flag("--negative") ? front::FilmLook::negative : front::FilmLook::print;
    film.contact_sheet = options.flag("--contact-sheet");
    film.mp4 = options.flag("--mp4");
    film.progress = &std::cerr;
    if (const auto fine = options.value("--fine")) {
        const auto n = parse_int(*fine);
        if (!n || *n < 1 || *n > 8) {
            std::cerr << "m44 plot: --fine " << *fine << ": give 1 to 8 image pixels a point\n";
            return exit_usage;
        }
        film.fine = *n;
    }

    return run_plot(options.words()[0], config, film);
}

} // namespace emu::cli
