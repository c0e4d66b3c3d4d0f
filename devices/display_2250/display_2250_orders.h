// The regeneration engine of the IBM 2250 Display Unit Model 1: it executes the orders in the
// buffer (control, graphic and character modes) for one regeneration pass and gives the stroke
// list, the beam timing and how the pass ended. Orders: SM byte X'2A' then a mode-control byte,
// as GSP/GAM emit them for every 2250 model and as the 2250 Model 3 Component Description
// GA27-2721 pp.21-26, 41 documents them (docs/display-2250.md, "Orders"); timing from GA27-2721
// p.27 (docs/display-2250.md, "Regeneration and timing"). Internal to the device.
#pragma once

#include "devices/display_2250/display_2250_types.h"

#include <cstdint>
#include <span>
#include <vector>

namespace dev {

// The mode the last Set Mode order chose; data halfwords are read under it.
enum class DisplayMode : std::uint8_t {
    none, // after Set Buffer Address and Start or a reset: data is skipped up to an order
    absolute_point,
    absolute_vector,
    incremental_point,
    incremental_vector,
    character,
};

enum class PenEnable : std::uint8_t {
    off,             // detects disabled: nothing drawn is detectable
    switch_required, // Enable Switch Detect: detects only with the tip switch pressed
    no_switch,       // Enable No Switch Detect: detects whenever the pen sees the beam
};

// The registers that carry from one pass to the next.
struct BeamState {
    std::uint16_t address = 0; // buffer address register
    std::uint16_t x = 0;       // deflection registers, raster units
    std::uint16_t y = 0;
    DisplayMode mode = DisplayMode::none;
    bool large = false;   // character size
    bool protect = false; // character text is protected against the keyboard
    PenEnable pen = PenEnable::off;
    bool defer = false; // Defer Response to Light Pen Detects in force
    bool detect_pending = false;
    std::uint16_t pending_address = 0;
    bool pending_in_character = false;
    bool timer_seen = false; // a Start Regeneration Timer has run since the last start
    bool operator==(const BeamState&) const = default;
};

struct PenInput {
    bool present = false; // pointed at the face
    bool switch_pressed = false;
    std::uint16_t x = 0;
    std::uint16_t y = 0;
    std::uint16_t aperture = 4; // radius in raster units
    bool operator==(const PenInput&) const = default;
};

// The order codes (second byte after SM X'2A').
struct Order {
    static constexpr std::uint8_t set_mode = 0x2A; // the SM byte
    static constexpr std::uint8_t absolute_point = 0x00;
    static constexpr std::uint8_t absolute_vector = 0x02;
    static constexpr std::uint8_t incremental_point = 0x04;
    static constexpr std::uint8_t incremental_vector = 0x05;
    static constexpr std::uint8_t character_basic = 0x40;
    static constexpr std::uint8_t character_large = 0x41;
    static constexpr std::uint8_t character_basic_protected = 0x44;
    static constexpr std::uint8_t character_large_protected = 0x45;
    static constexpr std::uint8_t no_operation = 0x80;
    static constexpr std::uint8_t end_order_sequence = 0x81;
    static constexpr std::uint8_t start_regeneration_timer = 0x82;
    static constexpr std::uint8_t defer_detects = 0x83;            // GDRD
    static constexpr std::uint8_t enable_switch_detect = 0x84;     // GESD (reconstructed code)
    static constexpr std::uint8_t enable_no_switch_detect = 0x85;  // GENSD (reconstructed)
    static constexpr std::uint8_t permit_detect_interrupts = 0x86; // GPDI (reconstructed)
    static constexpr std::uint8_t disable_detects = 0x87;          // (reconstructed)
    static constexpr std::uint8_t no_operation_4 = 0xC0;
    static constexpr std::uint8_t store_xy = 0xC8;               // + address (reconstructed code)
    static constexpr std::uint8_t move_immediate_address = 0xEB; // GMVA + address + value
    static constexpr std::uint8_t move_immediate_data = 0xEC;    // GMVD + address + value
    static constexpr std::uint8_t transfer_on_detect = 0xFD;     // GTDD (reconstructed code)
    static constexpr std::uint8_t transfer_on_no_detect = 0xFE;  // GTND (reconstructed code)
    static constexpr std::uint8_t transfer = 0xFF;               // + address

