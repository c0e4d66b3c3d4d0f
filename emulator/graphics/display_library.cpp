// The 2250 graphics library on the supervisor; see display_library.h for the decisions (the face,
// the orders, the cost per point). Orders and data follow GSP (docs/display-2250.md, "Orders");
// the channel program is GAM's write with restart (docs/display-2250.md, "Channel commands").
#include "emulator/graphics/display_library.h"

#include "devices/display_2250/display_2250_font.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace emu::graphics {

namespace {

using Order = dev::Order;

// CALL linkage of 44PS FORTRAN (as the CalComp library charges it).
constexpr std::array call_profile{OpCount{Op::L, 3}, OpCount{Op::BALR, 1}, OpCount{Op::STM, 1},
                                  OpCount{Op::LM, 1}, OpCount{Op::BCR_taken, 1}};
// Packing and storing one X,Y datum.
constexpr std::array datum_profile{OpCount{Op::O, 1}, OpCount{Op::STH, 2}, OpCount{Op::LA, 1},
                                   OpCount{Op::C, 1}, OpCount{Op::BC_not_taken, 1}};
constexpr std::array order_profile{OpCount{Op::LH, 1}, OpCount{Op::STH, 1}, OpCount{Op::LA, 1},
                                   OpCount{Op::C, 1}, OpCount{Op::BC_not_taken, 1}};
// STPOS: the two arguments stored as the pen.
constexpr std::array move_profile{OpCount{Op::LE, 2}, OpCount{Op::STE, 2}};
// A marker's four ends from its centre.
constexpr std::array marker_profile{OpCount{Op::AH, 2}, OpCount{Op::SH, 2}};
// Per character: fetch it, look it up in the generator's table, store it.
constexpr std::array character_profile{OpCount{Op::IC, 2}, OpCount{Op::LTR, 1},
                                       OpCount{Op::BC_not_taken, 1}, OpCount{Op::STC, 1},
                                       OpCount{Op::BCT, 1}};
constexpr std::array ccw_profile{OpCount{Op::ST, 2}, OpCount{Op::LA, 2}};

constexpr std::uint8_t write_buffer = 0x01;
constexpr std::uint8_t set_address_stop = 0x07;
constexpr std::uint8_t set_address_start = 0x27;
constexpr std::uint32_t ccw_area_bytes = 32; // three CCWs and the buffer address halfword
constexpr std::uint32_t address_offset = 24;
constexpr std::uint16_t blank_bit = 0x4000;

std::string hex(std::uint32_t v, int digits) {
    std::array<char, 16> text{};
    std::snprintf(text.data(), text.size(), "X'%0*X'", digits, v);
    return text.data();
}

} // namespace

double character_pitch_inches() {
    return static_cast<double>(dev::Font2250::basic_pitch * units_per_raster_unit) / units_per_inch;
}

double character_height_inches() {
    return static_cast<double>(dev::Font2250::basic_cell * units_per_raster_unit) / units_per_inch;
}

BufferOverflow::BufferOverflow(std::uint32_t bytes_needed, std::uint32_t capacity)
    : GraphicsError("2250 GRAPHIC DATA SET NEEDS " + std::to_string(bytes_needed) +
                    " BYTES; ITS BUFFER HOLDS " + std::to_string(capacity)),
      m_needed(bytes_needed), m_capacity(capacity) {}

bool ptext_drawable(std::uint8_t ebcdic) {
    return ebcdic == dev::Font2250::space_code || dev::Font2250::drawable(ebcdic);
}

DisplayLibrary::DisplayLibrary(Supervisor& supervisor, DeviceAddress display,
                               const dev::Display2250Instrument& instrument)
    : m_supervisor(supervisor), m_display(display), m_instrument(instrument),
      m_uncharged(supervisor.model()), m_fpu(supervisor), m_uncharged_fpu(m_uncharged) {}

void DisplayLibrary::require_open(std::string_view call) const {
    if (!m_open) {
        throw GraphicsError(std::string(call) + ": no graphic data set is open (begin first)");
    }
}

void DisplayLibrary::charge(std::span<const OpCount> profile) {
    if (m_pass == GdsPass::store) {
        m_supervisor.charge(profile);
    }
}

