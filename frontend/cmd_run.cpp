// `m44 run`: the main job, the demonstration of the thesis's first two levels
// (animsys/jobs/motion_job.h) on a fresh pack: the shipped MAN and WOMAN deck loaded through the
// 2540, RUN mapped onto WOMAN as WOMRUN, both shown on the 2250 frame by frame and plotted on the
// 835, the per-frame report and the core map printed on the 1403. Headless it writes the 2250's
// face as images, the film frames with a contact sheet, the core maps as pictures, the listing and
// the report; with --window the 2250 plays the frames live, paced to 24 a second of host time.
#include "animsys/jobs/motion_job.h"
#include "animsys/library/libraries.h"
#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "emulator/core/time_text.h"
#include "emulator/dasd/image_volume_store.h"
#include "frontend/commands.h"
#include "frontend/film/film_writer.h"
#include "frontend/image/image_file.h"
#include "frontend/lib/core_map_view.h"
#include "frontend/raster/phosphor_raster.h"
#include "frontend/window/display_window.h"
#include "tapes/embedded_decks.h"

#include <array>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace front::cli {

namespace {

constexpr int face_pixels = 768;
constexpr int bezel_pixels = 24;

std::string file_name(std::string label) {
    for (char& c : label) {
        c = c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return label;
}

// Every picture the 2250 shows: an image of its face, and in a window, live.
class FaceSink final : public anim::ShownPictureSink {
public:
    FaceSink(std::filesystem::path folder, front::DisplayWindow* window, bool step)
        : m_folder(std::move(folder)), m_window(window), m_step(step) {}

    void shown(const anim::ShownPicture& picture) override {
        const front::Image face = front::render(picture.face->strokes, face_pixels);
        char number[16];
        std::snprintf(number, sizeof number, "%03d_", ++m_count);
        const std::filesystem::path path = m_folder / (number + file_name(picture.label) + ".png");
        if (const auto written =
                front::write_image(path.string(), front::frame_face(face, bezel_pixels));
            !written.ok()) {
            throw emu::ConfigError("2250 face " + path.string() + ": " + written.error);
        }
        if (m_window != nullptr && !m_closed) {
            m_window->show(*picture.face, front::FunctionKeyboardView{});
            if (m_step) {
                // Step by step (R-V5): the next picture when a key, a function key or the pen
                // is pressed.
                for (;;) {
                    const front::WindowInput input = m_window->poll();
                    if (input.close) {
                        m_closed = true;
                        break;
                    }
                    if (!input.keys.empty() || !input.function_keys.empty() || !input.pen.empty()) {
                        break;
                    }
                    std::this_thread::sleep_for(std::chrono::milliseconds(10));
                }
                return;
            }
            // A person watching: a frame a 24th of a second of host time (R-V3).
            std::this_thread::sleep_until(m_next);
            m_next = std::chrono::steady_clock::now() + std::chrono::microseconds(41'667);
            m_closed = m_window->poll().close;
        }
    }
    int count() const { return m_count; }

private:
    std::filesystem::path m_folder;
    front::DisplayWindow* m_window;
    bool m_step = false;
    int m_count = 0;
    bool m_closed = false;
    std::chrono::steady_clock::time_point m_next = std::chrono::steady_clock::now();
};

void write_text(const std::filesystem::path& path, const std::string& text) {
    emu::ReplacingFile file(path.string(), "report");
    file.stream() << text;
    file.commit();
}

void write_core_map(const std::filesystem::path& path, const anim::CoreSnapshot& snapshot) {
    const front::Image image = front::draw_core_map(front::core_map_picture(
        snapshot, "CORE MAP " + snapshot.when + ": " + std::to_string(snapshot.usage.arrays) +
                      " ARRAYS, " + std::to_string(snapshot.usage.in_use) + " BYTES"));
    if (const auto written = front::write_image(path.string(), image); !written.ok()) {
        throw emu::ConfigError("core map " + path.string() + ": " + written.error);
    }
}

// The names a run writes in its output folder.
constexpr std::array<const char*, 7> run_results{
    "faces",           "film", "anim01.2314", "report.txt", "listing.txt", "core_map_busiest.png",
    "core_map_end.png"};

// A run writes into a staging folder beside the old results (OUT/.partial, made empty: what a
// killed run left there goes) and replaces them only when it has finished: a run killed part way
// leaves the previous results whole. A fresh pack every run (the same inputs, the same bytes).
// Returns the staging folder.
std::filesystem::path fresh_output(const std::filesystem::path& out) {
    const std::filesystem::path staging = out / ".partial";
    std::filesystem::remove_all(staging);
    std::filesystem::create_directories(staging / "faces");
    // The operator's utility: a new volume ANIM01, as m44 pack init writes it.
    dev::CkdImage image = dev::CkdImage::create(staging / "anim01.2314");
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume::init(store, "ANIM01", "M44");
    image.sync();
    return staging;
}

// The finished run's results take the old ones' places, one rename each.
void publish(const std::filesystem::path& staging, const std::filesystem::path& out) {
    if (const char* hook = std::getenv("M44_TEST_KILL_BEFORE_PUBLISH"); hook && *hook == '1') {
        std::raise(SIGKILL); // the tests' stand-in for a kill at the worst moment
    }
    for (const char* name : run_results) {
        const std::filesystem::path made = staging / name;
        if (!std::filesystem::exists(made)) {
            continue;
        }
        std::filesystem::remove_all(out / name);
        std::filesystem::rename(made, out / name);
    }
    std::filesystem::remove_all(staging);
}

// The film the 835 exposed.
front::FilmSummary write_film(emu::Installation& installation,
                              const std::filesystem::path& folder) {
    front::FilmWriterOptions film_options;
    film_options.folder = folder;
    film_options.contact_sheet = true;
    film_options.progress = nullptr;
    front::FilmWriter film(film_options);
    for (const dev::FilmFrame& frame : installation.plotter().take_frames()) {
        film.write(frame);
    }
    return film.finish();
}

std::string formatted_line(emu::Ticks format_ns) {
    return "LIBRARIES FORMATTED ON ANIM01 IN " + emu::ms_significant_text(format_ns) +
           " MS (EMULATED)\n\n";
}

// The core maps, the 1403's paper and the report.
void write_results(const std::filesystem::path& out, const anim::MotionJobReport& report,
                   const std::string& paper, emu::Ticks format_ns) {
    write_core_map(out / "core_map_busiest.png", report.busiest);
    write_core_map(out / "core_map_end.png", report.at_end);
    write_text(out / "listing.txt", paper);
    write_text(out / "report.txt", formatted_line(format_ns) + report.text() + "\nCORE " +
                                       report.busiest.when + ":\n" + report.busiest.text);
}

void print_summary(const std::filesystem::path& out, const anim::MotionJobReport& report,
                   emu::Ticks format_ns, int faces, const front::FilmSummary& film_summary,
                   const std::filesystem::path& pack_path) {
    std::cout << "\n"
              << formatted_line(format_ns) << report.text()
              << "\nreport (with the core map): " << (out / "report.txt").string()
              << "\n1403 printer output: " << (out / "listing.txt").string()
              << "\n2250 faces: " << faces << " images in " << (out / "faces").string()
              << "\n835 film: " << film_summary.frames << " frames in " << (out / "film").string();
    if (film_summary.contact_sheet) {
        std::cout << ", contact sheet "
                  << (out / "film" / film_summary.contact_sheet->filename()).string();
    }
    std::cout << "\ncore maps: " << (out / "core_map_busiest.png").string() << ", "
              << (out / "core_map_end.png").string() << "\nthe pack: " << pack_path.string()
              << " (m44 lib ls " << pack_path.string() << ")\n";
}

int main_job(Args args) {
    const Options options(args, {"--deck", "--out", "--every", "--storage", "--overlay"},
                          {"--window", "--step", "--skeletons", "--stick", "--no-film"});
    options.words(0, "");
    const emu::InstallationConfig config = installation_config(options);
    anim::MotionJobOptions job;
    if (const auto every = options.value("--every")) {
        const auto n = parse_number(*every);
        if (!n || *n < 1 || *n > 24) {
            throw UsageError("--every " + *every + ": give 1 to 24 (every nth frame)");
        }
        job.every_nth = static_cast<int>(*n);
    }
    if (options.flag("--step") && !options.flag("--window")) {
        throw UsageError("--step needs --window");
    }
    job.skeletons = options.flag("--skeletons");
    job.stick_figures = options.flag("--stick");
    job.film = !options.flag("--no-film");

    // The deck is checked whole before anything runs or any file is touched.
    std::string deck_name = "MANWOMAN";
    std::vector<dev::CardImage> deck;
    if (const auto path = options.value("--deck")) {
        deck_name = *path;
        deck = dev::parse_deck(emu::read_host_file(*path, "card deck"), *path);
    } else {
        deck = dev::parse_deck(emu::embedded_manwoman_deck(), deck_name);
    }

    const std::filesystem::path out = options.value("--out").value_or("m44-out");
    std::unique_ptr<front::DisplayWindow> window;
    if (options.flag("--window")) {
        std::string error;
        window = front::DisplayWindow::open(front::WindowOptions{}, error);
        if (!window) {
            std::cerr << "m44 run: --window: " << error << "\n";
            return exit_failure;
        }
    }
    // Everything is checked: from here the results are made beside the old ones.
    const std::filesystem::path staging = fresh_output(out);
    const std::filesystem::path pack_path = out / "anim01.2314";

    std::ostringstream paper;
    emu::HostBindings host{
        .printer_paper = &paper, .console_paper = &std::cout, .console_keyboard = nullptr};
    emu::Installation installation(config, host);
    std::cout << installation.describe() << "\n1052 console:\n";
    installation.disk(0).mount(dev::CkdImage::open(staging / "anim01.2314"));
    emu::DatasetServices services(installation);
    services.mount(0);
    anim::Libraries libraries(installation, services, 0);
    const emu::Ticks format_start = installation.supervisor().now();
    libraries.format();
    const emu::Ticks format_ns = installation.supervisor().now() - format_start;
    anim::ArrayArea area(installation.supervisor());

    FaceSink faces(staging / "faces", window.get(), options.flag("--step"));
    const anim::MotionJobReport report =
        anim::run_motion_job(installation, services, libraries, area, deck, deck_name, job, &faces);
    libraries.close();
    installation.printer().flush();
    installation.disk(0).pack()->sync();

    const front::FilmSummary film_summary = write_film(installation, staging / "film");
    write_results(staging, report, paper.str(), format_ns);
    installation.disk(0).unmount();
    publish(staging, out);
    print_summary(out, report, format_ns, faces.count(), film_summary, pack_path);
    return report.load.load ? exit_ok : exit_failure;
}

constexpr Command command_line{
    .name = "run",
    .synopsis = "run [--out DIR] [--deck FILE] [--every N] [--skeletons] [--stick] [--no-film]\n"
                "    [--window [--step]] [--storage SIZE] [--overlay SIZE]",
    .summary = "the main job: the MAN and WOMAN deck (embedded) loaded through the 2540 onto a\n"
               "fresh pack, RUN mapped onto WOMAN, both shown frame by frame on the 2250 and\n"
               "filmed on the 835, the per-frame report and the core map; images in DIR (m44-out)",
    .run = main_job,
    .notes = "--deck loads FILE instead of the shipped deck; --every N shows and films every Nth\n"
             "frame (1 to 24); --skeletons shows the skeletons in the frames too; --stick shows\n"
             "and films the frames as stick figures (the skeletons alone); --no-film leaves the\n"
             "835 out; --window plays the frames live on the 2250 at 24 a second, --step waiting\n"
             "for a key between them. SIZE is 32K, 64K, 128K or 256K (default 256K).",
};

} // namespace

const Command& run_command_line() {
    return command_line;
}

int run_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
