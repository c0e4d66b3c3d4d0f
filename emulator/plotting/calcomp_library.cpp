// The CalComp plotting library on the supervisor; see calcomp_library.h. The calling
// conventions follow docs/plotter-835.md, "The plotting library"; the instruction counts charged
// for each call are reconstructed from what a 44PS FORTRAN library would execute
// (docs/plotter-835.md, "CPU time").
#include "emulator/plotting/calcomp_library.h"

#include "devices/plotter_835/plot_records.h"
#include "emulator/core/error.h"
#include "emulator/hfp/short_clip.h"
#include "emulator/supervisor/channel_program.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace emu::plotting {

namespace {

// CALL linkage of 44PS FORTRAN: load the entry and argument list, BALR, save and restore the
// registers, return.
constexpr std::array call_profile{OpCount{Op::L, 3}, OpCount{Op::BALR, 1}, OpCount{Op::STM, 1},
                                  OpCount{Op::LM, 1}, OpCount{Op::BCR_taken, 1}};
// One pen motion, what is not floating point: the argument list and IPEN's tests (L 3, LPR,
// C 3 and their branches); the arithmetic is on the unit (page_to).
constexpr std::array motion_profile{OpCount{Op::L, 3}, OpCount{Op::LPR, 1}, OpCount{Op::C, 3},
                                    OpCount{Op::BC_taken, 1}, OpCount{Op::BC_not_taken, 2}};
// Packing one record word and storing it in the buffer.
constexpr std::array record_profile{
    OpCount{Op::SLL, 2}, OpCount{Op::N, 2}, OpCount{Op::OR, 2},          OpCount{Op::ST, 1},
    OpCount{Op::A, 1},   OpCount{Op::C, 1}, OpCount{Op::BC_not_taken, 1}};
// Per character, what is not floating point: fetch it, find its strokes, loop.
constexpr std::array character_profile{OpCount{Op::IC, 1}, OpCount{Op::SLL, 1}, OpCount{Op::L, 2},
                                       OpCount{Op::LA, 1}, OpCount{Op::BCT, 1}};
// Per glyph point: its two grid bytes fetched (IC 2); the rest on the unit.
constexpr std::array glyph_point_profile{OpCount{Op::IC, 2}};
// NUMBER: scale and round, then one digit at a time: times 10, fix, subtract, store (charged by
// profile: the digits are the host's formatting, number_text).
constexpr std::array number_setup_profile{OpCount{Op::LE, 2}, OpCount{Op::AE, 1},
                                          OpCount{Op::DE, 1}, OpCount{Op::CE, 2},
                                          OpCount{Op::LPER, 1}};
constexpr std::array digit_profile{OpCount{Op::ME, 1}, OpCount{Op::AW, 1}, OpCount{Op::SE, 1},
                                   OpCount{Op::STC, 1}, OpCount{Op::BCT, 1}};
constexpr std::array newpen_profile{OpCount{Op::L, 1}, OpCount{Op::N, 1}, OpCount{Op::C, 1},
                                    OpCount{Op::BC_not_taken, 1}};
constexpr std::array ccw_profile{OpCount{Op::ST, 2}, OpCount{Op::LA, 2}};

constexpr std::uint8_t write_command = 0x01;
constexpr std::uint8_t write_tape_mark_command = 0x1F;
constexpr std::uint32_t ccw_area_bytes = 16;

// The library's REAL*4 constants.
const ShortRect& field_range() {
    static const ShortRect range = ShortRect::constant(dev::plot_field_min, dev::plot_field_min,
                                                       dev::plot_field_max, dev::plot_field_max);
    return range;
}
constexpr Real4 zero = Real4::from_bits(0x0000'0000);
constexpr Real4 one = Real4::from_bits(0x4110'0000);
constexpr Real4 half = Real4::from_bits(0x4080'0000);
constexpr Real4 units_per_inch = Real4::from_bits(0x4319'0000); // 400 = X'190'
constexpr Real4 continue_code = Real4::from_bits(0x433E'7000);  // 999 = X'3E7'

bool branch(Fpu& fpu, bool taken) {
    fpu.account().charge(taken ? Op::BC_taken : Op::BC_not_taken);
    return taken;
}

} // namespace

CalCompPlotter::CalCompPlotter(Supervisor& supervisor)
    : m_supervisor(supervisor), m_fpu(supervisor), m_library(m_fpu), m_factor(one) {}

void CalCompPlotter::require_open(std::string_view call) const {
    if (!m_open) {
        throw std::logic_error(std::string(call) +
                               ": CALL PLOTS must come first (and again after PLOT(...,999))");
    }
}

void CalCompPlotter::plots(std::uint32_t buffer_bytes, DeviceAddress device,
                           PlotDestination destination) {
    m_supervisor.charge(call_profile);
    const std::uint32_t usable = buffer_bytes / dev::plot_record_bytes * dev::plot_record_bytes;
    if (usable == 0) {
        throw ConfigError("PLOTS: a buffer of " + std::to_string(buffer_bytes) +
                          " bytes holds no 4-byte plot record");
    }
    if (usable > 0xFFFF) {
        throw ConfigError("PLOTS: a buffer of " + std::to_string(buffer_bytes) +
                          " bytes is more than one CCW can write (65,535)");
    }
    if (m_buffer == 0 || usable > m_capacity) {
        m_buffer = m_supervisor.allocate_resident("PLOTS BUFFER", usable);
    }
    if (m_ccw == 0) {
        m_ccw = m_supervisor.allocate_resident("PLOTS CCW", ccw_area_bytes);
    }
    m_capacity = usable;
    m_fill = 0;
    m_device = device;
    m_destination = destination;
    m_open = true;
    m_factor = one;
    m_origin_x = m_origin_y = m_pen_x = m_pen_y = m_text_x = m_text_y = zero;
    m_beam_x = m_beam_y = 0;
    m_level = dev::intensity_levels - 1;
    ++m_counters.calls;
}

void CalCompPlotter::emit(std::uint32_t word) {
    m_supervisor.charge(record_profile);
    m_supervisor.storage().store_u32(m_buffer + m_fill, word);
    m_fill += static_cast<std::uint32_t>(dev::plot_record_bytes);
    ++m_counters.records;
    if (m_fill == m_capacity) {
        ship();
    }
}

void CalCompPlotter::ship() {
    if (m_fill == 0) {
        return;
    }
    m_supervisor.charge(ccw_profile);
    ChannelProgramWriter program(m_supervisor.storage(), m_ccw, ccw_area_bytes);
    program.add(write_command, m_buffer, 0, static_cast<std::uint16_t>(m_fill));
    const Ticks before = m_supervisor.now();
    const IoResult result = m_supervisor.execute(m_device, m_ccw);
    m_counters.io_wait_ns += m_supervisor.now() - before;
    ++m_counters.buffers_shipped;
    m_fill = 0;
    // A 2401 past its end-of-tape marker answers unit exception: the block is written.
    const bool eot_only = m_destination == PlotDestination::plot_tape && result.unit_exception() &&
                          !result.unit_check() && !result.not_operational();
    if (!result.ok() && !eot_only) {
        throw PlotIoError(
            "PLOT: writing buffer " + std::to_string(m_counters.buffers_shipped) + " to " +
            (m_destination == PlotDestination::on_line ? "the 835" : "the plot tape") + " ended " +
            result.describe());
    }
}

void CalCompPlotter::ship_tape_mark() {
    m_supervisor.charge(ccw_profile);
    ChannelProgramWriter program(m_supervisor.storage(), m_ccw, ccw_area_bytes);
    program.add(write_tape_mark_command, m_buffer, Ccw::suppress_length, 1);
    const Ticks before = m_supervisor.now();
    const IoResult result = m_supervisor.execute(m_device, m_ccw);
    m_counters.io_wait_ns += m_supervisor.now() - before;
    if (result.unit_check() || result.not_operational()) {
        throw PlotIoError("PLOT: the tape mark after the plot ended " + result.describe());
    }
}

void CalCompPlotter::emit_move_if_needed(std::int32_t x, std::int32_t y) {
    if (x != m_beam_x || y != m_beam_y) {
        emit(dev::encode_record(dev::PlotRecord::move(x, y)));
        m_beam_x = x;
        m_beam_y = y;
    }
}

std::int32_t CalCompPlotter::rounded(Real4 units) {
    // LTER; BC; AE or SE 0.5; IFIX (which truncates toward zero): halves away from zero.
    m_fpu.test(units);
    const bool minus = branch(m_fpu, m_fpu.last().cc == 1);
    return m_fpu.ifix(minus ? m_fpu.subtract(units, half, Operand::storage)
                            : m_fpu.add(units, half, Operand::storage));
}

void CalCompPlotter::page_to(Real4 px, Real4 py, bool down) {
    m_supervisor.charge(motion_profile);
    const ShortPoint from{m_pen_x, m_pen_y};
    m_pen_x = m_fpu.store(px);
    m_pen_y = m_fpu.store(py);
    if (!down) {
        return; // the move is kept until a draw needs it (pen-up moves cost no film time)
    }
    // Page inches to plot units: LE, ME 400 an axis.
    const auto units = [this](Real4 v) {
        return m_fpu.multiply(m_fpu.load(v), units_per_inch, Operand::storage);
    };
    ShortPoint a{units(from.x), units(from.y)};
    ShortPoint b{units(px), units(py)};
    if (!short_inside(m_fpu, field_range(), a) || !short_inside(m_fpu, field_range(), b)) {
        ++m_counters.clipped_draws;
        if (!short_clip_segment(m_fpu, field_range(), a, b)) {
            return;
        }
    }
    const std::int32_t sx = rounded(a.x);
    const std::int32_t sy = rounded(a.y);
    emit_move_if_needed(sx, sy);
    const std::int32_t ex = rounded(b.x);
    const std::int32_t ey = rounded(b.y);
    emit(dev::encode_record(dev::PlotRecord::draw(ex, ey)));
    m_beam_x = ex;
    m_beam_y = ey;
}

void CalCompPlotter::pen_to(Real4 x, Real4 y, bool down) {
    // ORIGIN + X * FACTOR: LE, ME, AE an axis.
    const Real4 px = m_fpu.add(m_fpu.multiply(m_fpu.load(x), m_factor, Operand::storage),
                               m_origin_x, Operand::storage);
    const Real4 py = m_fpu.add(m_fpu.multiply(m_fpu.load(y), m_factor, Operand::storage),
                               m_origin_y, Operand::storage);
    page_to(px, py, down);
}

void CalCompPlotter::plot(Real4 x, Real4 y, int ipen) {
    require_open("PLOT");
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    if (ipen == end_of_frame) {
        frame();
        return;
    }
    if (ipen == end_of_run) {
        pen_to(x, y, false);
        emit(dev::encode_record(dev::PlotRecord::end_of_plot()));
        ship();
        if (m_destination == PlotDestination::plot_tape) {
            ship_tape_mark();
        }
        m_open = false;
        return;
    }
    const int code = std::abs(ipen);
    if (code != pen_down && code != pen_up) {
        return; // CalComp's PLOT ignores other pen codes
    }
    pen_to(x, y, code == pen_down);
    if (ipen < 0) {
        m_origin_x = m_fpu.store(m_pen_x);
        m_origin_y = m_fpu.store(m_pen_y);
    }
}

void CalCompPlotter::factor(Real4 fact) {
    require_open("FACTOR");
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    // LE; LTER; BC (a factor not above zero is ignored); STE.
    m_fpu.test(m_fpu.load(fact));
    if (!branch(m_fpu, m_fpu.last().cc != 2)) {
        m_factor = m_fpu.store(fact);
    }
}

PlotterWhere CalCompPlotter::where() {
    require_open("WHERE");
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    // (PEN - ORIGIN) / FACTOR an axis, each stored, and FACTOR stored.
    const auto axis = [this](Real4 pen, Real4 origin) {
        return m_fpu.store(m_fpu.divide(m_fpu.subtract(m_fpu.load(pen), origin, Operand::storage),
                                        m_factor, Operand::storage));
    };
    const Real4 x = axis(m_pen_x, m_origin_x);
    const Real4 y = axis(m_pen_y, m_origin_y);
    return PlotterWhere{.x_inches = x.to_double(),
                        .y_inches = y.to_double(),
                        .factor = m_fpu.store(m_factor).to_double()};
}

CalCompPlotter::Rotation CalCompPlotter::rotation(Real4 height, int grid_units, int centre,
                                                  Real4 angle_degrees) {
    // A = ANGLE * (pi/180); S = SIN(A); C = COS(A); UNIT = HEIGHT / GRID; each stored.
    static const Real4 radians_per_degree = Real4::constant(std::numbers::pi / 180);
    const Real4 a = m_fpu.store(
        m_fpu.multiply(m_fpu.load(angle_degrees), radians_per_degree, Operand::storage));
    Rotation r;
    r.sin = m_fpu.store(m_library.sin(a));
    r.cos = m_fpu.store(m_library.cos(a));
    r.unit = m_fpu.store(
        m_fpu.divide(m_fpu.load(height), Real4::constant(grid_units), Operand::storage));
    r.centre = Real4::constant(centre);
    return r;
}

void CalCompPlotter::glyph_point(const GlyphPoint& g, Real4 base_x, Real4 base_y, const Rotation& r,
                                 bool down) {
    m_supervisor.charge(glyph_point_profile);
    // GX = (FLOAT(IX) - CX) * UNIT, GY the same; X = BX + GX*C - GY*S, Y = BY + GX*S + GY*C.
    const auto grid = [this, &r](int v) {
        return m_fpu.multiply(m_fpu.subtract(m_fpu.float_of(v), r.centre, Operand::storage), r.unit,
                              Operand::storage);
    };
    const Real4 gx = m_fpu.store(grid(g.x));
    const Real4 gy = m_fpu.store(grid(g.y));
    const auto turned = [this](Real4 base, Real4 p, Real4 pc, Real4 q, Real4 qc, bool plus) {
        const Real4 first = m_fpu.multiply(m_fpu.load(p), pc, Operand::storage);
        const Real4 second = m_fpu.multiply(m_fpu.load(q), qc, Operand::storage);
        const Real4 sum = plus ? m_fpu.add(first, second) : m_fpu.subtract(first, second);
        return m_fpu.add(sum, base, Operand::storage);
    };
    pen_to(turned(base_x, gx, r.cos, gy, r.sin, false), turned(base_y, gx, r.sin, gy, r.cos, true),
           down);
}

void CalCompPlotter::draw_glyph(const std::vector<GlyphPolyline>& lines, Real4 base_x, Real4 base_y,
                                const Rotation& r) {
    for (const auto& line : lines) {
        bool first = true;
        for (const GlyphPoint& g : line) {
            glyph_point(g, base_x, base_y, r, !first);
            first = false;
        }
        if (line.size() == 1) {
            glyph_point(line[0], base_x, base_y, r, true); // a dot: a draw of no length
        }
    }
}

void CalCompPlotter::symbol(Real4 x, Real4 y, Real4 height, std::string_view text,
                            Real4 angle_degrees) {
    require_open("SYMBOL");
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    // X or Y 999. continues the last text: CE and BC each.
    const bool continue_x =
        branch(m_fpu, m_fpu.compare(x, continue_code, Operand::storage) == HfpCompare::equal);
    const bool continue_y =
        branch(m_fpu, m_fpu.compare(y, continue_code, Operand::storage) == HfpCompare::equal);
    Real4 bx = continue_x ? m_text_x : x;
    Real4 by = continue_y ? m_text_y : y;
    const Rotation r = rotation(height, glyph_cap_units, 0, angle_degrees);
    const Real4 advance = m_fpu.store(
        m_fpu.multiply(m_fpu.load(r.unit), Real4::constant(glyph_advance_units), Operand::storage));
    const Real4 step_x = m_fpu.store(m_fpu.multiply(m_fpu.load(advance), r.cos, Operand::storage));
    const Real4 step_y = m_fpu.store(m_fpu.multiply(m_fpu.load(advance), r.sin, Operand::storage));
    for (const char ch : text) {
        m_supervisor.charge(character_profile);
        ++m_counters.characters;
        if (const auto glyph = character_glyph(ch)) {
            draw_glyph(*glyph, bx, by, r);
        }
        bx = m_fpu.store(m_fpu.add(m_fpu.load(bx), step_x, Operand::storage));
        by = m_fpu.store(m_fpu.add(m_fpu.load(by), step_y, Operand::storage));
    }
    pen_to(bx, by, false);
    m_text_x = bx;
    m_text_y = by;
}

void CalCompPlotter::symbol(Real4 x, Real4 y, Real4 height, int code, Real4 angle_degrees,
                            int nchar) {
    require_open("SYMBOL");
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    const bool continue_x =
        branch(m_fpu, m_fpu.compare(x, continue_code, Operand::storage) == HfpCompare::equal);
    const bool continue_y =
        branch(m_fpu, m_fpu.compare(y, continue_code, Operand::storage) == HfpCompare::equal);
    const Real4 cx = continue_x ? m_text_x : x;
    const Real4 cy = continue_y ? m_text_y : y;
    pen_to(cx, cy, nchar <= -2);
    if (const auto glyph = special_glyph(code)) {
        ++m_counters.characters;
        draw_glyph(*glyph, cx, cy, rotation(height, special_units, special_centre, angle_degrees));
    }
    pen_to(cx, cy, false); // the pen ends at the symbol's centre
    m_text_x = cx;
    m_text_y = cy;
}

std::string CalCompPlotter::number_text(double fpn, int ndec) {
    std::array<char, 64> buffer{};
    if (ndec > 0) {
        std::snprintf(buffer.data(), buffer.size(), "%.*f", std::min(ndec, 9), fpn);
    } else if (ndec == 0) {
        std::snprintf(buffer.data(), buffer.size(), "%.0f.", std::round(fpn));
    } else {
        const double scale = std::pow(10.0, -ndec - 1);
        std::snprintf(buffer.data(), buffer.size(), "%.0f", std::round(fpn / scale) * scale);
    }
    std::string text(buffer.data());
    if (text.rfind("-0", 0) == 0 && text.find_first_not_of("-0.") == std::string::npos) {
        text.erase(0, 1); // no minus sign on a zero
    }
    return text;
}

void CalCompPlotter::number(double x, double y, double height, double fpn, double angle_degrees,
                            int ndec) {
    require_open("NUMBER");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(number_setup_profile);
    const std::string text = number_text(fpn, ndec);
    for (const char ch : text) {
        if (ch >= '0' && ch <= '9') {
            m_supervisor.charge(digit_profile);
        }
    }
    symbol(x, y, height, text, angle_degrees);
}

void CalCompPlotter::newpen(int pen) {
    require_open("NEWPEN");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(newpen_profile);
    ++m_counters.calls;
    const int n = pen < 1 ? 1 : pen;
    const auto level = static_cast<std::uint8_t>(3 - (n - 1) % 4);
    if (level != m_level) {
        m_level = level;
        emit(dev::encode_record(dev::PlotRecord::intensity(level)));
    }
}

void CalCompPlotter::frame() {
    require_open("FRAME");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(Op::SDR, 1);
    ++m_counters.calls;
    ++m_counters.frames;
    emit(dev::encode_record(dev::PlotRecord::advance_film(1)));
    m_origin_x = m_fpu.store(zero);
    m_origin_y = m_fpu.store(zero);
    m_pen_x = m_fpu.store(zero);
    m_pen_y = m_fpu.store(zero);
}

} // namespace emu::plotting
