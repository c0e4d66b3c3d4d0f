// The IBM 2314 disk drive and control unit: selection, the rotational model, ending status,
// snapshots, and the facility; see disk_2314.h. The command set is in disk_2314_ccw.cpp.
// Reference: docs/disk-2314.md ("Geometry", "Commands", "Timing").
#include "devices/disk_2314/disk_2314.h"

#include "emulator/channel/channel.h"
#include "emulator/core/error.h"

#include <stdexcept>

namespace dev {

TrackLayout2314 TrackLayout2314::of(const CkdTrack& track) {
    TrackLayout2314 layout;
    std::uint32_t area = Timing2314::r0_area_at;
    for (std::size_t i = 0; i < track.records.size(); ++i) {
        const CkdCount& c = track.records[i].count;
        Place place;
        place.area_at = area;
        place.count_at = area - Timing2314::count_lead_bytes;
        place.key_at = area;
        place.data_at = area + (c.key_length > 0 ? c.key_length + Timing2314::key_gap_bytes : 0);
        place.data_end = place.data_at + c.data_length;
        layout.records.push_back(place);
        area += Capacity2314::non_last_bytes(c.key_length, c.data_length);
    }
    layout.next_area_at = area;
    return layout;
}

Disk2314::Disk2314(ControlUnit2314& control_unit, std::uint8_t drive_number)
    : m_control_unit(control_unit), m_drive(drive_number) {}

Disk2314::Disk2314()
    : m_own_control_unit(std::make_unique<ControlUnit2314>()), m_control_unit(*m_own_control_unit) {
}

Disk2314::~Disk2314() = default;

void Disk2314::mount(CkdImage pack) {
    if (m_phase == Phase::working) {
        throw emu::ConfigError("2314 drive " + std::to_string(m_drive) +
                               ": cannot change the pack while a command is in progress");
    }
    m_pack.emplace(std::move(pack));
    m_track_loaded = false;
    m_orientation = Orientation::none;
    if (m_cylinder >= m_pack->cylinders()) {
        m_cylinder = 0;
    }
}

void Disk2314::unmount() {
    if (m_phase == Phase::working) {
        throw emu::ConfigError("2314 drive " + std::to_string(m_drive) +
                               ": cannot demount the pack while a command is in progress");
    }
    m_pack.reset();
    m_track_loaded = false;
}

emu::UnitStatus Disk2314::check(std::uint8_t byte0, std::uint8_t byte1) {
    m_sense[0] |= byte0;
    m_sense[1] |= byte1;
    return emu::UnitStatus{emu::UnitStatus::unit_check};
}

bool Disk2314::load_track() {
    if (m_track_loaded && m_track.cylinder == m_cylinder && m_track.head == m_head) {
        return true;
    }
    try {
        m_track = m_pack->read_track(m_cylinder, m_head);
    } catch (const std::exception& error) {
        m_last_error = error.what();
        m_track_loaded = false;
        m_sense[0] |= Sense2314::data_check;
        m_sense[1] |= Sense2314::data_check_in_count;
        return false;
    }
    m_layout = TrackLayout2314::of(m_track);
    m_track_loaded = true;
    return true;
}

bool Disk2314::store_track() {
    try {
        m_pack->write_track(m_track);
    } catch (const std::exception& error) {
        // What is on the pack is what was there before: reread it.
        m_last_error = error.what();
        m_track_loaded = false;
        m_sense[0] |= Sense2314::equipment_check;
        return false;
    }
    m_layout = TrackLayout2314::of(m_track);
    return true;
}

// The next count to pass the heads at or after from_ns. A single-track search passing the index
// point counts the passes (two without a result: no record found); a multitrack one goes on to
// the next head (past the last: end of cylinder). R0 is skipped when asked.
Disk2314::Located Disk2314::next_count(emu::Ticks from_ns, bool skip_r0, bool multitrack) {
    emu::Ticks t = from_ns;
    for (int turn = 0; turn < CkdImage::heads + 3; ++turn) {
        const emu::Ticks phase = t % Timing2314::revolution_ns;
        for (std::size_t i = 0; i < m_layout.records.size(); ++i) {
            if (skip_r0 && i == 0 && m_track.records[0].count.record == 0) {
                continue;
            }
            const emu::Ticks at = emu::Ticks{m_layout.records[i].count_at} * Timing2314::byte_ns;
            if (at >= phase) {
                return Located{.found = true,
                               .record = static_cast<std::uint16_t>(i),
                               .at_ns = t + (at - phase)};
            }
        }
        // Nothing more on this track before the index point.
        const emu::Ticks index_ns = t + (Timing2314::revolution_ns - phase);
        if (multitrack) {
            if ((m_file_mask & FileMask::seek_bits) == FileMask::seek_none) {
                check(0, Sense2314::file_protected);
                return Located{.found = false, .record = 0, .at_ns = index_ns};
            }
            if (m_head + 1 >= CkdImage::heads) {
                check(0, Sense2314::end_of_cylinder);
                m_sense[3] |= Sense2314::byte3_end_of_cylinder;
                return Located{.found = false, .record = 0, .at_ns = index_ns};
            }
            ++m_head;
            if (!load_track()) {
                return Located{.found = false, .record = 0, .at_ns = index_ns};
            }
            skip_r0 = true; // a multitrack operation starts the next track at R1
        } else if (++m_index_passes >= 2) {
            check(0, Sense2314::no_record_found);
            return Located{.found = false, .record = 0, .at_ns = index_ns};
        }
        t = index_ns;
    }
    check(0, Sense2314::no_record_found);
    return Located{.found = false, .record = 0, .at_ns = t};
}

emu::UnitStatus Disk2314::schedule_reach(emu::Subchannel& subchannel, emu::Ticks reach_ns,
                                         emu::Ticks field_end_ns, std::uint16_t record) {
    m_op.reach_ns = reach_ns;
    m_op.field_end_ns = field_end_ns;
    m_op.record = record;
    m_phase = Phase::working;
    m_holds_control_unit = true;
    m_control_unit.hold(m_drive);
    m_timer.schedule(subchannel, reach_ns - subchannel.now(), Event::reach);
    return {};
}

// A condition found while planning (no record found, end of cylinder) that ends the command
// when the heads reach at_ns.
emu::UnitStatus Disk2314::schedule_failure(emu::Subchannel& subchannel, emu::Ticks at_ns) {
    m_op.status_bits = emu::UnitStatus::unit_check;
    m_op.field_end_ns = at_ns;
    m_phase = Phase::working;
    m_holds_control_unit = true;
    m_control_unit.hold(m_drive);
    m_orientation = Orientation::none;
    m_timer.schedule(subchannel, at_ns - subchannel.now(), Event::finish);
    return {};
}

emu::UnitStatus Disk2314::start(std::uint8_t command, emu::Subchannel& subchannel) {
    if (m_phase != Phase::idle) {
        return emu::UnitStatus{emu::UnitStatus::busy};
    }
    if (!m_control_unit.free_for(m_drive)) {
        return emu::UnitStatus{emu::UnitStatus::busy | emu::UnitStatus::status_modifier};
    }
    if (command == static_cast<std::uint8_t>(Command::sense)) {
        // Sense reports the last unit check once (six bytes; docs/disk-2314.md, "Commands").
        std::array<std::uint8_t, 6> record = m_sense;
        record[3] = static_cast<std::uint8_t>(record[3] | (ready() ? Sense2314::online : 0));
        record[4] = m_drive;
        subchannel.to_storage(record);
        m_sense = {};
        return emu::ce_de;
    }
    m_sense = {};
    m_op = Operation{.command = command};
    const emu::UnitStatus status = begin(command, subchannel);
    if (m_phase != Phase::working) {
        // Ended at initial selection (or a seek now in motion): the command is over.
        m_previous_command = command;
        m_previous_satisfied = false;
        m_orientation = Orientation::none;
    }
    return status;
}

void Disk2314::on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) {
    if (!m_timer.fired(arg)) {
        return; // scheduled before a system reset
    }
    switch (static_cast<Event>(kind)) {
    case Event::seek_complete:
        if (m_phase == Phase::seeking) {
            m_phase = Phase::idle;
            subchannel.present(emu::UnitStatus{emu::UnitStatus::device_end});
        }
        return;
    case Event::reach:
        if (m_phase == Phase::working) {
            reach(subchannel);
        }
        return;
    case Event::finish:
        if (m_phase == Phase::working) {
            finish(subchannel);
        }
        return;
    }
}

