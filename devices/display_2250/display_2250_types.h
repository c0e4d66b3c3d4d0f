// What the IBM 2250 Display Unit Model 1 hands to a front end: one stroke list per regeneration
// and its report. The beam draws on the 1024 x 1024 raster of a 12 x 12 inch face (one raster
// unit about 0.3 mm; docs/display-2250.md, "Orders"); coordinates here are raster units with
// the origin at the lower left, x to the right and y up, as the 2250's orders give them.
// Devices emit strokes, never pixels: the rasteriser (a front-end library) turns them into an
// image of the face, with the phosphor's glow and persistence.
#pragma once

#include "emulator/core/ticks.h"

#include <cstdint>
#include <vector>

namespace dev {

inline constexpr std::uint16_t raster_units = 1024; // 0..1023 on each axis

// One lit segment of the beam's path (a vector, a point when the ends are equal, or one
// stroke of a character). Beam-off moves are not strokes.
struct Stroke {
    std::uint16_t x0 = 0;
    std::uint16_t y0 = 0;
    std::uint16_t x1 = 0;
    std::uint16_t y1 = 0;
    // Beam intensity, 0 (lowest) to 255 (brightest); the Model 1's own levels map into this.
    std::uint8_t intensity = 255;
    // Drawn by an order with the light pen enabled: a pen over it detects.
    bool detectable = false;
    // Buffer address of the order that drew it (what sense reports after a detect).
    std::uint16_t buffer_address = 0;
    // When the beam drew it, counted from the start of the regeneration.
    emu::Ticks at_ns = 0;

    bool operator==(const Stroke&) const = default;
};

// Why a regeneration pass ended (added by the 2250 device; see docs/display-2250.md).
enum class RegenerationEnd : std::uint8_t {
    timer,                   // reached the next Start Regeneration Timer order: a whole frame
    returned_to_start,       // no timer order in the list: came back to the start address
    end_order_sequence,      // End Order Sequence: regeneration stopped, attention + unit check
    light_pen_detect,        // a light-pen detect stopped it, attention + unit check
    invalid_order,           // an undefined order: data check, attention + unit check
    coordinate_out_of_range, // graphic data off the raster or with stray bits: data check
    address_out_of_buffer,   // a transfer or move order named an address past the buffer
    timeout,                 // still running after the pass limit (a loop with no timer)
    stopped,                 // a channel command (Set Buffer Address and Stop) or a reset
};

// The figures a person measuring the display wants for each regeneration.
struct RegenerationReport {
    std::uint32_t bytes_executed = 0; // buffer bytes fetched as orders and data
    std::uint32_t orders_executed = 0;
    std::uint32_t strokes = 0;
    emu::Ticks regeneration_ns = 0;   // beam time of one pass through the order list
    emu::Ticks refresh_period_ns = 0; // time from one regeneration start to the next
    std::uint32_t refresh_millihertz = 0;
    bool flicker = false;          // refreshes slower than the phosphor can hide
    bool ended_by_timeout = false; // the list never reached its end within the hardware limit
    // Added by the 2250 device (fields after this line):
    RegenerationEnd ended_by = RegenerationEnd::timer;
    std::uint16_t start_address = 0; // buffer address the pass began at
    std::uint16_t end_address = 0;   // the buffer address register when it ended
    std::uint32_t characters = 0;    // character codes drawn by the character generator
    bool operator==(const RegenerationReport&) const = default;
};

// One regeneration: its strokes in drawing order, and its report.
struct Regeneration {
    std::vector<Stroke> strokes;
    RegenerationReport report;
    emu::Ticks started_ns = 0; // emulated time the pass began
};

} // namespace dev
