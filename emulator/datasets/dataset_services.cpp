// The supervisor's dataset services; see dataset_services.h.
#include "emulator/datasets/dataset_services.h"

#include "emulator/core/error.h"

#include <algorithm>

namespace emu {

namespace {

constexpr std::uint32_t heads = 20;

} // namespace

emu::dasd::DasdDate DatasetServices::today() const {
    // The machine's calendar: emulated days since the installation's epoch.
    return emu::dasd::date_after(emu::dasd::installation_epoch,
                                 m_units.supervisor().now() / (86'400 * ns_per_s));
}

emu::dasd::Volume& DatasetServices::dated(Mounted& mounted) {
    mounted.volume->set_today(today());
    return *mounted.volume;
}

void DatasetServices::mount(int drive) {
    for (const auto& m : m_mounted) {
        if (m->drive == drive) {
            return;
        }
    }
    auto mounted = std::make_unique<Mounted>();
    mounted->drive = drive;
    mounted->store = std::make_unique<ChannelVolumeStore>(
        m_units.supervisor(), m_units.disk_address(drive), m_units.disk(drive));
    mounted->volume = std::make_unique<emu::dasd::Volume>(*mounted->store);
    m_mounted.push_back(std::move(mounted));
}

std::vector<std::string> DatasetServices::volumes() const {
    std::vector<std::string> out;
    for (const auto& m : m_mounted) {
        out.push_back(m->volume->label().volser);
    }
    return out;
}

DatasetServices::Mounted& DatasetServices::volume_of(int drive) {
    for (const auto& m : m_mounted) {
        if (m->drive == drive) {
            return *m;
        }
    }
    throw ConfigError("2314 drive " + std::to_string(drive) + ": no volume is mounted there");
}

std::pair<DatasetServices::Mounted*, emu::dasd::DatasetInfo>
DatasetServices::find(const std::string& dsname) {
    for (const auto& m : m_mounted) {
        if (auto info = m->volume->find(dsname)) {
            return {m.get(), *info};
        }
    }
    throw InputError("dataset " + dsname + ": not on any mounted volume");
}

emu::dasd::DatasetInfo DatasetServices::allocate(int drive, const std::string& dsname,
                                                 const emu::dasd::DatasetAttributes& attributes,
                                                 const emu::dasd::SpaceRequest& space) {
    return dated(volume_of(drive)).allocate(dsname, attributes, space);
}

emu::dasd::DatasetInfo DatasetServices::put(int drive, const std::string& dsname,
                                            const emu::dasd::DatasetAttributes& attributes,
                                            const emu::dasd::SpaceRequest& space,
                                            const std::vector<emu::dasd::Bytes>& blocks) {
    return dated(volume_of(drive)).put_sequential(dsname, attributes, space, blocks);
}

std::vector<emu::dasd::Bytes> DatasetServices::read_all(const std::string& dsname) {
    return find(dsname).first->volume->read_sequential(dsname);
}

emu::dasd::DatasetInfo DatasetServices::extend(const std::string& dsname, std::uint32_t tracks) {
    return dated(*find(dsname).first).extend(dsname, tracks);
}

void DatasetServices::remove(const std::string& dsname) {
    if (std::any_of(m_open.begin(), m_open.end(),
                    [&](const Open& o) { return o.dsname == dsname; })) {
        throw InputError("dataset " + dsname + ": open, so it cannot be deleted");
    }
    find(dsname).first->volume->remove(dsname);
}

DatasetHandle DatasetServices::open(const std::string& dsname) {
    auto [on, info] = find(dsname);
    const auto fixed = static_cast<std::uint8_t>(info.f1.recfm & 0xC0);
    if (info.f1.dsorg != emu::dasd::dsorg_ps || fixed != emu::dasd::recfm_f ||
        info.f1.blksize == 0) {
        throw InputError("dataset " + dsname +
                         ": block access is built for fixed-block (RECFM F or FB) sequential "
                         "datasets; read this one whole");
    }
    if (dev::Capacity2314::records_per_track(0, info.f1.blksize) == 0) {
        throw InputError("dataset " + dsname + ": BLKSIZE " + std::to_string(info.f1.blksize) +
                         " exceeds a 2314 track (7294 bytes)");
    }
    Open open;
    open.id = m_next_handle++;
    open.dsname = dsname;
    open.on = on;
    take_extents(open, info);
    open.blksize = info.f1.blksize;
    // Blocks fill each track by the capacity rule, R1 onwards (emulator/dasd/volume_data.cpp).
    open.per_track = dev::Capacity2314::records_per_track(0, info.f1.blksize);
    // DS1LSTAR: the TTR of the last block (000000 when the dataset is empty).
    const emu::dasd::Ttr last = info.f1.last_used;
    open.blocks = last.record == 0 ? 0u : last.track * open.per_track + last.record;
    m_open.push_back(std::move(open));
    return DatasetHandle{m_open.back().id};
}

void DatasetServices::close(DatasetHandle handle) {
    std::erase_if(m_open, [&](const Open& o) { return o.id == handle.value; });
}

void DatasetServices::take_extents(Open& open, const emu::dasd::DatasetInfo& info) {
    open.info = info;
    open.tracks.clear();
    for (const emu::dasd::Extent& extent : info.extents) {
        for (emu::dasd::TrackNumber t = extent.first_track(); t <= extent.last_track(); ++t) {
            open.tracks.push_back(t);
        }
    }
}

DatasetServices::Open& DatasetServices::opened(DatasetHandle handle) {
    for (auto& o : m_open) {
        if (o.id == handle.value) {
            return o;
        }
    }
    throw InputError("dataset handle " + std::to_string(handle.value) + " is not open");
}

const DatasetServices::Open& DatasetServices::opened(DatasetHandle handle) const {
    for (const auto& o : m_open) {
        if (o.id == handle.value) {
            return o;
        }
    }
    throw InputError("dataset handle " + std::to_string(handle.value) + " is not open");
}

std::uint32_t DatasetServices::blocks(DatasetHandle handle) const {
    return opened(handle).blocks;
}

std::tuple<std::uint16_t, std::uint16_t, std::uint8_t>
DatasetServices::where(const Open& open, std::uint32_t block) const {
    if (block >= open.blocks) {
        throw InputError("dataset " + open.dsname + ": block " + std::to_string(block) +
                         " is past its " + std::to_string(open.blocks) + " blocks");
    }
    const emu::dasd::TrackNumber track = open.tracks.at(block / open.per_track);
    return {static_cast<std::uint16_t>(track / heads), static_cast<std::uint16_t>(track % heads),
            static_cast<std::uint8_t>(block % open.per_track + 1)};
}

emu::dasd::Bytes DatasetServices::read_block(DatasetHandle handle, std::uint32_t block) {
    const Open& open = opened(handle);
    const auto [cylinder, head, record] = where(open, block);
    emu::dasd::Bytes data = open.on->store->read_data(cylinder, head, record, open.blksize);
    // Block access takes every block of a fixed-block dataset as BLKSIZE long (append_blocks
    // writes no other); one that is not (a truncated FB block, a damaged or foreign pack) is
    // refused here, before a caller indexes into it.
    if (fixed(open) && data.size() != open.blksize) {
        throw InputError("dataset " + open.dsname + ": block " + std::to_string(block) + " has " +
                         std::to_string(data.size()) + " bytes; its DSCB says " +
                         format_text(open));
    }
    return data;
}

bool DatasetServices::fixed(const Open& open) {
    return (open.info.f1.recfm & emu::dasd::recfm_format_mask) == emu::dasd::recfm_f;
}

std::string DatasetServices::format_text(const Open& open) {
    const bool blocked = (open.info.f1.recfm & emu::dasd::recfm_blocked) != 0;
    return std::string("RECFM ") + (blocked ? "FB" : "F") + ", BLKSIZE " +
           std::to_string(open.blksize);
}

void DatasetServices::write_block(DatasetHandle handle, std::uint32_t block,
                                  const emu::dasd::Bytes& data) {
    const Open& open = opened(handle);
    const auto [cylinder, head, record] = where(open, block);
    open.on->store->write_key_data(cylinder, head, record, {}, data);
}

dev::CkdRecord DatasetServices::record_at(emu::dasd::TrackNumber track, std::uint8_t record,
                                          const emu::dasd::Bytes& data) const {
    dev::CkdRecord out;
    out.count = dev::CkdCount{static_cast<std::uint16_t>(track / heads),
                              static_cast<std::uint16_t>(track % heads), record, 0,
                              static_cast<std::uint16_t>(data.size())};
    out.data = data;
    return out;
}

std::uint32_t DatasetServices::append_blocks(DatasetHandle handle,
                                             const std::vector<emu::dasd::Bytes>& blocks) {
    Open& open = opened(handle);
    const std::uint32_t first = open.blocks;
    if (blocks.empty()) {
        return first;
    }
    // Check everything before anything is written.
    const std::uint8_t format = open.info.f1.recfm & emu::dasd::recfm_format_mask;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (blocks[i].size() != open.blksize || format != emu::dasd::recfm_f) {
            throw InputError("dataset " + open.dsname + ": appended block " +
                             std::to_string(first + i) + " has " +
                             std::to_string(blocks[i].size()) + " bytes; block access appends " +
                             "whole blocks of BLKSIZE " + std::to_string(open.blksize));
        }
    }
    const AppendPlan plan = plan_append(open, first, blocks.size());
    // Secondary extents first (each a complete VTOC change of its own).
    while (open.tracks.size() <= plan.eof_track) {
        const emu::dasd::DatasetInfo extended = dated(*open.on).extend(open.dsname);
        for (Open& other : m_open) {
            if (other.dsname == open.dsname) {
                take_extents(other, extended);
            }
        }
    }
    write_appended(open, plan, blocks);
    set_appended_end(open, plan);
    return first;
}

DatasetServices::AppendPlan DatasetServices::plan_append(const Open& open, std::uint32_t first,
                                                         std::size_t count) const {
    // Block n on relative track n / per_track, record n % per_track + 1 (the capacity rule, as
    // the volume code lays out a fixed-block dataset); the end-of-file record right after the
    // last block when the capacity rule lets it share that track, otherwise at R1 of the next
    // track.
    AppendPlan plan;
    plan.first = first;
    plan.last = first + static_cast<std::uint32_t>(count) - 1;
    plan.last_track = plan.last / open.per_track;
    plan.on_last_track = plan.last % open.per_track + 1;
    std::vector<dev::CkdCount> counts{dev::CkdCount{0, 0, 0, 0, 8}};
    for (std::uint32_t r = 1; r <= plan.on_last_track; ++r) {
        counts.push_back(dev::CkdCount{0, 0, static_cast<std::uint8_t>(r), 0, open.blksize});
    }
    counts.push_back(dev::CkdCount{0, 0, static_cast<std::uint8_t>(plan.on_last_track + 1), 0, 0});
    plan.eof_shares = dev::Capacity2314::fits(counts);
    plan.eof_track = plan.eof_shares ? plan.last_track : plan.last_track + 1;
    return plan;
}

void DatasetServices::write_appended(const Open& open, const AppendPlan& plan,
                                     const std::vector<emu::dasd::Bytes>& blocks) {
    emu::dasd::VolumeStore& store = *open.on->store;
    auto write_track = [&](std::uint32_t relative, std::uint8_t from_record,
                           std::vector<dev::CkdRecord> records) {
        const emu::dasd::TrackNumber track = open.tracks.at(relative);
        store.write_records(static_cast<std::uint16_t>(track / heads),
                            static_cast<std::uint16_t>(track % heads), from_record, records);
    };
    // 1. The new end-of-file record where it is beyond the last block's track; where it shares
    //    that track, a spare one at R1 of the next track (if the extents have one), so that a
    //    kill between the block and its EOF still leaves the chain ended within the extents.
    if (plan.eof_track < open.tracks.size() &&
        (plan.eof_track != plan.last_track || plan.eof_track + 1 < open.tracks.size())) {
        const std::uint32_t spare = plan.eof_shares ? plan.last_track + 1 : plan.eof_track;
        write_track(spare, 1, {record_at(open.tracks.at(spare), 1, {})});
    }
    // 2. The data tracks, the last first: the first track touched holds the old EOF, so the new
    //    blocks become part of the dataset's chain only when it is rewritten.
    const std::uint32_t first_track = plan.first / open.per_track;
    for (std::uint32_t relative = plan.last_track + 1; relative-- > first_track;) {
        const std::uint32_t from_block = std::max(plan.first, relative * open.per_track);
        const std::uint32_t to_block = std::min(plan.last, (relative + 1) * open.per_track - 1);
        const auto from_record = static_cast<std::uint8_t>(from_block % open.per_track + 1);
        std::vector<dev::CkdRecord> records;
        for (std::uint32_t b = from_block; b <= to_block; ++b) {
            records.push_back(record_at(open.tracks.at(relative),
                                        static_cast<std::uint8_t>(b % open.per_track + 1),
                                        blocks[b - plan.first]));
        }
        if (relative == plan.last_track && plan.eof_shares) {
            records.push_back(record_at(open.tracks.at(relative),
                                        static_cast<std::uint8_t>(plan.on_last_track + 1), {}));
        }
        write_track(relative, from_record, std::move(records));
    }
    store.sync();
}

void DatasetServices::set_appended_end(Open& open, const AppendPlan& plan) {
    // 3. DS1LSTAR (the last block) and DS1TRBAL (the track left after it, by the capacity rule).
    std::uint32_t used = 0;
    for (std::uint32_t r = 1; r <= plan.on_last_track; ++r) {
        used += dev::Capacity2314::non_last_bytes(0, open.blksize);
    }
    const auto balance = static_cast<std::uint16_t>(
        used >= dev::Capacity2314::track_bytes ? 0 : dev::Capacity2314::track_bytes - used);
    const emu::dasd::Ttr lstar{static_cast<std::uint16_t>(plan.last_track),
                               static_cast<std::uint8_t>(plan.on_last_track)};
    open.on->volume->set_end_of_data(open.info.dscb, open.dsname, lstar, balance);
    for (Open& other : m_open) {
        if (other.dsname == open.dsname) {
            other.blocks = plan.last + 1;
            other.info.f1.last_used = lstar;
            other.info.f1.track_balance = balance;
        }
    }
}

IoResult DatasetServices::read_into(DatasetHandle handle, std::uint32_t first, std::uint32_t bytes,
                                    std::uint32_t address) {
    const Open& open = opened(handle);
    if (bytes == 0) {
        throw InputError("dataset " + open.dsname + ": nothing to read");
    }
    IoResult result;
    std::uint32_t block = first;
    std::uint32_t left = bytes;
    while (left > 0) {
        const auto [cylinder, head, record] = where(open, block);
        // The rest of this track's blocks, as far as the bytes go.
        std::vector<std::uint16_t> lengths;
        std::uint32_t r = record;
        while (left > 0 && r <= open.per_track) {
            where(open, block); // a block past the end is an error naming it
            const std::uint32_t n = std::min<std::uint32_t>(left, open.blksize);
            lengths.push_back(static_cast<std::uint16_t>(n));
            left -= n;
            ++block;
            ++r;
        }
        // A whole block of a fixed-block dataset is read without SLI: a record of any other
        // length ends the program with incorrect length, instead of leaving core half read.
        const std::uint16_t exact = fixed(open) ? open.blksize : 0;
        try {
            result = open.on->store->read_into(cylinder, head, record, lengths, address, exact);
        } catch (const InputError& e) {
            const auto from = static_cast<std::uint32_t>(block - lengths.size());
            const std::string blocks = from + 1 == block ? "block " + std::to_string(from)
                                                         : "blocks " + std::to_string(from) + "-" +
                                                               std::to_string(block - 1);
            throw InputError("dataset " + open.dsname + ": " + blocks + " (" + format_text(open) +
                             "): " + e.what());
        }
        for (const std::uint16_t n : lengths) {
            address += n;
        }
    }
    return result;
}

} // namespace emu
