// The resident supervisor: the nucleus that the animation system calls for I/O, time, console
// messages and storage, in the spirit of the Model 44 Programming System's supervisor (IBM
// C28-6810, "Concepts and Facilities": interrupt handling, I/O supervision, program
// segmentation). The CPU is the host running the animation code; what the 360's CPU would have
// done (SIO, taking I/O interruptions, storing PSWs and CSWs, waiting) happens here, with its
// time charged through the Model 44 cost model.
#pragma once

#include "emulator/channel/channel.h"
#include "emulator/core/scheduler.h"
#include "emulator/cpu/cost_model.h"
#include "emulator/storage/core_storage.h"
#include "emulator/supervisor/core_map.h"

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace emu {

class OverlaySupervisor; // emulator/supervisor/overlay_supervisor.h

// Fixed locations of the 360 used by the supervisor (Principles of Operation, "Permanent
// Storage Assignment").
inline constexpr std::uint32_t external_old_psw_location = 24; // X'18'
inline constexpr std::uint32_t interval_timer_location = 80;   // X'50'
inline constexpr std::uint32_t permanent_area_bytes = 256;     // X'000'-X'0FF'

// The outcome of one I/O request, as the supervisor saw it.
struct IoResult {
    DeviceAddress device{};
    ConditionCode start_cc = ConditionCode::cc0; // the SIO that started it
    Csw csw{};           // channel-end CSW: last CCW + 8, residual count, channel status
    UnitStatus status{}; // every unit status bit seen for the request
    std::vector<std::uint8_t> sense; // read after a unit check
    std::uint32_t pci_count = 0;
    Ticks started_ns = 0;
    Ticks channel_end_ns = 0;
    Ticks device_end_ns = 0;

    bool not_operational() const { return start_cc == ConditionCode::cc3; }
    bool unit_check() const { return status.any(UnitStatus::unit_check); }
    bool unit_exception() const { return status.any(UnitStatus::unit_exception); }
    bool channel_error() const {
        return (csw.channel.bits & ~ChannelStatus::program_controlled_interruption) != 0;
    }
    bool ok() const {
        return !not_operational() && !unit_check() && !unit_exception() && !channel_error();
    }
    Ticks elapsed_ns() const { return device_end_ns - started_ns; }
    // "CE DE, IL, residual 0" style text.
    std::string describe() const;
};

struct IoRequestId {
    std::uint32_t value = 0;
};

struct SupervisorConfig {
    DeviceAddress console{0x009};
    // The resident control program: the thesis estimates 20K-30K bytes (R-M1).
    std::uint32_t resident_bytes = 24'576;
};

struct SupervisorCounters {
    std::uint64_t io_requests = 0;
    std::uint64_t interruptions_taken = 0;
    std::uint64_t sense_requests = 0;
    std::uint64_t busy_retries = 0;
    Ticks wait_ns = 0; // CPU in the wait state
    // Each channel's time with one of the supervisor's channel programs running on it (from
    // the SIO to channel end; overlapping programs on one channel counted once).
    std::array<Ticks, 3> channel_busy_ns{};
};

class Supervisor final : public EventSink, public CpuCharger {
public:
    Supervisor(CoreStorage& storage, EventLoop& loop, std::vector<Channel*> channels,
               const Model44CostModel& cost_model, SupervisorConfig config);

    CoreStorage& storage() { return m_storage; }
    EventLoop& loop() { return m_loop; }
    Ticks now() const { return m_loop.now(); }
    CoreMap& core_map() { return m_core_map; }
    const CoreMap& core_map() const { return m_core_map; }
    CpuAccount& cpu() { return m_cpu; }
    const CpuAccount& cpu() const { return m_cpu; }
    const SupervisorCounters& counters() const { return m_counters; }
    const SupervisorConfig& config() const { return m_config; }

    // CPU work: charges the cost model and lets emulated time (and the devices) run on by it.
    Ticks charge(Op op, std::uint64_t count = 1) override;
    const Model44CostModel& model() const override { return m_cpu.model(); }
    Ticks charge(std::span<const OpCount> profile);

    // A work area inside the resident region (buffers, CCW lists). The resident program's work
    // areas are fixed when it is link-edited, so a name asked for again gets the same area (a
    // larger length than before is a ConfigError). Throws ConfigError when the region is full.
    std::uint32_t allocate_resident(const std::string& name, std::uint32_t length,
                                    std::uint32_t alignment = 8);
    // The bytes of the resident region not yet given to a work area.
    std::uint32_t resident_room() const { return m_config.resident_bytes - m_resident_next; }

    // The overlay supervisor that gates the program's routines (it registers itself); throws
    // std::logic_error when there is none.
    OverlaySupervisor& overlays() const;
    void set_overlays(OverlaySupervisor* overlays) { m_overlays = overlays; }

    // I/O: start a channel program already in storage, then wait for it to end (channel end
    // and device end). A unit check is followed by a sense command, whose bytes are returned.
    IoRequestId start_io(DeviceAddress device, std::uint32_t ccw_address, std::uint8_t key = 0);
    IoResult wait(IoRequestId request);
    IoResult execute(DeviceAddress device, std::uint32_t ccw_address, std::uint8_t key = 0);
    bool done(IoRequestId request) const;

    // Status no request was waiting for (attention, a stray device end), oldest first.
    std::optional<Interruption> take_unsolicited();
    // Waits until an unsolicited interruption arrives or emulated time reaches limit_ns.
    std::optional<Interruption> wait_unsolicited(Ticks limit_ns);

    // The interval timer at X'50' (bit 23 counts 1/300 s, as on the System/360): set_timer
    // starts it with an interval; timer_expired() tells whether it has passed zero (the
    // external interruption was taken).
    void set_timer(Ticks interval_ns);
    // The program waits for a time (its next frame's, say): it sets the interval timer for the
    // rest of the interval and WAITs (two SVCs, charged); the CPU is in the wait state until then.
    void wait_until(Ticks when_ns);
    std::int32_t timer_word();
    bool timer_expired() const { return m_timer_expired; }

    // Console messages on the 1052: write a line; write a prompt and read the reply (nothing
    // when the operator cannot answer: intervention required, or CANCEL).
    IoResult write_console(std::string_view text);
    std::optional<std::string> read_console(std::string_view prompt);

    void on_event(const Event& event) override;
    void serialize(StateArchive& archive);

private:
    struct Request {
        std::uint32_t id = 0;
        DeviceAddress device{};
        std::uint32_t ccw_address = 0;
        std::uint8_t key = 0;
        IoResult result{};
        bool active = false; // SIO accepted; interruptions go to it
        bool retry = false;  // SIO found the device busy; start again when it frees
        bool done = false;
    };

    Channel* channel_for(DeviceAddress device) const;
    IoRequestId start(DeviceAddress device, std::uint32_t ccw_address, std::uint8_t key,
                      bool ahead_of_queue);
    void issue(Request& request);
    void absorb(Request& request, const Csw& csw);
    bool take_interruption();
    Request* active_request(DeviceAddress device);
    Request* find(IoRequestId id);
    void finish(Request& request);
    void store_timer_word();
    void count_channel_busy(std::uint8_t channel, Ticks from, Ticks to);

    CoreStorage& m_storage;
    EventLoop& m_loop;
    OverlaySupervisor* m_overlays = nullptr;
    std::vector<Channel*> m_channels;
    CpuAccount m_cpu;
    SupervisorConfig m_config;
    CoreMap m_core_map;
    AreaId m_resident_area{};
    ComponentId m_id{};
    struct ResidentArea {
        std::string name;
        std::uint32_t at = 0;
        std::uint32_t length = 0;
    };
    std::vector<ResidentArea> m_resident_areas;
    std::uint32_t m_resident_next = permanent_area_bytes;
    std::vector<Request> m_requests;
    std::uint32_t m_next_request_id = 0;
    std::array<Ticks, 3> m_channel_busy_until{}; // the end of the last busy stretch counted
    std::deque<Interruption> m_unsolicited;
    SupervisorCounters m_counters;
    std::uint32_t m_ccw_area = 0;
    std::uint32_t m_console_buffer = 0;
    std::uint32_t m_sense_buffer = 0;
    std::uint32_t m_sense_ccw = 0;
    std::int32_t m_timer_start_word = 0;
    Ticks m_timer_start_ns = 0;
    bool m_timer_running = false;
    bool m_timer_expired = false;
    std::optional<std::uint64_t> m_timer_event; // sequence number of the pending timer event
};

// Profiles of the supervisor's own code paths, charged on the cost model (reconstructed; see
// docs/faithfulness.md).
std::span<const OpCount> start_io_profile();
std::span<const OpCount> io_interruption_profile();

} // namespace emu
