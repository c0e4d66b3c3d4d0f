// The IBM 2250 Display Unit Model 1 on a System/360 channel: commands, status, sense, the
// buffer, regeneration scheduling, attention and the keyboards; see display_2250.h. Command
// codes, sense bytes 1-3 and the manual-input bytes follow GAM (IGG019OA, IGG019OE) and GSP
// (IFFACA08); status follows the 2250 Model 3 Component Description GA27-2721 p.32 and p.59
// (docs/display-2250.md, "Channel commands" and "Status and sense").
#include "devices/display_2250/display_2250.h"

#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <string>
#include <utility>

namespace dev {

namespace {

constexpr emu::UnitStatus attention{emu::UnitStatus::attention};
constexpr emu::UnitStatus unit_check{emu::UnitStatus::unit_check};

bool stops_with_attention(RegenerationEnd why) {
    switch (why) {
    case RegenerationEnd::end_order_sequence:
    case RegenerationEnd::light_pen_detect:
    case RegenerationEnd::invalid_order:
    case RegenerationEnd::coordinate_out_of_range:
    case RegenerationEnd::address_out_of_buffer:
        return true;
    default:
        return false;
    }
}

bool is_error(RegenerationEnd why) {
    return why == RegenerationEnd::invalid_order ||
           why == RegenerationEnd::coordinate_out_of_range ||
           why == RegenerationEnd::address_out_of_buffer;
}

} // namespace

Display2250::Display2250(Display2250Config config) : m_config(config) {
    if (m_config.buffer_bytes != 4'096 && m_config.buffer_bytes != 8'192) {
        throw emu::ConfigError("2250: a buffer of " + std::to_string(m_config.buffer_bytes) +
                               " bytes was not offered (give 4096 or 8192)");
    }
    // Every time must be positive: with a byte-pair time of 0, say, a loop in the buffer would
    // never reach the pass limit and a pass would never end.
    const std::pair<const char*, emu::Ticks> times[] = {
        {"buffer_ns_per_byte", m_config.buffer_ns_per_byte},
        {"timer_period_ns", m_config.timer_period_ns},
        {"pass_limit_ns", m_config.pass_limit_ns},
        {"flicker_period_ns", m_config.flicker_period_ns},
        {"timing.byte_pair_ns", m_config.timing.byte_pair_ns},
        {"timing.intensify_ns", m_config.timing.intensify_ns},
        {"timing.character_stroke_ns", m_config.timing.character_stroke_ns},
        {"timing.buffer_store_ns", m_config.timing.buffer_store_ns},
    };
    for (const auto& [name, value] : times) {
        if (value == 0) {
            throw emu::ConfigError(std::string("2250: ") + name + " must be greater than 0");
        }
    }
    if (m_config.pass_limit_ns < m_config.timer_period_ns) {
        throw emu::ConfigError("2250: the pass limit must be at least the timer period");
    }
    m_buffer.assign(m_config.buffer_bytes, 0);
    m_pen.aperture = m_config.pen_aperture;
}

std::uint32_t Display2250::data_rate_bytes_per_s() const {
    return static_cast<std::uint32_t>(emu::ns_per_s / m_config.buffer_ns_per_byte);
}

void Display2250::keep_regenerations(std::size_t capacity) {
    m_keep_capacity = capacity;
    while (m_kept.size() > m_keep_capacity) {
        m_kept.pop_front();
    }
}

std::optional<Regeneration> Display2250::take_regeneration() {
    if (m_kept.empty()) {
        return std::nullopt;
    }
    Regeneration taken = std::move(m_kept.front());
    m_kept.pop_front();
    return taken;
}

// Light pen ---------------------------------------------------------------------------------

void Display2250::light_pen_at(std::uint16_t x, std::uint16_t y) {
    m_pen.present = true;
    m_pen.x = std::min<std::uint16_t>(x, raster_units - 1);
    m_pen.y = std::min<std::uint16_t>(y, raster_units - 1);
}

void Display2250::light_pen_away() {
    m_pen.present = false;
}

void Display2250::light_pen_switch(bool pressed) {
    m_pen.switch_pressed = pressed;
}

// Keyboards ---------------------------------------------------------------------------------

bool Display2250::indicator(int key) const {
    if (key < 0 || key >= function_keys) {
        return false;
    }
    return (m_indicators >> (31 - key) & 1U) != 0;
}

std::optional<std::uint16_t> Display2250::cursor() const {
    if (!m_has_cursor) {
        return std::nullopt;
    }
    return m_cursor;
}

void Display2250::raise_attention() {
    if (m_subchannel == nullptr) {
        m_attention_waiting = true;
        return;
    }
    m_subchannel->unsolicited(attention);
}

bool Display2250::accept_manual_input(std::uint8_t flags, std::uint8_t key) {
    if (m_keyboard_locked) {
        return false;
    }
    // The keyboards lock until the program reads the input (GAM answers every keyboard
    // attention with Read Manual Input, which unlocks them).
    m_manual_input = {flags, key, m_overlay};
    m_keyboard_locked = true;
    raise_attention();
    return true;
}

bool Display2250::press_function_key(int key) {
    if (key < 0 || key >= function_keys) {
        return false;
    }
    return accept_manual_input(ManualInput::function_key, static_cast<std::uint8_t>(key));
}

bool Display2250::press_end() {
    return accept_manual_input(ManualInput::alphameric | ManualInput::end, 0);
}

bool Display2250::press_cancel() {
    return accept_manual_input(ManualInput::alphameric | ManualInput::cancel, 0);
}

bool Display2250::type_character(std::uint8_t ebcdic) {
    if (m_keyboard_locked || !m_has_cursor || !m_cursor_unprotected ||
        m_cursor >= m_buffer.size()) {
        return false;
    }
    m_buffer[m_cursor] = ebcdic;
    if (m_cursor + 1u < m_buffer.size()) {
        ++m_cursor;
    }
    return true;
}

std::size_t Display2250::type_text(std::string_view latin1) {
    std::size_t accepted = 0;
    for (const char c : latin1) {
        if (!type_character(emu::ascii_to_ebcdic(c))) {
            break;
        }
        ++accepted;
    }
    return accepted;
}

bool Display2250::press_advance() {
    if (m_keyboard_locked || !m_has_cursor || m_cursor + 1u >= m_buffer.size()) {
        return false;
    }
    ++m_cursor;
    return true;
}

bool Display2250::press_backspace() {
    if (m_keyboard_locked || !m_has_cursor || m_cursor == 0) {
        return false;
    }
    --m_cursor;
    return true;
}

// Commands ----------------------------------------------------------------------------------

void Display2250::meet(emu::Subchannel& subchannel) {
    m_subchannel = &subchannel;
    if (m_attention_waiting) {
        m_attention_waiting = false;
        subchannel.unsolicited(attention);
    }
}

void Display2250::set_condition(std::uint8_t sense0, std::uint8_t sense1, std::uint16_t address) {
    m_sense[0] = static_cast<std::uint8_t>(m_sense[0] | sense0);
    m_sense[1] = static_cast<std::uint8_t>(m_sense[1] | sense1);
    m_sense[2] = static_cast<std::uint8_t>(address >> 8);
    m_sense[3] = static_cast<std::uint8_t>(address);
    m_condition = true;
}

emu::UnitStatus Display2250::start(std::uint8_t command, emu::Subchannel& subchannel) {
    meet(subchannel);
    if (m_command_active) {
        return emu::UnitStatus{emu::UnitStatus::busy};
    }
    switch (static_cast<Command>(command)) {
    case Command::sense: {
        if (!m_condition) {
            m_sense[2] = static_cast<std::uint8_t>(m_state.address >> 8);
            m_sense[3] = static_cast<std::uint8_t>(m_state.address);
        }
        subchannel.to_storage(m_sense);
        m_sense = {};
        m_condition = false;
        return emu::ce_de;
    }
    case Command::no_operation:
        return emu::ce_de;
    case Command::write_buffer:
    case Command::read_buffer:
    case Command::read_cursor:
    case Command::set_address_stop:
    case Command::sound_alarm:
    case Command::read_manual_input:
    case Command::insert_cursor:
    case Command::read_xy:
    case Command::set_indicators:
    case Command::remove_cursor:
    case Command::set_address_start:
        break;
    default:
        m_sense = {};
        set_condition(Sense0::command_reject, 0, m_state.address);
        return unit_check;
    }
    m_sense = {};
    m_condition = false;
    m_command = command;
    m_command_active = true;
    m_end_status = {};
    m_command_timer.schedule(subchannel, 0, Event::command_transfer);
    return {};
}

std::optional<std::uint16_t> Display2250::read_address(emu::Subchannel& subchannel,
                                                       emu::Ticks& time) {
    std::array<std::uint8_t, 2> bytes{};
    const emu::Transfer t = subchannel.from_storage(bytes);
    time = t.channel_ns;
    if (t.count < 2) {
        return std::nullopt; // a short CCW: the channel reports incorrect length
    }
    const auto address = static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]);
    if (address >= m_buffer.size()) {
        set_condition(Sense0::buffer_address_check, 0, address);
        m_end_status = unit_check;
        return std::nullopt;
    }
    return address;
}

