// The data of OS/360 datasets on a volume: sequential blocks and partitioned members laid out
// by the 2314 capacity rule (R1..Rn a track, then an EOF record of data length 0), DS1LSTAR and
// DS1TRBAL, and PDS directories (256-byte blocks, 8-byte keys, entries sorted, the X'FF' entry).
// Follows IBM OS/360 Data Management Services GC26-3746 and Hercules dasdblks.h (PDSDIR); the
// DS1LSTAR / DS1TRBAL convention chosen is in docs/volumes-2314.md.
#include "emulator/core/error.h"
#include "emulator/dasd/volume.h"

#include <algorithm>

namespace emu::dasd {

struct Volume::Placed {
    std::uint32_t relative = 0;   // relative track
    std::uint8_t from_record = 1; // the first record written
    std::vector<dev::CkdRecord> records;
};

namespace {

constexpr std::size_t dir_block_bytes = 256;
constexpr std::size_t dir_key_bytes = 8;
const Bytes ff_name(8, 0xFF);

struct Layout {
    std::vector<dev::CkdRecord> records; // what to place: KL/DL and key/data set
};

struct Laid {
    Ttr last_block; // the last record before the EOF (0 when none)
    Ttr eof;
    std::uint16_t balance_after_last = 0; // DS1TRBAL with LSTAR at last_block
    std::uint16_t balance_after_eof = 0;  // DS1TRBAL with LSTAR at the EOF
    std::uint32_t tracks_needed = 0;      // relative tracks 0..n-1 touched
};

dev::CkdRecord data_record(Bytes key, Bytes data) {
    dev::CkdRecord record;
    record.count.key_length = static_cast<std::uint8_t>(key.size());
    record.count.data_length = static_cast<std::uint16_t>(data.size());
    record.key = std::move(key);
    record.data = std::move(data);
    return record;
}

std::uint16_t balance(const std::vector<dev::CkdCount>& counts, std::size_t through) {
    std::uint32_t used = 0;
    for (std::size_t i = 1; i <= through && i < counts.size(); ++i) {
        used += dev::Capacity2314::non_last_bytes(counts[i].key_length, counts[i].data_length);
    }
    return static_cast<std::uint16_t>(
        used >= dev::Capacity2314::track_bytes ? 0 : dev::Capacity2314::track_bytes - used);
}

// Places records (an EOF is added) from relative track start after the counts already there
// (R0 first). Fills placed with one entry a track touched.
template <typename PlacedT>
Laid lay_out(std::vector<dev::CkdRecord> records, std::uint32_t start,
             std::vector<dev::CkdCount> existing, std::vector<PlacedT>& placed) {
    const dev::CkdCount standard_r0{0, 0, 0, 0, 8};
    records.push_back(data_record({}, {}));
    Laid laid;
    std::vector<dev::CkdCount> counts = std::move(existing);
    PlacedT current;
    current.relative = start;
    current.from_record = static_cast<std::uint8_t>(counts.size());
    laid.last_block =
        Ttr{static_cast<std::uint16_t>(start), static_cast<std::uint8_t>(counts.size() - 1)};
    std::vector<dev::CkdCount> last_counts = counts;
    for (std::size_t i = 0; i < records.size(); ++i) {
        dev::CkdRecord& record = records[i];
        std::vector<dev::CkdCount> trial = counts;
        trial.push_back(record.count);
        if (!dev::Capacity2314::fits(trial)) {
            if (!current.records.empty()) {
                placed.push_back(std::move(current));
            }
            current = PlacedT{};
            current.relative =
                static_cast<std::uint32_t>((placed.empty() ? start : placed.back().relative) + 1);
            if (placed.empty()) {
                current.relative = start + 1;
            }
            current.from_record = 1;
            counts = {standard_r0};
            trial = {standard_r0, record.count};
            if (!dev::Capacity2314::fits(trial)) {
                throw emu::InputError("a block of " + std::to_string(record.data.size()) +
                                      " bytes does not fit a 2314 track (7294)");
            }
        }
        record.count.record = static_cast<std::uint8_t>(counts.size());
        counts.push_back(record.count);
        current.records.push_back(record);
        const Ttr at{static_cast<std::uint16_t>(current.relative), record.count.record};
        if (i + 1 < records.size()) {
            laid.last_block = at;
            last_counts = counts;
        } else {
            laid.eof = at;
            laid.balance_after_eof = balance(counts, counts.size() - 1);
        }
    }
    laid.balance_after_last = balance(last_counts, laid.last_block.record);
    if (laid.last_block.record == 0) {
        laid.balance_after_last = dev::Capacity2314::track_bytes;
    }
    placed.push_back(std::move(current));
    laid.tracks_needed = placed.back().relative + 1;
    return laid;
}

std::vector<dev::CkdRecord> block_records(const std::vector<Bytes>& blocks) {
    std::vector<dev::CkdRecord> records;
    records.reserve(blocks.size());
    for (const Bytes& block : blocks) {
        if (block.empty()) {
            throw emu::InputError("a block of 0 bytes would be an end-of-file record");
        }
        records.push_back(data_record({}, block));
    }
    return records;
}

// Blocks that the dataset's DCB attributes cannot hold are refused before anything is written.
void check_blocks(std::string_view what, const Format1Dscb& f1, const std::vector<Bytes>& blocks) {
    const std::uint8_t format = f1.recfm & recfm_format_mask;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const std::size_t size = blocks[i].size();
        std::string problem;
        if (size > f1.blksize) {
            problem = "exceeds BLKSIZE " + std::to_string(f1.blksize);
        } else if (format == recfm_f && f1.lrecl > 0 &&
                   ((f1.recfm & recfm_blocked) != 0 ? size % f1.lrecl != 0 : size != f1.lrecl)) {
            problem = "is not whole records of LRECL " + std::to_string(f1.lrecl);
        }
        if (!problem.empty()) {
            throw emu::InputError(std::string(what) + ": block " + std::to_string(i + 1) + " of " +
                                  std::to_string(size) + " bytes " + problem);
        }
    }
}

struct DirBlock {
    Bytes key;
    Bytes data;
};

// Packs sorted entries into directory blocks: the FF entry after the last, later blocks zero.
std::optional<std::vector<DirBlock>> pack_directory(const std::vector<MemberInfo>& members,
                                                    std::size_t blocks) {
    std::vector<DirBlock> out;
    DirBlock block{Bytes(dir_key_bytes, 0), Bytes(dir_block_bytes, 0)};
    std::size_t used = 2;
    auto close = [&]() {
        put_u16(block.data, static_cast<std::uint16_t>(used));
        out.push_back(block);
        block = DirBlock{Bytes(dir_key_bytes, 0), Bytes(dir_block_bytes, 0)};
        used = 2;
    };
    auto add = [&](const Bytes& name, Ttr ttr, std::uint8_t indicator, const Bytes& user) {
        const std::size_t size = 12 + user.size();
        if (used + size > dir_block_bytes) {
            close();
        }
        std::copy(name.begin(), name.end(), block.data.begin() + used);
        put_u16(std::span(block.data).subspan(used + 8, 2), ttr.track);
        block.data[used + 10] = ttr.record;
        block.data[used + 11] = indicator;
        std::copy(user.begin(), user.end(), block.data.begin() + used + 12);
        used += size;
        block.key = name;
    };
    for (const MemberInfo& member : members) {
        add(ebcdic_field(member.name, 8), member.ttr, member.indicator, member.user_data);
    }
    add(ff_name, Ttr{}, 0, {});
    close();
    if (out.size() > blocks) {
        return std::nullopt;
    }
    while (out.size() < blocks) {
        out.push_back(DirBlock{Bytes(dir_key_bytes, 0), Bytes(dir_block_bytes, 0)});
    }
    return out;
}

// A partitioned dataset's directory blocks (the records before the directory's EOF) and
// where they are.
struct DirectoryBlocks {
    std::vector<Cchhr> at;
    std::vector<DirBlock> blocks;
};

DirectoryBlocks read_directory_blocks(VolumeStore& store, const std::vector<TrackNumber>& tracks) {
    DirectoryBlocks out;
    for (std::uint32_t relative = 0; relative < tracks.size(); ++relative) {
        const TrackNumber track = tracks[relative];
        const dev::CkdTrack read = store.read_track(static_cast<std::uint16_t>(track / heads_2314),
                                                    static_cast<std::uint16_t>(track % heads_2314));
        bool ended = false;
        for (std::size_t i = 1; i < read.records.size() && !ended; ++i) {
            if (read.records[i].count.data_length == 0) {
                ended = true;
            } else {
                out.at.push_back(Cchhr{read.records[i].count.cylinder, read.records[i].count.head,
                                       read.records[i].count.record});
                out.blocks.push_back(DirBlock{read.records[i].key, read.records[i].data});
            }
        }
        if (ended) {
            break;
        }
    }
    return out;
}

// The counts of a track's records up to and with `last_record`.
std::vector<dev::CkdCount> counts_through(VolumeStore& store, TrackNumber track,
                                          std::uint8_t last_record) {
    std::vector<dev::CkdCount> counts;
    const dev::CkdTrack read = store.read_track(static_cast<std::uint16_t>(track / heads_2314),
                                                static_cast<std::uint16_t>(track % heads_2314));
    for (const dev::CkdRecord& record : read.records) {
        if (record.count.record <= last_record) {
            counts.push_back(record.count);
        }
    }
    return counts;
}

} // namespace

