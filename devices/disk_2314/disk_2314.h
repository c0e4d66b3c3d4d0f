// The IBM 2314 Direct Access Storage Facility: one 2314 disk drive (a 2316 pack) behind the
// 2314 control unit, on a high-speed multiplexor channel of the Model 44. Commands, status and
// sense follow the 2311/2314 command set (IBM Component Descriptions: 2314 DASF and 2844,
// GA26-3599; Hercules ckddasd.c; Cornwell's rcornwell/sims ibm360_dasd.c; docs/disk-2314.md,
// "Commands"); geometry and timing as docs/disk-2314.md gives them. Every reconstructed
// choice (the track's byte layout in time, the seek curve, sequencing details) is recorded in
// docs/disk-2314.md.
#pragma once

#include "devices/common/device_timer.h"
#include "devices/disk_2314/ckd_image.h"
#include "emulator/channel/io_device.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace emu {
class Channel;
} // namespace emu

namespace dev {

// Emulated-time model of a 2314 track and access mechanism (docs/disk-2314.md, "Timing").
struct Timing2314 {
    // 2400 rpm: one revolution is 25 ms; the index point passes at every multiple of it.
    static constexpr emu::Ticks revolution_ns = 25'000'000;
    // 312,000 bytes a second: 3205 ns a byte (312,012 B/s); 7800 byte times fit a revolution.
    static constexpr emu::Ticks byte_ns = 3'205;
    static constexpr std::uint32_t bytes_per_revolution = 7'800;
    // Byte positions from the index point (reconstructed): the HA at 0, R0's area at 397 so
    // that a standard R0 puts R1 at 506 = 7800 - 7294; a count passes 40 byte times before its
    // record's area (8 bytes of count, a 32-byte gap), a key is followed by a 45-byte gap.
    static constexpr std::uint32_t home_address_at = 0;
    static constexpr std::uint32_t r0_area_at = 397;
    static constexpr std::uint32_t count_lead_bytes = 40;
    static constexpr std::uint32_t key_gap_bytes = 45;
    // Seek: 25 ms for one cylinder, growing linearly by 105/198 ms a cylinder to 130 ms for 199
    // (an average of 60 ms over random seeks); reconstructed from the 25/60/130 ms figures.
    static constexpr emu::Ticks min_seek_ns = 25'000'000;
    static constexpr emu::Ticks max_seek_ns = 130'000'000;
    static constexpr emu::Ticks seek_ns(std::uint32_t cylinders) {
        if (cylinders == 0) {
            return 0;
        }
        return min_seek_ns + (emu::Ticks{cylinders} - 1) * (max_seek_ns - min_seek_ns) / 198;
    }
    // The time from now until byte position `at` of the track is next under the heads.
    static constexpr emu::Ticks wait_ns(emu::Ticks now, std::uint32_t at) {
        const emu::Ticks phase = now % revolution_ns;
        const emu::Ticks target = emu::Ticks{at} * byte_ns;
        return target >= phase ? target - phase : revolution_ns - phase + target;
    }
};

// Where each record's fields pass the heads, in byte times from the index point.
struct TrackLayout2314 {
    struct Place {
        std::uint32_t count_at = 0; // the 8-byte count field
        std::uint32_t key_at = 0;   // the key (equals data_at without a key)
        std::uint32_t data_at = 0;
        std::uint32_t data_end = 0;
        std::uint32_t area_at = 0; // start of the record's share of the capacity
    };
    std::vector<Place> records;
    std::uint32_t next_area_at = 0; // where a record written after the last would begin