emu::Transfer Display2250::move_bytes(emu::Subchannel& subchannel, std::uint32_t from,
                                      std::uint32_t to, bool to_storage) {
    // The buffer is storage, not a record: the 2250 moves bytes while the channel wants them
    // and stops, without a long-record indication, when the CCW's count runs out. It asks one
    // byte at a time, so a count shorter than the room is no incorrect length.
    emu::Transfer total;
    for (std::uint32_t a = from; a < to; ++a) {
        const std::span<std::uint8_t> one(m_buffer.data() + a, 1);
        const emu::Transfer t =
            to_storage ? subchannel.to_storage(one) : subchannel.from_storage(one);
        total.count += t.count;
        total.channel_ns += t.channel_ns;
        if (t.ended) {
            total.ended = true;
            return total;
        }
    }
    return total; // not ended: the channel has more to give or take than the buffer has room
}

void Display2250::transfer(emu::Subchannel& subchannel) {
    emu::Ticks time = 0;
    switch (static_cast<Command>(m_command)) {
    case Command::write_buffer:
    case Command::read_buffer:
    case Command::read_cursor:
        time = buffer_transfer(subchannel);
        break;
    case Command::set_address_stop:
    case Command::set_address_start:
    case Command::insert_cursor:
        time = address_transfer(subchannel);
        break;
    default:
        time = control_transfer(subchannel);
        break;
    }
    m_command_timer.schedule(subchannel, time, Event::command_end);
}