std::vector<TrackNumber> Volume::track_list(const DatasetInfo& dataset) const {
    std::vector<TrackNumber> tracks;
    for (const Extent& extent : dataset.extents) {
        for (TrackNumber t = extent.first_track(); t <= extent.last_track(); ++t) {
            tracks.push_back(t);
        }
    }
    return tracks;
}

void Volume::write_layout(const std::vector<TrackNumber>& tracks,
                          const std::vector<Placed>& layout) {
    // From the last track to the first: the first track holds what makes the rest reachable.
    for (auto placed = layout.rbegin(); placed != layout.rend(); ++placed) {
        const TrackNumber track = tracks.at(placed->relative);
        const auto cylinder = static_cast<std::uint16_t>(track / heads_2314);
        const auto head = static_cast<std::uint16_t>(track % heads_2314);
        std::vector<dev::CkdRecord> records = placed->records;
        for (dev::CkdRecord& record : records) {
            record.count.cylinder = cylinder;
            record.count.head = head;
        }
        m_store.write_records(cylinder, head, placed->from_record, records);
    }
}

DatasetInfo Volume::allocate(std::string_view dsname, const DatasetAttributes& attributes,
                             const SpaceRequest& space) {
    if (auto problem = dataset_name_problem(dsname)) {
        throw emu::InputError(*problem);
    }
    if (auto problem = attributes_problem(attributes)) {
        throw emu::InputError(std::string(dsname) + ": " + *problem);
    }
    if (find(dsname)) {
        throw emu::InputError("dataset " + std::string(dsname) + " is already on volume " +
                              m_label.volser);
    }
    std::vector<Placed> layout;
    std::vector<dev::CkdRecord> records;
    if (attributes.dsorg == dsorg_po) {
        if (space.directory_blocks == 0) {
            throw emu::InputError(std::string(dsname) + ": a PO dataset needs directory blocks");
        }
        const auto directory = pack_directory({}, space.directory_blocks);
        for (const DirBlock& block : *directory) {
            records.push_back(data_record(block.key, block.data));
        }
    }
    const Laid laid = lay_out(records, 0, {dev::CkdCount{0, 0, 0, 0, 8}}, layout);
    const std::uint32_t unit = space.unit == SpaceUnit::cylinders ? heads_2314 : 1;
    const std::uint32_t wanted = std::max(space.primary * unit, laid.tracks_needed);
    std::vector<Slot> vtoc = read_vtoc();
    std::vector<bool> free = free_map(vtoc);
    const std::vector<TrackRun> runs = take_space(free, (wanted + unit - 1) / unit * unit,
                                                  space.unit, max_primary_extents, dsname);
    const auto slot =
        std::find_if(vtoc.begin(), vtoc.end(), [](const Slot& s) { return s.dscb.all_zero(); });
    if (slot == vtoc.end()) {
        throw emu::InputError("the VTOC of volume " + m_label.volser + " is full");
    }
    DatasetInfo dataset;
    dataset.dscb = slot->at;
    slot->dscb.data[0] = 0xF1; // taken
    dataset.f1 = new_format1(dsname, attributes, space);
    dataset.extents = make_extents(runs, 0, space.unit);
    if (attributes.dsorg == dsorg_po) {
        dataset.f1.last_used = laid.eof;
        dataset.f1.track_balance = laid.balance_after_eof;
        dataset.f1.dir_bytes_used = 14;
    }
    write_layout(track_list(dataset), layout);
    m_store.sync();
    commit(extent_writes(dataset, vtoc), runs, {});
    return *find(dsname);
}

