// `m44 study overlays`: the core-budget study (issue 12). The main job, as `m44 run` runs it on
// its embedded deck, is run in this process at overlay areas from the smallest that works (the
// structure's longest path) upward in 2,048-byte steps (the storage-key block) until every
// segment can sit apart, and one step more; one size below the smallest is tried too, to show
// that the installation refuses it and with what message. Each run has a fresh installation and
// a fresh pack in a scratch folder and writes no images. For each area: the overlay loads per
// segment and in total, their emulated time, the job's elapsed emulated time, the bytes left for
// arrays and the most of them the job used. The table goes to stdout, and to DIR as
// overlay_study.md; the chart as overlay_study.svg (frontend/study_chart.h).
#include "frontend/cmd_study.h"

#include "animsys/core/routines.h"
#include "animsys/jobs/motion_job.h"
#include "animsys/library/libraries.h"
#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "emulator/dasd/image_volume_store.h"
#include "frontend/study_chart.h"
#include "tapes/embedded_decks.h"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

// The storage-key block: the sizes' step unless --step says otherwise.
constexpr std::uint32_t default_step = 2048;

// What every run shares.
struct StudyRun {
    emu::InstallationConfig config; // --storage applied; the overlay area set per run
    std::vector<dev::CardImage> deck;
    anim::MotionJobOptions job;
    std::filesystem::path scratch;
};

// A new volume ANIM01 on a new pack image, as `m44 run` makes one (cmd_run.cpp, fresh_output).
void fresh_pack(const std::filesystem::path& pack_path) {
    std::filesystem::remove(pack_path);
    dev::CkdImage image = dev::CkdImage::create(pack_path);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume::init(store, "ANIM01", "M44");
    image.sync();
}

// "installation:\nA\nB" -> "A; B": the installation's refusal on one line.
std::string one_line(std::string message) {
    constexpr std::string_view prefix = "installation:\n";
    if (message.starts_with(prefix)) {
        message.erase(0, prefix.size());
    }
    for (std::size_t at = message.find('\n'); at != std::string::npos; at = message.find('\n')) {
        message.replace(at, 1, "; ");
    }
    return message;
}

// The main job at one overlay area, the way `m44 run` sets it up (cmd_run.cpp, main_job): the
// installation, the pack on drive 0 with the libraries formatted, the array area, the job; the
// 1403's paper and the 1052's are kept in memory, the 2250's faces and the 835's frames are
// not written.
StudyRow run_at(const StudyRun& run, const std::vector<std::string>& segments,
                std::uint32_t overlay_bytes) {
    StudyRow row;
    row.overlay_bytes = overlay_bytes;
    emu::InstallationConfig config = run.config;
    config.overlay_bytes = overlay_bytes;
    std::ostringstream paper;
    std::ostringstream console;
    std::unique_ptr<emu::Installation> installation;
    try {
        installation = std::make_unique<emu::Installation>(
            config, emu::HostBindings{.printer_paper = &paper,
                                      .console_paper = &console,
                                      .console_keyboard = nullptr});
    } catch (const emu::ConfigError& refused) {
        row.refused = one_line(refused.what());
        return row;
    }
    const std::filesystem::path pack_path = run.scratch / "anim01.2314";
    fresh_pack(pack_path);
    try {
        installation->disk(0).mount(dev::CkdImage::open(pack_path));
        emu::DatasetServices services(*installation);
        services.mount(0);
        anim::Libraries libraries(*installation, services, 0);
        libraries.format();
        anim::ArrayArea area(installation->supervisor());
        emu::OverlaySupervisor& overlays = installation->overlays();
        // The job's own loads: those before it (the libraries' formatting enters the root) are
        // not the job's, as the job report's segment_load_ns does not count them.
        std::vector<std::uint64_t> before;
        for (const std::string& name : segments) {
            before.push_back(overlays.stats(*overlays.find(name)).loads);
        }
        const anim::MotionJobReport report = anim::run_motion_job(
            *installation, services, libraries, area, run.deck, "MANWOMAN", run.job, nullptr);
        libraries.close();
        installation->printer().flush();
        if (!report.load.load) {
            row.failed = "the deck was refused: " + report.load.text();
            return row;
        }
        for (std::size_t i = 0; i < segments.size(); ++i) {
            row.loads.push_back(overlays.stats(*overlays.find(segments[i])).loads - before[i]);
            row.total_loads += row.loads.back();
        }
        row.load_ns = report.segment_load_ns;
        row.elapsed_ns = report.elapsed_ns;
        for (const emu::CoreArea& a : installation->supervisor().core_map().by_address()) {
            if (a.kind == emu::CoreAreaKind::arrays) {
                row.array_bytes = a.length;
                row.array_high_water = a.high_water;
            }
        }
    } catch (const std::exception& failed) {
        row.failed = one_line(failed.what());
    }
    return row;
}

// The command line the study stands for (without --out, which changes no figure).
std::string command_text(const Options& options) {
    std::string text = "m44 study overlays";
    if (options.flag("--no-film")) {
        text += " --no-film";
    }
    for (const std::string_view name : {"--step", "--storage"}) {
        if (const auto value = options.value(name)) {
            text += " " + std::string(name) + " " + *value;
        }
    }
    return text;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    emu::ReplacingFile file(path, "overlay study");
    file.stream() << text;
    file.commit();
}

