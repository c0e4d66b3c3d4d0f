// Pictures on the CalComp 835's film through the CalComp library; see film_output.h for the
// decisions (the 2250's mapping, one frame per picture) and docs/plotter-835.md for the device.
#include "animsys/display/film_output.h"

#include "animsys/core/routines.h"
#include "emulator/graphics/screen_pen.h"

#include <algorithm>
#include <array>
#include <sstream>

namespace anim {

namespace {

namespace gfx = emu::graphics;
using emu::Op;
using emu::OpCount;

// The text's height in plotter inches: the 2250's basic character, 10 RU = 40 units of 400 an
// inch (a constant of the program).
const emu::Real4& text_height() {
    static const emu::Real4 height = emu::Real4::constant(
        gfx::character_height_inches() * gfx::units_per_inch / emu::plotting::plot_units_per_inch);
    return height;
}

// The 2250's mapping on the unit (display_library.h): the same viewport map, scissor and units,
// so a film frame has the strokes of the 2250's picture; every instruction is charged.
class FilmSink final : public PictureSink {
public:
    FilmSink(emu::plotting::CalCompPlotter& plotter, emu::Supervisor& supervisor)
        : m_plotter(plotter), m_fpu(supervisor) {}

    void viewport(const gfx::Viewport& viewport) override {
        m_pen.set_map(gfx::ViewportMap::compute(m_fpu, viewport));
    }
    void move(emu::Real4 x, emu::Real4 y) override { m_pen.move(emu::ShortPoint{x, y}); }
    void draw(emu::Real4 x, emu::Real4 y) override {
        bool cut = false;
        const std::optional<gfx::UnitSegment> s = m_pen.draw(m_fpu, emu::ShortPoint{x, y}, cut);
        if (cut) {
            ++clipped;
        }
        if (s) {
            line(s->from, s->to);
        }
    }
    void marker(emu::Real4 x, emu::Real4 y) override {
        const std::optional<gfx::UnitPoint> c = m_pen.at(m_fpu, emu::ShortPoint{x, y});
        if (!c) {
            ++clipped;
            return;
        }
        const auto at = [](std::int32_t w) { return std::clamp(w, 0, gfx::face_units); };
        line({at(c->x - gfx::marker_half_units), c->y}, {at(c->x + gfx::marker_half_units), c->y});
        line({c->x, at(c->y - gfx::marker_half_units)}, {c->x, at(c->y + gfx::marker_half_units)});
    }
    void text(emu::Real4 x, emu::Real4 y, std::string_view text) override {
        m_pen.move(emu::ShortPoint{x, y});
        const emu::ShortPoint f = m_pen.map().map(m_fpu, emu::ShortPoint{x, y});
        const emu::Real4 top = page(gfx::to_units(m_fpu, f.y));
        m_plotter.symbol(page(gfx::to_units(m_fpu, f.x)),
                         m_fpu.subtract(top, text_height(), emu::Operand::storage), text_height(),
                         text, emu::Real4{});
        m_plotted = false;
    }

    std::uint64_t draws = 0;
    std::uint64_t clipped = 0;

private:
    // Buffer units are plot units: FLOAT(U) / 400. is the plotter inch PLOT is given.
    emu::Real4 page(std::int32_t u) {
        static const emu::Real4 per_inch = emu::Real4::constant(emu::plotting::plot_units_per_inch);
        return m_fpu.divide(m_fpu.float_of(u), per_inch, emu::Operand::storage);
    }
    // PLOT(X0, Y0, 3) only when the pen is not already there (a polyline's next vector).
    void line(gfx::UnitPoint from, gfx::UnitPoint to) {
        if (!m_plotted || !(from == m_last)) {
            m_plotter.plot(page(from.x), page(from.y), emu::plotting::pen_up);
        }
        m_plotter.plot(page(to.x), page(to.y), emu::plotting::pen_down);
        m_plotted = true;
        m_last = to;
        ++draws;
    }

    emu::plotting::CalCompPlotter& m_plotter;
    emu::Fpu m_fpu;
    gfx::ScreenPen m_pen;
    bool m_plotted = false; // the plotter's pen is at m_last (a text call moves it elsewhere)
    gfx::UnitPoint m_last{};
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