emu::Ticks Display2250::buffer_transfer(emu::Subchannel& subchannel) {
    auto buffer_time = [&](const emu::Transfer& t) {
        return std::max(t.channel_ns, t.count * m_config.buffer_ns_per_byte);
    };
    const std::uint32_t size = static_cast<std::uint32_t>(m_buffer.size());
    const std::uint32_t from = std::min<std::uint32_t>(m_state.address, size);
    if (static_cast<Command>(m_command) == Command::write_buffer) {
        // Write Buffer does not stop regeneration (GAM's UNB write); a pass under way shows
        // the new bytes from the next pass on.
        const emu::Transfer t = move_bytes(subchannel, from, size, false);
        m_state.address = static_cast<std::uint16_t>(from + t.count);
        if (!t.ended) {
            // The channel has more bytes than the buffer has room: a write past the end.
            set_condition(Sense0::buffer_address_check, 0, m_state.address);
            m_end_status = unit_check;
        }
        return buffer_time(t);
    }
    std::uint32_t to = size;
    if (static_cast<Command>(m_command) == Command::read_cursor && m_has_cursor) {
        to = std::max<std::uint32_t>(from, m_cursor);
    }
    const emu::Transfer t = move_bytes(subchannel, from, to, true);
    m_state.address = static_cast<std::uint16_t>(from + t.count);
    if (!t.ended && static_cast<Command>(m_command) == Command::read_buffer) {
        set_condition(Sense0::buffer_address_check, 0, m_state.address);
        m_end_status = unit_check;
    }
    return buffer_time(t);
}

