// The demonstration job; see motion_job.h. Its routines run from the animation system's overlay
// segments (animsys/core/routines.h, docs/overlays.md), read from the system pack.
#include "animsys/jobs/motion_job.h"

#include "animsys/core/routines.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/jobs/printer_listing.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/time_text.h"
#include "emulator/datasets/pack_segment_library.h"
#include "emulator/graphics/display_library.h"
#include "emulator/plotting/calcomp_library.h"

#include <algorithm>
#include <cstdio>

namespace anim {

namespace {

// REPORT's data areas: the listing line, then its CCWs.
constexpr std::uint32_t report_line_buffer = 0;
constexpr std::uint32_t report_ccw_area = 136;

// A SPIC and its UPICs from the libraries into core, as they are stored (the rest pose).
struct StoredPicture {
    std::vector<ArrayHandle> upics;
    std::optional<SpicArray> spic;
};

void free_stored(ArrayArea& area, StoredPicture& p) {
    for (const ArrayHandle h : p.upics) {
        if (area.live(h)) {
            area.free(h);
        }
    }
    if (p.spic && area.live(p.spic->handle())) {
        p.spic->free_arrays();
    }
    p.upics.clear();
    p.spic.reset();
}

StoredPicture read_picture(ArrayArea& area, Libraries& libraries, const std::string& name) {
    StoredPicture p;
    try {
        p.spic.emplace(SpicArray::load(area, name, libraries.fetch(IndexId::spic, name)));
        for (const SpicNode& node : p.spic->nodes()) {
            if (node.kind != SpicRowKind::upic) {
                continue;
            }
            const ArrayName upic = p.spic->upic_name(node.row);
            p.upics.push_back(UpicArray::load(area, upic.a, upic.b,
                                              libraries.fetch(IndexId::upic, upic.a, upic.b))
                                  .handle());
        }
    } catch (...) {
        free_stored(area, p);
        throw;
    }
    return p;
}

// Frees a completed picture when it goes out of scope, however the scope is left.
struct FreedWith {
    ArrayArea& area;
    const CompletedPicture& picture;
    ~FreedWith() { free_picture(area, picture); }
};

std::vector<ArrayHandle> handles_of(const CompletedPicture& picture) {
    std::vector<ArrayHandle> handles;
    for (const PicturePart& part : picture.parts) {
        handles.push_back(part.handle);
    }
    return handles;
}

// Installs the job's segments on the pack unless they are there, and reads them from it.
std::unique_ptr<emu::PackSegmentLibrary> segments_on_the_pack(emu::SystemServices& m,
                                                              emu::DatasetServices& services) {
    emu::OverlaySupervisor& overlays = m.overlays();
    std::vector<emu::SegmentImage> images;
    for (const emu::SegmentId id : overlays.segments()) {
        images.push_back(overlays.image(id));
    }
    bool installed = true;
    try {
        services.close(services.open(std::string(emu::overlay_dsname)));
    } catch (const emu::InputError&) {
        installed = false;
    }
    if (!installed) {
        emu::PackSegmentLibrary::install(services, 0, images);
    }
    return std::make_unique<emu::PackSegmentLibrary>(services);
}

// What the passes after MAP share.
struct MotionRun {
    emu::SystemServices& m;
    emu::DatasetServices& services;
    Libraries& libraries;
    ArrayArea& area;
    const MotionJobOptions& options;
    ShownPictureSink* sink;
    MotionJobReport& report;
};

// The sequences shown and filmed: the source and its mapped copy.
std::vector<std::string> shown_sequences(const MotionJobOptions& options) {
    return {options.source_sequence, options.mapped_sequence};
}

// A picture shown on the 2250, its face passed to the sink.
PictureReport show(const MotionRun& run, PictureDisplay& display, const Picture& picture,
                   const std::string& label) {
    PictureReport r = display.show(picture);
    if (run.sink != nullptr) {
        run.sink->shown(
            ShownPicture{.label = label, .face = &run.m.display_instrument().last_regeneration()});
    }
    return r;
}

// The pictures asked for, as they are stored.
void show_pictures(const MotionRun& run, PictureDisplay& display) {
    for (const std::string& name : run.options.pictures) {
        StoredPicture stored = read_picture(run.area, run.libraries, name);
        run.report.pictures.push_back(show(
            run, display,
            Picture{
                .name = name,
                .upics = stored.upics,
                .options = {.skeleton = true, .flesh = true, .hinge_markers = true, .title = name}},
            name));
        free_stored(run.area, stored);
    }
}

// Every n-th frame of both sequences shown, each kept as its buffer load (R-V2).
void show_sequences(const MotionRun& run, PictureDisplay& display, BufferLoads& loads) {
    const MotionJobOptions& options = run.options;
    for (const std::string& name : shown_sequences(options)) {
        SequenceFrames frames(run.area, run.libraries, name);
        for (int k = 1; k <= frames.frame_count(); k += std::max(options.every_nth, 1)) {
            SequenceFrame f = frames.frame(k, "PLAY");
            const FreedWith freed{run.area, f.picture};
            const std::string label = name + " FRAME " + std::to_string(k);
            FrameFigures figures{
                .sequence = name,
                .frame = k,
                .how = f.how,
                .points = f.points,
                .generation_ns = f.cpu_ns,
                .display =
                    show(run, display,
                         Picture{.name = label,
                                 .upics = handles_of(f.picture),
                                 .options = {.skeleton = options.skeletons || options.stick_figures,
                                             .flesh = !options.stick_figures,
                                             .hinge_markers = false,
                                             .title = label}},
                         label)};
            // R-V2: the completed frame kept as its buffer load, never computed again to show.
            loads.record(run.m.supervisor(), run.area.address(display.buffer()),
                         figures.display.buffer_bytes, name, static_cast<std::uint16_t>(k));
            run.report.frames.push_back(std::move(figures));
        }
    }
}

// FMT12: sixteen frames of the first sequence side by side (R-V5), all in core at once.
void show_grid(const MotionRun& run, PictureDisplay& display) {
    const MotionJobOptions& options = run.options;
    SequenceFrames frames(run.area, run.libraries, options.source_sequence);
    std::vector<CompletedPicture> kept;
    struct FreedAll {
        ArrayArea& area;
        std::vector<CompletedPicture>& pictures;
        ~FreedAll() {
            for (const CompletedPicture& p : pictures) {
                free_picture(area, p);
            }
        }
    } freed{run.area, kept};
    std::vector<Picture> cells;
    for (int k = 1; k <= std::min(frames.frame_count(), 16); ++k) {
        kept.push_back(frames.frame(k, "GRID").picture);
        cells.push_back(Picture{.name = "F" + std::to_string(k),
                                .upics = handles_of(kept.back()),
                                .options = {.skeleton = options.stick_figures,
                                            .flesh = !options.stick_figures,
                                            .hinge_markers = false,
                                            .title = {}}});
    }
    run.report.busiest = run.area.snapshot("WITH 16 FMT12 FRAMES IN CORE");
    run.report.grid = display.show_frames(options.source_sequence + " FMT12", cells);
    if (run.sink != nullptr) {
        run.sink->shown(ShownPicture{.label = options.source_sequence + " FMT12",
                                     .face = &run.m.display_instrument().last_regeneration()});
    }
}

// 4. PLAY on the 2250.
void play_pass(const MotionRun& run) {
    emu::Supervisor& s = run.m.supervisor();
    const emu::Ticks t = s.now();
    {
        // The display's buffer in core lives as long as the pass.
        emu::graphics::DisplayLibrary graphics(s, run.m.addresses().display,
                                               run.m.display_instrument());
        PictureDisplay display(run.area, graphics);
        BufferLoads loads(run.area, run.services, 0);
        show_pictures(run, display);
        show_sequences(run, display, loads);
        // R-V3: the buffer loads played from the pack at 24 a second.
        run.report.playback = loads.play(graphics, s, run.area.address(display.buffer()));
        show_grid(run, display);
    }
    run.report.play_ns = s.now() - t;
}

// 5. FILM on the 835: the frames are computed again (they are not kept, R-Q1).
void film_pass(const MotionRun& run) {
    emu::Supervisor& s = run.m.supervisor();
    const MotionJobOptions& options = run.options;
    const emu::Ticks t = s.now();
    emu::plotting::CalCompPlotter plotter(s);
    FilmOutput film(run.area, plotter, run.m.addresses().plotter);
    for (const std::string& name : shown_sequences(options)) {
        SequenceFrames frames(run.area, run.libraries, name);
        for (int k = 1; k <= frames.frame_count(); k += std::max(options.every_nth, 1)) {
            SequenceFrame f = frames.frame(k, "FILM");
            const FreedWith freed{run.area, f.picture};
            run.report.film.push_back(
                film.plot(Picture{.name = name + " FRAME " + std::to_string(k),
                                  .upics = handles_of(f.picture),
                                  .options = {.skeleton = options.stick_figures,
                                              .flesh = !options.stick_figures,
                                              .hinge_markers = false,
                                              .title = {}}}));
        }
    }
    film.finish();
    run.report.film_ns = s.now() - t;
}

// 6. REPORT on the 1403.
void report_pass(const MotionRun& run) {
    const Entry called(run.area, Group::report);
    emu::SystemServices& m = run.m;
    MotionJobReport& report = run.report;
    const MotionJobOptions& options = run.options;
    report.at_end = run.area.snapshot("AT THE END OF THE JOB");
    std::vector<std::string> lines{"M44 MOTION JOB   " + options.source_sequence +
                                   ", MAPPED ONTO " + options.target_spic + " AS " +
                                   options.mapped_sequence};
    for (std::string& line :
         lines_of(report.mapping->text() + "\n" + report.frame_table() + "\nCORE " +
                  report.busiest.when + ":\n" + report.busiest.text)) {
        lines.push_back(std::move(line));
    }
    const std::uint32_t base = data_origin(m.overlays(), "REPORT");
    report.printing_ns = print_listing(
        m,
        PrinterArea{.line_buffer = base + report_line_buffer, .ccw_area = base + report_ccw_area},
        lines, "motion job");
    m.supervisor().write_console("M44 MOTION JOB ENDED: " + std::to_string(report.frames.size()) +
                                 " FRAMES SHOWN, " + std::to_string(report.film.size()) +
                                 " ON FILM");
}

} // namespace

std::string MotionJobReport::frame_table() const {
    std::string out = "SEQ     FRAME  HOW                            POINTS  GENERATE  LIST MS  "
                      "BYTES  LOAD MS  REGEN MS  REFRESH HZ  FLICKER  24/S\n";
    char line[200];
    for (const FrameFigures& f : frames) {
        std::snprintf(line, sizeof line,
                      "%-6s  %5d  %-29s  %6d  %8s  %7s  %5u  %7s  %8s  %10s  %-7s  %s\n",
                      f.sequence.c_str(), f.frame, f.how.substr(0, 29).c_str(), f.points,
                      emu::ms_text(f.generation_ns).c_str(), emu::ms_text(f.display.cpu_ns).c_str(),
                      f.display.buffer_bytes, emu::ms_text(f.display.load_ns).c_str(),
                      emu::ms_text(f.display.regeneration_ns).c_str(),
                      emu::decimal_text(f.display.refresh_millihertz, 3, 1).c_str(),
                      f.display.flicker ? "YES" : "NO", f.within_24() ? "YES" : "NO");
        out += line;
    }
    if (!frames.empty()) {
        const auto slowest = std::max_element(frames.begin(), frames.end(),
                                              [](const FrameFigures& a, const FrameFigures& b) {
                                                  return a.frame_ns() < b.frame_ns();
                                              });
        const auto biggest = std::max_element(
            frames.begin(), frames.end(), [](const FrameFigures& a, const FrameFigures& b) {
                return a.display.buffer_bytes < b.display.buffer_bytes;
            });
        const std::size_t in_time = static_cast<std::size_t>(std::count_if(
            frames.begin(), frames.end(), [](const FrameFigures& f) { return f.within_24(); }));
        std::snprintf(line, sizeof line,
                      "%zu FRAMES. SLOWEST %s FRAME %d: %s MS TO COMPUTE, BUILD AND LOAD "
                      "(24 A SECOND ALLOWS 41.667). LARGEST BUFFER LOAD %u BYTES.\n",
                      frames.size(), slowest->sequence.c_str(), slowest->frame,
                      emu::ms_text(slowest->frame_ns()).c_str(), biggest->display.buffer_bytes);
        out += line;
        out += in_time == frames.size()
                   ? "24 FRAMES A SECOND WAS WITHIN REACH OF THE 360/44 FOR EVERY FRAME.\n"
                   : std::to_string(frames.size() - in_time) + " OF " +
                         std::to_string(frames.size()) +
                         " FRAMES COULD NOT BE MADE AT 24 A SECOND ON THE 360/44.\n";
    }
    return out;
}

std::string MotionJobReport::text() const {
    std::string out = load.text() + "\n";
    if (mapping) {
        out += mapping->text() + "\n";
    }
    for (const PictureReport& p : pictures) {
        out += p.text() + "\n";
    }
    out += frame_table() + "\n";
    if (playback) {
        out += playback->text() + "\n";
    }
    if (grid) {
        out += "FMT12, 16 FRAMES SIDE BY SIDE:\n" + grid->text() + "\n";
    }
    if (!film.empty()) {
        out += std::to_string(film.size()) + " FILM FRAMES PLOTTED ON THE 835\n";
    }
    out += "OVERLAY SEGMENTS (FROM THE SYSTEM PACK), SEGMENT LOADS " +
           emu::ms_text(segment_load_ns) + " MS:\n";
    for (const std::string& s : segments) {
        out += "  " + s + "\n";
    }
    out += "EMULATED TIME, " + emu::ms_text(elapsed_ns) + " MS IN ALL:\n";
    for (const std::string& t : time_shares) {
        out += "  " + t + "\n";
    }
    out += "CORE, AREA BY AREA:\n";
    for (const std::string& a : core_areas) {
        out += "  " + a + "\n";
    }
    out += "CPU CHARGED BY ROUTINE GROUP (MODEL 44 COST MODEL):\n";
    for (const std::string& g : groups) {
        out += "  " + g + "\n";
    }
    out += "PLAY PASS " + emu::ms_text(play_ns) + " MS, FILM PASS " + emu::ms_text(film_ns) +
           " MS, PRINTING " + emu::ms_text(printing_ns) + " MS, WHOLE JOB " +
           emu::ms_text(elapsed_ns) + " MS; CPU " + emu::ms_text(cpu_ns) + " MS (EMULATED)\n";
    return out;
}

namespace {

// The program's main routine: everything after the job step has made the pack the system device.
MotionJobReport motion_program(emu::SystemServices& m, emu::DatasetServices& services,
                               Libraries& libraries, ArrayArea& area,
                               const std::vector<emu::CardImage>& deck,
                               const std::string& deck_name, const MotionJobOptions& options,
                               ShownPictureSink* sink) {
    const Entry called(m.supervisor(), Group::control);
    emu::Supervisor& s = m.supervisor();
    MotionJobReport report;
    const emu::Ticks start = s.now();
    const emu::Ticks cpu_start = s.cpu().total_ns();

    // 2. LOAD.
    report.load = batch::run_load_job(m, area, libraries, deck, deck_name);
    if (!report.load.load) {
        report.elapsed_ns = s.now() - start;
        report.cpu_ns = s.cpu().total_ns() - cpu_start;
        return report;
    }

    // 3. MAP.
    s.write_console("M44 MAP " + options.source_sequence + " ONTO " + options.target_spic + " AS " +
                    options.mapped_sequence);
    report.mapping = map_motion(area, libraries, options.source_sequence, options.target_spic,
                                options.mapped_sequence);

    const MotionRun run{m, services, libraries, area, options, sink, report};
    play_pass(run);
    if (options.film) {
        film_pass(run);
    }
    report_pass(run);
    report.elapsed_ns = s.now() - start;
    report.cpu_ns = s.cpu().total_ns() - cpu_start;
    return report;
}

// One line a segment: where it sits, its size, its loads.
std::vector<std::string> segment_lines(const emu::OverlaySupervisor& overlays) {
    std::vector<std::string> lines;
    char line[160];
    for (const emu::SegmentId id : overlays.segments()) {
        const emu::SegmentPlace p = overlays.place(id);
        const emu::SegmentStats& st = overlays.stats(id);
        std::snprintf(
            line, sizeof line, "%-8s %-8s X'%05X' %6u BYTES %7llu ENTRIES %3llu LOADS %10s MS",
            p.name.c_str(),
            p.root ? "(ROOT)" : (p.father ? overlays.place(*p.father).name.c_str() : "-"), p.origin,
            p.code_bytes + p.data_bytes, static_cast<unsigned long long>(st.entries),
            static_cast<unsigned long long>(st.loads), emu::ms_text(st.load_ns).c_str());
        lines.emplace_back(line);
    }
    return lines;
}

// One line a routine group: its calls and the CPU time its routines charged.
std::vector<std::string> group_lines(const emu::OverlaySupervisor& overlays) {
    std::vector<std::string> lines;
    char line[160];
    for (const emu::GroupId id : overlays.groups()) {
        const emu::GroupStats& st = overlays.group_stats(id);
        std::snprintf(line, sizeof line, "%-8s IN %-8s %8llu CALLS %12s MS",
                      overlays.group_name(id).c_str(),
                      overlays.place(overlays.group_segment(id)).name.c_str(),
                      static_cast<unsigned long long>(st.calls), emu::ms_text(st.cpu_ns).c_str());
        lines.emplace_back(line);
    }
    return lines;
}

// Where the job's emulated time went: the CPU (charged), the wait state, and each channel's
// busy time (which overlaps both); each with its share of the whole job in tenths of a percent.
std::vector<std::string> share_lines(const MotionJobReport& r, const emu::SupervisorCounters& a,
                                     const emu::SupervisorCounters& b) {
    const emu::Ticks whole = std::max<emu::Ticks>(r.elapsed_ns, 1);
    auto line = [&](const std::string& what, emu::Ticks ns) {
        return what + " " + emu::ms_text(ns) + " MS, " +
               emu::decimal_text(ns * 1'000 / whole, 1, 1) + "% OF THE JOB";
    };
    const emu::Ticks wait = b.wait_ns - a.wait_ns;
    // The rest is the instrument's: the 2250's regeneration figures are read by watching two
    // regenerations of each picture shown, with the program idle (docs/display-2250.md).
    const emu::Ticks watched = r.elapsed_ns - std::min(r.elapsed_ns, r.cpu_ns + wait);
    std::vector<std::string> lines{line("CPU (CHARGED)        ", r.cpu_ns),
                                   line("WAIT STATE           ", wait),
                                   line("2250 INSTRUMENT WATCHING", watched)};
    const char* names[] = {"CHANNEL 0 (MULTIPLEXOR)", "CHANNEL 1 (2314S)     ",
                           "CHANNEL 2 (2250, 835, TAPES)"};
    for (std::size_t c = 0; c < b.channel_busy_ns.size(); ++c) {
        lines.push_back(
            line(std::string(names[c]) + " BUSY", b.channel_busy_ns[c] - a.channel_busy_ns[c]));
    }
    return lines;
}

// One line an area of core: its length, what it holds at the end and the most it held.
std::vector<std::string> area_lines(const emu::CoreMap& map) {
    std::vector<std::string> lines;
    char line[160];
    for (const emu::CoreArea& a : map.by_address()) {
        std::snprintf(line, sizeof line,
                      "%-32s X'%05X' %7u BYTES, %7u USED AT THE END, %7u AT MOST", a.name.c_str(),
                      a.origin, a.length, a.used, a.high_water);
        lines.emplace_back(line);
    }
    return lines;
}

} // namespace

MotionJobReport run_motion_job(emu::SystemServices& m, emu::DatasetServices& services,
                               Libraries& libraries, ArrayArea& area,
                               const std::vector<emu::CardImage>& deck,
                               const std::string& deck_name, const MotionJobOptions& options,
                               ShownPictureSink* sink) {
    // 1. The job step (the operator's and the system's part, not the program's): the system
    // pack holds the segments, and they are read from it from now on.
    emu::OverlaySupervisor& overlays = m.overlays();
    emu::SegmentLibrary& cards = overlays.library();
    const std::unique_ptr<emu::PackSegmentLibrary> pack = segments_on_the_pack(m, services);
    overlays.use_library(*pack);
    struct Restore {
        emu::OverlaySupervisor& overlays;
        emu::SegmentLibrary& library;
        ~Restore() { overlays.use_library(library); }
    } restore{overlays, cards};
    const emu::Ticks loads_before = overlays.total_load_ns();
    const emu::SupervisorCounters counters_before = m.supervisor().counters();
    MotionJobReport report =
        motion_program(m, services, libraries, area, deck, deck_name, options, sink);
    report.time_shares = share_lines(report, counters_before, m.supervisor().counters());
    report.segment_load_ns = overlays.total_load_ns() - loads_before;
    report.segments = segment_lines(overlays);
    report.groups = group_lines(overlays);
    report.core_areas = area_lines(m.supervisor().core_map());
    return report;
}

} // namespace anim
