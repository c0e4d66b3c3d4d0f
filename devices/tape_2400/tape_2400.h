// The IBM 2401 Magnetic Tape Unit Model 6 (9-track, 112.5 in/s, 1600 bpi phase encoded, with the
// dual-density feature for 800 bpi NRZI), on an IBM 2803/2804 Tape Control, with its reel held as
// an AWSTAPE image (aws_tape.h). Commands, status and six sense bytes follow IBM 2400-Series
// Magnetic Tape Units / 2803, 2804 Tape Controls Component Description (GA22-6866) as Hercules
// tapeccws.c and Richard Cornwell's rcornwell/sims IBM360/ibm360_mt.c model them; speeds, densities
// and the 0.6 in gap: docs/tape-2400.md, "Model", which gives every number with its source or
// the word "reconstructed".
#pragma once

#include "devices/common/device_timer.h"
#include "devices/tape_2400/aws_tape.h"
#include "emulator/channel/io_device.h"
#include "emulator/core/ticks.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace dev {

// Where the reflective markers sit on the reel, in thousandths of an inch of tape after the
// load-point marker. A 2,400 ft reel with 10 ft of leader before the load point and at least
// 14 ft of trailer after the end-of-tape marker (reconstructed) has 2,376 ft between them.
struct TapeReel {
    std::uint64_t eot_marker_thou = 2'376ULL * 12 * 1'000;
};

// 9-track densities the dual-density 2401-6 records (the 2803 mode set selects one).
enum class TapeDensity : std::uint8_t { nrzi_800 = 0, pe_1600 = 1 };

