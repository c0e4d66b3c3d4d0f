// The plotting library among the supervisor's services: CalComp's "basic software" calls
// (PLOTS, PLOT, FACTOR, WHERE, SYMBOL, NUMBER, NEWPEN) with their FORTRAN calling conventions
// (from the USGS, DECUS and CSM reimplementations; docs/plotter-835.md, "The plotting library"),
// plus a frame advance for the microfilm plotter (PLOT with IPEN -999 and the named entry FRAME,
// as that page recommends). It builds 835 plot records (devices/plotter_835/plot_records.h) in a
// buffer in emulated core and ships each full buffer by a channel program: a Write CCW to the
// 835 on line, or to a 2401 tape drive for the off-line plotter. The arithmetic a 360/44 FORTRAN
// library would do is computed in REAL*4 on the Model 44's unit (emulator/hfp), each instruction
// charged as it runs, SIN and COS by the FORTRAN IV library; what is not floating point is
// charged by the reconstructed profiles of docs/plotter-835.md ("CPU time"). The arguments are
// REAL*4 as the caller passes them; each double overload passes REAL*4 constants.
#pragma once

#include "emulator/channel/device_address.h"
#include "emulator/hfp/fortran_library.h"
#include "emulator/hfp/real4.h"
#include "emulator/plotting/symbol_font.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace emu::plotting {

// The plotter's page: the square raster is 10.24 plotter inches a side, so one step of the
// 1,024-point raster is CalComp's 0.01 inch (reconstructed; docs/plotter-835.md, "Inches").
inline constexpr double raster_inches = 10.24;
inline constexpr double plot_units_per_inch = 4'096 / raster_inches; // 400

enum class PlotDestination : std::uint8_t {
    on_line,   // LDEV names the 835 on a channel
    plot_tape, // LDEV names a 2401 drive with a plot tape (write ring in)
};

// IPEN codes of PLOT.
inline constexpr int pen_down = 2;
inline constexpr int pen_up = 3;
inline constexpr int end_of_run = 999;
inline constexpr int end_of_frame = -999;
// SYMBOL's "continue from where the last SYMBOL ended".
inline constexpr double continue_text = 999.0;

struct PlotterWhere {
    double x_inches = 0; // the pen, in inches from the current origin, unscaled by FACTOR
    double y_inches = 0;
    double factor = 1;
};

struct PlottingCounters {
    std::uint64_t calls = 0;
    std::uint64_t records = 0;
    std::uint64_t buffers_shipped = 0;
    std::uint64_t frames = 0;
    std::uint64_t characters = 0;
    std::uint64_t clipped_draws = 0; // cut to the records' 14-bit coordinate fields
    Ticks io_wait_ns = 0;            // emulated time spent in Supervisor::execute
};

// An I/O request that did not end normally (unit check, unit exception, not operational).
class PlotIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CalCompPlotter {
public:
    explicit CalCompPlotter(Supervisor& supervisor);

