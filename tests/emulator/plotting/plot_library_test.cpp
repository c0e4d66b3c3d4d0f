// Tests of the plotting library (emulator/plotting) driving the 835 on line and through a plot
// tape off line, the golden frames of the known plot, the emulated time of a known plot, and
// `m44 plot`.
#include "devices/plotter_835/plot_controller.h"
#include "emulator/plotting/symbol_font.h"
#include "frontend/cmd_plot.h"
#include "frontend/film/film_writer.h"
#include "tests/devices/plotter_835/plot_rig.h"

#include <cstdlib>
#include <gtest/gtest.h>

namespace {

using emu::plotting::CalCompPlotter;
using emu::plotting::PlotDestination;

// Runs the known plot on line; returns the frames.
std::vector<dev::FilmFrame> on_line_film(dev::Plotter835Config config = {}) {
    plot_test::PlotRig rig(config);
    CalCompPlotter p(rig.supervisor());
    p.plots(400, rig.address, PlotDestination::on_line);
    plot_test::known_plot(p);
    return rig.plotter.take_frames();
}

// Runs the known plot onto a plot tape; returns the tape's path.
std::filesystem::path plot_tape(const std::filesystem::path& dir) {
    plot_test::PlotRig rig;
    const auto path = dir / "known.aws";
    dev::AwsTape::create(path);
    rig.machine->tape(0).mount(path, true);
    CalCompPlotter p(rig.supervisor());
    p.plots(400, rig.machine->tape_address(0), PlotDestination::plot_tape);
    plot_test::known_plot(p);
    rig.machine->tape(0).unmount();
    return path;
}

TEST(CalCompLibrary, OnLineAndOffLineGiveTheSameFilm) {
    const auto on_line = on_line_film();
    const auto dir = plot_test::scratch_dir("same");
    dev::PlotController controller(plot_tape(dir));
    EXPECT_EQ(controller.count_frames(), 3u);
    controller.run();
    EXPECT_TRUE(controller.ended_cleanly()) << controller.error().value_or("");
    const auto off_line = controller.take_frames();
    ASSERT_EQ(on_line.size(), 3u);
    ASSERT_EQ(off_line.size(), on_line.size());
    for (std::size_t i = 0; i < on_line.size(); ++i) {
        EXPECT_EQ(off_line[i].strokes, on_line[i].strokes) << "frame " << i + 1;
        EXPECT_EQ(off_line[i].exposure_ns, on_line[i].exposure_ns);
    }
    EXPECT_EQ(controller.blocks_read(), 4u); // 400-byte buffers: several blocks
}

TEST(CalCompLibrary, KnownPlotFramesHoldWhatWasDrawn) {
    const auto frames = on_line_film();
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[0].number, 1u);
    EXPECT_EQ(frames[0].strokes.size(), 161u); // lines, text, symbols, numbers
    // The border's first side: (0.5, 2.0) to (9.7, 2.0) inches = 200,800 to 3880,800 units.
    EXPECT_EQ(frames[0].strokes[0], (dev::FilmStroke{50, 200, 970, 200, 3}));
    // The factor 0.5 line: from the new origin (2, 3) + (0, 0) to (2, 3) + (1, 0).
    bool found = false;
    for (const auto& s : frames[0].strokes) {
        found |= s == dev::FilmStroke{200, 300, 300, 300, 3};
    }
    EXPECT_TRUE(found);
    EXPECT_EQ(frames[2].vectors_clipped, 2u);
    // NEWPEN(4) drew the clipped lines at the faintest level.
    EXPECT_EQ(frames[2].strokes[0].level, 0);
}

TEST(CalCompLibrary, GoldenFramesWithinTolerance) {
    const auto frames = on_line_film();
    const bool update = std::getenv("M44_UPDATE_GOLDEN") != nullptr;
    for (const auto& frame : frames) {
        const auto image = front::render_frame(frame, 1, front::FilmLook::print);
        const auto golden =
            plot_test::data_dir() / ("known_frame_" + std::to_string(frame.number) + ".png");
        if (update) {
            ASSERT_TRUE(front::write_image(golden.string(), image).ok());
            continue;
        }
        const auto read = front::read_image(golden.string());
        ASSERT_TRUE(read.ok()) << read.error;
        EXPECT_TRUE(front::images_match(image, read.image, 8, 0.002))
            << "frame " << frame.number << " differs from " << golden;
    }
}