void DisplayLibrary::begin(std::uint32_t address, std::uint32_t capacity, GdsPass pass) {
    if (address % 2 != 0) {
        throw GraphicsError("INGDS: buffer address " + hex(address, 6) + " is odd");
    }
    const std::uint32_t limit = std::min(capacity, buffer_limit());
    if (limit < 8) {
        throw GraphicsError("INGDS: a buffer of " + std::to_string(capacity) +
                            " bytes holds no list (the timer, a mode and a transfer order)");
    }
    if (pass == GdsPass::store && address + limit > m_supervisor.storage().size()) {
        throw GraphicsError("INGDS: buffer " + hex(address, 6) + " + " + std::to_string(limit) +
                            " is past the end of storage");
    }
    m_pass = pass;
    m_open = true;
    m_address = address;
    m_capacity = limit;
    m_mode = Mode::none;
    m_pen = ScreenPen{}; // the default viewport (its map a constant) and the pen at (0, 0)
    m_viewport = Viewport{};
    m_beam_known = false;
    m_counts = GdsCounts{};
    charge(call_profile);
    count_call();
    emit_order(Order::start_regeneration_timer);
}

void DisplayLibrary::set_viewport(const Viewport& viewport) {
    require_open("SGDSL");
    const auto bad = [](const Rect& r) { return !(r.width() > 0) || !(r.height() > 0); };
    if (bad(viewport.window) || bad(viewport.screen)) {
        throw GraphicsError("SGDSL: a viewport's window and screen need width and height > 0");
    }
    const Rect& s = viewport.screen;
    if (!face.contains(s.left, s.bottom) || !face.contains(s.right, s.top)) {
        throw GraphicsError("SGDSL: the screen rectangle is not on the 12 x 12 inch face");
    }
    charge(call_profile);
    count_call();
    m_pen.set_map(ViewportMap::compute(fpu(), viewport));
    m_viewport = viewport;
}

void DisplayLibrary::count_call() {
    if (m_pass == GdsPass::store) {
        ++m_counters.calls;
    }
}

void DisplayLibrary::reserve(std::uint32_t bytes) {
    if (m_pass == GdsPass::store && m_counts.bytes + bytes > m_capacity) {
        throw BufferOverflow(m_counts.bytes + bytes, m_capacity);
    }
}

void DisplayLibrary::store16(std::uint16_t value) {
    if (m_pass == GdsPass::store) {
        m_supervisor.storage().store_u16(m_address + m_counts.bytes, value);
    }
    m_counts.bytes += 2;
}

void DisplayLibrary::emit_order(std::uint8_t mode_byte) {
    const std::uint16_t length = Order::length(mode_byte);
    reserve(length);
    charge(order_profile);
    store16(static_cast<std::uint16_t>((Order::set_mode << 8) | mode_byte));
    for (std::uint16_t k = 2; k < length; k += 2) {
        store16(0); // the operand: the transfer's address 0, the start of the list
    }
    ++m_counts.orders;
}

void DisplayLibrary::emit_datum(std::int32_t x, std::int32_t y, bool blank) {
    reserve(4);
    charge(datum_profile);
    store16(static_cast<std::uint16_t>(x | (blank ? blank_bit : 0)));
    store16(static_cast<std::uint16_t>(y));
}

void DisplayLibrary::set_mode(Mode mode) {
    if (m_mode == mode) {
        return;
    }
    switch (mode) {
    case Mode::vector:
        emit_order(Order::absolute_vector);
        break;
    case Mode::point:
        emit_order(Order::absolute_point);
        break;
    case Mode::character:
        emit_order(Order::character_basic);
        break;
    case Mode::none:
        break;
    }
    m_mode = mode;
}

// A beam-off positioning: a datum with the blank bit, in vector or point mode (the device
// honours the bit in both, so no mode change is needed).
void DisplayLibrary::position(std::int32_t x, std::int32_t y) {
    if (m_beam_known && m_beam_x == x && m_beam_y == y) {
        return;
    }
    if (m_mode != Mode::vector && m_mode != Mode::point) {
        set_mode(Mode::vector);
    }
    emit_datum(x, y, true);
    ++m_counts.moves;
    m_beam_known = true;
    m_beam_x = x;
    m_beam_y = y;
}

