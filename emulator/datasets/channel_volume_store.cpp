// The volume code's record-level interface run through channel programs; see
// channel_volume_store.h.
#include "emulator/datasets/channel_volume_store.h"

#include "emulator/core/error.h"
#include "emulator/supervisor/channel_program.h"

#include <algorithm>
#include <string>

namespace emu {

namespace {

// 2314 commands (docs/disk-2314.md), by the drive's own names.
using Command = dev::Disk2314::Command;
constexpr std::uint8_t code(Command c) {
    return static_cast<std::uint8_t>(c);
}
constexpr std::uint8_t multitrack = 0x80;
constexpr std::uint8_t seek = code(Command::seek);
constexpr std::uint8_t set_file_mask = code(Command::set_file_mask);
constexpr std::uint8_t search_id_equal = code(Command::search_id_equal);
constexpr std::uint8_t search_ha_equal = code(Command::search_home_address_equal);
constexpr std::uint8_t search_key_equal_mt = code(Command::search_key_equal) | multitrack;
constexpr std::uint8_t read_ha = code(Command::read_home_address);
constexpr std::uint8_t read_r0 = code(Command::read_r0);
constexpr std::uint8_t read_count_mt = code(Command::read_count) | multitrack;
constexpr std::uint8_t read_ckd = code(Command::read_ckd);
constexpr std::uint8_t read_data_command = code(Command::read_data);
constexpr std::uint8_t write_r0 = code(Command::write_r0);
constexpr std::uint8_t write_ckd = code(Command::write_ckd);
constexpr std::uint8_t write_kd = code(Command::write_key_data);
constexpr std::uint8_t erase = code(Command::erase);
constexpr std::uint8_t read_count = code(Command::read_count);

// File masks: bits 0-1 are the write control. 00 permits every write but Write HA and Write R0;
// 11 permits them all (used only to rewrite R0).
constexpr std::uint8_t mask_writes = 0x00;
constexpr std::uint8_t mask_all_writes = 0xC0;

constexpr std::uint8_t cc = Ccw::chain_command;
constexpr std::uint8_t sli = Ccw::suppress_length;

// Sizes of the store's areas: at most 80 records a track (the 2314 holds 72 of the smallest),
// a track's keys and data with their counts, the arguments (a key is at most 255 bytes).
constexpr std::uint32_t max_records = 80;
constexpr std::uint32_t ccw_area_bytes = 8 * (max_records + 8);
constexpr std::uint32_t argument_bytes = 320;
constexpr std::uint32_t buffer_bytes = 8'192;
constexpr std::uint32_t key_argument = 24; // offset of the search key in the argument area
constexpr std::uint32_t counts_at = 32;    // offset of the counts in the buffer

using dev::ckd::decode_count;
using dev::ckd::encode_count;

std::string where(DeviceAddress address, std::uint16_t cylinder, std::uint16_t head) {
    return "2314 at " + address.text() + ", cylinder " + std::to_string(cylinder) + " head " +
           std::to_string(head);
}

} // namespace

ChannelVolumeStore::ChannelVolumeStore(Supervisor& supervisor, DeviceAddress address,
                                       dev::Disk2314& drive)
    : m_supervisor(supervisor), m_address(address), m_drive(drive) {
    if (drive.pack() == nullptr) {
        throw ConfigError("2314 at " + address.text() + ": no pack is mounted");
    }
    const std::string name = "2314 " + address.text();
    m_ccw_area = supervisor.allocate_resident(name + " channel programs", ccw_area_bytes);
    m_arguments = supervisor.allocate_resident(name + " arguments", argument_bytes);
    m_buffer = supervisor.allocate_resident(name + " track buffer", buffer_bytes);
}

std::uint16_t ChannelVolumeStore::cylinders() const {
    return m_drive.pack() ? m_drive.pack()->cylinders() : dev::CkdImage::primary_cylinders;
}

void ChannelVolumeStore::put_seek(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record) {
    // BBCCHH for the seek, then CCHHR for a search right after it (Search HA Equal uses its
    // first four bytes).
    const auto cc_hi = static_cast<std::uint8_t>(cylinder >> 8);
    const auto cc_lo = static_cast<std::uint8_t>(cylinder);
    const auto hh_hi = static_cast<std::uint8_t>(head >> 8);
    const auto hh_lo = static_cast<std::uint8_t>(head);
    const std::array<std::uint8_t, 6> bbcchh{0, 0, cc_hi, cc_lo, hh_hi, hh_lo};
    const std::array<std::uint8_t, 5> cchhr{cc_hi, cc_lo, hh_hi, hh_lo, record};
    m_supervisor.storage().store_bytes(m_arguments, bbcchh);
    m_supervisor.storage().store_bytes(m_arguments + 8, cchhr);
}

void ChannelVolumeStore::add_search(ChannelProgramWriter& program, std::uint8_t command,
                                    std::uint16_t length) {
    const std::uint32_t search = program.add(command, m_arguments + 8, cc, length);
    program.transfer_in_channel(search);
}

IoResult ChannelVolumeStore::run() {
    const IoResult result = m_supervisor.execute(m_address, m_ccw_area);
    ++m_programs;
    m_io_ns += result.elapsed_ns();
    return result;
}

bool ChannelVolumeStore::no_record_found(const IoResult& result) const {
    return result.unit_check() && result.sense.size() > 1 &&
           (result.sense[1] & dev::Sense2314::no_record_found) != 0 &&
           (result.sense[0] & ~dev::Sense2314::track_condition_check) == 0;
}

bool ChannelVolumeStore::end_of_cylinder(const IoResult& result) const {
    return result.unit_check() && result.sense.size() > 1 &&
           (result.sense[1] & dev::Sense2314::end_of_cylinder) != 0;
}

void ChannelVolumeStore::fail(const char* what, std::uint16_t cylinder, std::uint16_t head,
                              const IoResult& result) const {
    throw InputError(where(m_address, cylinder, head) + ": " + what + ": " + result.describe());
}

ChannelVolumeStore::Counts ChannelVolumeStore::read_counts(std::uint16_t cylinder,
                                                           std::uint16_t head) {
    // Read Count, multitrack: past the last record of the track the drive goes on to the next
    // head's R1 (or ends with end of cylinder on the last head), so the first count of another
    // track marks the end. The chain is kept short and lengthened only for a full track, since
    // every count beyond the track's end costs rotation on the next one.
    CoreStorage& core = m_supervisor.storage();
    for (const std::uint32_t chain : {4u, 16u, max_records}) {
        put_seek(cylinder, head);
        ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
        program.add(seek, m_arguments, cc, 6);
        program.add(read_ha, m_buffer, cc, 5);
        program.add(read_r0, m_buffer + 8, cc | sli, 24);
        const std::uint32_t first_count_ccw = m_ccw_area + 8 * 3;
        for (std::uint32_t i = 0; i < chain; ++i) {
            program.add(read_count_mt, m_buffer + counts_at + 8 * i, i + 1 < chain ? cc : 0, 8);
        }
        const IoResult result = run();
        std::uint32_t read = chain;
        if (!result.ok()) {
            const std::uint32_t failed = result.csw.ccw_address - 8;
            if (!(no_record_found(result) || end_of_cylinder(result)) || failed < first_count_ccw) {
                fail("reading the counts", cylinder, head, result);
            }
            read = (failed - first_count_ccw) / 8;
        }
        Counts out;
        const auto bytes = core.view(m_buffer + counts_at, 8 * read);
        for (std::uint32_t i = 0; i < read; ++i) {
            const dev::CkdCount c = decode_count(bytes.subspan(8 * i, 8));
            if (c.cylinder != cylinder || c.head != head) {
                out.reached_index = true;
                break;
            }
            out.counts.push_back(c);
        }
        if (out.reached_index || !result.ok()) {
            out.reached_index = true;
            return out;
        }
    }
    throw InputError(where(m_address, cylinder, head) + ": more than " +
                     std::to_string(max_records) + " records on the track");
}

dev::CkdTrack ChannelVolumeStore::read_track(std::uint16_t cylinder, std::uint16_t head) {
    const Counts counts = read_counts(cylinder, head);
    CoreStorage& core = m_supervisor.storage();
    // Every record gets its own place in the buffer: R0 first, then R1 onwards.
    const std::uint32_t r0_at = m_buffer + 8;
    const auto r0_count = decode_count(core.view(r0_at, 8));
    const std::uint32_t r0_bytes = 8 + r0_count.key_length + r0_count.data_length;
    std::vector<std::uint32_t> places;
    std::uint32_t at = r0_at + r0_bytes;
    for (const auto& c : counts.counts) {
        const std::uint32_t n = 8 + c.key_length + c.data_length;
        if (at + n > m_buffer + buffer_bytes) {
            throw InputError(where(m_address, cylinder, head) +
                             ": the track's records exceed the track buffer");
        }
        places.push_back(at);
        at += n;
    }
    // The next revolution reads them. An end-of-file record (data length 0) ends its chain
    // with unit exception, so reading goes on after it with a Search ID Equal on it.
    std::size_t next = 0;
    bool first_program = true;
    while (first_program || next < counts.counts.size()) {
        put_seek(cylinder, head, first_program ? 0 : counts.counts[next - 1].record);
        ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
        program.add(seek, m_arguments, cc, 6);
        if (first_program) {
            program.add(read_ha, m_buffer, cc, 5);
            program.add(read_r0, r0_at, counts.counts.empty() ? 0 : cc,
                        static_cast<std::uint16_t>(r0_bytes));
        } else {
            add_search(program, search_id_equal, 5);
        }
        const std::uint32_t first_read = m_ccw_area + 8 * 3; // seek + two CCWs before the reads
        for (std::size_t i = next; i < counts.counts.size(); ++i) {
            const auto& c = counts.counts[i];
            program.add(read_ckd, places[i], i + 1 < counts.counts.size() ? cc : 0,
                        static_cast<std::uint16_t>(8 + c.key_length + c.data_length));
        }
        const IoResult result = run();
        first_program = false;
        if (result.ok()) {
            next = counts.counts.size();
            continue;
        }
        const std::uint32_t failed = result.csw.ccw_address - 8;
        if (!result.unit_exception() || result.unit_check() || result.channel_error() ||
            failed < first_read) {
            fail("reading the track", cylinder, head, result);
        }
        next += (failed - first_read) / 8 + 1; // the end-of-file record was read
    }
    const auto ha = core.view(m_buffer, 5);
    dev::CkdTrack track{.flag = ha[0],
                        .cylinder = static_cast<std::uint16_t>((ha[1] << 8) | ha[2]),
                        .head = static_cast<std::uint16_t>((ha[3] << 8) | ha[4]),
                        .records = {}};
    auto record_at = [&](std::uint32_t place) {
        const auto c = decode_count(core.view(place, 8));
        const auto key = core.view(place + 8, c.key_length);
        const auto data = core.view(place + 8 + c.key_length, c.data_length);
        return dev::CkdRecord{
            .count = c, .key = {key.begin(), key.end()}, .data = {data.begin(), data.end()}};
    };
    track.records.push_back(record_at(r0_at));
    for (const std::uint32_t place : places) {
        track.records.push_back(record_at(place));
    }
    return track;
}

std::optional<emu::dasd::FoundRecord>
ChannelVolumeStore::search_key(emu::dasd::TrackNumber first, emu::dasd::TrackNumber last,
                               std::span<const std::uint8_t> key) {
    if (key.empty() || key.size() > 255) {
        throw InputError("2314 at " + m_address.text() + ": a search key has 1 to 255 bytes");
    }
    CoreStorage& core = m_supervisor.storage();
    core.store_bytes(m_arguments + key_argument, key);
    emu::dasd::TrackNumber track = first;
    while (track <= last) {
        const auto cylinder = static_cast<std::uint16_t>(track / 20);
        const auto head = static_cast<std::uint16_t>(track % 20);
        // Read HA orients the drive at the index point, so the search starts at the track's
        // first record; Search Key Equal, multitrack, loops with its TIC; then the count after
        // the record found tells where it is.
        put_seek(cylinder, head);
        ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
        program.add(seek, m_arguments, cc, 6);
        program.add(read_ha, m_buffer + 16, cc, 5);
        const std::uint32_t search = program.add(search_key_equal_mt, m_arguments + key_argument,
                                                 cc, static_cast<std::uint16_t>(key.size()));
        program.transfer_in_channel(search);
        program.add(read_count, m_buffer, 0, 8);
        const IoResult result = run();
        std::optional<dev::CkdCount> found;
        if (result.ok()) {
            const auto next = decode_count(core.view(m_buffer, 8));
            if (next.record > 1) {
                found = dev::CkdCount{.cylinder = next.cylinder,
                                      .head = next.head,
                                      .record = static_cast<std::uint8_t>(next.record - 1)};
            } else {
                // The count read came round past the index point to R1: the record found was
                // the last on its track.
                const Counts counts = read_counts(next.cylinder, next.head);
                if (counts.counts.empty()) {
                    fail("locating the record found", next.cylinder, next.head, result);
                }
                found = counts.counts.back();
            }
        } else if (end_of_cylinder(result) || no_record_found(result)) {
            track = (cylinder + 1u) * 20u; // not on this cylinder from here
            continue;
        } else {
            fail("searching for a key", cylinder, head, result);
        }
        if (found->cylinder * 20u + found->head > last) {
            return std::nullopt;
        }
        // Read the record itself: Search ID Equal on the one before it, then Read CKD.
        put_seek(found->cylinder, found->head, static_cast<std::uint8_t>(found->record - 1));
        ChannelProgramWriter read(core, m_ccw_area, ccw_area_bytes);
        read.add(seek, m_arguments, cc, 6);
        add_search(read, search_id_equal, 5);
        read.add(read_ckd, m_buffer, sli, static_cast<std::uint16_t>(buffer_bytes));
        const IoResult got = run();
        if (!got.ok()) {
            fail("reading the record found", found->cylinder, found->head, got);
        }
        const auto c = decode_count(core.view(m_buffer, 8));
        const auto k = core.view(m_buffer + 8, c.key_length);
        const auto d = core.view(m_buffer + 8 + c.key_length, c.data_length);
        return emu::dasd::FoundRecord{
            .count = c, .key = {k.begin(), k.end()}, .data = {d.begin(), d.end()}};
    }
    return std::nullopt;
}

void ChannelVolumeStore::write_key_data(std::uint16_t cylinder, std::uint16_t head,
                                        std::uint8_t record, std::span<const std::uint8_t> key,
                                        std::span<const std::uint8_t> data) {
    // Check the record and its lengths first (a revolution), so nothing is written on a
    // mismatch.
    const Counts counts = read_counts(cylinder, head);
    const auto it = std::find_if(counts.counts.begin(), counts.counts.end(),
                                 [&](const dev::CkdCount& c) { return c.record == record; });
    if (it == counts.counts.end() || it->key_length != key.size() ||
        it->data_length != data.size()) {
        throw InputError(
            where(m_address, cylinder, head) + ", record " + std::to_string(record) + ": " +
            (it == counts.counts.end() ? "no such record" : "key and data lengths differ"));
    }
    CoreStorage& core = m_supervisor.storage();
    put_seek(cylinder, head, record);
    core.store_u8(m_arguments + 16, mask_writes);
    core.store_bytes(m_buffer, key);
    core.store_bytes(m_buffer + static_cast<std::uint32_t>(key.size()), data);
    ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
    program.add(seek, m_arguments, cc, 6);
    program.add(set_file_mask, m_arguments + 16, cc, 1);
    add_search(program, search_id_equal, 5);
    program.add(write_kd, m_buffer, 0, static_cast<std::uint16_t>(key.size() + data.size()));
    const IoResult result = run();
    if (!result.ok()) {
        fail("writing key and data", cylinder, head, result);
    }
}

void ChannelVolumeStore::write_records(std::uint16_t cylinder, std::uint16_t head,
                                       std::uint8_t from_record,
                                       std::span<const dev::CkdRecord> records) {
    // Check everything before anything is written: the counts, the numbering, the capacity.
    std::vector<dev::CkdCount> kept;
    if (from_record > 0) {
        const Counts counts = read_counts(cylinder, head);
        for (const auto& c : counts.counts) {
            if (c.record < from_record) {
                kept.push_back(c);
            }
        }
        if (from_record > 1 && (kept.empty() || kept.back().record != from_record - 1)) {
            throw InputError(where(m_address, cylinder, head) + ": no record " +
                             std::to_string(from_record - 1) + " to write after");
        }
    }
    std::uint32_t bytes = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto& r = records[i];
        if (r.count.cylinder != cylinder || r.count.head != head ||
            r.count.record != from_record + i || r.key.size() != r.count.key_length ||
            r.data.size() != r.count.data_length) {
            throw InputError(where(m_address, cylinder, head) + ": record " +
                             std::to_string(from_record + i) + " has a bad count");
        }
        if (i > 0 || from_record > 0) {
            kept.push_back(r.count);
        }
        bytes += 8 + r.count.key_length + r.count.data_length;
    }
    if (!dev::Capacity2314::fits(kept) || bytes > buffer_bytes || records.size() > max_records) {
        throw InputError(where(m_address, cylinder, head) +
                         ": the records do not fit on the track");
    }
    CoreStorage& core = m_supervisor.storage();
    put_seek(cylinder, head, from_record == 0 ? 0 : static_cast<std::uint8_t>(from_record - 1));
    core.store_u8(m_arguments + 16, from_record == 0 ? mask_all_writes : mask_writes);
    ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
    program.add(seek, m_arguments, cc, 6);
    program.add(set_file_mask, m_arguments + 16, cc, 1);
    if (from_record == 0) {
        add_search(program, search_ha_equal, 4);
    } else {
        add_search(program, search_id_equal, 5);
    }
    std::uint32_t at = m_buffer;
    if (records.empty()) {
        // Nothing to write: erase the rest of the track after the record searched for.
        const auto count = encode_count(dev::CkdCount{.cylinder = cylinder,
                                                      .head = head,
                                                      .record = from_record,
                                                      .key_length = 0,
                                                      .data_length = 0});
        core.store_bytes(at, count);
        program.add(erase, at, 0, 8);
    }
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto& r = records[i];
        const auto count = encode_count(r.count);
        core.store_bytes(at, count);
        core.store_bytes(at + 8, r.key);
        core.store_bytes(at + 8 + r.count.key_length, r.data);
        const auto n = static_cast<std::uint16_t>(8 + r.count.key_length + r.count.data_length);
        const std::uint8_t command = (from_record == 0 && i == 0) ? write_r0 : write_ckd;
        program.add(command, at, i + 1 < records.size() ? cc : 0, n);
        at += n;
    }
    const IoResult result = run();
    if (!result.ok()) {
        fail("writing records", cylinder, head, result);
    }
}

