// IBM 2250 Display Unit Model 1: order decoding and the regeneration pass; see
// display_2250_orders.h. Orders and data formats follow GSP/GAM (docs/display-2250.md, "Orders":
// SM X'2A' + mode byte, order lengths, 12-bit absolute coordinates with the blank bit
// X'40', incremental bytes shifted left one with the low X bit 1 and the blank bit in the low Y
// bit) and the 2250 Model 3 Component Description GA27-2721 (pp.12, 21-26, 27, 41: character
// spacing and wrap, light-pen orders, timing). Codes GSP does not show are reconstructed and
// listed in docs/display-2250.md.
#include "devices/display_2250/display_2250_orders.h"

#include "devices/display_2250/display_2250_font.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

namespace dev {

namespace {

constexpr int raster_max = raster_units - 1;

std::uint16_t clamp_raster(int v) {
    return static_cast<std::uint16_t>(std::clamp(v, 0, raster_max));
}

std::uint32_t larger_change(int x0, int y0, int x1, int y1) {
    return static_cast<std::uint32_t>(std::max(std::abs(x1 - x0), std::abs(y1 - y0)));
}

class Pass {
public:
    Pass(std::span<const std::uint8_t> buffer, const BeamState& state, const PassSetup& setup)
        : m_buffer(buffer), m_mem(buffer.data()), m_size(static_cast<std::uint32_t>(buffer.size())),
          m_setup(setup) {
        m_result.end = state;
    }

    PassResult run();

private:
    struct Stop {
        RegenerationEnd why;
    };

    std::uint16_t read16(std::uint32_t address) const {
        const std::uint32_t a = address % m_size;
        return static_cast<std::uint16_t>((m_mem[a] << 8) | m_mem[(a + 1) % m_size]);
    }
    void store16(std::uint16_t address, std::uint16_t value) {
        if (m_local.empty()) {
            m_local.assign(m_buffer.begin(), m_buffer.end());
            m_mem = m_local.data();
        }
        m_undo.emplace_back(address, read16(address));
        m_local[address] = static_cast<std::uint8_t>(value >> 8);
        m_local[address + 1u] = static_cast<std::uint8_t>(value);
        m_result.writes.emplace_back(address, value);
    }
    std::uint16_t advance(std::uint16_t address, std::uint32_t bytes) const {
        return static_cast<std::uint16_t>((address + bytes) % m_size);
    }
    void fail(RegenerationEnd why, std::uint8_t sense1, std::uint16_t at) {
        m_stop = Stop{why};
        m_result.sense1 = sense1;
        m_result.sense_address = at;
        state().address = at;
    }
    BeamState& state() { return m_result.end; }
    RegenerationReport& report() { return m_result.regeneration.report; }

    // Each returns the item's time; effects go into the state, strokes and counters.
    emu::Ticks order(std::uint16_t at, std::uint8_t mc);
    emu::Ticks data_item(std::uint16_t at, std::uint16_t word); // by the mode set
    // What an item changed, to take it back when it would end past the pass's limit.
    struct ItemMark {
        BeamState state;
        RegenerationReport counters;
        std::size_t strokes = 0;
        std::size_t writes = 0;
    };
    void take_back(const ItemMark& mark);
    // An order's groups: each does its order, or says it is not one of its group. `ended`:
    // the order stopped regeneration and counted itself.
    enum class OrderDone { done, ended, invalid, address_fault, not_mine };
    OrderDone mode_order(std::uint8_t mc, std::uint16_t length, std::uint16_t next);
    OrderDone detect_order(std::uint8_t mc, std::uint16_t length, std::uint16_t next);
    OrderDone buffer_order(std::uint16_t at, std::uint8_t mc, std::uint16_t& next,
                           emu::Ticks& cost);
    emu::Ticks absolute(std::uint16_t at, std::uint16_t xw);
    emu::Ticks incremental(std::uint16_t at, std::uint16_t word);
    emu::Ticks characters(std::uint16_t at, std::uint16_t word);
    emu::Ticks new_line();
    emu::Ticks draw_character(std::uint16_t at, std::uint8_t code);
    // Adds a lit stroke; true when a detect stops regeneration here.
    bool add_stroke(Stroke stroke, std::uint16_t at, bool in_character);