emu::Ticks Display2250::address_transfer(emu::Subchannel& subchannel) {
    emu::Ticks time = 0;
    const emu::Ticks now = subchannel.now();
    const auto address = read_address(subchannel, time);
    if (!address) {
        return time;
    }
    if (static_cast<Command>(m_command) == Command::insert_cursor) {
        m_has_cursor = true;
        m_cursor = *address;
        m_cursor_unprotected = false; // known once a regeneration draws it
        return time;
    }
    stop_regeneration(now);
    m_state.address = *address;
    if (static_cast<Command>(m_command) == Command::set_address_start) {
        // Start resets graphic and character mode (GA27-2721 p.37).
        m_state.mode = DisplayMode::none;
        m_state.timer_seen = false;
        m_origin = static_cast<std::uint16_t>(*address + (*address & 1));
        if (m_origin >= m_buffer.size()) {
            m_origin = 0;
        }
    }
    return time;
}

emu::Ticks Display2250::control_transfer(emu::Subchannel& subchannel) {
    switch (static_cast<Command>(m_command)) {
    case Command::remove_cursor:
    case Command::sound_alarm: {
        std::array<std::uint8_t, 2> ignored{};
        const emu::Ticks time = subchannel.from_storage(ignored).channel_ns;
        if (static_cast<Command>(m_command) == Command::remove_cursor) {
            m_has_cursor = false;
        } else {
            ++m_alarms;
        }
        return time;
    }
    case Command::set_indicators: {
        std::array<std::uint8_t, 4> lamps{};
        const emu::Transfer t = subchannel.from_storage(lamps);
        m_indicators = (std::uint32_t{lamps[0]} << 24) | (std::uint32_t{lamps[1]} << 16) |
                       (std::uint32_t{lamps[2]} << 8) | lamps[3];
        return t.channel_ns;
    }
    case Command::read_manual_input: {
        const emu::Ticks time = subchannel.to_storage(m_manual_input).channel_ns;
        m_manual_input = {};
        m_keyboard_locked = false;
        return time;
    }
    case Command::read_xy: {
        const auto x = static_cast<std::uint16_t>(m_state.x << 2);
        const auto y = static_cast<std::uint16_t>(m_state.y << 2);
        const std::array<std::uint8_t, 4> xy{
            static_cast<std::uint8_t>(x >> 8), static_cast<std::uint8_t>(x),
            static_cast<std::uint8_t>(y >> 8), static_cast<std::uint8_t>(y)};
        return subchannel.to_storage(xy).channel_ns;
    }
    default:
        return 0;
    }
}

void Display2250::on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) {
    meet(subchannel);
    switch (static_cast<Event>(kind)) {
    case Event::command_transfer:
        if (m_command_timer.fired(arg) && m_command_active) {
            transfer(subchannel);
        }
        return;
    case Event::command_end:
        if (m_command_timer.fired(arg) && m_command_active) {
            m_command_active = false;
            const emu::UnitStatus status = emu::ce_de | m_end_status;
            m_end_status = {};
            subchannel.present(status);
            if (static_cast<Command>(m_command) == Command::set_address_start &&
                !status.any(emu::UnitStatus::unit_check) && !m_regenerating) {
                m_regenerating = true;
                m_timer_expiry_ns = 0;
                begin_pass(subchannel);
            }
        }
        return;
    case Event::regeneration_end:
        if (m_regen_timer.fired(arg) && m_pass_active) {
            end_pass(subchannel);
        }
        return;
    }
}

void Display2250::halt(emu::Subchannel& subchannel) {
    // HIO ends the channel operation; regeneration goes on.
    m_command_timer.cancel(subchannel);
    m_command_active = false;
    m_end_status = {};
}

void Display2250::system_reset() {
    m_command_timer.reset();
    m_regen_timer.reset();
    m_command_active = false;
    m_end_status = {};
    m_regenerating = false;
    m_pass_active = false;
    m_pass = {};
    m_state = BeamState{};
    m_sense = {};
    m_condition = false;
    m_keyboard_locked = true;
    m_manual_input = {};
    m_indicators = 0;
    m_has_cursor = false;
    m_cursor_unprotected = false;
    m_attention_waiting = false;
}

// Regeneration ------------------------------------------------------------------------------

PassSetup Display2250::pass_setup(emu::Ticks limit_ns, RegenerationEnd limit_end) const {
    PassSetup setup;
    setup.origin = m_origin;
    setup.limit_ns = limit_ns;
    setup.limit_end = limit_end;
    setup.has_cursor = m_has_cursor;
    setup.cursor = m_cursor;
    setup.incremental_feature = m_config.incremental_vectors;
    setup.character_generator = m_config.character_generator;
    setup.pen = m_pen;
    setup.timing = m_config.timing;
    return setup;
}