std::vector<std::uint8_t> ChannelVolumeStore::read_data(std::uint16_t cylinder, std::uint16_t head,
                                                        std::uint8_t record,
                                                        std::uint16_t max_bytes) {
    if (max_bytes >= buffer_bytes) {
        throw InputError(where(m_address, cylinder, head) + ": a block of " +
                         std::to_string(max_bytes) + " bytes exceeds the track buffer");
    }
    CoreStorage& core = m_supervisor.storage();
    put_seek(cylinder, head, record);
    ChannelProgramWriter program(core, m_ccw_area, ccw_area_bytes);
    program.add(seek, m_arguments, cc, 6);
    add_search(program, search_id_equal, 5);
    // One byte more than the block may hold: a longer block shows as the count run out.
    const auto asked = static_cast<std::uint16_t>(max_bytes + 1);
    program.add(read_data_command, m_buffer, sli, asked);
    const IoResult result = run();
    if (!result.ok()) {
        fail("reading a block", cylinder, head, result);
    }
    if (result.csw.count == 0) {
        throw InputError(where(m_address, cylinder, head) + ", record " + std::to_string(record) +
                         ": the block is longer than " + std::to_string(max_bytes) + " bytes");
    }
    const auto bytes = core.view(m_buffer, static_cast<std::uint32_t>(asked - result.csw.count));
    return {bytes.begin(), bytes.end()};
}