DatasetInfo Volume::put_sequential(std::string_view dsname, const DatasetAttributes& attributes,
                                   const SpaceRequest& space, const std::vector<Bytes>& blocks) {
    if (auto problem = dataset_name_problem(dsname)) {
        throw emu::InputError(*problem);
    }
    if (auto problem = attributes_problem(attributes)) {
        throw emu::InputError(std::string(dsname) + ": " + *problem);
    }
    if (attributes.dsorg != dsorg_ps) {
        throw emu::InputError(std::string(dsname) + ": put_sequential makes a PS dataset");
    }
    if (find(dsname)) {
        throw emu::InputError("dataset " + std::string(dsname) + " is already on volume " +
                              m_label.volser);
    }
    Format1Dscb shape;
    shape.recfm = attributes.recfm;
    shape.lrecl = attributes.lrecl;
    shape.blksize = attributes.blksize;
    check_blocks(dsname, shape, blocks);
    std::vector<Placed> layout;
    const Laid laid = lay_out(block_records(blocks), 0, {dev::CkdCount{0, 0, 0, 0, 8}}, layout);
    const std::uint32_t unit = space.unit == SpaceUnit::cylinders ? heads_2314 : 1;
    const std::uint32_t primary =
        space.primary == 0 ? (laid.tracks_needed + unit - 1) / unit : space.primary;
    std::vector<Slot> vtoc = read_vtoc();
    std::vector<bool> free = free_map(vtoc);
    std::vector<TrackRun> runs =
        take_space(free, primary * unit, space.unit, max_primary_extents, dsname);
    DatasetInfo dataset;
    dataset.extents = make_extents(runs, 0, space.unit);
    while (dataset.tracks() < laid.tracks_needed) {
        if (space.secondary == 0 || dataset.extents.size() >= max_extents) {
            throw emu::InputError(std::string(dsname) + ": the data needs " +
                                  std::to_string(laid.tracks_needed) + " tracks; the space " +
                                  "given holds " + std::to_string(dataset.tracks()));
        }
        const std::vector<TrackRun> more =
            take_space(free, space.secondary * unit, space.unit, 1, dsname);
        for (const Extent& extent :
             make_extents(more, static_cast<std::uint8_t>(dataset.extents.size()), space.unit)) {
            dataset.extents.push_back(extent);
        }
        runs.insert(runs.end(), more.begin(), more.end());
    }
    const auto slot =
        std::find_if(vtoc.begin(), vtoc.end(), [](const Slot& s) { return s.dscb.all_zero(); });
    if (slot == vtoc.end()) {
        throw emu::InputError("the VTOC of volume " + m_label.volser + " is full");
    }
    dataset.dscb = slot->at;
    slot->dscb.data[0] = 0xF1; // taken
    dataset.f1 = new_format1(dsname, attributes, space);
    dataset.f1.last_used = laid.last_block;
    dataset.f1.track_balance = laid.balance_after_last;
    // Data first, in space the F5 still calls free; then the DSCBs and the F5 (commit).
    write_layout(track_list(dataset), layout);
    m_store.sync();
    commit(extent_writes(dataset, vtoc), runs, {});
    return *find(dsname);
}