    // CALL PLOTS(IBUF, NLOC, LDEV): a buffer of buffer_bytes in the resident area (a whole
    // number of 4-byte records, at least one), the 835 or the tape drive at device. Must come
    // first; a second PLOTS after PLOT(...,999) starts a new run.
    void plots(std::uint32_t buffer_bytes, DeviceAddress device, PlotDestination destination);
    // CALL PLOT(X, Y, IPEN): 3 move, 2 draw, -3/-2 the same and then (X, Y) is the new origin,
    // 999 end of run (buffer flushed, END record, a tape mark on a plot tape), -999 end of frame.
    void plot(Real4 x, Real4 y, int ipen);
    void plot(double x, double y, int ipen) { plot(Real4::constant(x), Real4::constant(y), ipen); }
    // CALL FACTOR(FACT): later coordinates are multiplied by FACT (> 0; others are ignored).
    void factor(Real4 fact);
    void factor(double fact) { factor(Real4::constant(fact)); }
    // CALL WHERE(RXPAGE, RYPAGE, RFACT).
    PlotterWhere where();
    // CALL SYMBOL(X, Y, HEIGHT, IBCD, ANGLE, NCHAR) with NCHAR >= 1: the text's characters,
    // HEIGHT inches high, ANGLE degrees anticlockwise; X or Y 999. continues the last text.
    void symbol(Real4 x, Real4 y, Real4 height, std::string_view text, Real4 angle_degrees);
    void symbol(double x, double y, double height, std::string_view text, double angle_degrees) {
        symbol(Real4::constant(x), Real4::constant(y), Real4::constant(height), text,
               Real4::constant(angle_degrees));
    }
    // The same with NCHAR < 0: special symbol code centred at (X, Y), the pen up to it for
    // NCHAR = -1 and down (a line from the pen) for NCHAR <= -2.
    void symbol(Real4 x, Real4 y, Real4 height, int code, Real4 angle_degrees, int nchar);
    void symbol(double x, double y, double height, int code, double angle_degrees, int nchar) {
        symbol(Real4::constant(x), Real4::constant(y), Real4::constant(height), code,
               Real4::constant(angle_degrees), nchar);
    }
    // CALL NUMBER(X, Y, HEIGHT, FPN, ANGLE, NDEC): NDEC > 0 decimals; 0 rounded with a point;
    // -1 an integer; < -1 rounded to 10**(-NDEC-1) places before the point, no point.
    void number(double x, double y, double height, double fpn, double angle_degrees, int ndec);
    // CALL NEWPEN(N): pen N is beam intensity level 3 - (N-1) mod 4 (pen 1 full).
    void newpen(int pen);
    // CALL FRAME: the frame is exposed and the film advanced; the origin returns to the
    // lower left of the raster.
    void frame();

    bool open() const { return m_open; }
    const PlottingCounters& counters() const { return m_counters; }
    std::uint32_t buffer_address() const { return m_buffer; }
    std::uint32_t buffer_bytes() const { return m_capacity; }

    // The text NUMBER draws for fpn and ndec (host formatting of CalComp's rules: the one
    // arithmetic of the library not done on the unit, docs/faithfulness.md).
    static std::string number_text(double fpn, int ndec);

private:
    void require_open(std::string_view call) const;
    void pen_to(Real4 x, Real4 y, bool down); // user inches, origin-relative, before FACTOR
    void page_to(Real4 px, Real4 py, bool down);
    std::int32_t rounded(Real4 units); // to the nearest integer, halves away from zero
    void emit_move_if_needed(std::int32_t x, std::int32_t y);
    void emit(std::uint32_t word);
    void ship();
    void ship_tape_mark();
    // Strokes of a glyph: grid point (gx, gy) is at base + rotation((gx - cx, gy - cy) * unit).
    struct Rotation {
        Real4 unit;
        Real4 cos;
        Real4 sin;
        Real4 centre; // cx = cy, in grid units
    };
    Rotation rotation(Real4 height, int grid_units, int centre, Real4 angle_degrees);
    void draw_glyph(const std::vector<GlyphPolyline>& lines, Real4 base_x, Real4 base_y,
                    const Rotation& r);
    void glyph_point(const GlyphPoint& g, Real4 base_x, Real4 base_y, const Rotation& r, bool down);

    Supervisor& m_supervisor;
    Fpu m_fpu;
    FortranLibrary m_library;
    bool m_open = false;
    DeviceAddress m_device{};
    PlotDestination m_destination = PlotDestination::on_line;
    std::uint32_t m_buffer = 0;
    std::uint32_t m_capacity = 0;
    std::uint32_t m_fill = 0;
    std::uint32_t m_ccw = 0;
    Real4 m_factor;
    Real4 m_origin_x; // page inches
    Real4 m_origin_y;
    Real4 m_pen_x; // page inches
    Real4 m_pen_y;
    Real4 m_text_x; // where the next SYMBOL continues, user inches
    Real4 m_text_y;
    std::int32_t m_beam_x = 0; // where the 835's beam is (plot units), as the records left it
    std::int32_t m_beam_y = 0;
    std::uint8_t m_level = 3;
    PlottingCounters m_counters;
};

} // namespace emu::plotting
