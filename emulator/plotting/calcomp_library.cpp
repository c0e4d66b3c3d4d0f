// The CalComp plotting library on the supervisor; see calcomp_library.h. The calling
// conventions follow docs/plotter-835.md, "The plotting library"; the instruction counts charged
// for each call are reconstructed from what a 44PS FORTRAN library would execute
// (docs/plotter-835.md, "CPU time").
#include "emulator/plotting/calcomp_library.h"

#include "devices/plotter_835/plot_records.h"
#include "emulator/core/clip.h"
#include "emulator/core/error.h"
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
// One pen motion: test IPEN, then per axis: load, times FACTOR, plus origin, times units per
// inch, fix by an unnormalised add of X'4E00...' (the 360 has no float-to-fixed instruction),
// store and load the integer; range tests for the record's fields.
constexpr std::array motion_profile{
    OpCount{Op::L, 3},        OpCount{Op::LPR, 1},          OpCount{Op::C, 7},
    OpCount{Op::BC_taken, 1}, OpCount{Op::BC_not_taken, 6}, OpCount{Op::LE, 2},
    OpCount{Op::ME, 4},       OpCount{Op::AE, 2},           OpCount{Op::AW, 2},
    OpCount{Op::STD, 2},      OpCount{Op::STE, 2}};
// Packing one record word and storing it in the buffer.
constexpr std::array record_profile{
    OpCount{Op::SLL, 2}, OpCount{Op::N, 2}, OpCount{Op::OR, 2},          OpCount{Op::ST, 1},
    OpCount{Op::A, 1},   OpCount{Op::C, 1}, OpCount{Op::BC_not_taken, 1}};
// Cutting a segment to the fields' range (Liang-Barsky, four edges).
constexpr std::array clip_profile{OpCount{Op::DE, 4}, OpCount{Op::ME, 8}, OpCount{Op::AE, 8},
                                  OpCount{Op::CE, 8}, OpCount{Op::BC_not_taken, 8}};
constexpr std::array factor_profile{OpCount{Op::LE, 1}, OpCount{Op::LTER, 1},
                                    OpCount{Op::BC_not_taken, 1}, OpCount{Op::STE, 1}};
constexpr std::array where_profile{OpCount{Op::LE, 4}, OpCount{Op::SE, 2}, OpCount{Op::DE, 2},
                                   OpCount{Op::STE, 3}};
// SYMBOL's set-up: SIN and COS of the angle (short polynomials), the grid unit.
constexpr std::array symbol_setup_profile{OpCount{Op::LE, 4}, OpCount{Op::ME, 14},
                                          OpCount{Op::AE, 10}, OpCount{Op::DE, 1},
                                          OpCount{Op::STE, 4}};
// Per character: fetch it, find its strokes, step the base along the baseline.
constexpr std::array character_profile{OpCount{Op::IC, 1}, OpCount{Op::SLL, 1}, OpCount{Op::L, 2},
                                       OpCount{Op::LA, 1}, OpCount{Op::AE, 2},  OpCount{Op::ME, 2},
                                       OpCount{Op::BCT, 1}};
// Per glyph point: rotate and scale the grid point.
constexpr std::array glyph_point_profile{OpCount{Op::IC, 2}, OpCount{Op::SE, 2}, OpCount{Op::ME, 4},
                                         OpCount{Op::AE, 2}, OpCount{Op::SE, 1}};
// NUMBER: scale and round, then one digit at a time: times 10, fix, subtract, store.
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

// Liang-Barsky against the 14-bit field range; false when nothing is left.
bool clip_to_fields(double& x0, double& y0, double& x1, double& y1) {
    const double lo = dev::plot_field_min, hi = dev::plot_field_max;
    return clip_segment(ClipRect{.left = lo, .bottom = lo, .right = hi, .top = hi}, x0, y0, x1, y1);
}

bool in_fields(double v) {
    return v >= dev::plot_field_min && v <= dev::plot_field_max;
}

} // namespace

CalCompPlotter::CalCompPlotter(Supervisor& supervisor) : m_supervisor(supervisor) {}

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
    m_factor = 1;
    m_origin_x = m_origin_y = m_pen_x = m_pen_y = m_text_x = m_text_y = 0;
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