// The 2401-6's timing (docs/tape-2400.md, "Timing"): integer nanoseconds, lengths of tape in
// thousandths of an inch ("thou").
namespace tape2401 {

// Tape speed 112.5 in/s (2401 Models 3 and 6), in thousandths of an inch a second.
inline constexpr std::uint64_t speed_thou_per_s = 112'500;
// Inter-record gap of 9-track tape: 0.6 in.
inline constexpr std::uint64_t gap_thou = 600;
// Erase Gap erases 3.5 in of tape (reconstructed).
inline constexpr std::uint64_t erase_gap_thou = 3'500;
// From stop to full speed (and back): 1.5 ms (vacuum-column drives, [S]).
inline constexpr emu::Ticks accelerate_ns = 1'500'000;
// Rewind at 500 in/s average (reconstructed: about one minute a full reel).
inline constexpr std::uint64_t rewind_thou_per_s = 500'000;
// Rewind-unload: the rewind, then unthreading the tape onto the file reel (reconstructed).
inline constexpr emu::Ticks unload_ns = 5 * emu::ns_per_s;
constexpr std::uint32_t bits_per_inch(TapeDensity density) {
    return density == TapeDensity::pe_1600 ? 1'600 : 800;
}
// Time for length_thou of tape to pass the head at full speed, to the nearest ns.
constexpr emu::Ticks tape_ns(std::uint64_t length_thou) {
    return (length_thou * emu::ns_per_s + speed_thou_per_s / 2) / speed_thou_per_s;
}
// Time for bytes to pass the head: bytes / (speed x density), to the nearest ns.
constexpr emu::Ticks data_ns(std::uint64_t bytes, TapeDensity density) {
    const std::uint64_t thou_bytes_per_s = speed_thou_per_s * bits_per_inch(density);
    return (bytes * emu::ns_per_s * 1'000 + thou_bytes_per_s / 2) / thou_bytes_per_s;
}
inline constexpr emu::Ticks gap_ns = tape_ns(gap_thou);
// From rest: accelerating (losing half the acceleration time against full speed) through
// the first half of the gap before the block; stopping is the same in the half after it.
inline constexpr emu::Ticks start_ns = tape_ns(gap_thou / 2) + accelerate_ns / 2;
inline constexpr emu::Ticks stop_ns = start_ns;
// A command in the same direction that reaches the drive within the stop time of the last
// block's end finds the tape still in that gap and goes on at full speed: the next block
// begins one gap time after the last one ended.
inline constexpr emu::Ticks coast_ns = stop_ns;
// A tape mark is timed and measured as a one-byte block (reconstructed).
inline constexpr std::uint64_t tape_mark_bytes = 1;
// Length of tape a block of bytes takes, with the gap before it (rounded up to 0.001 in).
constexpr std::uint64_t block_thou(std::uint64_t bytes, TapeDensity density) {
    return (bytes * 1'000 + bits_per_inch(density) - 1) / bits_per_inch(density) + gap_thou;
}
// Rewind from length_thou after the load point: start, run at rewind speed, stop.
constexpr emu::Ticks rewind_ns(std::uint64_t length_thou) {
    return 2 * accelerate_ns +
           (length_thou * emu::ns_per_s + rewind_thou_per_s / 2) / rewind_thou_per_s;
}

} // namespace tape2401

class Tape2400 final : public emu::IoDevice {
public:
    using Density = TapeDensity;
    static constexpr std::size_t sense_bytes = 6;

    enum class Command : std::uint8_t {
        write = 0x01,
        read = 0x02,
        no_operation = 0x03,
        sense = 0x04,
        rewind = 0x07,
        read_backward = 0x0C,
        rewind_unload = 0x0F,
        erase_gap = 0x17,
        write_tape_mark = 0x1F,
        backspace_block = 0x27,
        backspace_file = 0x2F,
        forward_space_block = 0x37,
        forward_space_file = 0x3F,
        mode_set_1600 = 0xC3, // 9-track mode set: 1600 bpi phase encoded
        mode_set_800 = 0xCB,  // 9-track mode set: 800 bpi NRZI
    };

    // Sense byte 0 and 1 bits (GA22-6866 "Sense Bytes", as in ibm360_mt.c).
    struct SenseBit {
        static constexpr std::uint8_t command_reject = 0x80;        // byte 0
        static constexpr std::uint8_t intervention_required = 0x40; // byte 0
        static constexpr std::uint8_t bus_out_check = 0x20;         // byte 0
        static constexpr std::uint8_t equipment_check = 0x10;       // byte 0
        static constexpr std::uint8_t data_check = 0x08;            // byte 0
        static constexpr std::uint8_t overrun = 0x04;               // byte 0
        static constexpr std::uint8_t tu_status_a = 0x40;           // byte 1: selected and ready
        static constexpr std::uint8_t tu_status_b = 0x20;           // byte 1: not ready (rewinding)
        static constexpr std::uint8_t load_point = 0x08;            // byte 1
        static constexpr std::uint8_t write_status = 0x04;  // byte 1: the last command wrote
        static constexpr std::uint8_t file_protect = 0x02;  // byte 1: no write ring
        static constexpr std::uint8_t phase_encoded = 0x04; // byte 3: 1600 bpi mode
        static constexpr std::uint8_t backward = 0x01;      // byte 3: the tape last moved back
    };

    enum class Event : std::uint16_t {
        data = 1, // the tape has reached the block: move it
        ending,   // the block has passed the head: channel end and device end
        rewound,  // the rewind has reached the load point
        unloaded, // the tape is off the drive
    };

    explicit Tape2400(TapeReel reel = {});
    ~Tape2400() override;
    Tape2400(const Tape2400&) = delete;
    Tape2400& operator=(const Tape2400&) = delete;

    // Operator: mount a reel, with or without its write-enable ring. The image is opened and
    // validated (emu::InputError for a bad one; nothing changes then); the tape is at load point.
    void mount(const std::filesystem::path& image, bool write_ring);
    // Operator: take the reel off (it is synced first).
    void unmount();
    bool mounted() const { return m_tape.has_value(); }
    bool write_ring() const { return m_write_ring; }
    const AwsTape* tape() const { return m_tape ? &*m_tape : nullptr; }
    std::size_t position() const { return m_tape ? m_tape->position() : 0; }
    bool at_load_point() const { return m_tape && m_tape->at_load_point(); }
    // Past the end-of-tape reflective marker (writing gets unit exception).
    bool past_eot_marker() const { return m_position_thou > m_reel.eot_marker_thou; }
    std::uint64_t position_thou() const { return m_position_thou; }
    Density density() const { return m_density; }
    const std::array<std::uint8_t, sense_bytes>& sense() const { return m_sense; }

    // emu::IoDevice
    std::string_view model() const override { return "2401-6"; }
    std::uint32_t data_rate_bytes_per_s() const override;
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& subchannel) override;
    bool busy() const override { return m_state != State::idle; }
    void on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) override;
    void halt(emu::Subchannel& subchannel) override;
    void system_reset() override;
    // Position, density, sense, mounted state and timing; not the tape's bytes: the same image
    // must be mounted before a snapshot is loaded (emu::StateError otherwise).
    void serialize(emu::StateArchive& archive) override;

private:
    enum class State : std::uint8_t { idle, starting, transferring, rewinding, unloading };
    enum class Direction : std::uint8_t { none, forward, backward };

    emu::UnitStatus reject(std::uint8_t byte0_bits);
    emu::Ticks latency_ns(Direction direction, emu::Ticks now) const;
    // Carries out the command at the block; returns the time it took and sets m_ending.
    emu::Ticks perform(emu::Subchannel& subchannel);
    emu::Ticks perform_read(emu::Subchannel& subchannel, bool backward);
    emu::Ticks perform_write(emu::Subchannel& subchannel);
    emu::Ticks perform_space_file(bool backward);
    void passed(std::uint32_t length, bool tape_mark, bool backward);
    void refresh_sense_status();
    void finish_rewind();
    void sync_image();

    TapeReel m_reel;
    std::optional<AwsTape> m_tape;
    bool m_write_ring = false;
    Density m_density = Density::pe_1600;
    std::array<std::uint8_t, sense_bytes> m_sense{};

    State m_state = State::idle;
    std::uint8_t m_command = 0;
    emu::UnitStatus m_ending{};
    std::uint64_t m_position_thou = 0;
    emu::Ticks m_last_end_ns = 0;
    Direction m_last_direction = Direction::none;
    bool m_busy_refused = false; // a command got busy while rewinding: device end follows
    std::vector<std::uint8_t> m_buffer;
    DeviceTimer m_timer;
};

} // namespace dev