    std::span<const std::uint8_t> m_buffer;
    const std::uint8_t* m_mem;
    std::vector<std::uint8_t> m_local; // copy-on-write when the pass stores into the buffer
    std::uint32_t m_size;
    const PassSetup& m_setup;
    PassResult m_result;
    std::optional<Stop> m_stop;
    emu::Ticks m_now = 0; // pass-relative time at the start of the item being executed
    emu::Ticks m_item_elapsed = 0;
    std::vector<std::pair<std::uint16_t, std::uint16_t>> m_undo;
};

bool Pass::add_stroke(Stroke stroke, std::uint16_t at, bool in_character) {
    BeamState& s = state();
    stroke.detectable = s.pen != PenEnable::off;
    stroke.buffer_address = at;
    stroke.at_ns = m_now + m_item_elapsed;
    m_result.regeneration.strokes.push_back(stroke);
    const PenInput& pen = m_setup.pen;
    if (!stroke.detectable || !pen.present ||
        (s.pen == PenEnable::switch_required && !pen.switch_pressed) || !pen_sees(pen, stroke)) {
        return false;
    }
    const std::uint8_t bits = static_cast<std::uint8_t>(
        Sense1::light_pen_detect | (in_character ? Sense1::detect_in_character : 0));
    if (s.defer) {
        if (!s.detect_pending) {
            s.detect_pending = true;
            s.pending_address = at;
            s.pending_in_character = in_character;
        }
        return false;
    }
    fail(RegenerationEnd::light_pen_detect, bits, at);
    return true;
}

emu::Ticks Pass::order(std::uint16_t at, std::uint8_t mc) {
    const RegenerationTiming& tm = m_setup.timing;
    const std::uint16_t length = Order::length(mc);
    emu::Ticks cost = (length / 2) * tm.byte_pair_ns;
    std::uint16_t next = advance(at, length);
    OrderDone done = mode_order(mc, length, next);
    if (done == OrderDone::not_mine) {
        done = detect_order(mc, length, next);
    }
    if (done == OrderDone::not_mine) {
        done = buffer_order(at, mc, next, cost);
    }
    switch (done) {
    case OrderDone::done:
        break;
    case OrderDone::ended:
        return cost;
    case OrderDone::address_fault:
        report().bytes_executed += length;
        fail(RegenerationEnd::address_out_of_buffer, Sense1::address_out_of_buffer, at);
        return cost;
    case OrderDone::not_mine:
    case OrderDone::invalid:
        report().bytes_executed += 2;
        fail(RegenerationEnd::invalid_order, Sense1::invalid_order, at);
        return tm.byte_pair_ns;
    }
    report().bytes_executed += length;
    ++report().orders_executed;
    state().address = next;
    return cost;
}

Pass::OrderDone Pass::mode_order(std::uint8_t mc, std::uint16_t length, std::uint16_t next) {
    BeamState& s = state();
    switch (mc) {
    case Order::absolute_point:
        s.mode = DisplayMode::absolute_point;
        return OrderDone::done;
    case Order::absolute_vector:
        s.mode = DisplayMode::absolute_vector;
        return OrderDone::done;
    case Order::incremental_point:
    case Order::incremental_vector:
        if (!m_setup.incremental_feature) {
            return OrderDone::invalid;
        }
        s.mode = mc == Order::incremental_point ? DisplayMode::incremental_point
                                                : DisplayMode::incremental_vector;
        return OrderDone::done;
    case Order::character_basic:
    case Order::character_large:
    case Order::character_basic_protected:
    case Order::character_large_protected:
        if (!m_setup.character_generator) {
            return OrderDone::invalid;
        }
        s.mode = DisplayMode::character;
        s.large = (mc & 0x01) != 0;
        s.protect = (mc & 0x04) != 0;
        return OrderDone::done;
    case Order::no_operation:
    case Order::no_operation_4:
        return OrderDone::done;
    case Order::end_order_sequence:
        report().bytes_executed += length;
        ++report().orders_executed;
        fail(RegenerationEnd::end_order_sequence, Sense1::end_order_sequence, next);
        return OrderDone::ended;
    case Order::start_regeneration_timer:
        s.timer_seen = true; // only ever the first item of a pass: the device timed the wait
        return OrderDone::done;
    default:
        return OrderDone::not_mine;
    }
}

Pass::OrderDone Pass::detect_order(std::uint8_t mc, std::uint16_t length, std::uint16_t next) {
    BeamState& s = state();
    switch (mc) {
    case Order::defer_detects:
        s.defer = true;
        return OrderDone::done;
    case Order::enable_switch_detect:
        s.pen = PenEnable::switch_required;
        return OrderDone::done;
    case Order::enable_no_switch_detect:
        s.pen = PenEnable::no_switch;
        return OrderDone::done;
    case Order::permit_detect_interrupts:
        s.defer = false;
        if (s.detect_pending) {
            s.detect_pending = false;
            report().bytes_executed += length;
            ++report().orders_executed;
            const auto bits = static_cast<std::uint8_t>(
                Sense1::light_pen_detect |
                (s.pending_in_character ? Sense1::detect_in_character : 0));
            fail(RegenerationEnd::light_pen_detect, bits, s.pending_address);
            s.address = next;
            return OrderDone::ended;
        }
        return OrderDone::done;
    case Order::disable_detects:
        s.pen = PenEnable::off;
        s.detect_pending = false;
        return OrderDone::done;
    default:
        return OrderDone::not_mine;
    }
}

Pass::OrderDone Pass::buffer_order(std::uint16_t at, std::uint8_t mc, std::uint16_t& next,
                                   emu::Ticks& cost) {
    BeamState& s = state();
    const RegenerationTiming& tm = m_setup.timing;
    const auto to = static_cast<std::uint16_t>(read16(at + 2u) & 0xFFFE);
    switch (mc) {
    case Order::store_xy:
        if (to + 4u > m_size) {
            return OrderDone::address_fault;
        }
        store16(to, static_cast<std::uint16_t>(s.x << 2));
        store16(static_cast<std::uint16_t>(to + 2), static_cast<std::uint16_t>(s.y << 2));
        cost += 2 * tm.buffer_store_ns;
        return OrderDone::done;
    case Order::move_immediate_address:
    case Order::move_immediate_data:
        if (to + 2u > m_size) {
            return OrderDone::address_fault;
        }
        store16(to, read16(at + 4u));
        cost += tm.buffer_store_ns;
        return OrderDone::done;
    case Order::transfer:
    case Order::transfer_on_detect:
    case Order::transfer_on_no_detect: {
        if (to >= m_size) {
            return OrderDone::address_fault;
        }
        const bool take = mc == Order::transfer ||
                          (mc == Order::transfer_on_detect ? s.detect_pending : !s.detect_pending);
        if (mc != Order::transfer) {
            s.detect_pending = false;
        }
        if (take) {
            next = to;
        }
        return OrderDone::done;
    }
    default:
        return OrderDone::not_mine;
    }
}

emu::Ticks Pass::absolute(std::uint16_t at, std::uint16_t xw) {
    BeamState& s = state();
    const RegenerationTiming& tm = m_setup.timing;
    const std::uint16_t yw = read16(at + 2u);
    report().bytes_executed += 4;
    const emu::Ticks fetch = 2 * tm.byte_pair_ns;
    // X: bits 4-15 the 12-bit value, X'4000' the blank bit; X'B000' and Y's top four bits
    // are no part of the format.
    if ((xw & 0xB000) != 0 || (yw & 0xF000) != 0) {
        fail(RegenerationEnd::coordinate_out_of_range, Sense1::coordinate_out_of_range, at);
        return fetch;
    }
    const bool blank = (xw & 0x4000) != 0;
    const auto nx = static_cast<std::uint16_t>((xw & 0x0FFF) >> 2);
    const auto ny = static_cast<std::uint16_t>((yw & 0x0FFF) >> 2);
    const bool point = s.mode == DisplayMode::absolute_point;
    const emu::Ticks move = positioning_ns(larger_change(s.x, s.y, nx, ny));
    emu::Ticks cost = std::max(fetch, move) + (point && !blank ? tm.intensify_ns : 0);
    const Stroke stroke = point ? Stroke{.x0 = nx, .y0 = ny, .x1 = nx, .y1 = ny}
                                : Stroke{.x0 = s.x, .y0 = s.y, .x1 = nx, .y1 = ny};
    s.x = nx;
    s.y = ny;
    s.address = advance(at, 4);
    if (!blank) {
        add_stroke(stroke, at, false);
    }
    return cost;
}

emu::Ticks Pass::incremental(std::uint16_t at, std::uint16_t word) {
    BeamState& s = state();
    const RegenerationTiming& tm = m_setup.timing;
    report().bytes_executed += 2;
    const auto xb = static_cast<std::uint8_t>(word >> 8);
    const auto yb = static_cast<std::uint8_t>(word);
    if ((xb & 0x01) == 0) {
        fail(RegenerationEnd::coordinate_out_of_range, Sense1::coordinate_out_of_range, at);
        return tm.byte_pair_ns;
    }
    const int dx = static_cast<std::int8_t>(xb) >> 1;
    const int dy = static_cast<std::int8_t>(yb & 0xFE) >> 1;
    const bool blank = (yb & 0x01) != 0;
    const int nx = s.x + dx;
    const int ny = s.y + dy;
    if (nx < 0 || nx > raster_max || ny < 0 || ny > raster_max) {
        fail(RegenerationEnd::coordinate_out_of_range, Sense1::coordinate_out_of_range, at);
        return tm.byte_pair_ns;
    }
    const bool point = s.mode == DisplayMode::incremental_point;
    const emu::Ticks move = positioning_ns(larger_change(s.x, s.y, nx, ny));
    const emu::Ticks cost =
        std::max(tm.byte_pair_ns, move) + (point && !blank ? tm.intensify_ns : 0);
    const auto ux = static_cast<std::uint16_t>(nx);
    const auto uy = static_cast<std::uint16_t>(ny);
    const Stroke stroke = point ? Stroke{.x0 = ux, .y0 = uy, .x1 = ux, .y1 = uy}
                                : Stroke{.x0 = s.x, .y0 = s.y, .x1 = ux, .y1 = uy};
    s.x = ux;
    s.y = uy;
    s.address = advance(at, 2);
    if (!blank) {
        add_stroke(stroke, at, false);
    }
    return cost;
}

emu::Ticks Pass::new_line() {
    BeamState& s = state();
    const int line = s.large ? Font2250::large_line : Font2250::basic_line;
    int y = s.y - line;
    if (y < line) {
        y = raster_max; // below the last line: back to the top (GA27-2721 p.12)
    }
    const emu::Ticks flyback = positioning_ns(larger_change(s.x, s.y, 0, y));
    s.x = 0;
    s.y = static_cast<std::uint16_t>(y);
    return flyback;
}

emu::Ticks Pass::draw_character(std::uint16_t at, std::uint8_t code) {
    BeamState& s = state();
    const RegenerationTiming& tm = m_setup.timing;
    const int scale = s.large ? Font2250::large_scale : Font2250::basic_scale;
    const int pitch = s.large ? Font2250::large_pitch : Font2250::basic_pitch;
    const int cell = s.large ? Font2250::large_cell : Font2250::basic_cell;
    const int limit = s.large ? Font2250::large_right_limit : Font2250::basic_right_limit;
    emu::Ticks spent = 0;
    if (s.x + cell / 2 > limit) {
        spent += new_line();
    }
    if (m_setup.has_cursor && m_setup.cursor == at) {
        m_result.cursor_drawn = true;
        m_result.cursor_unprotected = !s.protect;
    }
    // The beam position is the top left of the character cell.
    const int left = s.x;
    const int top = s.y;
    auto px = [&](int gx) { return clamp_raster(left + gx * scale); };
    auto py = [&](int gy) { return clamp_raster(top - (Font2250::grid_height - gy) * scale); };
    const auto strokes = Font2250::glyph(code);
    if (!strokes.empty()) {
        ++report().characters;
    }
    // Strokes are timed from the start of the character; the item's own offset is added later.
    const emu::Ticks base = m_item_elapsed;
    for (const GlyphStroke& g : strokes) {
        m_item_elapsed = base + spent;
        spent += tm.character_stroke_ns;
        if (add_stroke(Stroke{.x0 = px(g.x0), .y0 = py(g.y0), .x1 = px(g.x1), .y1 = py(g.y1)}, at,
                       true)) {
            s.x = clamp_raster(left + pitch);
            m_item_elapsed = base;
            return spent;
        }
    }
    if (m_setup.has_cursor && m_setup.cursor == at) {
        // The cursor: a bar under the cell.
        m_item_elapsed = base + spent;
        spent += tm.character_stroke_ns;
        const std::uint16_t under = clamp_raster(top - (Font2250::grid_height + 1) * scale);
        Stroke bar{.x0 = px(0), .y0 = under, .x1 = px(Font2250::grid_width), .y1 = under};
        bar.detectable = false;
        bar.buffer_address = at;
        bar.at_ns = m_now + m_item_elapsed;
        m_result.regeneration.strokes.push_back(bar);
    }
    m_item_elapsed = base;
    spent += tm.character_stroke_ns; // the advance to the next cell
    s.x = clamp_raster(left + pitch);
    return spent;
}

emu::Ticks Pass::characters(std::uint16_t at, std::uint16_t word) {
    BeamState& s = state();
    const RegenerationTiming& tm = m_setup.timing;
    report().bytes_executed += 2;
    s.address = advance(at, 2);
    emu::Ticks spent = 0;
    for (std::uint16_t k = 0; k < 2; ++k) {
        const auto code = static_cast<std::uint8_t>(k == 0 ? word >> 8 : word);
        const auto byte_address = static_cast<std::uint16_t>(at + k);
        if (code == Font2250::null_code) {
            continue;
        }
        m_item_elapsed = spent;
        if (code == Font2250::new_line_code) {
            spent += new_line();
            continue;
        }
        spent += draw_character(byte_address, code);
        if (m_stop) {
            // A detect: the address register holds the halfword of the detected character.
            s.address = at;
            break;
        }
    }
    m_item_elapsed = 0;
    return std::max(tm.byte_pair_ns, spent);
}

emu::Ticks Pass::data_item(std::uint16_t at, std::uint16_t word) {
    BeamState& s = state();
    switch (s.mode) {
    case DisplayMode::none:
        // After a start or reset, data is skipped until an order (GA27-2721 p.37).
        report().bytes_executed += 2;
        s.address = advance(at, 2);
        return m_setup.timing.byte_pair_ns;
    case DisplayMode::absolute_point:
    case DisplayMode::absolute_vector:
        return absolute(at, word);
    case DisplayMode::incremental_point:
    case DisplayMode::incremental_vector:
        return incremental(at, word);
    case DisplayMode::character:
        return characters(at, word);
    }
    return 0;
}

void Pass::take_back(const ItemMark& mark) {
    state() = mark.state;
    report() = mark.counters;
    m_result.regeneration.strokes.resize(mark.strokes);
    m_result.writes.resize(mark.writes);
    for (auto it = m_undo.rbegin(); it != m_undo.rend(); ++it) {
        m_local[it->first] = static_cast<std::uint8_t>(it->second >> 8);
        m_local[it->first + 1u] = static_cast<std::uint8_t>(it->second);
    }
    m_result.sense1 = 0;
    m_stop.reset();
}

PassResult Pass::run() {
    BeamState& s = state();
    if ((s.address & 1) != 0) {
        s.address = advance(s.address, 1); // an odd start goes on to the next even address
    }
    s.address = static_cast<std::uint16_t>(s.address % m_size);
    report().start_address = s.address;
    std::uint32_t items = 0;
    RegenerationEnd why = RegenerationEnd::timer;
    for (;;) {
        const std::uint16_t at = s.address;
        if (items > 0 && !s.timer_seen && at == m_setup.origin) {
            why = RegenerationEnd::returned_to_start;
            break;
        }
        const std::uint16_t word = read16(at);
        const bool is_order = (word >> 8) == Order::set_mode;
        if (is_order && (word & 0xFF) == Order::start_regeneration_timer && items > 0) {
            why = RegenerationEnd::timer;
            break;
        }
        // Keep what is needed to take the item back if it would end past the limit.
        const ItemMark mark{s, report(), m_result.regeneration.strokes.size(),
                            m_result.writes.size()};
        m_undo.clear();
        m_item_elapsed = 0;
        const emu::Ticks cost =
            is_order ? order(at, static_cast<std::uint8_t>(word)) : data_item(at, word);
        if (m_now + cost > m_setup.limit_ns) {
            // The item would end after the limit: it does not happen in this pass.
            take_back(mark);
            why = m_setup.limit_end;
            break;
        }
        m_now += cost;
        ++items;
        if (m_stop) {
            why = m_stop->why;
            break;
        }
    }
    RegenerationReport& r = report();
    r.strokes = static_cast<std::uint32_t>(m_result.regeneration.strokes.size());
    r.regeneration_ns = m_now;
    r.ended_by = why;
    r.ended_by_timeout = why == RegenerationEnd::timeout;
    r.end_address = s.address;
    m_result.ended_by = why;
    m_result.duration_ns = m_now;
    return std::move(m_result);
}

} // namespace

PassResult run_regeneration(std::span<const std::uint8_t> buffer, const BeamState& state,
                            const PassSetup& setup) {
    Pass pass(buffer, state, setup);
    return pass.run();
}

bool at_timer_order(std::span<const std::uint8_t> buffer, const BeamState& state) {
    const std::size_t size = buffer.size();
    std::size_t a = state.address;
    if ((a & 1) != 0) {
        ++a;
    }
    a %= size;
    return buffer[a] == Order::set_mode &&
           buffer[(a + 1) % size] == Order::start_regeneration_timer;
}

bool pen_sees(const PenInput& pen, const Stroke& stroke) {
    const std::int64_t x0 = stroke.x0;
    const std::int64_t y0 = stroke.y0;
    const std::int64_t dx = std::int64_t{stroke.x1} - x0;
    const std::int64_t dy = std::int64_t{stroke.y1} - y0;
    const std::int64_t px = std::int64_t{pen.x} - x0;
    const std::int64_t py = std::int64_t{pen.y} - y0;
    const std::int64_t r2 = std::int64_t{pen.aperture} * pen.aperture;
    const std::int64_t length2 = dx * dx + dy * dy;
    const std::int64_t dot = px * dx + py * dy;
    if (length2 == 0 || dot <= 0) {
        return px * px + py * py <= r2;
    }
    if (dot >= length2) {
        const std::int64_t qx = px - dx;
        const std::int64_t qy = py - dy;
        return qx * qx + qy * qy <= r2;
    }
    const std::int64_t cross = px * dy - py * dx;
    return cross * cross <= r2 * length2;
}

} // namespace dev