TEST(CalCompLibrary, EmulatedTimeOfAKnownPlot) {
    plot_test::PlotRig rig;
    CalCompPlotter p(rig.supervisor());
    p.plots(400, rig.address, PlotDestination::on_line);
    const emu::Ticks cpu_before = rig.supervisor().cpu().total_ns();
    p.plot(1.0, 2.0, 3);
    p.plot(5.0, 2.0, 2);
    p.plot(5.0, 5.0, 2);
    p.plot(0.0, 0.0, 999);
    // MOVE 400,800; DRAW 2000,800; DRAW 2000,2000; END (which advances the exposed frame).
    namespace p835 = dev::plot835;
    const emu::Ticks plotting = 4 * p835::record_decode_ns + p835::move_ns +
                                p835::draw_time_ns(1600) + p835::draw_time_ns(1200) +
                                p835::advance_film_ns;
    EXPECT_EQ(rig.plotter.engine().plotting_ns(), plotting);
    EXPECT_EQ(p.counters().records, 4u);
    EXPECT_EQ(p.counters().buffers_shipped, 1u);
    // The request waits for the 12 bytes through the channel and the plotting.
    EXPECT_EQ(p.counters().io_wait_ns, plotting + 107'250);
    // The arithmetic on the unit, by hand: each PLOT's ORIGIN + X * FACTOR (LE, ME, AE an axis)
    // and the pen stored (STE 2); each of the two draws both ends in plot units (LE, ME 400 each
    // of 4 values), the two ends tested against the fields (CE 4 each), and the 4 values rounded
    // (LTER, BC, AE 0.5, then IFIX: SDR, LE, LPER, AW, STD, L, TM, BC).
    const emu::CpuAccount& cpu = rig.supervisor().cpu();
    EXPECT_EQ(cpu.count(emu::Op::ME), 4u * 2 + 2 * 4);
    EXPECT_EQ(cpu.count(emu::Op::AE), 4u * 2 + 2 * 4);
    EXPECT_EQ(cpu.count(emu::Op::LE), 4u * 2 + 2 * 4 + 2 * 4);
    EXPECT_EQ(cpu.count(emu::Op::STE), 4u * 2);
    EXPECT_EQ(cpu.count(emu::Op::CE), 2u * 2 * 4);
    EXPECT_EQ(cpu.count(emu::Op::LTER), 2u * 4);
    EXPECT_EQ(cpu.count(emu::Op::AW), 2u * 4);
    EXPECT_EQ(cpu.count(emu::Op::LPER), 2u * 4);
    EXPECT_EQ(cpu.count(emu::Op::DE), 0u);
    // With the linkage, the calls' profiles, the records and the supervisor's I/O path.
    EXPECT_EQ(cpu.total_ns() - cpu_before, 884'090);
    EXPECT_FALSE(p.open());
    EXPECT_THROW(p.plot(1, 1, 2), std::logic_error);
}

TEST(CalCompLibrary, WhereFactorAndOrigin) {
    plot_test::PlotRig rig;
    CalCompPlotter p(rig.supervisor());
    p.plots(64, rig.address, PlotDestination::on_line);
    p.plot(1.0, 1.0, -3);
    p.factor(2.0);
    p.plot(1.5, 0.5, 3);
    const auto w = p.where();
    EXPECT_DOUBLE_EQ(w.x_inches, 1.5);
    EXPECT_DOUBLE_EQ(w.y_inches, 0.5);
    EXPECT_DOUBLE_EQ(w.factor, 2.0);
    p.factor(-1.0); // ignored
    EXPECT_DOUBLE_EQ(p.where().factor, 2.0);
    p.frame();
    EXPECT_DOUBLE_EQ(p.where().x_inches, 0.0);
}

TEST(CalCompLibrary, SymbolContinuationEqualsOneCall) {
    const auto strokes = [](bool split) {
        plot_test::PlotRig rig;
        CalCompPlotter p(rig.supervisor());
        p.plots(64, rig.address, PlotDestination::on_line);
        if (split) {
            p.symbol(1.0, 1.0, 0.5, "AB", 20.0);
            p.symbol(emu::plotting::continue_text, emu::plotting::continue_text, 0.5, "C", 20.0);
        } else {
            p.symbol(1.0, 1.0, 0.5, "ABC", 20.0);
        }
        p.plot(0, 0, 999);
        return rig.plotter.take_frames().at(0).strokes;
    };
    EXPECT_EQ(strokes(true), strokes(false));
}

TEST(CalCompLibrary, NumberTextFollowsCalCompRules) {
    EXPECT_EQ(CalCompPlotter::number_text(3.14159, 2), "3.14");
    EXPECT_EQ(CalCompPlotter::number_text(12.6, 0), "13.");
    EXPECT_EQ(CalCompPlotter::number_text(12.6, -1), "13");
    EXPECT_EQ(CalCompPlotter::number_text(1260.0, -3), "1300");
    EXPECT_EQ(CalCompPlotter::number_text(-0.001, 1), "0.0");
}

TEST(SymbolFont, EveryCharacterAndSymbolIsOnItsGrid) {
    const std::string set = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.,-+*/=()$':?";
    for (const char c : set) {
        const auto g = emu::plotting::character_glyph(c);
        ASSERT_TRUE(g) << c;
        EXPECT_FALSE(g->empty()) << c;
        for (const auto& line : *g) {
            for (const auto& pt : line) {
                EXPECT_TRUE(pt.x >= 0 && pt.x <= 4 && pt.y >= 0 && pt.y <= 6) << c;
            }
        }
    }
    for (int code = 0; code < emu::plotting::special_symbol_count; ++code) {
        EXPECT_TRUE(emu::plotting::special_glyph(code)) << code;
    }
    EXPECT_FALSE(emu::plotting::special_glyph(15));
    EXPECT_FALSE(emu::plotting::character_glyph('#'));
}

TEST(FilmWriter, FramesContactSheetAndMp4Note) {
    const auto dir = plot_test::scratch_dir("writer");
    std::ostringstream progress;
    front::FilmWriter writer({.folder = dir / "film",
                              .contact_sheet = true,
                              .mp4 = true,
                              .progress = &progress,
                              .expected_frames = 3});
    writer.write_all(on_line_film());
    const auto summary = writer.finish();
    EXPECT_EQ(summary.frames, 3u);
    EXPECT_TRUE(std::filesystem::exists(dir / "film" / "frame_00001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "film" / "frame_00003.png"));
    ASSERT_TRUE(summary.contact_sheet);
    EXPECT_TRUE(std::filesystem::exists(*summary.contact_sheet));
    EXPECT_NE(progress.str().find("film: 3 of 3 frames"), std::string::npos) << progress.str();
    if (!front::find_on_path("ffmpeg")) {
        ASSERT_EQ(summary.notes.size(), 1u);
        EXPECT_NE(summary.notes[0].find("ffmpeg is not on PATH"), std::string::npos);
    }
    const auto frame1 = front::read_image((dir / "film" / "frame_00001.png").string());
    ASSERT_TRUE(frame1.ok());
    EXPECT_EQ(frame1.image.width, 1024); // the 16 mm aperture on the 1,024 raster
    EXPECT_EQ(frame1.image.height, 748);
}

TEST(FilmWriter, FineRenderingAndTiff) {
    const auto frames = on_line_film({.raster = 4096, .lens = dev::Lens::tv});
    const auto image = front::render_frame(frames.at(0), 1, front::FilmLook::negative);
    EXPECT_EQ(image.width, 4096);
    EXPECT_EQ(image.height, 3072);
    const auto coarse = on_line_film({.raster = 1024, .lens = dev::Lens::tv});
    const auto fine = front::render_frame(coarse.at(0), 2, front::FilmLook::print);
    EXPECT_EQ(fine.width, 2048);
    const auto dir = plot_test::scratch_dir("tiff");
    front::FilmWriter writer({.folder = dir, .format = front::ImageFormat::tiff});
    EXPECT_EQ(writer.write(coarse.at(0)).filename(), "frame_00001.tif");
}

TEST(PlotCommand, TurnsAPlotTapeIntoFilm) {
    const auto dir = plot_test::scratch_dir("cli");
    const auto tape = plot_tape(dir);
    const std::vector<std::string> args{tape.string(), (dir / "out").string(), "--lens",
                                        "35mm",        "--contact-sheet",      "--mp4"};
    EXPECT_EQ(front::cli::plot_command(args), 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frame_00003.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "contact_sheet.png"));
    const std::vector<std::string> bad{tape.string(), (dir / "x").string(), "--lens", "70mm"};
    EXPECT_EQ(front::cli::plot_command(bad), front::cli::exit_usage);
}

TEST(PlotCommand, BadTapeKeepsTheFramesBeforeIt) {
    const auto dir = plot_test::scratch_dir("clibad");
    auto block = dev::encode_records(std::vector<dev::PlotRecord>{dev::PlotRecord::draw(4000, 4000),
                                                                  dev::PlotRecord::advance_film(),
                                                                  dev::PlotRecord::draw(0, 4000)});
    block.push_back(0x20); // a truncated fourth record
    const auto bytes = dev::AwsTape::encode(std::vector<dev::AwsRecord>{{.data = block}});
    const auto tape = dir / "bad.aws";
    std::ofstream(tape, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    const std::vector<std::string> args{tape.string(), (dir / "out").string()};
    EXPECT_EQ(front::cli::plot_command(args), front::cli::exit_failure);
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frame_00001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frame_00002.png")); // the partial frame
}

} // namespace