int overlays(Args args) {
    const Options options(args, {"--out", "--step", "--storage"}, {"--no-film"});
    options.words(0, "");
    std::uint32_t step = default_step;
    if (const auto text = options.value("--step")) {
        const auto n = parse_number(*text);
        if (!n || *n < 8 || *n > 65'536 || *n % 8 != 0) {
            throw UsageError("--step " + *text +
                             ": give the step in bytes, a multiple of 8 from 8 to 65536");
        }
        step = *n;
    }
    StudyRun run{.config = installation_config(options),
                 .deck = dev::parse_deck(emu::embedded_manwoman_deck(), "MANWOMAN"),
                 .job = {},
                 .scratch = {}};
    run.job.film = !options.flag("--no-film");

    const emu::OverlayStructure& structure = run.config.overlay_structure;
    StudySetup setup;
    setup.command = command_text(options);
    setup.longest_path = structure.longest_path();
    setup.smallest = (structure.longest_path_bytes() + 7) / 8 * 8;
    setup.link_edited = anim::overlay_area_bytes;
    setup.step = step;
    setup.storage = run.config.storage_bytes;
    setup.resident = run.config.resident_bytes;
    setup.film = run.job.film;
    setup.segments.push_back(structure.root.name);
    setup.segment_bytes.push_back(structure.root.bytes());
    for (const emu::OverlaySegmentSpec& segment : structure.segments) {
        setup.segments.push_back(segment.name);
        setup.segment_bytes.push_back(segment.bytes());
        setup.apart += segment.bytes();
    }
    // From the smallest up to the first size with every segment apart, then one step more.
    std::vector<std::uint32_t> sizes{setup.smallest - 8};
    for (std::uint32_t bytes = setup.smallest;; bytes += step) {
        sizes.push_back(bytes);
        if (bytes >= setup.apart) {
            sizes.push_back(bytes + step);
            break;
        }
    }

    const std::filesystem::path out = options.value("--out").value_or("m44-out");
    run.scratch = out / "overlay_study.scratch";
    std::filesystem::create_directories(run.scratch);
    std::cout << "THE MAIN JOB AT " << sizes.size() - 1 << " OVERLAY AREAS (" << setup.command
              << "): " << setup.storage << " BYTES OF CORE, RESIDENT REGION " << setup.resident
              << " BYTES, FILM " << (setup.film ? "ON" : "OFF") << "\nLONGEST PATH "
              << setup.longest_path << " " << setup.smallest << " BYTES; EVERY SEGMENT APART "
              << setup.apart << " BYTES; LOADS DURING THE JOB, TIMES EMULATED\n"
              << study_table_header(setup) << std::flush;
    std::vector<StudyRow> rows;
    for (const std::uint32_t bytes : sizes) {
        rows.push_back(run_at(run, setup.segments, bytes));
        std::cout << study_table_line(setup, rows.back()) << std::flush;
    }
    std::filesystem::remove_all(run.scratch);

    write_text(out / "overlay_study.md", study_markdown(setup, rows));
    write_text(out / "overlay_study.svg", study_svg(setup, rows));
    std::cout << "table: " << (out / "overlay_study.md").string()
              << "\nchart: " << (out / "overlay_study.svg").string() << "\n";
    // The size below the smallest is meant to be refused; a row above it that did not run is
    // a job that failed (the table says why), so the study exits 1 having written everything.
    std::string failed;
    std::size_t count = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (!rows[i].ran()) {
            failed += (failed.empty() ? "" : ", ") + std::to_string(rows[i].overlay_bytes);
            ++count;
        }
    }
    if (!failed.empty()) {
        std::cerr << "m44 study overlays: the main job did not run at " << count << " of "
                  << rows.size() - 1 << " overlay areas (" << failed << "); the table says why\n";
        return exit_failure;
    }
    if (rows.front().refused.empty()) {
        std::cerr << "m44 study overlays: " << rows.front().overlay_bytes
                  << " bytes, below the longest path, was not refused\n";
        return exit_failure;
    }
    return exit_ok;
}

constexpr Command verbs[] = {
    {.name = "study overlays",
     .synopsis = "study overlays [--out DIR] [--no-film] [--step BYTES] [--storage SIZE]",
     .summary =
         "the core-budget study: the main job at overlay areas from the smallest that works\n"
         "upward until every segment fits apart; loads, their emulated time and the core\n"
         "left for arrays, as a table on stdout, DIR/overlay_study.md and .svg (m44-out)",
     .run = overlays,
     .notes = "The areas go up from the longest path of the animation system's overlay structure\n"
              "in 2048-byte steps (--step BYTES, a multiple of 8); one size below the smallest is\n"
              "tried first and shown refused. Every run is the main job as m44 run runs it on its\n"
              "embedded deck (--no-film without the 835), on a fresh pack in DIR's scratch\n"
              "folder, with no images written. Exit 1 when a size that should work does not.\n"
              "SIZE is 32K, 64K, 128K or 256K (default 256K)."},
};

constexpr Command command_line{
    .name = "study",
    .summary = "the core-budget study: the main job at overlay areas from the smallest that works\n"
               "upward until every segment fits apart; loads, their emulated time and the core\n"
               "left for arrays, as a table on stdout, DIR/overlay_study.md and .svg (m44-out)",
    .verbs = verbs,
};

} // namespace

const Command& study_command_line() {
    return command_line;
}

} // namespace front::cli