IoResult ChannelVolumeStore::read_into(std::uint16_t cylinder, std::uint16_t head,
                                       std::uint8_t first, std::span<const std::uint16_t> lengths,
                                       std::uint32_t address, std::uint16_t exact) {
    if (lengths.empty() || lengths.size() > max_records) {
        throw InputError(where(m_address, cylinder, head) + ": " + std::to_string(lengths.size()) +
                         " records asked in one program (1 to " + std::to_string(max_records) +
                         ")");
    }
    put_seek(cylinder, head, first);
    ChannelProgramWriter program(m_supervisor.storage(), m_ccw_area, ccw_area_bytes);
    program.add(seek, m_arguments, cc, 6);
    add_search(program, search_id_equal, 5);
    std::uint32_t at = address;
    for (std::size_t i = 0; i < lengths.size(); ++i) {
        const bool last = i + 1 == lengths.size();
        const std::uint8_t length_flag = exact != 0 && lengths[i] == exact ? 0 : sli;
        program.add(read_data_command, at, static_cast<std::uint8_t>(length_flag | (last ? 0 : cc)),
                    lengths[i]);
        at += lengths[i];
    }
    const IoResult result = run();
    if (!result.ok()) {
        fail("reading records into core", cylinder, head, result);
    }
    return result;
}

void ChannelVolumeStore::sync() {
    if (dev::CkdImage* pack = m_drive.pack()) {
        pack->sync();
    }
}

} // namespace emu