void Volume::write_sequential(std::string_view dsname, const std::vector<Bytes>& blocks) {
    DatasetInfo dataset = require(dsname);
    if ((dataset.f1.dsorg & ~dsorg_unmovable) != dsorg_ps) {
        throw emu::InputError("dataset " + std::string(dsname) + " is not sequential (PS)");
    }
    check_blocks(dsname, dataset.f1, blocks);
    std::vector<Placed> layout;
    const Laid laid = lay_out(block_records(blocks), 0, {dev::CkdCount{0, 0, 0, 0, 8}}, layout);
    // 1. Truncate: an EOF at R1 of the first track, DS1LSTAR 0.
    const TrackNumber first = dataset.extents.at(0).first_track();
    const auto c0 = static_cast<std::uint16_t>(first / heads_2314);
    const auto h0 = static_cast<std::uint16_t>(first % heads_2314);
    dev::CkdRecord eof = data_record({}, {});
    eof.count = dev::CkdCount{c0, h0, 1, 0, 0};
    m_store.write_records(c0, h0, 1, std::span(&eof, 1));
    dataset.f1.last_used = Ttr{};
    dataset.f1.track_balance = dev::Capacity2314::track_bytes;
    const DscbRecord truncated = dataset.f1.encode();
    m_store.write_key_data(dataset.dscb.cylinder, dataset.dscb.head, dataset.dscb.record,
                           truncated.key, truncated.data);
    m_store.sync();
    // 2. Secondary extents as needed (each a complete VTOC change).
    while (dataset.tracks() < laid.tracks_needed) {
        dataset = extend(dsname);
    }
    // 3. The data, last track first; 4. DS1LSTAR and DS1TRBAL.
    write_layout(track_list(dataset), layout);
    m_store.sync();
    dataset.f1.last_used = laid.last_block;
    dataset.f1.track_balance = laid.balance_after_last;
    const DscbRecord done = dataset.f1.encode();
    m_store.write_key_data(dataset.dscb.cylinder, dataset.dscb.head, dataset.dscb.record, done.key,
                           done.data);
    m_store.sync();
}

