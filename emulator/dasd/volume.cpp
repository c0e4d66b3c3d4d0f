// An OS/360 volume on a 2314 pack: init, the VTOC, space (F5) and the DSCB write order; see
// volume.h and docs/volumes-2314.md. Datasets' data: volume_data.cpp.
#include "emulator/dasd/volume.h"

#include "emulator/core/error.h"

#include <algorithm>

namespace emu::dasd {

namespace {

constexpr std::uint16_t primary_cylinders = 200;
constexpr TrackNumber volume_tracks = std::uint32_t{primary_cylinders} * heads_2314;
constexpr std::uint8_t dscbs_per_track = 25;

dev::CkdRecord make_record(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record,
                           Bytes key, Bytes data) {
    dev::CkdRecord out;
    out.count = dev::CkdCount{cylinder, head, record, static_cast<std::uint8_t>(key.size()),
                              static_cast<std::uint16_t>(data.size())};
    out.key = std::move(key);
    out.data = std::move(data);
    return out;
}

Bytes as_bytes(const auto& array) {
    return Bytes(array.begin(), array.end());
}

void mark(std::vector<bool>& map, TrackNumber first, std::uint32_t count, bool value) {
    for (TrackNumber t = first; t < first + count && t < map.size(); ++t) {
        map[t] = value;
    }
}

std::vector<TrackRun> runs_of(const std::vector<bool>& map) {
    std::vector<TrackRun> runs;
    for (TrackNumber t = 0; t < map.size(); ++t) {
        if (!map[t]) {
            continue;
        }
        if (!runs.empty() && runs.back().first + runs.back().count == t) {
            ++runs.back().count;
        } else {
            runs.push_back(TrackRun{t, 1});
        }
    }
    return runs;
}

} // namespace

std::uint32_t DatasetInfo::tracks() const {
    std::uint32_t total = 0;
    for (const Extent& extent : extents) {
        total += extent.tracks();
    }
    return total;
}

std::optional<std::string> attributes_problem(const DatasetAttributes& a) {
    if (a.dsorg != dsorg_ps && a.dsorg != dsorg_po) {
        return std::string("DSORG must be PS or PO");
    }
    const std::uint8_t format = a.recfm & recfm_format_mask;
    if (format == 0 || (a.recfm & (recfm_spanned | recfm_track_overflow)) != 0) {
        return "RECFM " + recfm_text(a.recfm) + " is not one of F, FB, V, VB, U";
    }
    if (a.blksize == 0 || a.blksize > dev::Capacity2314::track_bytes) {
        return "BLKSIZE " + std::to_string(a.blksize) + " must be 1-7294 (a 2314 track; " +
               "track overflow is not supported)";
    }
    if (format == recfm_f) {
        if (a.lrecl == 0) {
            return std::string("LRECL must be given for RECFM F or FB");
        }
        if ((a.recfm & recfm_blocked) == 0 && a.blksize != a.lrecl) {
            return "RECFM F needs BLKSIZE = LRECL (" + std::to_string(a.lrecl) + ")";
        }
        if (a.blksize % a.lrecl != 0) {
            return "RECFM FB needs BLKSIZE a multiple of LRECL (" + std::to_string(a.lrecl) + ")";
        }
    }
    if (format == recfm_v && (a.lrecl < 5 || a.lrecl + 4 > a.blksize)) {
        return "RECFM V/VB needs LRECL 5.. and BLKSIZE >= LRECL + 4";
    }
    return std::nullopt;
}

void Volume::init(VolumeStore& store, std::string_view volser, std::string_view owner,
                  std::uint16_t vtoc_tracks) {
    if (auto problem = volser_problem(volser)) {
        throw emu::ConfigError(*problem);
    }
    if (vtoc_tracks < 1 || vtoc_tracks > heads_2314 - 1) {
        throw emu::ConfigError("the VTOC must be 1-19 tracks (cylinder 0 from head 1)");
    }
    // Cylinder 0 track 0: IPL1 (a disabled-wait PSW and a NOP CCW), IPL2, VOL1 as dasdinit.
    Bytes ipl1(24, 0);
    ipl1[1] = 0x06; // PSW X'00060000 0000000F'
    ipl1[7] = 0x0F;
    ipl1[8] = 0x03; // CCW X'03000000 00000001': NOP
    ipl1[15] = 0x01;
    Vol1Label label;
    label.volser = std::string(volser);
    label.vtoc = Cchhr{0, 1, 1};
    label.owner = std::string(owner);
    const std::vector<dev::CkdRecord> track0 = {
        make_record(0, 0, 1, ebcdic_field("IPL1", 4), ipl1),
        make_record(0, 0, 2, ebcdic_field("IPL2", 4), Bytes(144, 0)),
        make_record(0, 0, 3, ebcdic_field("VOL1", 4), label.encode())};
    const Extent vtoc = Extent::of_tracks(Extent::type_data, 0, 1, vtoc_tracks);
    Format4Dscb f4 = Format4Dscb::for_2314(
        vtoc, store.cylinders() > primary_cylinders
                  ? static_cast<std::uint16_t>((store.cylinders() - primary_cylinders) * heads_2314)
                  : 0);
    f4.format0_count = static_cast<std::uint16_t>(vtoc_tracks * dscbs_per_track - 2);
    Format5Dscb f5;
    const TrackNumber first_free = 1 + vtoc_tracks;
    const std::uint32_t free_count = volume_tracks - first_free;
    f5.extents[0] = FreeExtent{static_cast<std::uint16_t>(first_free),
                               static_cast<std::uint16_t>(free_count / heads_2314),
                               static_cast<std::uint8_t>(free_count % heads_2314)};
    // VTOC tracks from the last to the first, then track 0: until VOL1 exists the pack holds
    // no volume at all.
    for (std::uint16_t head = vtoc_tracks; head >= 1; --head) {
        std::vector<dev::CkdRecord> records;
        for (std::uint8_t r = 1; r <= dscbs_per_track; ++r) {
            DscbRecord dscb;
            if (head == 1 && r == 1) {
                dscb = f4.encode();
            } else if (head == 1 && r == 2) {
                dscb = f5.encode();
            }
            records.push_back(make_record(0, head, r, as_bytes(dscb.key), as_bytes(dscb.data)));
        }
        store.write_records(0, head, 1, records);
    }
    store.sync();
    store.write_records(0, 0, 1, track0);
    store.sync();
}

Volume::Volume(VolumeStore& store) : m_store(store), m_today(installation_epoch) {
    const dev::CkdTrack track0 = m_store.read_track(0, 0);
    const auto vol1 = std::find_if(track0.records.begin(), track0.records.end(),
                                   [](const dev::CkdRecord& r) { return r.count.record == 3; });
    if (vol1 == track0.records.end() || vol1->key != ebcdic_field("VOL1", 4)) {
        throw emu::InputError("cyl 0 head 0 rec 3: no VOL1 label (not an OS/360 volume)");
    }
    try {
        m_label = Vol1Label::decode(vol1->data);
    } catch (const emu::InputError& error) {
        throw emu::InputError(std::string("cyl 0 head 0 rec 3: ") + error.what());
    }
    m_format4_at = m_label.vtoc;
    const Format4Dscb f4 = format4();
    if (f4.device_cylinders != primary_cylinders || f4.device_heads != heads_2314 ||
        f4.track_length != dev::Capacity2314::track_bytes) {
        throw emu::InputError(cchhr_text(m_format4_at) + ": the F4 DSCB does not describe a 2314");
    }
}

Format4Dscb Volume::format4() {
    const dev::CkdTrack track = m_store.read_track(m_format4_at.cylinder, m_format4_at.head);
    for (const dev::CkdRecord& record : track.records) {
        if (record.count.record == m_format4_at.record && record.key.size() == dscb_key_bytes &&
            record.data.size() == dscb_data_bytes && record.data[0] == 0xF4) {
            DscbRecord dscb;
            std::copy(record.key.begin(), record.key.end(), dscb.key.begin());
            std::copy(record.data.begin(), record.data.end(), dscb.data.begin());
            return Format4Dscb::decode(dscb);
        }
    }
    throw emu::InputError(cchhr_text(m_format4_at) +
                          ": the VOL1 VTOC pointer does not lead to an F4 DSCB");
}

std::vector<Volume::Slot> Volume::read_vtoc() {
    const Format4Dscb f4 = format4();
    std::vector<Slot> slots;
    for (TrackNumber t = f4.vtoc_extent.first_track(); t <= f4.vtoc_extent.last_track(); ++t) {
        const auto cylinder = static_cast<std::uint16_t>(t / heads_2314);
        const auto head = static_cast<std::uint16_t>(t % heads_2314);
        const dev::CkdTrack track = m_store.read_track(cylinder, head);
        for (std::size_t i = 1; i < track.records.size(); ++i) {
            const dev::CkdRecord& record = track.records[i];
            if (record.key.size() != dscb_key_bytes || record.data.size() != dscb_data_bytes) {
                throw emu::InputError(cchhr_text({cylinder, head, record.count.record}) +
                                      ": VTOC record is not a 44+96-byte DSCB");
            }
            Slot slot{{cylinder, head, record.count.record}, {}};
            std::copy(record.key.begin(), record.key.end(), slot.dscb.key.begin());
            std::copy(record.data.begin(), record.data.end(), slot.dscb.data.begin());
            slots.push_back(slot);
        }
    }
    return slots;
}

DatasetInfo Volume::dataset_at(const std::vector<Slot>& vtoc, const Slot& slot) {
    DatasetInfo info;
    info.dscb = slot.at;
    info.f1 = Format1Dscb::decode(slot.dscb);
    for (const Extent& extent : info.f1.extents) {
        if (extent.used() && info.extents.size() < info.f1.extent_count) {
            info.extents.push_back(extent);
        }
    }
    if (info.f1.extent_count > 3 || info.f1.next != Cchhr{}) {
        const auto f3 = std::find_if(vtoc.begin(), vtoc.end(),
                                     [&](const Slot& s) { return s.at == info.f1.next; });
        if (f3 == vtoc.end() || f3->dscb.format() != DscbFormat::f3) {
            throw emu::InputError(cchhr_text(slot.at) + " (" + info.f1.dsname +
                                  "): the F3 pointer " + cchhr_text(info.f1.next) +
                                  " does not lead to an F3 DSCB");
        }
        info.f3 = f3->at;
        for (const Extent& extent : Format3Dscb::decode(f3->dscb).extents) {
            if (extent.used() && info.extents.size() < info.f1.extent_count) {
                info.extents.push_back(extent);
            }
        }
    }
    return info;
}

std::vector<DatasetInfo> Volume::datasets() {
    const std::vector<Slot> vtoc = read_vtoc();
    std::vector<DatasetInfo> out;
    for (const Slot& slot : vtoc) {
        if (slot.dscb.format() == DscbFormat::f1) {
            out.push_back(dataset_at(vtoc, slot));
        }
    }
    return out;
}

std::optional<DatasetInfo> Volume::find(std::string_view dsname) {
    const Bytes key = dsname_key(dsname);
    const std::vector<Slot> vtoc = read_vtoc();
    for (const Slot& slot : vtoc) {
        if (slot.dscb.format() == DscbFormat::f1 &&
            std::equal(key.begin(), key.end(), slot.dscb.key.begin())) {
            return dataset_at(vtoc, slot);
        }
    }
    return std::nullopt;
}

DatasetInfo Volume::require(std::string_view dsname) {
    if (auto problem = dataset_name_problem(dsname)) {
        throw emu::InputError(*problem);
    }
    auto found = find(dsname);
    if (!found) {
        throw emu::InputError("dataset " + std::string(dsname) + " is not on volume " +
                              m_label.volser);
    }
    return *found;
}

std::vector<bool> Volume::allocated_map(const std::vector<Slot>& vtoc) {
    return allocated_map(vtoc, format4());
}

std::vector<bool> Volume::allocated_map(const std::vector<Slot>& vtoc, const Format4Dscb& f4) {
    std::vector<bool> map(volume_tracks, false);
    map[0] = true;
    mark(map, f4.vtoc_extent.first_track(), f4.vtoc_extent.tracks(), true);
    for (const Slot& slot : vtoc) {
        if (slot.dscb.format() == DscbFormat::f1) {
            for (const Extent& extent : dataset_at(vtoc, slot).extents) {
                mark(map, extent.first_track(), extent.tracks(), true);
            }
        }
    }
    return map;
}

namespace {

std::string track_text(TrackNumber t) {
    return "track " + std::to_string(t) + " (cylinder " + std::to_string(t / heads_2314) +
           " head " + std::to_string(t % heads_2314) + ")";
}

} // namespace

// Before any space is taken or given back: every track has at most one owner (track 0, the
// VTOC, a dataset's extent), and the F5 calls none of them free. A volume that breaks either
// rule is refused whole, so a write never lands on another dataset's tracks.
void Volume::check_space(const std::vector<Slot>& vtoc, const Format4Dscb& f4,
                         const std::vector<bool>& free) {
    std::vector<std::string> owner(volume_tracks);
    const auto own = [&](TrackNumber first, std::uint32_t count, const std::string& who) {
        for (TrackNumber t = first; t < first + count && t < volume_tracks; ++t) {
            if (!owner[t].empty()) {
                throw emu::InputError("volume " + m_label.volser + ": " + track_text(t) +
                                      " belongs to " + owner[t] + " and to " + who +
                                      ": the VTOC is inconsistent and nothing is written (m44 "
                                      "pack check lists what is wrong)");
            }
            owner[t] = who;
            if (free[t]) {
                throw emu::InputError("volume " + m_label.volser + ": the F5 DSCB calls " +
                                      track_text(t) + " free, but " + who +
                                      " holds it: the VTOC is inconsistent and nothing is "
                                      "written (m44 pack check lists what is wrong)");
            }
        }
    };
    own(0, 1, "the volume label track");
    own(f4.vtoc_extent.first_track(), f4.vtoc_extent.tracks(), "the VTOC");
    for (const Slot& slot : vtoc) {
        if (slot.dscb.format() == DscbFormat::f1) {
            const DatasetInfo dataset = dataset_at(vtoc, slot);
            for (const Extent& extent : dataset.extents) {
                own(extent.first_track(), extent.tracks(),
                    "dataset " + dataset.f1.dsname + " (extent " + std::to_string(extent.sequence) +
                        ")");
            }
        }
    }
}

std::vector<bool> Volume::free_map(const std::vector<Slot>& vtoc) {
    const Format4Dscb f4 = format4();
    if ((f4.vtoc_indicators & vtoci_dos) != 0) {
        std::vector<bool> map = allocated_map(vtoc, f4);
        map.flip();
        check_space(vtoc, f4, map);
        return map;
    }
    std::vector<bool> map(volume_tracks, false);
    Cchhr next{m_format4_at.cylinder, m_format4_at.head,
               static_cast<std::uint8_t>(m_format4_at.record + 1)};
    for (std::size_t guard = 0; guard < vtoc.size() && next != Cchhr{}; ++guard) {
        const auto f5 =
            std::find_if(vtoc.begin(), vtoc.end(), [&](const Slot& s) { return s.at == next; });
        if (f5 == vtoc.end() || f5->dscb.format() != DscbFormat::f5) {
            throw emu::InputError(cchhr_text(next) + ": the F5 chain does not lead to an F5 DSCB");
        }
        const Format5Dscb decoded = Format5Dscb::decode(f5->dscb);
        for (const FreeExtent& extent : decoded.extents) {
            if (extent.used()) {
                mark(map, extent.relative_track, extent.track_count(), true);
            }
        }
        next = decoded.next;
    }
    check_space(vtoc, f4, map);
    return map;
}

std::vector<TrackRun> Volume::free_space() {
    return runs_of(free_map(read_vtoc()));
}

std::uint32_t Volume::free_tracks() {
    std::uint32_t total = 0;
    for (const TrackRun& run : free_space()) {
        total += run.count;
    }
    return total;
}

std::vector<TrackRun> Volume::take_space(std::vector<bool>& free, std::uint32_t tracks,
                                         SpaceUnit unit, std::uint32_t max_runs,
                                         std::string_view dsname) {
    std::vector<TrackRun> runs;
    if (unit == SpaceUnit::cylinders) {
        // Whole free cylinders, first fit, in up to max_runs extents on cylinder boundaries.
        std::uint32_t wanted = tracks / heads_2314;
        for (std::uint32_t c = 0; c < primary_cylinders && wanted > 0; ++c) {
            const bool whole =
                std::all_of(free.begin() + c * heads_2314, free.begin() + (c + 1) * heads_2314,
                            [](bool b) { return b; });
            if (!whole) {
                continue;
            }
            if (!runs.empty() && runs.back().first + runs.back().count == c * heads_2314) {
                runs.back().count += heads_2314;
            } else if (runs.size() < max_runs) {
                runs.push_back(TrackRun{c * heads_2314, heads_2314});
            } else {
                break;
            }
            --wanted;
        }
        if (wanted > 0) {
            throw emu::InputError("no space on volume " + m_label.volser + " for " +
                                  std::string(dsname) + ": " + std::to_string(tracks / heads_2314) +
                                  " free cylinders wanted in up to " + std::to_string(max_runs) +
                                  " extents");
        }
    } else {
        // Tracks: the first free run that holds them all, else the largest runs (up to max).
        std::vector<TrackRun> candidates = runs_of(free);
        const auto whole = std::find_if(candidates.begin(), candidates.end(),
                                        [&](const TrackRun& r) { return r.count >= tracks; });
        if (whole != candidates.end()) {
            runs.push_back(TrackRun{whole->first, tracks});
        } else {
            std::stable_sort(
                candidates.begin(), candidates.end(),
                [](const TrackRun& a, const TrackRun& b) { return a.count > b.count; });
            std::uint32_t wanted = tracks;
            for (const TrackRun& run : candidates) {
                if (wanted == 0 || runs.size() == max_runs) {
                    break;
                }
                runs.push_back(TrackRun{run.first, std::min(run.count, wanted)});
                wanted -= runs.back().count;
            }
            if (wanted > 0) {
                throw emu::InputError("no space on volume " + m_label.volser + " for " +
                                      std::string(dsname) + ": " + std::to_string(tracks) +
                                      " tracks wanted in up to " + std::to_string(max_runs) +
                                      " extents");
            }
            std::sort(runs.begin(), runs.end(),
                      [](const TrackRun& a, const TrackRun& b) { return a.first < b.first; });
        }
    }
    for (const TrackRun& run : runs) {
        mark(free, run.first, run.count, false);
    }
    return runs;
}

std::vector<Extent> Volume::make_extents(const std::vector<TrackRun>& runs,
                                         std::uint8_t first_sequence, SpaceUnit unit) {
    std::vector<Extent> extents;
    for (const TrackRun& run : runs) {
        extents.push_back(Extent::of_tracks(
            unit == SpaceUnit::cylinders ? Extent::type_cylinder_boundary : Extent::type_data,
            static_cast<std::uint8_t>(first_sequence + extents.size()), run.first, run.count));
    }
    return extents;
}

std::vector<Volume::DscbWrite> Volume::extent_writes(const DatasetInfo& dataset,
                                                     std::vector<Slot>& vtoc) {
    // The F3 first (a new one takes an F0 slot), then the F1 that points at it.
    std::vector<DscbWrite> writes;
    Format1Dscb f1 = dataset.f1;
    f1.extent_count = static_cast<std::uint8_t>(dataset.extents.size());
    f1.extents = {};
    for (std::size_t i = 0; i < 3 && i < dataset.extents.size(); ++i) {
        f1.extents[i] = dataset.extents[i];
    }
    f1.next = {};
    if (dataset.extents.size() > 3) {
        Cchhr at;
        if (dataset.f3) {
            at = *dataset.f3;
        } else {
            const auto free_slot = std::find_if(vtoc.begin(), vtoc.end(), [](const Slot& s) {
                return s.dscb.format() == DscbFormat::f0 && s.dscb.all_zero();
            });
            if (free_slot == vtoc.end()) {
                throw emu::InputError("the VTOC of volume " + m_label.volser +
                                      " is full (no F0 DSCB for a Format-3)");
            }
            at = free_slot->at;
            free_slot->dscb.data[0] = 0xF3; // taken
        }
        Format3Dscb f3;
        for (std::size_t i = 3; i < dataset.extents.size(); ++i) {
            f3.extents[i - 3] = dataset.extents[i];
        }
        writes.push_back(DscbWrite{at, f3.encode()});
        f1.next = at;
    }
    writes.push_back(DscbWrite{dataset.dscb, f1.encode()});
    return writes;
}

void Volume::commit(std::vector<DscbWrite> writes, const std::vector<TrackRun>& allocated,
                    const std::vector<TrackRun>& freed) {
    std::vector<Slot> vtoc = read_vtoc();
    std::vector<bool> free = free_map(vtoc);
    for (const TrackRun& run : allocated) {
        mark(free, run.first, run.count, false);
    }
    for (const TrackRun& run : freed) {
        mark(free, run.first, run.count, true);
    }
    // 1. The DOS bit: from here until step 4 the F5 is not valid.
    Format4Dscb f4 = format4();
    f4.vtoc_indicators |= vtoci_dos;
    for (const DscbWrite& write : writes) {
        if (write.dscb.format() == DscbFormat::f1) {
            f4.last_format1 = std::max(f4.last_format1, write.at);
        }
    }
    write_dscb(m_format4_at, f4.encode());
    m_store.sync();
    // 2. The dataset's DSCBs in the order given.
    write_dataset_dscbs(writes, vtoc);
    m_store.sync();
    // 3. The F5 chain; F5s no longer needed become F0.
    const std::vector<Cchhr> f5_slots = write_format5_chain(free, vtoc);
    std::uint16_t format0 = 0;
    Cchhr highest{};
    for (Slot& slot : vtoc) {
        const bool chained = std::find(f5_slots.begin(), f5_slots.end(), slot.at) != f5_slots.end();
        if (slot.dscb.format() == DscbFormat::f5 && !chained) {
            slot.dscb = DscbRecord{};
            write_dscb(slot.at, slot.dscb);
        }
        if (chained) {
            continue;
        }
        if (slot.dscb.all_zero()) {
            ++format0;
        }
        if (slot.dscb.format() == DscbFormat::f1) {
            highest = std::max(highest, slot.at);
        }
    }
    m_store.sync();
    // 4. The F4 again: counts exact, the DOS bit clear; the F5 is valid from here on.
    const std::uint32_t slots_in_vtoc = f4.vtoc_extent.tracks() * std::uint32_t{f4.dscbs_per_track};
    f4.format0_count = static_cast<std::uint16_t>(format0 + (slots_in_vtoc - vtoc.size()));
    f4.last_format1 = highest;
    f4.vtoc_indicators &= static_cast<std::uint8_t>(~vtoci_dos);
    write_dscb(m_format4_at, f4.encode());
    m_store.sync();
}

void Volume::write_dscb(const Cchhr& at, const DscbRecord& dscb) {
    m_store.write_key_data(at.cylinder, at.head, at.record, dscb.key, dscb.data);
}

void Volume::write_dataset_dscbs(const std::vector<DscbWrite>& writes, std::vector<Slot>& vtoc) {
    for (const DscbWrite& write : writes) {
        write_dscb(write.at, write.dscb);
        const auto slot =
            std::find_if(vtoc.begin(), vtoc.end(), [&](const Slot& s) { return s.at == write.at; });
        if (slot != vtoc.end()) {
            slot->dscb = write.dscb;
        }
    }
    // Orphans of an earlier interrupted change: an F3 no F1 points at.
    for (Slot& slot : vtoc) {
        if (slot.dscb.format() != DscbFormat::f3) {
            continue;
        }
        const bool referenced = std::any_of(vtoc.begin(), vtoc.end(), [&](const Slot& s) {
            return s.dscb.format() == DscbFormat::f1 && Format1Dscb::decode(s.dscb).next == slot.at;
        });
        if (!referenced) {
            slot.dscb = DscbRecord{};
            write_dscb(slot.at, slot.dscb);
        }
    }
}

std::vector<Cchhr> Volume::write_format5_chain(const std::vector<bool>& free,
                                               const std::vector<Slot>& vtoc) {
    // The second DSCB of the VTOC, then (more than 26 free extents) other F5s in F0 slots.
    const std::vector<TrackRun> runs = runs_of(free);
    const Cchhr first_f5{m_format4_at.cylinder, m_format4_at.head,
                         static_cast<std::uint8_t>(m_format4_at.record + 1)};
    std::vector<Cchhr> f5_slots{first_f5};
    const std::size_t needed = std::max<std::size_t>(
        1, (runs.size() + Format5Dscb::extents_per_dscb - 1) / Format5Dscb::extents_per_dscb);
    for (const Slot& slot : vtoc) {
        if (f5_slots.size() < needed && slot.at != first_f5 &&
            (slot.dscb.format() == DscbFormat::f5 || slot.dscb.all_zero())) {
            f5_slots.push_back(slot.at);
        }
    }
    if (f5_slots.size() < needed) {
        throw emu::InputError("the VTOC of volume " + m_label.volser +
                              " is full (no F0 DSCB for a Format-5)");
    }
    for (std::size_t i = needed; i-- > 0;) {
        Format5Dscb f5;
        for (std::size_t j = 0; j < Format5Dscb::extents_per_dscb; ++j) {
            const std::size_t n = i * Format5Dscb::extents_per_dscb + j;
            if (n < runs.size()) {
                f5.extents[j] = FreeExtent{static_cast<std::uint16_t>(runs[n].first),
                                           static_cast<std::uint16_t>(runs[n].count / heads_2314),
                                           static_cast<std::uint8_t>(runs[n].count % heads_2314)};
            }
        }
        f5.next = i + 1 < needed ? f5_slots[i + 1] : Cchhr{};
        write_dscb(f5_slots[i], f5.encode());
    }
    return f5_slots;
}

Format1Dscb Volume::new_format1(std::string_view dsname, const DatasetAttributes& attributes,
                                const SpaceRequest& space) {
    Format1Dscb f1;
    f1.dsname = std::string(dsname);
    f1.volser = m_label.volser;
    f1.volume_sequence = 1;
    f1.created = m_today;
    f1.system_code = "IBM OS/360";
    f1.dsorg = attributes.dsorg;
    f1.recfm = attributes.recfm;
    f1.blksize = attributes.blksize;
    f1.lrecl = attributes.lrecl;
    f1.dsind = dsind_last_volume;
    if (space.secondary > 0) {
        f1.secondary_units = space.unit == SpaceUnit::cylinders ? scalo_cylinders : scalo_tracks;
        f1.secondary_quantity = space.secondary;
    }
    f1.track_balance = dev::Capacity2314::track_bytes;
    return f1;
}

DatasetInfo Volume::extend(std::string_view dsname, std::uint32_t tracks) {
    DatasetInfo dataset = require(dsname);
    if (dataset.extents.size() >= max_extents) {
        throw emu::InputError("dataset " + std::string(dsname) + " already has 16 extents");
    }
    const bool cylinders = dataset.f1.secondary_units == scalo_cylinders;
    if (tracks == 0) {
        tracks = dataset.f1.secondary_quantity * (cylinders ? heads_2314 : 1);
    }
    if (tracks == 0) {
        throw emu::InputError("dataset " + std::string(dsname) +
                              " is full and has no secondary quantity");
    }
    std::vector<Slot> vtoc = read_vtoc();
    std::vector<bool> free = free_map(vtoc);
    const SpaceUnit unit = cylinders ? SpaceUnit::cylinders : SpaceUnit::tracks;
    const std::vector<TrackRun> runs = take_space(free, tracks, unit, 1, dsname);
    for (const Extent& extent :
         make_extents(runs, static_cast<std::uint8_t>(dataset.extents.size()), unit)) {
        dataset.extents.push_back(extent);
    }
    commit(extent_writes(dataset, vtoc), runs, {});
    return require(dsname);
}

void Volume::remove(std::string_view dsname) {
    const DatasetInfo dataset = require(dsname);
    // The F1 first: a kill before the F3 goes leaves an orphan F3 that the next change clears.
    std::vector<DscbWrite> writes{DscbWrite{dataset.dscb, DscbRecord{}}};
    if (dataset.f3) {
        writes.push_back(DscbWrite{*dataset.f3, DscbRecord{}});
    }
    std::vector<TrackRun> freed;
    for (const Extent& extent : dataset.extents) {
        freed.push_back(TrackRun{extent.first_track(), extent.tracks()});
    }
    commit(writes, {}, freed);
}

void Volume::set_end_of_data(const Cchhr& at, std::string_view dsname, Ttr last_used,
                             std::uint16_t track_balance) {
    // The DSCB's own track is read back first, so that only the two fields change and a
    // stale caller cannot write over another dataset's DSCB.
    const dev::CkdTrack track = m_store.read_track(at.cylinder, at.head);
    const auto found =
        std::find_if(track.records.begin(), track.records.end(), [&](const dev::CkdRecord& r) {
            return r.count.record == at.record && r.key.size() == dscb_key_bytes &&
                   r.data.size() == dscb_data_bytes;
        });
    DscbRecord dscb;
    if (found != track.records.end()) {
        std::copy(found->key.begin(), found->key.end(), dscb.key.begin());
        std::copy(found->data.begin(), found->data.end(), dscb.data.begin());
    }
    const Bytes key = dsname_key(dsname);
    if (found == track.records.end() || dscb.format() != DscbFormat::f1 ||
        !std::equal(key.begin(), key.end(), dscb.key.begin())) {
        throw emu::InputError(cchhr_text(at) + ": not the Format-1 DSCB of " + std::string(dsname));
    }
    Format1Dscb f1 = Format1Dscb::decode(dscb);
    f1.last_used = last_used;
    f1.track_balance = track_balance;
    const DscbRecord updated = f1.encode();
    m_store.write_key_data(at.cylinder, at.head, at.record, updated.key, updated.data);
    m_store.sync();
}

} // namespace emu::dasd
