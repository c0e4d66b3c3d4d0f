// The IBM 2250 Display Unit Model 1: a vector display with its own buffer, light pen,
// programmed function keyboard and alphameric keyboard, attached straight to a System/360
// channel. The Model 1's own manual (A27-2701) is lost; commands, orders, data formats, sense
// and manual input follow what IBM's GAM/GSP code (MVS 3.8j source) shows for the Model 1, and
// the rest the 2250 Model 3 Component Description GA27-2721. docs/display-2250.md tags each fact
// with its source and gives every reconstructed choice.
// Regeneration is timed on the emulated clock: one event per pass, each pass's strokes kept as
// the last dev::Regeneration for front ends.
#pragma once

#include "devices/common/device_timer.h"
#include "devices/display_2250/display_2250_instrument.h"
#include "devices/display_2250/display_2250_orders.h"
#include "devices/display_2250/display_2250_types.h"
#include "emulator/channel/io_device.h"

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace dev {

struct Display2250Config {
    // 8,192 bytes, or 4,096 as the smaller option (reconstructed sizes; GAM sizes the buffer
    // from SYSGEN in 256-byte sections).
    std::uint32_t buffer_bytes = 8'192;
    bool character_generator = true; // the Character Generator feature
    bool incremental_vectors = true; // the Graphic Design Feature (incremental modes)
    // The buffer takes or gives one byte a microsecond at most (a 2 us byte-pair cycle,
    // GA27-2721 p.27); a slower channel sets the pace.
    emu::Ticks buffer_ns_per_byte = 1'000;
    // The regeneration timer: at most 40 refreshes a second (GA27-2721 p.27; Wikipedia).
    emu::Ticks timer_period_ns = 25 * emu::ns_per_ms;
    // A pass with no timer order that neither returns to its start nor stops is reported (and
    // goes on) after this much beam time: 1 s, about four times the longest single traversal
    // of an 8K buffer (about 250 ms), so only a loop reaches it (reconstructed).
    emu::Ticks pass_limit_ns = emu::ns_per_s;
    // Refreshes slower than this period flicker (30 Hz; reconstructed, docs/display-2250.md).
    emu::Ticks flicker_period_ns = 33'333'334;
    std::uint16_t pen_aperture = 4; // radius in raster units (reconstructed)
    RegenerationTiming timing{};
};

class Display2250 final : public emu::IoDevice, public Display2250Instrument {
public:
    // Channel command codes (GAM IGG019OA's table, used for the Model 1; docs/display-2250.md).
    enum class Command : std::uint8_t {
        write_buffer = 0x01,
        read_buffer = 0x02,
        no_operation = 0x03,
        sense = 0x04,
        read_cursor = 0x06,
        set_address_stop = 0x07, // + 2-byte buffer address; stops regeneration
        sound_alarm = 0x0B,
        read_manual_input = 0x0E, // 3 bytes
        insert_cursor = 0x0F,     // + 2-byte buffer address
        read_xy = 0x12,           // 4 bytes: X, Y in buffer units
        set_indicators = 0x1B,    // 4 bytes: the 32 lamps
        remove_cursor = 0x1F,
        set_address_start = 0x27, // + 2-byte buffer address; starts regeneration
    };

    enum class Event : std::uint16_t {
        command_transfer = 1, // initial selection is over: move the command's data
        command_end,          // the data has moved: channel end and device end
        regeneration_end,     // a regeneration pass is over
    };

    // Sense byte 0 (standard S/360 bits; X'04' reconstructed).
    struct Sense0 {
        static constexpr std::uint8_t command_reject = 0x80;
        static constexpr std::uint8_t intervention_required = 0x40;
        static constexpr std::uint8_t bus_out_check = 0x20;
        static constexpr std::uint8_t equipment_check = 0x10;
        static constexpr std::uint8_t data_check = 0x08; // a regeneration error (byte 1 says which)
        static constexpr std::uint8_t buffer_address_check = 0x04; // past the buffer's end
    };
    // Read Manual Input byte 0 (GAM IGG019OE).
    struct ManualInput {
        static constexpr std::uint8_t alphameric = 0x80;
        static constexpr std::uint8_t function_key = 0x40;
        static constexpr std::uint8_t end = 0x20;
        static constexpr std::uint8_t cancel = 0x10;
    };

    static constexpr int function_keys = 32;

    explicit Display2250(Display2250Config config = {});

    // Host side: the picture.
    const Regeneration& last_regeneration() const override { return m_last; }
    std::uint64_t regenerations() const override { return m_regenerations; }
    // Keeps up to capacity finished regenerations for a front end to drain (0, the default,
    // keeps none); the oldest is dropped when full.
    void keep_regenerations(std::size_t capacity);
    std::optional<Regeneration> take_regeneration();
    std::uint64_t regenerations_dropped() const { return m_dropped; }
    bool regenerating() const override { return m_regenerating; }

    // Host side: the buffer and registers, for tools and tests.
    std::span<const std::uint8_t> buffer() const { return m_buffer; }
    std::uint16_t buffer_address() const { return m_state.address; }
    std::uint16_t beam_x() const { return m_state.x; }
    std::uint16_t beam_y() const { return m_state.y; }
    const std::array<std::uint8_t, 4>& sense_bytes() const { return m_sense; }
    const Display2250Config& config() const override { return m_config; }

    // Host side: the light pen. Pointing takes effect from the next regeneration: the first
    // detectable stroke drawn within the aperture then detects.
    void light_pen_at(std::uint16_t x, std::uint16_t y);
    void light_pen_away();
    void light_pen_switch(bool pressed);

    // Host side: the programmed function keyboard. A key (0-31) gives attention; false when
    // the keyboards are locked (until the program's Read Manual Input) or the key is no key.
    bool press_function_key(int key);
    void insert_overlay(std::uint8_t code) { m_overlay = code; }
    void remove_overlay() { m_overlay = 0; }
    std::uint8_t overlay() const { return m_overlay; }
    // The lamps the program set, bit 31-n for key n (key 0 is the first bit sent).
    std::uint32_t indicators() const { return m_indicators; }
    bool indicator(int key) const;

    // Host side: the alphameric keyboard. A character goes into the buffer at the cursor when
    // the cursor stands in unprotected text (as the last regeneration drew it) and moves the
    // cursor on; END and CANCEL give attention. False when nothing happened.
    bool type_character(std::uint8_t ebcdic);
    std::size_t type_text(std::string_view latin1); // characters accepted
    bool press_end();
    bool press_cancel();
    bool press_advance();
    bool press_backspace();
    bool keyboard_locked() const { return m_keyboard_locked; }
    std::optional<std::uint16_t> cursor() const;
    std::uint64_t alarms() const { return m_alarms; }

    // emu::IoDevice
    std::string_view model() const override { return "2250-1"; }
    std::uint32_t data_rate_bytes_per_s() const override;
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& subchannel) override;
    bool busy() const override { return m_command_active; }
    void on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) override;
    void halt(emu::Subchannel& subchannel) override;
    void system_reset() override;
    void serialize(emu::StateArchive& archive) override;