void Display2250::begin_pass(emu::Subchannel& subchannel) {
    const emu::Ticks now = subchannel.now();
    emu::Ticks start = now;
    m_timer_before_pass_ns = m_timer_expiry_ns;
    if (at_timer_order(m_buffer, m_state)) {
        // Start Regeneration Timer waits for the last period to run out, then starts another.
        start = std::max(now, m_timer_expiry_ns);
        m_timer_expiry_ns = start + m_config.timer_period_ns;
    }
    m_pass_start = m_state;
    m_pass_pen = m_pen;
    m_pass_started_ns = start;
    m_pass = run_regeneration(m_buffer, m_state,
                              pass_setup(m_config.pass_limit_ns, RegenerationEnd::timeout));
    m_pass.regeneration.started_ns = start;
    m_pass_active = true;
    m_regen_timer.schedule(subchannel, start - now + m_pass.duration_ns, Event::regeneration_end);
}

void Display2250::commit(PassResult&& pass, emu::Ticks refresh_period_ns) {
    for (const auto& [address, value] : pass.writes) {
        m_buffer[address] = static_cast<std::uint8_t>(value >> 8);
        m_buffer[address + 1u] = static_cast<std::uint8_t>(value);
    }
    m_state = pass.end;
    if (pass.cursor_drawn) {
        m_cursor_unprotected = pass.cursor_unprotected;
    }
    RegenerationReport& report = pass.regeneration.report;
    report.refresh_period_ns = refresh_period_ns;
    report.refresh_millihertz =
        refresh_period_ns == 0
            ? 0
            : static_cast<std::uint32_t>((emu::ns_per_s * 1'000 + refresh_period_ns / 2) /
                                         refresh_period_ns);
    report.flicker = refresh_period_ns > m_config.flicker_period_ns;
    m_last = std::move(pass.regeneration);
    ++m_regenerations;
    if (m_keep_capacity > 0) {
        if (m_kept.size() == m_keep_capacity) {
            m_kept.pop_front();
            ++m_dropped;
        }
        m_kept.push_back(m_last);
    }
    m_pass_active = false;
}

void Display2250::end_pass(emu::Subchannel& subchannel) {
    const emu::Ticks now = subchannel.now();
    const RegenerationEnd why = m_pass.ended_by;
    if (stops_with_attention(why)) {
        const std::uint8_t sense0 = is_error(why) ? Sense0::data_check : 0;
        const std::uint8_t sense1 = m_pass.sense1;
        const std::uint16_t address = m_pass.sense_address;
        commit(std::move(m_pass), 0);
        m_regenerating = false;
        m_sense = {};
        set_condition(sense0, sense1, address);
        subchannel.unsolicited(attention | unit_check);
        return;
    }
    // The next pass begins now, or when the timer runs out if it starts with the timer order.
    const emu::Ticks next_start =
        at_timer_order(m_buffer, m_pass.end) ? std::max(now, m_timer_expiry_ns) : now;
    commit(std::move(m_pass), next_start - m_pass_started_ns);
    begin_pass(subchannel);
}

void Display2250::stop_regeneration(emu::Ticks now_ns) {
    if (!m_regenerating) {
        return;
    }
    m_regenerating = false;
    if (!m_pass_active) {
        return;
    }
    if (m_subchannel != nullptr) {
        m_regen_timer.cancel(*m_subchannel);
    }
    m_pass_active = false;
    if (now_ns <= m_pass_started_ns) {
        // Still waiting for the timer: the pass never began.
        m_timer_expiry_ns = m_timer_before_pass_ns;
        m_state = m_pass_start;
        return;
    }
    // Run the pass again up to now: what the beam had done when the command stopped it.
    PassSetup setup = pass_setup(now_ns - m_pass_started_ns, RegenerationEnd::stopped);
    setup.pen = m_pass_pen;
    PassResult cut = run_regeneration(m_buffer, m_pass_start, setup);
    cut.regeneration.started_ns = m_pass_started_ns;
    if (stops_with_attention(cut.ended_by)) {
        // The pass's own stop came at the same instant: keep it as it was.
        cut = std::move(m_pass);
    }
    commit(std::move(cut), 0);
}

} // namespace dev
