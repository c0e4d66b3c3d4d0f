// The IBM 2314's channel commands: control (seek, recalibrate, set file mask), searches, reads
// and writes, with the file mask, the sequence rules and the unit checks. Codes and semantics:
// Hercules ckddasd.c, rcornwell/sims ibm360_dasd.c and IBM GA26-3599. Reconstructed details are
// listed in docs/disk-2314.md, "Commands".
#include "devices/disk_2314/disk_2314.h"

#include <algorithm>

namespace dev {

namespace {

using Command = Disk2314::Command;

constexpr std::uint8_t code(Command command) {
    return static_cast<std::uint8_t>(command);
}

constexpr bool is_search_id(std::uint8_t base) {
    return base == code(Command::search_id_equal) || base == code(Command::search_id_high) ||
           base == code(Command::search_id_high_or_equal);
}
constexpr bool is_search_key(std::uint8_t base) {
    return base == code(Command::search_key_equal) || base == code(Command::search_key_high) ||
           base == code(Command::search_key_high_or_equal);
}
constexpr bool is_search(std::uint8_t base) {
    return is_search_id(base) || is_search_key(base) ||
           base == code(Command::search_home_address_equal);
}
constexpr bool is_multitrack_read(std::uint8_t base) {
    return base == code(Command::read_home_address) || base == code(Command::read_r0) ||
           base == code(Command::read_count) || base == code(Command::read_data) ||
           base == code(Command::read_key_data) || base == code(Command::read_ckd);
}

// Compares the first n bytes of the track's field with the search argument: <0, 0, >0.
int compare(std::span<const std::uint8_t> field, std::span<const std::uint8_t> argument,
            std::size_t n) {
    for (std::size_t i = 0; i < n && i < field.size() && i < argument.size(); ++i) {
        if (field[i] != argument[i]) {
            return field[i] < argument[i] ? -1 : 1;
        }
    }
    return 0;
}

bool satisfied(std::uint8_t base, int order) {
    switch (base & 0x70) {
    case 0x20: // equal: X'29', X'31', X'39'
    case 0x30:
        return order == 0;
    case 0x40: // high: X'49', X'51'
    case 0x50:
        return order > 0;
    default: // high or equal: X'69', X'71'
        return order >= 0;
    }
}

} // namespace

emu::UnitStatus Disk2314::begin(std::uint8_t command, emu::Subchannel& subchannel) {
    const auto base = static_cast<std::uint8_t>(command & 0x7F);
    if (!subchannel.chained()) {
        // A new channel program: the file mask of the last one no longer applies, and nothing
        // chains from its commands (a Write Data needs its search in the same program).
        m_file_mask = 0;
        m_file_mask_set = false;
        m_previous_command = 0;
        m_previous_satisfied = false;
        m_orientation = Orientation::none;
        m_index_passes = 0;
    }
    const bool mt = (command & multitrack) != 0;
    if (command == code(Command::no_operation) || command == code(Command::restore)) {
        return emu::ce_de;
    }
    // A search in a search/TIC loop keeps counting index passes; anything else starts afresh.
    if (!is_search(base) || !is_search(m_previous_command & 0x7F) || m_previous_satisfied) {
        m_index_passes = 0;
    }
    const bool known =
        !mt ? true : (is_search_id(base) || is_search_key(base) || is_multitrack_read(base));
    if (!known) {
        return check(Sense2314::command_reject);
    }
    if (!ready()) {
        return check(Sense2314::intervention_required);
    }
    switch (static_cast<Command>(base)) {
    case Command::seek:
    case Command::seek_cylinder:
    case Command::seek_head:
        return start_seek(command, subchannel);
    case Command::recalibrate:
        return start_recalibrate(subchannel);
    case Command::set_file_mask:
        return start_set_file_mask(subchannel);
    case Command::search_id_equal:
    case Command::search_id_high:
    case Command::search_id_high_or_equal:
    case Command::search_key_equal:
    case Command::search_key_high:
    case Command::search_key_high_or_equal:
    case Command::search_home_address_equal:
        return start_search(command, subchannel);
    case Command::read_ipl:
    case Command::read_home_address:
    case Command::read_r0:
    case Command::read_count:
    case Command::read_data:
    case Command::read_key_data:
    case Command::read_ckd:
        return start_read(command, subchannel);
    case Command::write_home_address:
    case Command::write_r0:
    case Command::write_ckd:
    case Command::write_data:
    case Command::write_key_data:
    case Command::erase:
        return start_write(command, subchannel);
    default:
        // Write Special CKD (track overflow), Reserve/Release (no two-channel switch), Sense I/O
        // and every code the 2314 does not have.
        return check(Sense2314::command_reject);
    }
}

emu::UnitStatus Disk2314::start_seek(std::uint8_t command, emu::Subchannel& subchannel) {
    std::array<std::uint8_t, 6> bbcchh{};
    const emu::Transfer moved = subchannel.from_storage(bbcchh);
    if (moved.count < bbcchh.size()) {
        return emu::ce_de | check(Sense2314::command_reject);
    }
    const std::uint8_t seek_mask = m_file_mask & FileMask::seek_bits;
    const bool allowed = command == code(Command::seek) ? seek_mask == FileMask::seek_all
                         : command == code(Command::seek_cylinder)
                             ? seek_mask <= FileMask::seek_cylinder_head
                             : seek_mask != FileMask::seek_none;
    if (!allowed) {
        return emu::ce_de | check(Sense2314::command_reject, Sense2314::file_protected);
    }
    const auto bin = static_cast<std::uint16_t>((bbcchh[0] << 8) | bbcchh[1]);
    const auto cc = static_cast<std::uint16_t>((bbcchh[2] << 8) | bbcchh[3]);
    const auto hh = static_cast<std::uint16_t>((bbcchh[4] << 8) | bbcchh[5]);
    const bool head_only = command == code(Command::seek_head);
    if (bin != 0 || hh >= CkdImage::heads || (!head_only && cc >= m_pack->cylinders())) {
        return emu::ce_de | check(Sense2314::seek_check);
    }
    m_orientation = Orientation::none;
    m_index_passes = 0;
    m_head = hh;
    if (head_only) {
        return emu::ce_de; // head selection is electronic: no motion
    }
    const std::uint32_t distance = cc > m_cylinder ? cc - m_cylinder : m_cylinder - cc;
    m_cylinder = cc;
    if (distance == 0) {
        return emu::ce_de;
    }
    // The channel is free at once; device end comes when the arm has settled.
    m_phase = Phase::seeking;
    m_timer.schedule(subchannel, Timing2314::seek_ns(distance), Event::seek_complete);
    return emu::UnitStatus{emu::UnitStatus::channel_end};
}

emu::UnitStatus Disk2314::start_recalibrate(emu::Subchannel& subchannel) {
    if ((m_file_mask & FileMask::seek_bits) != FileMask::seek_all) {
        return check(Sense2314::command_reject, Sense2314::file_protected);
    }
    const std::uint32_t distance = m_cylinder;
    m_cylinder = 0;
    m_head = 0;
    m_orientation = Orientation::none;
    m_index_passes = 0;
    if (distance == 0) {
        return emu::ce_de;
    }
    m_phase = Phase::seeking;
    m_timer.schedule(subchannel, Timing2314::seek_ns(distance), Event::seek_complete);
    return emu::UnitStatus{emu::UnitStatus::channel_end};
}

emu::UnitStatus Disk2314::start_set_file_mask(emu::Subchannel& subchannel) {
    std::array<std::uint8_t, 1> mask{};
    const emu::Transfer moved = subchannel.from_storage(mask);
    if (moved.count < 1 || (mask[0] & FileMask::reserved_bits) != 0) {
        return emu::ce_de | check(Sense2314::command_reject);
    }
    if (m_file_mask_set) {
        // Only one Set File Mask in a channel program.
        return emu::ce_de | check(Sense2314::command_reject);
    }
    m_file_mask = mask[0];
    m_file_mask_set = true;
    return emu::ce_de;
}

emu::UnitStatus Disk2314::start_search(std::uint8_t command, emu::Subchannel& subchannel) {
    const auto base = static_cast<std::uint8_t>(command & 0x7F);
    const bool mt = (command & multitrack) != 0;
    if (!load_track()) {
        return check(0);
    }
    const emu::Ticks now = subchannel.now();
    if (base == code(Command::search_home_address_equal)) {
        const emu::Ticks at = at_position(now, Timing2314::home_address_at);
        return schedule_reach(subchannel, at,
                              at + CkdImage::home_address_bytes * Timing2314::byte_ns, 0);
    }
    const Located found = next_count(now, is_search_key(base), mt);
    if (!found.found) {
        return schedule_failure(subchannel, found.at_ns);
    }
    const TrackLayout2314::Place& place = m_layout.records[found.record];
    if (is_search_id(base)) {
        return schedule_reach(subchannel, found.at_ns,
                              found.at_ns + CkdImage::count_bytes * Timing2314::byte_ns,
                              found.record);
    }
    const emu::Ticks key_ns = at_position(found.at_ns, place.key_at);
    const std::uint8_t kl = m_track.records[found.record].count.key_length;
    return schedule_reach(subchannel, key_ns, key_ns + kl * Timing2314::byte_ns, found.record);
}

emu::UnitStatus Disk2314::start_read(std::uint8_t command, emu::Subchannel& subchannel) {
    const auto base = static_cast<std::uint8_t>(command & 0x7F);
    const bool mt = (command & multitrack) != 0;
    emu::Ticks now = subchannel.now();
    if (base == code(Command::read_ipl)) {
        // Read IPL: the arm returns to cylinder 0, head 0, and the data of R1 is read.
        const std::uint32_t distance = m_cylinder;
        m_cylinder = 0;
        m_head = 0;
        now += Timing2314::seek_ns(distance);
        if (!load_track()) {
            return check(0);
        }
        if (m_track.records.size() < 2) {
            check(0, Sense2314::no_record_found);
            return schedule_failure(subchannel, now + 2 * Timing2314::revolution_ns);
        }
        const TrackLayout2314::Place& r1 = m_layout.records[1];
        const emu::Ticks at = at_position(now, r1.data_at);
        return schedule_reach(subchannel, at, at + (r1.data_end - r1.data_at) * Timing2314::byte_ns,
                              1);
    }
    if (!load_track()) {
        return check(0);
    }
    if (base == code(Command::read_home_address)) {
        const emu::Ticks at = at_position(now, Timing2314::home_address_at);
        return schedule_reach(subchannel, at,
                              at + CkdImage::home_address_bytes * Timing2314::byte_ns, 0);
    }
    if (base == code(Command::read_r0)) {
        if (m_track.records.empty() || m_track.records[0].count.record != 0) {
            check(0, Sense2314::no_record_found);
            return schedule_failure(subchannel, at_position(now, 0) + Timing2314::revolution_ns);
        }
        const TrackLayout2314::Place& r0 = m_layout.records[0];
        const emu::Ticks at = at_position(now, r0.count_at);
        return schedule_reach(subchannel, at,
                              at + (r0.data_end - r0.count_at) * Timing2314::byte_ns, 0);
    }
    const bool data_only = base == code(Command::read_data);
    const bool key_and_data = base == code(Command::read_key_data);
    // Read Data / Read Key and Data right after the count (or key) of a record read that record
    // if its field has not yet passed; otherwise every read takes the next record.
    if ((data_only || key_and_data) &&
        (m_orientation == Orientation::count || (data_only && m_orientation == Orientation::key)) &&
        m_orientation_record < m_layout.records.size()) {
        const TrackLayout2314::Place& place = m_layout.records[m_orientation_record];
        const std::uint32_t first = data_only ? place.data_at : place.key_at;
        const emu::Ticks at = at_position(m_orientation_ns, first);
        if (at >= now) {
            return schedule_reach(subchannel, at,
                                  at + (place.data_end - first) * Timing2314::byte_ns,
                                  m_orientation_record);
        }
    }
    const bool skip_r0 = m_orientation != Orientation::home_address;
    const Located found = next_count(now, skip_r0, mt);
    if (!found.found) {
        return schedule_failure(subchannel, found.at_ns);
    }
    const TrackLayout2314::Place& place = m_layout.records[found.record];
    if (base == code(Command::read_count)) {
        return schedule_reach(subchannel, found.at_ns,
                              found.at_ns + CkdImage::count_bytes * Timing2314::byte_ns,
                              found.record);
    }
    const std::uint32_t first = data_only      ? place.data_at
                                : key_and_data ? place.key_at
                                               : place.count_at;
    const emu::Ticks at = at_position(found.at_ns, first);
    return schedule_reach(subchannel, at, at + (place.data_end - first) * Timing2314::byte_ns,
                          found.record);
}

emu::UnitStatus Disk2314::start_write(std::uint8_t command, emu::Subchannel& subchannel) {
    if (!load_track()) {
        return check(0);
    }
    const std::uint8_t write_mask = m_file_mask & FileMask::write_bits;
    const bool update =
        command == code(Command::write_data) || command == code(Command::write_key_data);
    const bool format = command == code(Command::write_ckd) || command == code(Command::erase);
    const bool allowed = update   ? write_mask != FileMask::inhibit_all_writes
                         : format ? (write_mask == FileMask::inhibit_ha_r0 ||
                                     write_mask == FileMask::allow_all_writes)
                                  : write_mask == FileMask::allow_all_writes;
    if (!allowed) {
        return check(Sense2314::command_reject, Sense2314::file_protected);
    }
    const auto previous = static_cast<std::uint8_t>(m_previous_command & 0x7F);
    const bool after_equal_search =
        m_previous_satisfied &&
        (previous == code(Command::search_id_equal) || previous == code(Command::search_key_equal));
    const bool oriented = m_orientation_record < m_layout.records.size();
    bool in_sequence = false;
    if (command == code(Command::write_data)) {
        in_sequence = after_equal_search && oriented;
    } else if (command == code(Command::write_key_data)) {
        in_sequence = after_equal_search && previous == code(Command::search_id_equal) && oriented;
    } else if (format) {
        in_sequence = oriented && (after_equal_search || ((previous == code(Command::write_r0) ||
                                                           previous == code(Command::write_ckd)) &&
                                                          m_orientation == Orientation::data));
    } else if (command == code(Command::write_r0)) {
        // After a good Write HA (the normal formatting sequence), a Read HA, or a satisfied
        // Search HA Equal.
        in_sequence =
            m_orientation == Orientation::home_address &&
            (previous == code(Command::read_home_address) ||
             previous == code(Command::write_home_address) ||
             (previous == code(Command::search_home_address_equal) && m_previous_satisfied));
    } else {
        in_sequence = true; // Write HA
    }
    if (!in_sequence) {
        return check(Sense2314::command_reject, Sense2314::invalid_sequence);
    }
    const emu::Ticks now = subchannel.now();
    const std::uint16_t k = m_orientation_record;
    if (update) {
        const TrackLayout2314::Place& place = m_layout.records[k];
        const std::uint32_t first =
            command == code(Command::write_data) ? place.data_at : place.key_at;
        const emu::Ticks at = at_position(now, first);
        return schedule_reach(subchannel, at, at + (place.data_end - first) * Timing2314::byte_ns,
                              k);
    }
    if (format) {
        const std::uint32_t area = k + 1u < m_layout.records.size()
                                       ? m_layout.records[k + 1u].area_at
                                       : m_layout.next_area_at;
        const emu::Ticks at = at_position(now, area - Timing2314::count_lead_bytes);
        return schedule_reach(subchannel, at, at, static_cast<std::uint16_t>(k + 1));
    }
    if (command == code(Command::write_r0)) {
        const emu::Ticks at =
            at_position(now, Timing2314::r0_area_at - Timing2314::count_lead_bytes);
        return schedule_reach(subchannel, at, at, 0);
    }
    const emu::Ticks at = at_position(now, Timing2314::home_address_at);
    return schedule_reach(subchannel, at, at + Timing2314::revolution_ns, 0);
}

void Disk2314::reach(emu::Subchannel& subchannel) {
    if (!load_track()) {
        m_op.status_bits = emu::UnitStatus::unit_check;
        m_timer.schedule(subchannel, 0, Event::finish);
        return;
    }
    const auto base = static_cast<std::uint8_t>(m_op.command & 0x7F);
    // The track may have been reread since the command was planned (after a snapshot was
    // loaded) and be shorter now: the record planned for is then not found.
    const bool home_address = base == code(Command::search_home_address_equal) ||
                              base == code(Command::read_home_address) ||
                              base == code(Command::write_home_address);
    const bool formats = base == code(Command::write_r0) || base == code(Command::write_ckd) ||
                         base == code(Command::erase);
    const std::size_t records = m_track.records.size();
    if (!home_address && (formats ? m_op.record > records : m_op.record >= records)) {
        check(0, Sense2314::no_record_found);
        m_op.status_bits = emu::UnitStatus::unit_check;
        m_orientation = Orientation::none;
        m_timer.schedule(subchannel, 0, Event::finish);
        return;
    }
    if (is_search(base)) {
        reach_search(subchannel);
    } else if ((base & 0x03) == 0x02) {
        reach_read(subchannel);
    } else {
        reach_write(subchannel);
    }
}

void Disk2314::reach_search(emu::Subchannel& subchannel) {
    const auto base = static_cast<std::uint8_t>(m_op.command & 0x7F);
    std::vector<std::uint8_t> field;
    if (base == code(Command::search_home_address_equal)) {
        const auto ha = ckd::encode_home_address(CkdHomeAddress{
            .flag = m_track.flag, .cylinder = m_track.cylinder, .head = m_track.head});
        field.assign(ha.begin() + 1, ha.end()); // CCHH: the flag byte is not compared
        m_orientation = Orientation::home_address;
    } else if (is_search_id(base)) {
        const auto count = ckd::encode_count(m_track.records[m_op.record].count);
        field.assign(count.begin(), count.begin() + 5);
        m_orientation = Orientation::count;
    } else {
        field = m_track.records[m_op.record].key;
        m_orientation = Orientation::key;
    }
    m_orientation_record = m_op.record;
    m_orientation_ns = m_op.field_end_ns;
    emu::Transfer moved;
    bool hit = false;
    if (!field.empty()) {
        std::vector<std::uint8_t> argument(field.size());
        moved = subchannel.from_storage(argument);
        hit = moved.count > 0 && satisfied(base, compare(field, argument, moved.count));
    }
    if (hit) {
        m_op.status_bits |= emu::UnitStatus::status_modifier;
        m_index_passes = 0;
    }
    const emu::Ticks end = std::max(m_op.field_end_ns, m_op.reach_ns + moved.channel_ns);
    m_timer.schedule(subchannel, end - subchannel.now(), Event::finish);
}

void Disk2314::reach_read(emu::Subchannel& subchannel) {
    const auto base = static_cast<std::uint8_t>(m_op.command & 0x7F);
    std::vector<std::uint8_t> bytes;
    m_orientation = Orientation::data;
    if (base == code(Command::read_home_address)) {
        const auto ha = ckd::encode_home_address(CkdHomeAddress{
            .flag = m_track.flag, .cylinder = m_track.cylinder, .head = m_track.head});
        bytes.assign(ha.begin(), ha.end());
        m_orientation = Orientation::home_address;
    } else {
        const CkdRecord& record = m_track.records[m_op.record];
        const auto count = ckd::encode_count(record.count);
        const bool with_count = base == code(Command::read_count) ||
                                base == code(Command::read_ckd) || base == code(Command::read_r0);
        const bool with_key = base == code(Command::read_key_data) ||
                              base == code(Command::read_ckd) || base == code(Command::read_r0);
        if (with_count) {
            bytes.assign(count.begin(), count.end());
        }
        if (base == code(Command::read_count)) {
            m_orientation = Orientation::count;
        } else {
            if (with_key) {
                bytes.insert(bytes.end(), record.key.begin(), record.key.end());
            }
            bytes.insert(bytes.end(), record.data.begin(), record.data.end());
            // An end-of-file record (data length zero) ends a data read with unit exception.
            if (record.count.data_length == 0 && base != code(Command::read_r0)) {
                m_op.status_bits |= emu::UnitStatus::unit_exception;
            }
        }
    }
    m_orientation_record = m_op.record;
    m_orientation_ns = m_op.field_end_ns;
    m_index_passes = 0;
    const emu::Transfer moved = subchannel.to_storage(bytes);
    const emu::Ticks end = std::max(m_op.field_end_ns, m_op.reach_ns + moved.channel_ns);
    m_timer.schedule(subchannel, end - subchannel.now(), Event::finish);
}

void Disk2314::reach_write(emu::Subchannel& subchannel) {
    const std::uint8_t command = m_op.command;
    emu::Ticks channel_ns = 0;
    auto take = [&](std::size_t n) {
        std::vector<std::uint8_t> bytes(n, 0); // what the channel does not send is written as 0
        if (n > 0) {
            const emu::Transfer moved = subchannel.from_storage(bytes);
            channel_ns += moved.channel_ns;
        }
        return bytes;
    };
    CkdTrack updated = m_track;
    bool erase_to_index = false;
    if (command == code(Command::write_data) || command == code(Command::write_key_data)) {
        CkdRecord& record = updated.records[m_op.record];
        if (command == code(Command::write_key_data)) {
            record.key = take(record.count.key_length);
        }
        record.data = take(record.count.data_length);
    } else if (command == code(Command::write_home_address)) {
        const CkdHomeAddress ha = ckd::decode_home_address(take(CkdImage::home_address_bytes));
        if (ha.flag != 0 || ha.cylinder != m_cylinder || ha.head != m_head) {
            // The image keeps every track at the slot its HA names: no other HA can be stored.
            m_last_error = "2314 Write HA: the home address must name its own track";
            reject_write(Sense2314::command_reject, 0);
        }
        updated.records.clear();
    } else {
        // Write R0, Write CKD, Erase: a count, then key and data; the rest of the track is erased.
        const CkdCount c = ckd::decode_count(take(CkdImage::count_bytes));
        auto body = take(std::size_t{c.key_length} + c.data_length);
        updated.records.resize(m_op.record);
        if (command == code(Command::erase)) {
            erase_to_index = true;
        } else {
            CkdRecord record{.count = c,
                             .key = {body.begin(), body.begin() + c.key_length},
                             .data = {body.begin() + c.key_length, body.end()}};
            updated.records.push_back(std::move(record));
            const TrackLayout2314::Place place = TrackLayout2314::of(updated).records.back();
            m_op.field_end_ns =
                m_op.reach_ns + (place.data_end - place.count_at) * Timing2314::byte_ns;
        }
    }
    if (m_op.status_bits == 0) {
        commit_write(std::move(updated));
    }
    if (erase_to_index) {
        m_op.field_end_ns = at_position(m_op.reach_ns + 1, 0);
    }
    if (m_op.status_bits != 0 || erase_to_index) {
        m_orientation = Orientation::none;
    } else if (command == code(Command::write_home_address)) {
        m_orientation = Orientation::home_address; // a Write R0 may follow
    } else {
        m_orientation = Orientation::data;
    }
    m_orientation_record = m_op.record;
    m_orientation_ns = m_op.field_end_ns;
    m_index_passes = 0;
    const emu::Ticks end = std::max(m_op.field_end_ns, m_op.reach_ns + channel_ns);
    m_timer.schedule(subchannel, end - subchannel.now(), Event::finish);
}

void Disk2314::reject_write(std::uint8_t byte0, std::uint8_t byte1) {
    check(byte0, byte1);
    m_op.status_bits |= emu::UnitStatus::unit_check;
}

void Disk2314::commit_write(CkdTrack updated) {
    std::vector<CkdCount> counts;
    for (const CkdRecord& r : updated.records) {
        counts.push_back(r.count);
    }
    if (!Capacity2314::fits(counts)) {
        reject_write(0, Sense2314::track_overrun);
    } else if (auto problem = CkdImage::structure_problem(updated)) {
        m_last_error = "2314 write: " + *problem;
        reject_write(Sense2314::command_reject, 0);
    } else {
        CkdTrack before = std::move(m_track);
        m_track = std::move(updated);
        if (!store_track()) {
            m_track = std::move(before);
            m_op.status_bits |= emu::UnitStatus::unit_check;
        }
    }
}

} // namespace dev