private:
    void meet(emu::Subchannel& subchannel);
    void raise_attention();
    bool accept_manual_input(std::uint8_t flags, std::uint8_t key);
    void transfer(emu::Subchannel& subchannel);
    // The command's data transfer by kind; each returns its time.
    emu::Ticks buffer_transfer(emu::Subchannel& subchannel);  // Write/Read Buffer, Read Cursor
    emu::Ticks address_transfer(emu::Subchannel& subchannel); // Set Address, Insert Cursor
    emu::Ticks control_transfer(emu::Subchannel& subchannel); // the other commands' bytes
    emu::Transfer move_bytes(emu::Subchannel& subchannel, std::uint32_t from, std::uint32_t to,
                             bool to_storage);
    std::optional<std::uint16_t> read_address(emu::Subchannel& subchannel, emu::Ticks& time);
    PassSetup pass_setup(emu::Ticks limit_ns, RegenerationEnd limit_end) const;
    void begin_pass(emu::Subchannel& subchannel);
    void end_pass(emu::Subchannel& subchannel);
    void stop_regeneration(emu::Ticks now_ns);
    void commit(PassResult&& pass, emu::Ticks refresh_period_ns);
    void set_condition(std::uint8_t sense0, std::uint8_t sense1, std::uint16_t address);

    Display2250Config m_config;
    std::vector<std::uint8_t> m_buffer;
    BeamState m_state{}; // the registers as of the last pass end (or command)

    // Regeneration.
    bool m_regenerating = false;
    std::uint16_t m_origin = 0;
    emu::Ticks m_timer_expiry_ns = 0;
    bool m_pass_active = false; // a pass is computed and its end event queued
    BeamState m_pass_start{};
    PenInput m_pass_pen{};
    emu::Ticks m_pass_started_ns = 0;
    emu::Ticks m_timer_before_pass_ns = 0;
    PassResult m_pass;
    DeviceTimer m_regen_timer;

    Regeneration m_last;
    std::uint64_t m_regenerations = 0;
    std::deque<Regeneration> m_kept;
    std::size_t m_keep_capacity = 0;
    std::uint64_t m_dropped = 0;

    // Status and sense.
    std::array<std::uint8_t, 4> m_sense{};
    bool m_condition = false; // sense bytes 2-3 hold the address of a condition

    // Light pen.
    PenInput m_pen{};

    // Keyboards and indicators.
    bool m_keyboard_locked = true; // until the program's first Read Manual Input
    std::array<std::uint8_t, 3> m_manual_input{};
    std::uint8_t m_overlay = 0;
    std::uint32_t m_indicators = 0;
    bool m_has_cursor = false;
    std::uint16_t m_cursor = 0;
    bool m_cursor_unprotected = false; // how the last regeneration drew the cursor byte
    std::uint64_t m_alarms = 0;
    bool m_attention_waiting = false; // raised before the device met its subchannel

    // The channel command in progress.
    bool m_command_active = false;
    std::uint8_t m_command = 0;
    emu::UnitStatus m_end_status{};
    DeviceTimer m_command_timer;
    emu::Subchannel* m_subchannel = nullptr; // learned at the first command or event
};

} // namespace dev
