// The Model 44's multiplexor channels.
// The Model 44 had up to three multiplexor channels: one standard (byte-multiplex, for unit-record
// devices) and up to two high-speed multiplexors (burst mode for disks, tapes and displays); see
// docs/faithfulness.md for the rates. The channel fetches CCWs from storage (CAW at X'48'), runs
// command and data chaining, TIC, SKIP, SLI and PCI, checks lengths, and stores the CSW at X'40'.
// It follows the System/360 Principles of Operation (A22-6821), "Input/Output Operations", and
// the Model 44 figures docs/faithfulness.md ("Channels") gives with their sources.
#pragma once

#include "emulator/channel/ccw.h"
#include "emulator/channel/device_address.h"
#include "emulator/channel/io_device.h"
#include "emulator/core/scheduler.h"
#include "emulator/storage/core_storage.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace emu {

enum class ChannelKind : std::uint8_t {
    multiplexor,            // the standard channel: byte-multiplex mode
    high_speed_multiplexor, // burst mode: one device holds the channel for a whole record
};

struct ChannelTiming {
    Ticks ns_per_byte = 0;  // the channel's own time to move one byte
    Ticks ccw_fetch_ns = 0; // fetching a CCW: a doubleword, two 4-byte storage cycles
};

ChannelTiming default_timing(ChannelKind kind);

// An I/O interruption waiting for the CPU to take it.
struct Interruption {
    DeviceAddress device{};
    Csw csw{};
    Ticks when_ns = 0;
    std::uint64_t seq = 0;
};

// Counts for reports and benchmarks.
struct ChannelCounters {
    std::uint64_t ccws_executed = 0;
    std::uint64_t bytes_moved = 0;
    std::uint64_t interruptions = 0;
};

class Channel : public EventSink {
public:
    Channel(std::uint8_t number, ChannelKind kind, CoreStorage& storage, EventLoop& loop,
            ChannelTiming timing);
    Channel(std::uint8_t number, ChannelKind kind, CoreStorage& storage, EventLoop& loop)
        : Channel(number, kind, storage, loop, default_timing(kind)) {}
    ~Channel() override;
    Channel(const Channel&) = delete;
    Channel& operator=(const Channel&) = delete;

    std::uint8_t number() const { return m_number; }
    ChannelKind kind() const { return m_kind; }
    const ChannelTiming& timing() const { return m_timing; }

    // Wiring: one subchannel per device. Throws ConfigError if the unit is already taken.
    void attach(std::uint8_t unit, IoDevice& device);
    bool attached(std::uint8_t unit) const;
    IoDevice* device(std::uint8_t unit) const;
    std::vector<std::uint8_t> units() const;

    // The I/O instructions. Where the 360 stores a CSW (condition code 1) it is stored at X'40'
    // and also returned through csw.
    ConditionCode start_io(DeviceAddress address, Csw* csw = nullptr);
    ConditionCode test_io(DeviceAddress address, Csw* csw = nullptr);
    ConditionCode halt_io(DeviceAddress address, Csw* csw = nullptr);
    ConditionCode test_channel() const;

    // Interruptions, oldest first.
    bool interruption_pending() const { return !m_pending.empty(); }
    const Interruption* next_interruption() const;
    // Takes the oldest interruption off the queue (the CPU stores its CSW).
    Interruption accept_interruption();

    const ChannelCounters& counters() const { return m_counters; }
    bool working(std::uint8_t unit) const;

    void system_reset();
    void serialize(StateArchive& archive);

    void on_event(const Event& event) override;

private:
    class Sub;
    friend class Sub;

    Sub* find(std::uint8_t unit) const;
    void queue_interruption(DeviceAddress device, const Csw& csw);
    void store_csw(const Csw& csw);

    std::uint8_t m_number;
    ChannelKind m_kind;
    CoreStorage& m_storage;
    EventLoop& m_loop;
    ChannelTiming m_timing;
    ComponentId m_id{};
    std::vector<std::unique_ptr<Sub>> m_subs;
    std::deque<Interruption> m_pending;
    std::uint64_t m_next_seq = 0;
    Ticks m_burst_until_ns = 0;
    std::uint8_t m_burst_unit = 0;
    ChannelCounters m_counters;
};

} // namespace emu