    static TrackLayout2314 of(const CkdTrack& track);
};

// Sense bytes of the 2314 (docs/disk-2314.md, "Commands"; bits as in Hercules and rcornwell/sims).
struct Sense2314 {
    // byte 0
    static constexpr std::uint8_t command_reject = 0x80;
    static constexpr std::uint8_t intervention_required = 0x40;
    static constexpr std::uint8_t bus_out_check = 0x20;
    static constexpr std::uint8_t equipment_check = 0x10;
    static constexpr std::uint8_t data_check = 0x08;
    static constexpr std::uint8_t overrun = 0x04;
    static constexpr std::uint8_t track_condition_check = 0x02;
    static constexpr std::uint8_t seek_check = 0x01;
    // byte 1
    static constexpr std::uint8_t data_check_in_count = 0x80;
    static constexpr std::uint8_t track_overrun = 0x40;
    static constexpr std::uint8_t end_of_cylinder = 0x20;
    static constexpr std::uint8_t invalid_sequence = 0x10;
    static constexpr std::uint8_t no_record_found = 0x08;
    static constexpr std::uint8_t file_protected = 0x04;
    static constexpr std::uint8_t missing_address_marker = 0x02;
    static constexpr std::uint8_t overflow_incomplete = 0x01;
    // byte 3 (Hercules' 2314 values)
    static constexpr std::uint8_t online = 0x40;
    static constexpr std::uint8_t byte3_end_of_cylinder = 0x04;
};

// The 2314 control unit's one data path: a drive holds it from initial selection to ending
// status of every command except the arm motion of a seek, which runs on its own, so seeks on
// several drives overlap. Another drive asked for a command meanwhile answers control-unit busy
// (busy with status modifier).
class ControlUnit2314 {
public:
    bool free_for(std::uint8_t drive) const { return m_holder < 0 || m_holder == drive; }
    void hold(std::uint8_t drive) { m_holder = drive; }
    void release(std::uint8_t drive) {
        if (m_holder == drive) {
            m_holder = -1;
        }
    }

private:
    int m_holder = -1;
};

class Disk2314 final : public emu::IoDevice {
public:
    enum class Command : std::uint8_t {
        write_special_ckd = 0x01,
        read_ipl = 0x02,
        no_operation = 0x03,
        sense = 0x04,
        write_data = 0x05,
        read_data = 0x06,
        seek = 0x07,
        seek_cylinder = 0x0B,
        write_key_data = 0x0D,
        read_key_data = 0x0E,
        erase = 0x11,
        read_count = 0x12,
        recalibrate = 0x13,
        write_r0 = 0x15,
        read_r0 = 0x16,
        restore = 0x17,
        write_home_address = 0x19,
        read_home_address = 0x1A,
        seek_head = 0x1B,
        write_ckd = 0x1D,
        read_ckd = 0x1E,
        set_file_mask = 0x1F,
        search_key_equal = 0x29,
        search_id_equal = 0x31,
        search_home_address_equal = 0x39,
        search_key_high = 0x49,
        search_id_high = 0x51,
        search_key_high_or_equal = 0x69,
        search_id_high_or_equal = 0x71,
    };
    static constexpr std::uint8_t multitrack = 0x80;

    // File mask (Set File Mask, X'1F'): bits 0-1 write permission, bits 3-4 seek permission.
    struct FileMask {
        static constexpr std::uint8_t write_bits = 0xC0;
        static constexpr std::uint8_t inhibit_ha_r0 = 0x00;
        static constexpr std::uint8_t inhibit_all_writes = 0x40;
        static constexpr std::uint8_t updates_only = 0x80;
        static constexpr std::uint8_t allow_all_writes = 0xC0;
        static constexpr std::uint8_t seek_bits = 0x18;
        static constexpr std::uint8_t seek_all = 0x00;
        static constexpr std::uint8_t seek_cylinder_head = 0x08;
        static constexpr std::uint8_t seek_head_only = 0x10;
        static constexpr std::uint8_t seek_none = 0x18;
        static constexpr std::uint8_t reserved_bits = 0x27;
    };

    enum class Event : std::uint16_t {
        seek_complete = 1, // the access mechanism has arrived: device end
        reach,             // the field the command works on is under the heads
        finish,            // the field has passed: ending status
    };

    // A drive on a facility's control unit; drive_number (0-7) is its module address.
    Disk2314(ControlUnit2314& control_unit, std::uint8_t drive_number);
    // A drive with a control unit of its own.
    Disk2314();
    ~Disk2314() override;
    Disk2314(const Disk2314&) = delete;
    Disk2314& operator=(const Disk2314&) = delete;

    // Host side: mount and demount the pack (an operator's action; the drive is then ready or
    // not ready). The pack must not be changed while an operation is in progress.
    void mount(CkdImage pack);
    void unmount();
    bool ready() const { return m_pack.has_value(); }
    CkdImage* pack() { return m_pack ? &*m_pack : nullptr; }

    std::uint8_t drive_number() const { return m_drive; }
    std::uint16_t cylinder() const { return m_cylinder; }
    std::uint16_t head() const { return m_head; }
    std::uint8_t file_mask() const { return m_file_mask; }
    const std::array<std::uint8_t, 6>& sense_bytes() const { return m_sense; }
    // The host-side reason for the last equipment or data check (a bad track in the image, a
    // failed host write), or empty.
    const std::string& last_error() const { return m_last_error; }

    // emu::IoDevice
    std::string_view model() const override { return "2314"; }
    std::uint32_t data_rate_bytes_per_s() const override {
        return static_cast<std::uint32_t>(emu::ns_per_s / Timing2314::byte_ns);
    }
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& subchannel) override;
    bool busy() const override { return m_phase != Phase::idle; }
    void on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) override;
    void halt(emu::Subchannel& subchannel) override;
    void system_reset() override;
    void serialize(emu::StateArchive& archive) override;

