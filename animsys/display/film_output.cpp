// Pictures on the CalComp 835's film through the CalComp library; see film_output.h for the
// decisions (the 2250's mapping, one frame per picture) and docs/plotter-835.md for the device.
#include "animsys/display/film_output.h"

#include "animsys/core/routines.h"

#include <algorithm>
#include <array>
#include <sstream>

namespace anim {

namespace {

namespace gfx = emu::graphics;
using emu::Op;
using emu::OpCount;

// The viewport and the scissor test for one point (the CalComp library charges the rest).
constexpr std::array viewport_profile{OpCount{Op::ME, 2}, OpCount{Op::AE, 2}, OpCount{Op::CE, 4},
                                      OpCount{Op::BC_not_taken, 4}};

// Buffer units are plot units: 400 to the plotter inch.
double page(std::int32_t units) {
    return static_cast<double>(units) / emu::plotting::plot_units_per_inch;
}

class FilmSink final : public PictureSink {
public:
    FilmSink(emu::plotting::CalCompPlotter& plotter, emu::Supervisor& supervisor)
        : m_plotter(plotter), m_supervisor(supervisor) {}

    void viewport(const gfx::Viewport& viewport) override { m_viewport = viewport; }
    void move(double x, double y) override {
        m_pen_x = x;
        m_pen_y = y;
    }
    void draw(double x, double y) override {
        m_supervisor.charge(viewport_profile);
        double x0 = m_viewport.map_x(m_pen_x), y0 = m_viewport.map_y(m_pen_y);
        double x1 = m_viewport.map_x(x), y1 = m_viewport.map_y(y);
        m_pen_x = x;
        m_pen_y = y;
        const gfx::Rect& s = m_viewport.screen;
        if (!s.contains(x0, y0) || !s.contains(x1, y1)) {
            ++clipped;
            if (!gfx::clip_segment(s, x0, y0, x1, y1)) {
                return;
            }
        }
        line(gfx::to_units(x0), gfx::to_units(y0), gfx::to_units(x1), gfx::to_units(y1));
    }
    void marker(double x, double y) override {
        m_supervisor.charge(viewport_profile);
        m_pen_x = x;
        m_pen_y = y;
        const double fx = m_viewport.map_x(x), fy = m_viewport.map_y(y);
        if (!m_viewport.screen.contains(fx, fy)) {
            ++clipped;
            return;
        }
        const std::int32_t u = gfx::to_units(fx), v = gfx::to_units(fy);
        const auto at = [](std::int32_t w) { return std::clamp(w, 0, gfx::face_units); };
        line(at(u - gfx::marker_half_units), v, at(u + gfx::marker_half_units), v);
        line(u, at(v - gfx::marker_half_units), u, at(v + gfx::marker_half_units));
    }
    void text(double x, double y, std::string_view text) override {
        m_supervisor.charge(viewport_profile);
        const std::int32_t u = gfx::to_units(m_viewport.map_x(x));
        const std::int32_t v = gfx::to_units(m_viewport.map_y(y));
        const double height = gfx::character_height_inches() * gfx::units_per_inch /
                              emu::plotting::plot_units_per_inch;
        m_plotter.symbol(page(u), page(v) - height, height, text, 0.0);
    }

    std::uint64_t draws = 0;
    std::uint64_t clipped = 0;

private:
    void line(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
        m_plotter.plot(page(x0), page(y0), emu::plotting::pen_up);
        m_plotter.plot(page(x1), page(y1), emu::plotting::pen_down);
        ++draws;
    }

    emu::plotting::CalCompPlotter& m_plotter;
    emu::Supervisor& m_supervisor;
    gfx::Viewport m_viewport{};
    double m_pen_x = 0;
    double m_pen_y = 0;
};

} // namespace

std::string FilmReport::text() const {
    std::ostringstream out;
    out << "picture " << name << " on film: frame " << frame << ", " << records << " plot records, "
        << draws << " vectors, " << clipped << " cut at the edge, " << cpu_ns / 1'000
        << " us of CPU\n";
    return out.str();
}

FilmOutput::FilmOutput(ArrayArea& area, emu::plotting::CalCompPlotter& plotter,
                       emu::DeviceAddress plotter_address, std::uint32_t buffer_bytes)
    : m_area(area), m_plotter(plotter), m_address(plotter_address), m_buffer_bytes(buffer_bytes) {
    const Entry called(area, Group::film);
    open();
}

void FilmOutput::open() {
    if (!m_plotter.open()) {
        m_plotter.plots(m_buffer_bytes, m_address, emu::plotting::PlotDestination::on_line);
    }
}

template <typename Trace> FilmReport FilmOutput::expose(const std::string& name, Trace&& trace) {
    open();
    emu::Supervisor& supervisor = m_area.supervisor();
    const emu::Ticks cpu_before = supervisor.cpu().total_ns();
    const std::uint64_t records_before = m_plotter.counters().records;
    FilmSink sink(m_plotter, supervisor);
    trace(sink);
    m_plotter.frame();
    FilmReport report;
    report.name = name;
    report.frame = m_plotter.counters().frames;
    report.records = m_plotter.counters().records - records_before;
    report.draws = sink.draws;
    report.clipped = sink.clipped;
    report.cpu_ns = supervisor.cpu().total_ns() - cpu_before;
    return report;
}

FilmReport FilmOutput::plot(const Picture& picture) {
    const Entry called(m_area, Group::film);
    check_picture(m_area, picture);
    return expose(picture.name,
                  [&](PictureSink& sink) { trace_picture(m_area, picture, sink, true); });
}

FilmReport FilmOutput::plot_frames(std::string_view name, std::span<const Picture> frames,
                                   const FrameGrid& grid) {
    const Entry called(m_area, Group::film);
    if (frames.size() > static_cast<std::size_t>(max_frames)) {
        throw ArrayError("frames " + std::string(name) + ": " + std::to_string(frames.size()) +
                         " pictures; FMT12 shows at most 16");
    }
    for (const Picture& frame : frames) {
        check_picture(m_area, frame);
    }
    return expose(std::string(name),
                  [&](PictureSink& sink) { trace_frames(m_area, frames, grid, sink, true); });
}

void FilmOutput::finish() {
    const Entry called(m_area, Group::film);
    if (m_plotter.open()) {
        m_plotter.plot(0.0, 0.0, emu::plotting::end_of_run);
    }
}

} // namespace anim