void Disk2314::finish(emu::Subchannel& subchannel) {
    m_phase = Phase::idle;
    m_holds_control_unit = false;
    m_control_unit.release(m_drive);
    m_previous_command = m_op.command;
    m_previous_satisfied = (m_op.status_bits & emu::UnitStatus::status_modifier) != 0;
    subchannel.present(emu::ce_de | emu::UnitStatus{m_op.status_bits});
}

void Disk2314::halt(emu::Subchannel& subchannel) {
    m_timer.cancel(subchannel);
    // A seek under way still ends at its cylinder; the arm is simply not waited for.
    m_phase = Phase::idle;
    m_holds_control_unit = false;
    m_control_unit.release(m_drive);
    m_orientation = Orientation::none;
}

void Disk2314::system_reset() {
    m_timer.reset();
    m_phase = Phase::idle;
    m_holds_control_unit = false;
    m_control_unit.release(m_drive);
    m_sense = {};
    m_file_mask = 0;
    m_file_mask_set = false;
    m_orientation = Orientation::none;
    m_previous_command = 0;
    m_previous_satisfied = false;
    m_index_passes = 0;
}

void Disk2314::serialize(emu::StateArchive& archive) {
    archive.tag("2314", 2);
    // The pack is the image file, not part of the snapshot: the same one must be mounted.
    bool mounted = m_pack.has_value();
    std::string image = mounted ? m_pack->path().string() : std::string{};
    std::uint16_t cylinders = mounted ? m_pack->cylinders() : 0;
    archive.io(mounted);
    archive.io(image);
    archive.io(cylinders);
    if (archive.loading()) {
        const bool same =
            mounted == m_pack.has_value() &&
            (!mounted || (image == m_pack->path().string() && cylinders == m_pack->cylinders()));
        if (!same) {
            throw emu::StateError(
                "2314: the snapshot needs " +
                (mounted ? "the pack '" + image + "' (" + std::to_string(cylinders) + " cylinders)"
                         : std::string("no pack")) +
                " mounted");
        }
    }
    archive.io(m_drive);
    archive.io(m_cylinder);
    archive.io(m_head);
    if (archive.loading() &&
        (m_cylinder >= CkdImage::cylinders_with_alternates || m_head >= CkdImage::heads)) {
        throw emu::StateError("2314: saved position cylinder " + std::to_string(m_cylinder) +
                              " head " + std::to_string(m_head) + " is not on a pack");
    }
    archive.io(m_phase);
    archive.io(m_holds_control_unit);
    archive.io(m_file_mask);
    archive.io(m_file_mask_set);
    for (std::uint8_t& byte : m_sense) {
        archive.io(byte);
    }
    archive.io(m_orientation);
    archive.io(m_orientation_record);
    archive.io(m_orientation_ns);
    archive.io(m_previous_command);
    archive.io(m_previous_satisfied);
    archive.io(m_index_passes);
    archive.io(m_op.command);
    archive.io(m_op.record);
    archive.io(m_op.reach_ns);
    archive.io(m_op.field_end_ns);
    archive.io(m_op.status_bits);
    m_timer.serialize(archive);
    if (archive.loading()) {
        if (m_phase > Phase::working || m_orientation > Orientation::data) {
            throw emu::StateError("2314: saved drive state is out of range");
        }
        m_track_loaded = false; // the pack is the image file: read it again
        if (m_holds_control_unit) {
            m_control_unit.hold(m_drive);
        } else {
            m_control_unit.release(m_drive);
        }
    }
}

Facility2314::Facility2314() {
    for (std::uint8_t n = 0; n < drive_count; ++n) {
        m_drives.push_back(std::make_unique<Disk2314>(m_control_unit, n));
    }
}

Disk2314& Facility2314::drive(std::uint8_t number) {
    if (number >= drive_count) {
        throw emu::ConfigError("2314 facility: no drive " + std::to_string(number) +
                               " (drives are 0 to 7)");
    }
    return *m_drives[number];
}

void Facility2314::attach(emu::Channel& channel, std::uint8_t first_unit) {
    if (first_unit % drive_count != 0) {
        throw emu::ConfigError("2314 facility: the first unit address must be a multiple of 8");
    }
    for (std::uint8_t n = 0; n < drive_count; ++n) {
        channel.attach(static_cast<std::uint8_t>(first_unit + n), *m_drives[n]);
    }
}

} // namespace dev