private:
    enum class Phase : std::uint8_t { idle, seeking, working };
    enum class Orientation : std::uint8_t { none, home_address, count, key, data };

    // The command in progress, as plain data so a snapshot can hold it.
    struct Operation {
        std::uint8_t command = 0;
        std::uint16_t record = 0;     // index of the record worked on in the current track
        emu::Ticks reach_ns = 0;      // when the field is under the heads (absolute)
        emu::Ticks field_end_ns = 0;  // when it has passed
        std::uint8_t status_bits = 0; // status found while planning (unit check ...)
    };
    struct Located {
        bool found = false;
        std::uint16_t record = 0;
        emu::Ticks at_ns = 0; // the count (found) or the index point where it failed
    };

    // disk_2314.cpp
    emu::UnitStatus begin(std::uint8_t command, emu::Subchannel& subchannel);
    emu::UnitStatus check(std::uint8_t byte0, std::uint8_t byte1 = 0);
    emu::UnitStatus schedule_reach(emu::Subchannel& subchannel, emu::Ticks reach_ns,
                                   emu::Ticks field_end_ns, std::uint16_t record);
    emu::UnitStatus schedule_failure(emu::Subchannel& subchannel, emu::Ticks at_ns);
    void finish(emu::Subchannel& subchannel);
    bool load_track();
    bool store_track();
    Located next_count(emu::Ticks from_ns, bool skip_r0, bool multitrack);
    emu::Ticks at_position(emu::Ticks from_ns, std::uint32_t byte) const {
        return from_ns + Timing2314::wait_ns(from_ns, byte);
    }

    // disk_2314_ccw.cpp: initial selection of each command group
    emu::UnitStatus start_seek(std::uint8_t command, emu::Subchannel& subchannel);
    emu::UnitStatus start_recalibrate(emu::Subchannel& subchannel);
    emu::UnitStatus start_set_file_mask(emu::Subchannel& subchannel);
    emu::UnitStatus start_search(std::uint8_t command, emu::Subchannel& subchannel);
    emu::UnitStatus start_read(std::uint8_t command, emu::Subchannel& subchannel);
    emu::UnitStatus start_write(std::uint8_t command, emu::Subchannel& subchannel);
    // ... and the transfer when the field is reached
    void reach(emu::Subchannel& subchannel);
    void reach_search(emu::Subchannel& subchannel);
    void reach_read(emu::Subchannel& subchannel);
    void reach_write(emu::Subchannel& subchannel);
    // A write's unit check with its sense; the track written when it fits and is well formed.
    void reject_write(std::uint8_t byte0, std::uint8_t byte1);
    void commit_write(CkdTrack updated);

    std::unique_ptr<ControlUnit2314> m_own_control_unit;
    ControlUnit2314& m_control_unit;
    std::uint8_t m_drive = 0;
    std::optional<CkdImage> m_pack;

    // The current track, read from the pack when first needed (not part of a snapshot).
    CkdTrack m_track;
    TrackLayout2314 m_layout;
    bool m_track_loaded = false;

    std::uint16_t m_cylinder = 0;
    std::uint16_t m_head = 0;
    Phase m_phase = Phase::idle;
    bool m_holds_control_unit = false;
    std::uint8_t m_file_mask = 0;
    bool m_file_mask_set = false; // a Set File Mask has run in this channel program
    std::array<std::uint8_t, 6> m_sense{};
    Orientation m_orientation = Orientation::none;
    std::uint16_t m_orientation_record = 0;
    emu::Ticks m_orientation_ns = 0; // when the oriented field passed
    // The previous command and whether it was a satisfied search: the sequence rules of
    // Write Data, Write CKD, Write R0 and Erase.
    std::uint8_t m_previous_command = 0;
    bool m_previous_satisfied = false;
    std::uint8_t m_index_passes = 0;
    Operation m_op;
    DeviceTimer m_timer;
    std::string m_last_error;
};

// A 2314 facility: the control unit and its eight drives (the Model 1's 2312 and two 2313
// modules, 8 online, the spare not modelled) at consecutive unit addresses.
class Facility2314 {
public:
    static constexpr std::uint8_t drive_count = 8;

    Facility2314();
    Disk2314& drive(std::uint8_t number);
    // Attaches drive n at unit first_unit + n (the installation's one wiring place calls it).
    void attach(emu::Channel& channel, std::uint8_t first_unit);

private:
    ControlUnit2314 m_control_unit;
    std::vector<std::unique_ptr<Disk2314>> m_drives;
};

} // namespace dev
