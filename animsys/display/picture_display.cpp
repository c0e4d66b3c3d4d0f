// Pictures on the 2250 (thesis R-U3, R-V4, R-V5; appendix A FMT4 and FMT12; docs/layouts.md
// section 2); see picture_display.h for the decisions. Every point is read from the UPIC arrays in
// emulated core as the list is built; the list itself is built in core by the graphics library.
#include "animsys/display/picture_display.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "emulator/core/time_text.h"
#include "emulator/text/ebcdic.h"

#include <array>
#include <optional>
#include <sstream>

namespace anim {

namespace {

namespace gfx = emu::graphics;
using emu::Op;
using emu::OpCount;

constexpr std::size_t max_title = 64;
constexpr double title_top = 5.5; // face inches: the cells' tops, in the strip above the area
constexpr double label_inset = 0.04;

// Reading one row: the intensity, the loop.
constexpr std::array row_profile{OpCount{Op::LH, 1}, OpCount{Op::LTR, 1},
                                 OpCount{Op::BC_not_taken, 1}, OpCount{Op::BXLE, 1}};
// The two E fields of an even-numbered row, moved to an aligned word before LE.
constexpr std::array halfword_row_profile{OpCount{Op::LH, 4}, OpCount{Op::STH, 4}};
constexpr std::array header_profile{OpCount{Op::LH, 4}, OpCount{Op::L, 2}};

constexpr bool upic_form(ArrayKind kind) {
    return kind == ArrayKind::upic || kind == ArrayKind::tcc || kind == ArrayKind::acc;
}

constexpr gfx::Viewport face_viewport{.window = gfx::face, .screen = gfx::face};

// The unit a trace computes on: charged in a store pass, not in the count pass.
class Fpu4 {
public:
    Fpu4(emu::Supervisor& supervisor, bool charge)
        : m_uncharged(supervisor.model()),
          m_fpu(charge ? static_cast<emu::CpuCharger&>(supervisor) : m_uncharged) {}
    emu::Fpu& fpu() { return m_fpu; }

private:
    emu::UnchargedAccount m_uncharged;
    emu::Fpu m_fpu;
};

std::string array_text(ArrayArea& area, ArrayHandle handle) {
    return std::string(array_kind_name(area.kind(handle))) + " " + area.name(handle);
}

// A row as the trace reads it: X and Y as the short images in core, and I.
struct RowE {
    emu::Real4 x;
    emu::Real4 y;
    std::int16_t intensity = 0;
};

// Reads row `row` of the UPIC, charging what the 44 would execute to fetch it.
RowE fetch(ArrayArea& area, const UpicArray& upic, int row, bool charge) {
    if (charge) {
        area.supervisor().charge(row_profile);
        if (upic.row_address(row) % 4 != 0) {
            area.supervisor().charge(halfword_row_profile);
        }
    }
    const UpicArray::PointE e = upic.point_e(row);
    return RowE{.x = e.x, .y = e.y, .intensity = upic.point(row).intensity};
}

void trace_upic(ArrayArea& area, ArrayHandle handle, const PictureOptions& options,
                PictureSink& sink, bool charge) {
    const UpicArray upic(area, handle);
    if (charge) {
        area.supervisor().charge(header_profile);
    }
    const int nu = upic.rows_used();
    const int ha = upic.hinges_allowed();
    const int hu = upic.hinges_used();
    for (int row = ha + 2; options.flesh && row <= nu; ++row) {
        const RowE p = fetch(area, upic, row, charge);
        // The first flesh row has no previous point: a move whatever its I.
        if (row == ha + 2 || p.intensity == 0) {
            sink.move(p.x, p.y);
        } else {
            sink.draw(p.x, p.y);
        }
    }
    if (options.skeleton && hu == 1 && !options.flesh && nu >= ha + 2) {
        // A stick figure's end limb: its skeleton reference, pivot to the first flesh point.
        const RowE pivot = fetch(area, upic, UpicArray::pivot_row, charge);
        const RowE end = fetch(area, upic, ha + 2, charge);
        sink.move(pivot.x, pivot.y);
        sink.draw(end.x, end.y);
    }
    if (options.skeleton && hu > 1) {
        // R-U3: the vectors joining the pivot to the attachment points (layouts.md section 2).
        const RowE pivot = fetch(area, upic, UpicArray::pivot_row, charge);
        for (int row = 3; row <= hu + 1; ++row) {
            const RowE a = fetch(area, upic, row, charge);
            sink.move(pivot.x, pivot.y);
            sink.draw(a.x, a.y);
        }
    }
    if (options.hinge_markers) {
        for (int row = UpicArray::pivot_row; row <= hu + 1; ++row) {
            const RowE h = fetch(area, upic, row, charge);
            if (h.intensity == 1) {
                sink.marker(h.x, h.y);
            }
        }
    }
}

void trace_contents(ArrayArea& area, const Picture& picture, PictureSink& sink, bool charge) {
    for (const ArrayHandle handle : picture.upics) {
        trace_upic(area, handle, picture.options, sink, charge);
    }
}

// The 2250 side: every call goes to the graphics library.
class LibrarySink final : public PictureSink {
public:
    explicit LibrarySink(gfx::DisplayLibrary& library) : m_library(library) {}
    void viewport(const gfx::Viewport& viewport) override { m_library.set_viewport(viewport); }
    void move(emu::Real4 x, emu::Real4 y) override { m_library.move(x, y); }
    void draw(emu::Real4 x, emu::Real4 y) override { m_library.draw(x, y); }
    void marker(emu::Real4 x, emu::Real4 y) override { m_library.marker(x, y); }
    void text(emu::Real4 x, emu::Real4 y, std::string_view text) override {
        m_library.text(x, y, text);
    }

private:
    gfx::DisplayLibrary& m_library;
};

std::string microseconds(emu::Ticks ns) {
    return emu::us_text(ns) + " us";
}

const char* end_text(dev::RegenerationEnd why) {
    switch (why) {
    case dev::RegenerationEnd::timer:
        return "a whole frame";
    case dev::RegenerationEnd::returned_to_start:
        return "returned to its start";
    case dev::RegenerationEnd::end_order_sequence:
        return "End Order Sequence";
    case dev::RegenerationEnd::light_pen_detect:
        return "a light-pen detect";
    case dev::RegenerationEnd::invalid_order:
        return "an undefined order";
    case dev::RegenerationEnd::coordinate_out_of_range:
        return "a coordinate out of range";
    case dev::RegenerationEnd::address_out_of_buffer:
        return "an address past the buffer";
    case dev::RegenerationEnd::timeout:
        return "the pass limit";
    case dev::RegenerationEnd::stopped:
        return "a command";
    }
    return "?";
}

} // namespace

DisplayBufferFull::DisplayBufferFull(const std::string& picture, std::uint32_t bytes,
                                     std::uint32_t capacity)
    : ArrayError("PICTURE " + picture + " NEEDS " + std::to_string(bytes) +
                 " BYTES OF 2250 BUFFER; THE BUFFER HOLDS " + std::to_string(capacity) +
                 " (SHOW THE SKELETON ONLY, OR FEWER POINTS)"),
      m_bytes(bytes), m_capacity(capacity) {}

std::string PictureReport::text() const {
    std::ostringstream out;
    out << "picture " << name << " on the 2250\n"
        << "  buffer        " << buffer_bytes << " of " << buffer_capacity << " bytes, " << orders
        << " orders, " << vectors << " vectors, " << moves << " beam-off moves, " << characters
        << " characters, " << markers << " hinge markers, " << clipped << " cut at the edge\n"
        << "  generation    " << microseconds(cpu_ns) << " of CPU\n"
        << "  load          " << microseconds(load_ns) << " (07, 01, 27 on the channel)\n"
        << "  regeneration  " << microseconds(regeneration_ns) << " a pass, " << strokes
        << " strokes, ended by " << end_text(ended_by) << "\n"
        << "  refresh       " << emu::decimal_text(refresh_millihertz, 3, 3) << " Hz (every "
        << microseconds(refresh_period_ns) << "), "
        << (flicker ? "FLICKERS (slower than 30 Hz)" : "no flicker") << "\n";
    return out.str();
}

void check_picture(ArrayArea& area, const Picture& picture) {
    const Entry called(area, Group::trace);
    charges::field_check(area, picture.upics.size()); // each array live and of UPIC form
    const std::string what = "picture " + picture.name;
    for (std::size_t k = 0; k < picture.upics.size(); ++k) {
        const ArrayHandle handle = picture.upics[k];
        if (!area.live(handle)) {
            throw ArrayError(what + ": array " + std::to_string(k + 1) +
                             " of its list is not in core");
        }
        if (!upic_form(area.kind(handle))) {
            throw ArrayError(what + ": array " + std::to_string(k + 1) + " (" +
                             array_text(area, handle) + ") is not in UPIC form");
        }
        const UpicArray upic(area, handle);
        const int nu = upic.rows_used();
        const int ha = upic.hinges_allowed();
        const int hu = upic.hinges_used();
        if (nu > upic.rows_allowed() || hu < 1 || hu > ha || ha + 1 > nu) {
            throw ArrayError(what + ": " + array_text(area, handle) +
                             ": header, NU/HA/HU: not a UPIC header (NU " + std::to_string(nu) +
                             ", HA " + std::to_string(ha) + ", HU " + std::to_string(hu) + ")");
        }
        for (int row = 2; row <= nu; ++row) {
            const bool hinge = row <= hu + 1;
            if (!hinge && row <= ha + 1) {
                continue; // a free hinge slot
            }
            const std::int16_t i = upic.point(row).intensity;
            if (hinge ? (i != 0 && i != 1) : i < 0) {
                throw ArrayError(what + ": " + array_text(area, handle) + ": row " +
                                 std::to_string(row) + ", I: " + std::to_string(i) +
                                 (hinge ? " is not 0 or 1 for a hinge" : " is negative"));
            }
        }
    }
    const std::string& title = picture.options.title;
    if (title.size() > max_title) {
        throw ArrayError(what + ": title: " + std::to_string(title.size()) +
                         " characters; a title line holds " + std::to_string(max_title));
    }
    for (std::size_t i = 0; i < title.size(); ++i) {
        const std::uint8_t code = emu::ascii_to_ebcdic(title[i]);
        if (!gfx::ptext_drawable(code)) {
            throw ArrayError(what + ": title: character " + std::to_string(i + 1) + " ('" +
                             title.substr(i, 1) + "') is not in the 2250's character set");
        }
    }
}

void trace_picture(ArrayArea& area, const Picture& picture, PictureSink& sink, bool charge) {
    // The uncharged count pass is the host's look ahead (docs/faithfulness.md), not a call.
    std::optional<Entry> called;
    if (charge) {
        called.emplace(area, Group::trace);
    }
    sink.viewport(picture.options.viewport);
    trace_contents(area, picture, sink, charge);
    const std::string& title = picture.options.title;
    if (!title.empty()) {
        sink.viewport(face_viewport);
        // X = -FLOAT(N) * PITCH / 2 on the unit (HER halves), the cells' tops at the constant.
        Fpu4 unit(area.supervisor(), charge);
        emu::Fpu& fpu = unit.fpu();
        const emu::Real4 width = fpu.multiply(fpu.float_of(static_cast<std::int32_t>(title.size())),
                                              emu::Real4::constant(gfx::character_pitch_inches()),
                                              emu::Operand::storage);
        sink.text(fpu.negate(fpu.halve(width)), emu::Real4::constant(title_top), title);
    }
}

gfx::Rect frame_cell(emu::Fpu& fpu, int index, const FrameGrid& grid) {
    if (index < 0 || index >= max_frames) {
        throw ArrayError("FMT12 has frames F1 to F16; there is no F" + std::to_string(index + 1));
    }
    const auto corner = [](double v, const char* which) {
        const emu::Real4 e = emu::Real4::constant(v);
        if (e.to_double() != v) {
            throw ArrayError(std::string("FMT12 frame area: its ") + which + " " +
                             std::to_string(v) + " is not a REAL*4 value");
        }
        return e;
    };
    const emu::Real4 left = corner(grid.area.left, "left");
    const emu::Real4 right = corner(grid.area.right, "right");
    const emu::Real4 bottom = corner(grid.area.bottom, "bottom");
    const emu::Real4 top = corner(grid.area.top, "top");
    // W = (R - L) / 4, H = (T - B) / 4; the cell's left L + COLUMN * W, top T - ROW * H.
    const emu::Real4 quarter = emu::Real4::constant(1.0 / frame_columns);
    const emu::Real4 w =
        fpu.multiply(fpu.subtract(fpu.load(right), left, emu::Operand::storage), quarter);
    const emu::Real4 h =
        fpu.multiply(fpu.subtract(fpu.load(top), bottom, emu::Operand::storage), quarter);
    const emu::Real4 cell_left =
        fpu.add(fpu.multiply(fpu.float_of(index % frame_columns), w), left, emu::Operand::storage);
    const emu::Real4 cell_top =
        fpu.subtract(fpu.load(top), fpu.multiply(fpu.float_of(index / frame_columns), h));
    return gfx::Rect{.left = cell_left.to_double(),
                     .bottom = fpu.subtract(cell_top, h).to_double(),
                     .right = fpu.add(cell_left, w).to_double(),
                     .top = cell_top.to_double()};
}

gfx::Viewport frame_viewport(emu::Fpu& fpu, int index, const FrameGrid& grid) {
    return gfx::Viewport{.window = gfx::picture_area, .screen = frame_cell(fpu, index, grid)};
}

void trace_frames(ArrayArea& area, std::span<const Picture> frames, const FrameGrid& grid,
                  PictureSink& sink, bool charge) {
    std::optional<Entry> called; // as trace_picture's
    if (charge) {
        called.emplace(area, Group::trace);
    }
    Fpu4 unit(area.supervisor(), charge);
    emu::Fpu& fpu = unit.fpu();
    const emu::Real4 inset = emu::Real4::constant(label_inset);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const int index = static_cast<int>(k);
        const gfx::Rect cell = frame_cell(fpu, index, grid);
        sink.viewport(gfx::Viewport{.window = gfx::picture_area, .screen = cell});
        trace_contents(area, frames[k], sink, charge);
        if (grid.labels) {
            sink.viewport(face_viewport);
            sink.text(fpu.add(emu::Real4::constant(cell.left), inset, emu::Operand::storage),
                      fpu.subtract(emu::Real4::constant(cell.top), inset, emu::Operand::storage),
                      "F" + std::to_string(index + 1));
        }
    }
}