    // Length in bytes by mode-control byte (GSP ORGEN: to X'BF' 2, X'C0'-X'EA' 4, X'EB'-X'EC'
    // 6, above 4).
    static constexpr std::uint16_t length(std::uint8_t mc) {
        if (mc <= 0xBF) {
            return 2;
        }
        if (mc == 0xEB || mc == 0xEC) {
            return 6;
        }
        return 4;
    }
};

// Sense byte 1: what stopped regeneration.
struct Sense1 {
    static constexpr std::uint8_t light_pen_detect = 0x80;        // GSP IGG019OE
    static constexpr std::uint8_t end_order_sequence = 0x40;      // GSP IGG019OE
    static constexpr std::uint8_t detect_in_character = 0x20;     // GSP IFFACA08
    static constexpr std::uint8_t invalid_order = 0x10;           // reconstructed
    static constexpr std::uint8_t coordinate_out_of_range = 0x08; // reconstructed
    static constexpr std::uint8_t address_out_of_buffer = 0x04;   // reconstructed
};

struct RegenerationTiming {
    emu::Ticks byte_pair_ns = 2'000;        // buffer fetch, 2 us a byte pair (GA27-2721 p.27)
    emu::Ticks intensify_ns = 1'000;        // per unblanked point (p.27)
    emu::Ticks character_stroke_ns = 2'000; // per generator stroke or advance (reconstructed)
    emu::Ticks buffer_store_ns =
        2'000; // a halfword stored by a move or store order (reconstructed)
};

// Beam positioning time for a move whose larger axis change is n raster units (GA27-2721 p.27):
// 8 us up to 16 RU, then 8 + 92 (n - 16) / 1007 us, rounded to the nearest nanosecond.
constexpr emu::Ticks positioning_ns(std::uint32_t n) {
    if (n <= 16) {
        return 8'000;
    }
    return 8'000 + (92'000ULL * (n - 16) + 503) / 1007;
}

struct PassSetup {
    std::uint16_t origin = 0; // the address regeneration was started at
    emu::Ticks limit_ns = 0;  // no item may end after this (pass-relative)
    RegenerationEnd limit_end = RegenerationEnd::timeout;
    bool has_cursor = false;
    std::uint16_t cursor = 0;
    bool incremental_feature = true;
    bool character_generator = true;
    PenInput pen{};
    RegenerationTiming timing{};
};

struct PassResult {
    Regeneration regeneration; // strokes and the report (refresh period filled in by the device)
    BeamState end{};
    RegenerationEnd ended_by = RegenerationEnd::timer;
    emu::Ticks duration_ns = 0;
    // Halfwords the pass stored (move immediate, store X-Y), in order: applied at its end.
    std::vector<std::pair<std::uint16_t, std::uint16_t>> writes;
    std::uint8_t sense1 = 0; // for a pass that stopped regeneration with an attention
    std::uint16_t sense_address = 0;
    bool cursor_drawn = false; // the cursor byte was drawn in character mode
    bool cursor_unprotected = false;
};

// Runs one pass over buffer from state. Never throws on any buffer contents; always ends
// (at the next timer order, the origin, a stop condition, or setup.limit_ns).
PassResult run_regeneration(std::span<const std::uint8_t> buffer, const BeamState& state,
                            const PassSetup& setup);

// True when the item at the state's address (made even) is a Start Regeneration Timer order.
bool at_timer_order(std::span<const std::uint8_t> buffer, const BeamState& state);

// Squared-distance test of the pen against a stroke (integer arithmetic).
bool pen_sees(const PenInput& pen, const Stroke& stroke);

} // namespace dev
