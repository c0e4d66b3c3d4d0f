// Pictures on film: the same pictures the 2250 shows (picture_display.h), plotted on the CalComp
// 835 microfilm plotter through the CalComp library (emulator/plotting/calcomp_library.h), one
// film frame per picture (thesis chapter 2, the M/F output of FMT13 and FMT19, R-I2's RECORD ALL
// INTERACTIONS; docs/plotter-835.md).
//
// Decisions (reconstructed):
// - The mapping is the 2250's: a point's face inches become the same integer units as in the
//   2250's buffer (341 an inch about 2046, display_library.h), and those are passed to PLOT as
//   plotter inches of 400 units (origin 0, FACTOR 1). The 835 quantises a unit u to the raster
//   point floor(u x raster / 4096), the 2250 to floor(u / 4), so on the 1,024-point raster the
//   film frame has the very strokes of the 2250 picture, point for point. The picture area
//   (units 0-4092 across, 512-3581 up) lies inside the TV and full-raster lens masks; the 16 mm
//   and 35 mm masks (aspect 1.37) cut about 0.1 in off its top and bottom.
// - Scissoring, skeletons, markers and the FMT12 grid are those of the 2250 (the same trace, the
//   same clip). Text goes through SYMBOL at the 2250's basic character height (10 RU, 0.1
//   plotter inch), its baseline one character height below the cell's top; the glyphs are
//   CalComp's, not the character generator's.
// - A frame is exposed by FRAME (ADVANCE FILM) after each picture. The plot records reach the 835
//   when the PLOTS buffer fills and when finish() ends the run (PLOT with 999).
// - Arithmetic and cost: the reading of core as on the 2250 (picture_display.h); the viewport
//   map, the scissor and the units in REAL*4 on the unit exactly as the 2250 package computes
//   them (display_library.h), then FLOAT(U) / 400. for PLOT; each instruction charged as it
//   runs; the CalComp library charges its own calls.
#pragma once

#include "animsys/display/picture_display.h"
#include "emulator/plotting/calcomp_library.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace anim {

struct FilmReport {
    std::string name;
    std::uint64_t frame = 0;   // the frame's number in the run, from 1
    std::uint64_t records = 0; // plot records built for it
    std::uint64_t draws = 0;   // vectors sent to PLOT
    std::uint64_t clipped = 0; // vectors and markers cut or dropped by the scissor
    emu::Ticks cpu_ns = 0;     // reading core and building the records, charged
    std::string text() const;
};

class FilmOutput {
public:
    // PLOTS(buffer_bytes, plotter, on line) when the run is not open yet.
    FilmOutput(ArrayArea& area, emu::plotting::CalCompPlotter& plotter,
               emu::DeviceAddress plotter_address, std::uint32_t buffer_bytes = 1'024);

    // One film frame of the picture.
    FilmReport plot(const Picture& picture);
    // One film frame of up to 16 frames laid out as FMT12 (picture_display.h).
    FilmReport plot_frames(std::string_view name, std::span<const Picture> frames,
                           const FrameGrid& grid = {});
    // PLOT(0, 0, 999): the run ends and the last records are shipped to the 835.
    void finish();

private:
    void open();
    template <typename Trace> FilmReport expose(const std::string& name, Trace&& trace);

    ArrayArea& m_area;
    emu::plotting::CalCompPlotter& m_plotter;
    emu::DeviceAddress m_address;
    std::uint32_t m_buffer_bytes;
};

} // namespace anim
