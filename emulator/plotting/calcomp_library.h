// The plotting library among the supervisor's services: CalComp's "basic software" calls
// (PLOTS, PLOT, FACTOR, WHERE, SYMBOL, NUMBER, NEWPEN) with their FORTRAN calling conventions
// (from the USGS, DECUS and CSM reimplementations; docs/plotter-835.md, "The plotting library"),
// plus a frame advance for the microfilm plotter (PLOT with IPEN -999 and the named entry FRAME,
// as that page recommends). It builds 835 plot records (devices/plotter_835/plot_records.h) in a
// buffer in emulated core and ships each full buffer by a channel program: a Write CCW to the
// 835 on line, or to a 2401 tape drive for the off-line plotter. The arithmetic a 360/44 FORTRAN
// library would do is charged on the Model 44 cost model; docs/plotter-835.md gives the
// reconstructed instruction counts per call.
#pragma once

#include "emulator/channel/device_address.h"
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
    void plot(double x, double y, int ipen);
    // CALL FACTOR(FACT): later coordinates are multiplied by FACT (> 0; others are ignored).
    void factor(double fact);
    // CALL WHERE(RXPAGE, RYPAGE, RFACT).
    PlotterWhere where();
    // CALL SYMBOL(X, Y, HEIGHT, IBCD, ANGLE, NCHAR) with NCHAR >= 1: the text's characters,
    // HEIGHT inches high, ANGLE degrees anticlockwise; X or Y 999. continues the last text.
    void symbol(double x, double y, double height, std::string_view text, double angle_degrees);
    // The same with NCHAR < 0: special symbol code centred at (X, Y), the pen up to it for
    // NCHAR = -1 and down (a line from the pen) for NCHAR <= -2.
    void symbol(double x, double y, double height, int code, double angle_degrees, int nchar);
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

    // The text NUMBER draws for fpn and ndec (host formatting of CalComp's rules).
    static std::string number_text(double fpn, int ndec);

private:
    void require_open(std::string_view call) const;
    void pen_to(double x, double y, bool down); // user inches, origin-relative, before FACTOR
    void page_to(double px, double py, bool down);
    void emit_move_if_needed(std::int32_t x, std::int32_t y);
    void emit(std::uint32_t word);
    void ship();
    void ship_tape_mark();
    // Strokes of a glyph: grid point (gx, gy) is at base + rotation((gx - cx, gy - cy) * unit).
    void draw_glyph(const std::vector<GlyphPolyline>& lines, double base_x, double base_y,
                    double unit, double cos_a, double sin_a, double cx, double cy);

    Supervisor& m_supervisor;
    bool m_open = false;
    DeviceAddress m_device{};
    PlotDestination m_destination = PlotDestination::on_line;
    std::uint32_t m_buffer = 0;
    std::uint32_t m_capacity = 0;
    std::uint32_t m_fill = 0;
    std::uint32_t m_ccw = 0;
    double m_factor = 1;
    double m_origin_x = 0; // page inches
    double m_origin_y = 0;
    double m_pen_x = 0; // page inches
    double m_pen_y = 0;
    double m_text_x = 0; // where the next SYMBOL continues, user inches
    double m_text_y = 0;
    std::int32_t m_beam_x = 0; // where the 835's beam is (plot units), as the records left it
    std::int32_t m_beam_y = 0;
    std::uint8_t m_level = 3;
    PlottingCounters m_counters;
};

} // namespace emu::plotting