void CalCompPlotter::page_to(double px, double py, bool down) {
    m_supervisor.charge(motion_profile);
    const double from_x = m_pen_x * plot_units_per_inch, from_y = m_pen_y * plot_units_per_inch;
    m_pen_x = px;
    m_pen_y = py;
    if (!down) {
        return; // the move is kept until a draw needs it (pen-up moves cost no film time)
    }
    double x0 = from_x, y0 = from_y;
    double x1 = px * plot_units_per_inch, y1 = py * plot_units_per_inch;
    if (!in_fields(x0) || !in_fields(y0) || !in_fields(x1) || !in_fields(y1)) {
        m_supervisor.charge(clip_profile);
        ++m_counters.clipped_draws;
        if (!clip_to_fields(x0, y0, x1, y1)) {
            return;
        }
    }
    const auto sx = static_cast<std::int32_t>(std::lround(x0));
    const auto sy = static_cast<std::int32_t>(std::lround(y0));
    emit_move_if_needed(sx, sy);
    const auto ex = static_cast<std::int32_t>(std::lround(x1));
    const auto ey = static_cast<std::int32_t>(std::lround(y1));
    emit(dev::encode_record(dev::PlotRecord::draw(ex, ey)));
    m_beam_x = ex;
    m_beam_y = ey;
}

void CalCompPlotter::pen_to(double x, double y, bool down) {
    page_to(m_origin_x + x * m_factor, m_origin_y + y * m_factor, down);
}

void CalCompPlotter::plot(double x, double y, int ipen) {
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
        m_supervisor.charge(Op::STE, 2);
        m_origin_x = m_pen_x;
        m_origin_y = m_pen_y;
    }
}

void CalCompPlotter::factor(double fact) {
    require_open("FACTOR");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(factor_profile);
    ++m_counters.calls;
    if (fact > 0) {
        m_factor = fact;
    }
}

PlotterWhere CalCompPlotter::where() {
    require_open("WHERE");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(where_profile);
    ++m_counters.calls;
    return PlotterWhere{.x_inches = (m_pen_x - m_origin_x) / m_factor,
                        .y_inches = (m_pen_y - m_origin_y) / m_factor,
                        .factor = m_factor};
}

void CalCompPlotter::draw_glyph(const std::vector<GlyphPolyline>& lines, double base_x,
                                double base_y, double unit, double cos_a, double sin_a, double cx,
                                double cy) {
    for (const auto& line : lines) {
        bool first = true;
        for (const GlyphPoint& g : line) {
            m_supervisor.charge(glyph_point_profile);
            const double gx = (g.x - cx) * unit, gy = (g.y - cy) * unit;
            pen_to(base_x + gx * cos_a - gy * sin_a, base_y + gx * sin_a + gy * cos_a, !first);
            first = false;
        }
        if (line.size() == 1) {
            pen_to(base_x + (line[0].x - cx) * unit * cos_a - (line[0].y - cy) * unit * sin_a,
                   base_y + (line[0].x - cx) * unit * sin_a + (line[0].y - cy) * unit * cos_a,
                   true);
        }
    }
}

void CalCompPlotter::symbol(double x, double y, double height, std::string_view text,
                            double angle_degrees) {
    require_open("SYMBOL");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(symbol_setup_profile);
    ++m_counters.calls;
    const double bx0 = x == continue_text ? m_text_x : x;
    const double by0 = y == continue_text ? m_text_y : y;
    const double a = angle_degrees * std::numbers::pi / 180;
    const double c = std::cos(a), s = std::sin(a);
    const double unit = height / glyph_cap_units;
    const double advance = unit * glyph_advance_units;
    double bx = bx0, by = by0;
    for (const char ch : text) {
        m_supervisor.charge(character_profile);
        ++m_counters.characters;
        if (const auto glyph = character_glyph(ch)) {
            draw_glyph(*glyph, bx, by, unit, c, s, 0, 0);
        }
        bx += advance * c;
        by += advance * s;
    }
    pen_to(bx, by, false);
    m_text_x = bx;
    m_text_y = by;
}

void CalCompPlotter::symbol(double x, double y, double height, int code, double angle_degrees,
                            int nchar) {
    require_open("SYMBOL");
    m_supervisor.charge(call_profile);
    m_supervisor.charge(symbol_setup_profile);
    ++m_counters.calls;
    const double cx = x == continue_text ? m_text_x : x;
    const double cy = y == continue_text ? m_text_y : y;
    pen_to(cx, cy, nchar <= -2);
    const double a = angle_degrees * std::numbers::pi / 180;
    if (const auto glyph = special_glyph(code)) {
        ++m_counters.characters;
        draw_glyph(*glyph, cx, cy, height / special_units, std::cos(a), std::sin(a), special_centre,
                   special_centre);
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
    m_supervisor.charge(Op::STE, 4);
    ++m_counters.calls;
    ++m_counters.frames;
    emit(dev::encode_record(dev::PlotRecord::advance_film(1)));
    m_origin_x = m_origin_y = m_pen_x = m_pen_y = 0;
}

} // namespace emu::plotting