void DisplayLibrary::vector_units(std::int32_t x0, std::int32_t y0, std::int32_t x1,
                                  std::int32_t y1) {
    set_mode(Mode::vector);
    position(x0, y0);
    emit_datum(x1, y1, false);
    ++m_counts.vectors;
    m_beam_known = true;
    m_beam_x = x1;
    m_beam_y = y1;
}

void DisplayLibrary::move(Real4 x, Real4 y) {
    require_open("STPOS");
    charge(call_profile);
    charge(move_profile);
    count_call();
    m_pen.move(ShortPoint{.x = x, .y = y});
}

void DisplayLibrary::draw(Real4 x, Real4 y) {
    require_open("PLINE");
    charge(call_profile);
    count_call();
    bool cut = false;
    const std::optional<UnitSegment> s = m_pen.draw(fpu(), ShortPoint{.x = x, .y = y}, cut);
    if (cut) {
        ++m_counts.clipped;
    }
    if (s) {
        vector_units(s->from.x, s->from.y, s->to.x, s->to.y);
    }
}

// The part PPNT and MARKER share: the call charged, the pen moved, its units; nullopt (counted
// as cut) when it falls outside the scissor.
std::optional<UnitPoint> DisplayLibrary::pen_at(std::string_view call, Real4 x, Real4 y) {
    require_open(call);
    charge(call_profile);
    count_call();
    const std::optional<UnitPoint> u = m_pen.at(fpu(), ShortPoint{.x = x, .y = y});
    if (!u) {
        ++m_counts.clipped;
    }
    return u;
}

void DisplayLibrary::point(Real4 x, Real4 y) {
    const std::optional<UnitPoint> u = pen_at("PPNT", x, y);
    if (!u) {
        return;
    }
    set_mode(Mode::point);
    emit_datum(u->x, u->y, false);
    ++m_counts.points;
    m_beam_known = true;
    m_beam_x = u->x;
    m_beam_y = u->y;
}

void DisplayLibrary::marker(Real4 x, Real4 y) {
    const std::optional<UnitPoint> c = pen_at("MARKER", x, y);
    if (!c) {
        return;
    }
    charge(marker_profile);
    const auto at = [](std::int32_t w) { return std::clamp(w, 0, face_units); };
    vector_units(at(c->x - marker_half_units), c->y, at(c->x + marker_half_units), c->y);
    vector_units(c->x, at(c->y - marker_half_units), c->x, at(c->y + marker_half_units));
    ++m_counts.markers;
}

void DisplayLibrary::text(Real4 x, Real4 y, std::string_view latin1) {
    require_open("PTEXT");
    charge(call_profile);
    count_call();
    m_pen.move(ShortPoint{.x = x, .y = y});
    if (latin1.empty()) {
        return;
    }
    const ShortPoint f = m_pen.map().map(fpu(), ShortPoint{.x = x, .y = y});
    if (!short_inside(fpu(), face_short, f)) {
        throw GraphicsError("PTEXT '" + std::string(latin1) + "': its position is off the face");
    }
    for (std::size_t i = 0; i < latin1.size(); ++i) {
        const std::uint8_t code = ascii_to_ebcdic(latin1[i]);
        if (!ptext_drawable(code)) {
            throw GraphicsError("PTEXT '" + std::string(latin1) + "': character " +
                                std::to_string(i + 1) + " (EBCDIC " + hex(code, 2) +
                                ") is not in the 2250's character set");
        }
    }
    position(to_units(fpu(), f.x), to_units(fpu(), f.y));
    set_mode(Mode::character);
    const auto n = static_cast<std::uint32_t>(latin1.size());
    reserve((n + 1) / 2 * 2);
    for (std::uint32_t i = 0; i < n; i += 2) {
        charge(character_profile);
        const std::uint8_t first = ascii_to_ebcdic(latin1[i]);
        std::uint8_t second = dev::Font2250::null_code; // pads the text to a halfword
        if (i + 1 < n) {
            charge(character_profile);
            second = ascii_to_ebcdic(latin1[i + 1]);
        }
        store16(static_cast<std::uint16_t>((first << 8) | second));
    }
    m_counts.characters += n;
    m_beam_known = false; // the generator moved the beam along the line
}

