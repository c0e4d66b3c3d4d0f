// `m44 plot`: a plot tape through the 835's off-line controller onto film; see cmd_plot.h and
// docs/plotter-835.md ("For people"). Frames are written as they are exposed, so a bad record
// or a tape without an end keeps every frame before it.
#include "frontend/cmd_plot.h"

#include "devices/plotter_835/plot_controller.h"
#include "emulator/core/time_text.h"
#include "frontend/film/film_writer.h"

#include <charconv>
#include <iostream>

namespace front::cli {

namespace {

// The largest frame image: 8192 pixels a side (--fine 8 on the 1,024 raster, --fine 2 on the
// 4,096), about 0.3 GB of exposure for one frame while it is drawn (docs/reliability.md).
constexpr int max_image_side = 8'192;

std::optional<int> parse_int(std::string_view text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

std::string ms(emu::Ticks ns) {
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

int plot(Args args) {
    const Options options(args, {"--fine", "--lens", "--raster"},
                          {"--tiff", "--negative", "--contact-sheet", "--mp4"});
    options.words(2, "TAPE and OUTDIR");
    dev::Plotter835Config config;
    if (const auto lens = options.value("--lens")) {
        const auto chosen = dev::lens_from_name(*lens);
        if (!chosen) {
            throw UsageError("--lens " + *lens + ": give 16mm, 35mm, TV or full");
        }
        config.lens = *chosen;
    }
    if (const auto raster = options.value("--raster")) {
        const auto n = parse_int(*raster);
        if (!n || (*n != 1'024 && *n != 4'096)) {
            throw UsageError("--raster " + *raster + ": give 1024 or 4096");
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
            throw UsageError("--fine " + *fine + ": give 1 to 8 image pixels a point");
        }
        film.fine = *n;
    }
    // Refused up front: an image side past this is gigabytes of memory for one frame (--fine 8
    // --raster 4096 would be 32768 pixels across, 5.5 GB).
    if (film.fine * config.raster > max_image_side) {
        throw UsageError("--fine " + std::to_string(film.fine) + " --raster " +
                         std::to_string(config.raster) + ": the frames would be " +
                         std::to_string(film.fine * config.raster) + " pixels across; at most " +
                         std::to_string(max_image_side) + " (--fine N times --raster R)");
    }

    return run_plot(options.words()[0], config, film);
}

constexpr Command command_line{
    .name = "plot",
    .synopsis =
        "plot TAPE OUTDIR [--tiff] [--fine N] [--lens 16mm|35mm|TV|full] [--raster 1024|4096]\n"
        "     [--negative] [--contact-sheet] [--mp4]",
    .summary = "turn a CalComp 835 plot tape into film: frame images, a contact sheet, an MP4",
    .run = plot,
    .notes = "Frames are PNG (--tiff: TIFF), --fine N image pixels a plotter point (1 to 8), as a\n"
             "print (--negative: the negative); --mp4 needs ffmpeg on the PATH. It exits 1 on a\n"
             "bad record, keeping the frames exposed before it.",
};

} // namespace

const Command& plot_command_line() {
    return command_line;
}

int plot_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