PictureDisplay::PictureDisplay(ArrayArea& area, gfx::DisplayLibrary& library)
    : m_area(area), m_library(library), m_capacity(library.buffer_limit()) {
    const Entry called(area, Group::display);
    m_buffer =
        m_area.allocate(ArrayKind::io_buffer, {.a = "*G2250", .b = "", .frame = 0}, m_capacity, 2);
}

PictureDisplay::~PictureDisplay() {
    try {
        if (m_area.live(m_buffer)) {
            m_area.free(m_buffer);
        }
    } catch (const std::exception&) {
        // Freeing a live block does not fail; a destructor must not throw regardless.
    }
}

template <typename Trace>
PictureReport PictureDisplay::present(const std::string& name, Trace&& trace) {
    LibrarySink sink(m_library);
    // The count pass: nothing is written to core and nothing charged.
    m_library.begin(0, m_capacity, gfx::GdsPass::count);
    trace(sink, false);
    const std::uint32_t bytes = m_library.end();
    if (bytes > m_capacity) {
        throw DisplayBufferFull(name, bytes, m_capacity);
    }
    PictureReport report;
    report.name = name;
    report.buffer_capacity = m_capacity;
    emu::Supervisor& supervisor = m_area.supervisor();
    const std::uint8_t flags = m_area.flags(m_buffer);
    m_area.set_flags(m_buffer, static_cast<std::uint8_t>(flags | flag_pinned));
    try {
        const emu::Ticks cpu_before = supervisor.cpu().total_ns();
        m_library.begin(m_area.address(m_buffer), m_capacity, gfx::GdsPass::store);
        trace(sink, true);
        m_library.end();
        report.cpu_ns = supervisor.cpu().total_ns() - cpu_before;
        const gfx::GdsCounts& c = m_library.counts();
        report.buffer_bytes = c.bytes;
        report.orders = c.orders;
        report.vectors = c.vectors;
        report.moves = c.moves;
        report.characters = c.characters;
        report.markers = c.markers;
        report.clipped = c.clipped;
        report.load_ns = m_library.execute();
        const gfx::RegenerationFigures f = m_library.measure();
        report.regeneration_ns = f.regeneration_ns;
        report.refresh_period_ns = f.refresh_period_ns;
        report.refresh_millihertz = f.refresh_millihertz;
        report.flicker = f.flicker;
        report.strokes = f.strokes;
        report.ended_by = f.ended_by;
    } catch (...) {
        m_area.set_flags(m_buffer, flags);
        throw;
    }
    m_area.set_flags(m_buffer, flags);
    return report;
}

PictureReport PictureDisplay::show(const Picture& picture) {
    const Entry called(m_area, Group::display);
    check_picture(m_area, picture);
    return present(picture.name, [&](PictureSink& sink, bool charge) {
        trace_picture(m_area, picture, sink, charge);
    });
}

PictureReport PictureDisplay::show_frames(std::string_view name, std::span<const Picture> frames,
                                          const FrameGrid& grid) {
    const Entry called(m_area, Group::display);
    if (frames.size() > static_cast<std::size_t>(max_frames)) {
        throw ArrayError("frames " + std::string(name) + ": " + std::to_string(frames.size()) +
                         " pictures; FMT12 shows at most 16");
    }
    const gfx::Rect& a = grid.area;
    if (!(a.width() > 0) || !(a.height() > 0) || !gfx::face.contains(a.left, a.bottom) ||
        !gfx::face.contains(a.right, a.top)) {
        throw ArrayError("frames " + std::string(name) + ": the frame area is not on the face");
    }
    for (const Picture& frame : frames) {
        check_picture(m_area, frame);
    }
    return present(std::string(name), [&](PictureSink& sink, bool charge) {
        trace_frames(m_area, frames, grid, sink, charge);
    });
}

} // namespace anim