std::vector<Bytes> Volume::read_chain(const std::vector<TrackNumber>& tracks, Ttr from,
                                      std::string_view what) {
    std::vector<Bytes> out;
    for (std::uint32_t relative = from.track; relative < tracks.size(); ++relative) {
        const TrackNumber track = tracks[relative];
        const dev::CkdTrack read =
            m_store.read_track(static_cast<std::uint16_t>(track / heads_2314),
                               static_cast<std::uint16_t>(track % heads_2314));
        const std::uint8_t start = relative == from.track ? from.record : 1;
        bool found_start = false;
        for (const dev::CkdRecord& record : read.records) {
            if (record.count.record < start || record.count.record == 0) {
                continue;
            }
            found_start = true;
            if (record.count.data_length == 0) {
                return out;
            }
            out.push_back(record.data);
        }
        if (!found_start) {
            throw emu::InputError(std::string(what) + ": cyl " +
                                  std::to_string(track / heads_2314) + " head " +
                                  std::to_string(track % heads_2314) + ": no record " +
                                  std::to_string(start) + " where the data goes on (TTR " +
                                  std::to_string(relative) + "/" + std::to_string(start) + ")");
        }
    }
    throw emu::InputError(std::string(what) + ": no end-of-file record within its " +
                          std::to_string(tracks.size()) + " tracks");
}

std::vector<Bytes> Volume::read_sequential(std::string_view dsname) {
    const DatasetInfo dataset = require(dsname);
    if ((dataset.f1.dsorg & ~dsorg_unmovable) != dsorg_ps) {
        throw emu::InputError("dataset " + std::string(dsname) + " is not sequential (PS)");
    }
    // DS1LSTAR 0 is an empty dataset: a rewrite cut short after its truncation (online, where
    // a track's records are written one CCW at a time) reads as empty, never as a mixture.
    if (dataset.f1.last_used == Ttr{}) {
        return {};
    }
    return read_chain(track_list(dataset), Ttr{0, 1}, dsname);
}

std::vector<MemberInfo> Volume::read_directory(const DatasetInfo& dataset,
                                               const std::vector<TrackNumber>& tracks) {
    if ((dataset.f1.dsorg & ~dsorg_unmovable) != dsorg_po) {
        throw emu::InputError("dataset " + dataset.f1.dsname + " is not partitioned (PO)");
    }
    std::vector<MemberInfo> members;
    for (TrackNumber track : tracks) {
        const dev::CkdTrack read =
            m_store.read_track(static_cast<std::uint16_t>(track / heads_2314),
                               static_cast<std::uint16_t>(track % heads_2314));
        for (std::size_t i = 1; i < read.records.size(); ++i) {
            const dev::CkdRecord& record = read.records[i];
            const std::string where =
                dataset.f1.dsname + ": directory " +
                cchhr_text({record.count.cylinder, record.count.head, record.count.record});
            if (record.data.size() != dir_block_bytes || record.key.size() != dir_key_bytes) {
                throw emu::InputError(where + ": not a directory block (KL 8, DL 256)");
            }
            const std::size_t used = get_u16(record.data);
            std::size_t at = 2;
            while (at + 12 <= used && used <= dir_block_bytes) {
                const Bytes name(record.data.begin() + static_cast<std::ptrdiff_t>(at),
                                 record.data.begin() + static_cast<std::ptrdiff_t>(at + 8));
                if (name == ff_name) {
                    return members;
                }
                MemberInfo member;
                member.name = text_field(name);
                member.ttr =
                    Ttr{get_u16(std::span(record.data).subspan(at + 8, 2)), record.data[at + 10]};
                member.indicator = record.data[at + 11];
                const std::size_t user = 2u * (member.indicator & 0x1F);
                member.user_data.assign(
                    record.data.begin() + static_cast<std::ptrdiff_t>(at + 12),
                    record.data.begin() +
                        static_cast<std::ptrdiff_t>(std::min(at + 12 + user, dir_block_bytes)));
                if (members.empty() || members.back().name != member.name) {
                    members.push_back(member); // a repeat is an interrupted STOW's copy
                }
                at += 12 + user;
            }
        }
    }
    throw emu::InputError(dataset.f1.dsname + ": the directory has no X'FF' last entry");
}