std::uint32_t DisplayLibrary::end() {
    require_open("ENDGDS");
    charge(call_profile);
    count_call();
    emit_order(Order::transfer);
    m_open = false;
    if (m_pass == GdsPass::store) {
        m_stored_address = m_address;
        m_stored_bytes = m_counts.bytes;
        ++m_counters.data_sets;
    }
    return m_counts.bytes;
}

Ticks DisplayLibrary::execute() {
    if (m_open) {
        throw GraphicsError("EXEC: the graphic data set is still open (end it first)");
    }
    if (!m_stored_address) {
        throw GraphicsError("EXEC: no graphic data set has been stored");
    }
    m_supervisor.charge(call_profile);
    ++m_counters.calls;
    if (m_ccw == 0) {
        m_ccw = m_supervisor.allocate_resident("2250 CCW", ccw_area_bytes);
    }
    CoreStorage& core = m_supervisor.storage();
    const std::uint32_t address_field = m_ccw + address_offset;
    core.store_u16(address_field, 0); // the list starts at buffer address 0
    m_supervisor.charge(ccw_profile);
    m_supervisor.charge(ccw_profile);
    m_supervisor.charge(ccw_profile);
    ChannelProgramWriter program(core, m_ccw, address_offset);
    program.add(set_address_stop, address_field, Ccw::chain_command, 2);
    program.add(write_buffer, *m_stored_address, Ccw::chain_command,
                static_cast<std::uint16_t>(m_stored_bytes));
    program.add(set_address_start, address_field, 0, 2);
    const Ticks before = m_supervisor.now();
    const IoResult result = m_supervisor.execute(m_display, m_ccw);
    m_counters.io_wait_ns += m_supervisor.now() - before;
    if (!result.ok()) {
        throw DisplayIoError("EXEC: loading " + std::to_string(m_stored_bytes) +
                             " bytes into the 2250 at " + m_display.text() + " ended " +
                             result.describe());
    }
    ++m_counters.loads;
    m_counters.bytes_loaded += m_stored_bytes;
    m_regenerations_at_load = m_instrument.regenerations();
    return result.elapsed_ns();
}

Ticks DisplayLibrary::execute_list(std::uint32_t address, std::uint32_t bytes) {
    if (m_open) {
        throw GraphicsError("EXEC: a graphic data set is open (end it first)");
    }
    if (bytes == 0 || bytes > buffer_limit() || address % 2 != 0) {
        throw GraphicsError("EXEC: a list of " + std::to_string(bytes) + " bytes at " +
                            std::to_string(address) + " does not fit the 2250's " +
                            std::to_string(buffer_limit()) + "-byte buffer on a halfword boundary");
    }
    m_stored_address = address;
    m_stored_bytes = bytes;
    return execute();
}

RegenerationFigures DisplayLibrary::measure() {
    const dev::Display2250Config& config = m_instrument.config();
    const Ticks limit = m_supervisor.now() + 2 * (config.pass_limit_ns + config.timer_period_ns);
    EventLoop& loop = m_supervisor.loop();
    // The second pass: the first begins with the beam where the previous list left it, every
    // later one where this list leaves it, so the second is the one that repeats.
    while (m_instrument.regenerations() < m_regenerations_at_load + 2) {
        if (!m_instrument.regenerating() || loop.now() > limit || !loop.run_next()) {
            throw GraphicsError("MEASURE: the 2250 finished no regeneration of the loaded list");
        }
    }
    const dev::RegenerationReport& r = m_instrument.last_regeneration().report;
    return RegenerationFigures{.regeneration_ns = r.regeneration_ns,
                               .refresh_period_ns = r.refresh_period_ns,
                               .refresh_millihertz = r.refresh_millihertz,
                               .flicker = r.flicker,
                               .strokes = r.strokes,
                               .characters = r.characters,
                               .bytes_executed = r.bytes_executed,
                               .orders_executed = r.orders_executed,
                               .ended_by = r.ended_by};
}

} // namespace emu::graphics