std::vector<MemberInfo> Volume::members(std::string_view dsname) {
    const DatasetInfo dataset = require(dsname);
    return read_directory(dataset, track_list(dataset));
}

std::vector<Bytes> Volume::read_member(std::string_view dsname, std::string_view member) {
    if (auto problem = member_name_problem(member)) {
        throw emu::InputError(*problem);
    }
    const DatasetInfo dataset = require(dsname);
    const std::vector<TrackNumber> tracks = track_list(dataset);
    for (const MemberInfo& entry : read_directory(dataset, tracks)) {
        if (entry.name == member) {
            return read_chain(tracks, entry.ttr,
                              std::string(dsname) + "(" + std::string(member) + ")");
        }
    }
    throw emu::InputError("member " + std::string(member) + " is not in " + std::string(dsname));
}

void Volume::put_member(std::string_view dsname, std::string_view member,
                        const std::vector<Bytes>& blocks) {
    if (auto problem = member_name_problem(member)) {
        throw emu::InputError(*problem);
    }
    DatasetInfo dataset = require(dsname);
    std::vector<TrackNumber> tracks = track_list(dataset);
    std::vector<MemberInfo> entries = read_directory(dataset, tracks);
    check_blocks(std::string(dsname) + "(" + std::string(member) + ")", dataset.f1, blocks);
    const DirectoryBlocks directory = read_directory_blocks(m_store, tracks);
    const std::vector<Cchhr>& dir_at = directory.at;
    const std::vector<DirBlock>& old_blocks = directory.blocks;
    // The directory is in EBCDIC collating order (letters before digits).
    const Bytes wanted = ebcdic_field(member, 8);
    auto place = std::lower_bound(
        entries.begin(), entries.end(), wanted,
        [](const MemberInfo& e, const Bytes& n) { return ebcdic_field(e.name, 8) < n; });
    if (place == entries.end() || place->name != member) {
        place = entries.insert(place, MemberInfo{std::string(member), {}, 0, {}});
    }
    if (!pack_directory(entries, dir_at.size())) {
        throw emu::InputError(std::string(dsname) + ": the directory (" +
                              std::to_string(dir_at.size()) + " blocks) is full; " +
                              std::string(member) + " was not added");
    }
    // 1. The member's data after DS1LSTAR (extending first when it needs more tracks).
    const Ttr last = dataset.f1.last_used;
    const std::vector<dev::CkdCount> existing =
        counts_through(m_store, tracks.at(last.track), last.record);
    std::vector<Placed> layout;
    const Laid laid = lay_out(block_records(blocks), last.track, existing, layout);
    while (tracks.size() < laid.tracks_needed) {
        dataset = extend(dsname);
        tracks = track_list(dataset);
    }
    write_layout(tracks, layout);
    m_store.sync();
    // 2. DS1LSTAR: the member's EOF.
    place->ttr =
        Ttr{static_cast<std::uint16_t>(layout.front().relative), layout.front().from_record};
    const std::vector<DirBlock> new_blocks = *pack_directory(entries, dir_at.size());
    dataset.f1.last_used = laid.eof;
    dataset.f1.track_balance = laid.balance_after_eof;
    for (const DirBlock& block : new_blocks) {
        if (block.key == ff_name) {
            dataset.f1.dir_bytes_used = static_cast<std::uint8_t>(get_u16(block.data));
        }
    }
    const DscbRecord f1 = dataset.f1.encode();
    m_store.write_key_data(dataset.dscb.cylinder, dataset.dscb.head, dataset.dscb.record, f1.key,
                           f1.data);
    m_store.sync();
    // 3. STOW: the directory blocks that change, the last first.
    for (std::size_t i = new_blocks.size(); i-- > 0;) {
        if (new_blocks[i].key != old_blocks[i].key || new_blocks[i].data != old_blocks[i].data) {
            m_store.write_key_data(dir_at[i].cylinder, dir_at[i].head, dir_at[i].record,
                                   new_blocks[i].key, new_blocks[i].data);
        }
    }
    m_store.sync();
}

} // namespace emu::dasd
