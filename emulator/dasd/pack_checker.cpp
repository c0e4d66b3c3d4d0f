// The strict pack checker; see pack_checker.h and docs/volumes-2314.md "Checker".
#include "emulator/dasd/pack_checker.h"

#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "emulator/dasd/dscb.h"
#include "emulator/dasd/volume.h"

#include <algorithm>
#include <map>

namespace emu::dasd {

namespace {

constexpr TrackNumber volume_tracks = 200u * heads_2314;
constexpr int owner_free = -1;
constexpr int owner_label = -2;
constexpr int owner_vtoc = -3;

struct Dataset {
    Cchhr at;
    Format1Dscb f1;
    std::vector<Extent> extents;
    std::vector<TrackNumber> tracks;
};

class Checker {
public:
    explicit Checker(const dev::CkdImage& image) : m_image(image) {}

    CheckReport run() {
        read_tracks();
        if (!check_label()) {
            return m_report;
        }
        if (!check_format4()) {
            return m_report;
        }
        check_vtoc();
        check_space();
        for (const Dataset& dataset : m_datasets) {
            const std::uint16_t org =
                dataset.f1.dsorg & static_cast<std::uint16_t>(~dsorg_unmovable);
            if (org == dsorg_ps) {
                check_sequential(dataset);
            } else if (org == dsorg_po) {
                check_partitioned(dataset);
            }
        }
        return m_report;
    }

private:
    void add(Finding::Severity severity, std::optional<Cchhr> at, std::string dataset,
             std::string message, bool with_record = true) {
        Finding finding;
        finding.severity = severity;
        if (at) {
            finding.cylinder = at->cylinder;
            finding.head = at->head;
            if (with_record) {
                finding.record = at->record;
            }
        }
        finding.dataset = std::move(dataset);
        finding.message = std::move(message);
        m_report.findings.push_back(std::move(finding));
    }
    void error(std::optional<Cchhr> at, std::string dataset, std::string message,
               bool with_record = true) {
        add(Finding::Severity::error, at, std::move(dataset), std::move(message), with_record);
    }
    void note(std::optional<Cchhr> at, std::string dataset, std::string message,
              bool with_record = true) {
        add(Finding::Severity::note, at, std::move(dataset), std::move(message), with_record);
    }
    static Cchhr place(TrackNumber track, std::uint8_t record = 0) {
        return Cchhr{static_cast<std::uint16_t>(track / heads_2314),
                     static_cast<std::uint16_t>(track % heads_2314), record};
    }

    void read_tracks() {
        m_tracks.resize(std::size_t{m_image.cylinders()} * heads_2314);
        for (TrackNumber t = 0; t < m_tracks.size(); ++t) {
            const Cchhr at = place(t);
            try {
                m_tracks[t] = m_image.read_track(at.cylinder, at.head);
            } catch (const emu::InputError& problem) {
                error(at, "", problem.what(), false);
                continue;
            }
            const dev::CkdTrack& track = *m_tracks[t];
            for (std::size_t i = 0; i < track.records.size(); ++i) {
                const dev::CkdCount& count = track.records[i].count;
                const Cchhr here{at.cylinder, at.head, count.record};
                if (count.cylinder != at.cylinder || count.head != at.head) {
                    error(here, "",
                          "count names cyl " + std::to_string(count.cylinder) + " head " +
                              std::to_string(count.head) + ", not its own track");
                }
                if (count.record != i) {
                    error(here, "",
                          "record " + std::to_string(i) + " on the track is numbered " +
                              std::to_string(count.record));
                }
            }
            if (!track.records.empty() && (track.records[0].count.key_length != 0 ||
                                           track.records[0].count.data_length != 8)) {
                error(Cchhr{at.cylinder, at.head, 0}, "",
                      "R0 is not the standard keyless 8-byte R0");
            }
        }
    }

    const dev::CkdRecord* record_at(const Cchhr& at) const {
        const TrackNumber t = std::uint32_t{at.cylinder} * heads_2314 + at.head;
        if (at.head >= heads_2314 || t >= m_tracks.size() || !m_tracks[t]) {
            return nullptr;
        }
        for (const dev::CkdRecord& record : m_tracks[t]->records) {
            if (record.count.record == at.record) {
                return &record;
            }
        }
        return nullptr;
    }

    bool check_label() {
        const struct {
            std::uint8_t record;
            const char* key;
            std::uint16_t length;
        } expected[] = {{1, "IPL1", 24}, {2, "IPL2", 144}, {3, "VOL1", 80}};
        for (const auto& e : expected) {
            const Cchhr at{0, 0, e.record};
            const dev::CkdRecord* record = record_at(at);
            if (record == nullptr || record->key != ebcdic_field(e.key, 4) ||
                record->data.size() != e.length) {
                error(at, "",
                      std::string("no ") + e.key + " record (key '" + e.key + "', " +
                          std::to_string(e.length) + " data bytes)");
                if (e.record == 3) {
                    return false;
                }
            }
        }
        try {
            m_label = Vol1Label::decode(record_at(Cchhr{0, 0, 3})->data);
        } catch (const emu::InputError& problem) {
            error(Cchhr{0, 0, 3}, "", problem.what());
            return false;
        }
        if (auto problem = volser_problem(m_label.volser)) {
            error(Cchhr{0, 0, 3}, "", *problem);
        }
        return true;
    }

    bool check_format4() {
        const Cchhr at = m_label.vtoc;
        const dev::CkdRecord* record = record_at(at);
        if (at.cylinder >= 200 || at.head >= heads_2314 || (at.cylinder == 0 && at.head == 0) ||
            record == nullptr) {
            error(Cchhr{0, 0, 3}, "",
                  "the VOL1 VTOC pointer " + cchhr_text(at) +
                      " does not name a record on the volume");
            return false;
        }
        if (record->key.size() != dscb_key_bytes || record->data.size() != dscb_data_bytes ||
            record->data[0] != 0xF4 ||
            std::any_of(record->key.begin(), record->key.end(), [](auto b) { return b != 0x04; })) {
            error(at, "", "the first DSCB of the VTOC (the VOL1 pointer) is not an F4 DSCB");
            return false;
        }
        std::copy(record->key.begin(), record->key.end(), m_f4_record.key.begin());
        std::copy(record->data.begin(), record->data.end(), m_f4_record.data.begin());
        m_f4 = Format4Dscb::decode(m_f4_record);
        const Format4Dscb want = Format4Dscb::for_2314(m_f4.vtoc_extent, m_f4.alternate_tracks);
        auto constant = [&](const char* name, std::uint32_t have, std::uint32_t expected) {
            if (have != expected) {
                error(at, "",
                      std::string("F4 ") + name + " is " + std::to_string(have) +
                          ", the 2314's is " + std::to_string(expected));
            }
        };
        constant("DS4DEVSZ cylinders", m_f4.device_cylinders, want.device_cylinders);
        constant("DS4DEVSZ tracks", m_f4.device_heads, want.device_heads);
        constant("DS4DEVTK", m_f4.track_length, want.track_length);
        constant("DS4DEVI", m_f4.keyed_overhead, want.keyed_overhead);
        constant("DS4DEVL", m_f4.last_keyed_overhead, want.last_keyed_overhead);
        constant("DS4DEVK", m_f4.keyless_difference, want.keyless_difference);
        constant("DS4DEVFG", m_f4.device_flags, want.device_flags);
        constant("DS4DEVTL", m_f4.tolerance, want.tolerance);
        constant("DS4DEVDT", m_f4.dscbs_per_track, want.dscbs_per_track);
        constant("DS4DEVDB", m_f4.dir_blocks_per_track, want.dir_blocks_per_track);
        constant("DS4NOEXT", m_f4.vtoc_extents, 1);
        const Extent& vtoc = m_f4.vtoc_extent;
        const TrackNumber pointer = std::uint32_t{at.cylinder} * heads_2314 + at.head;
        if (!vtoc.used() || vtoc.begin_head >= heads_2314 || vtoc.end_head >= heads_2314 ||
            vtoc.last_track() >= volume_tracks || vtoc.first_track() > vtoc.last_track() ||
            vtoc.first_track() != pointer || at.record != 1) {
            error(at, "", "the F4's VTOC extent (DS4VTOCE) does not begin at the F4");
            return false;
        }
        m_dos = (m_f4.vtoc_indicators & vtoci_dos) != 0;
        if (m_dos) {
            note(at, "",
                 "the DOS bit (DS4VTOCI X'80') is set: the F5 is not maintained and free "
                 "space is taken from the extents (dasdload does this; an interrupted "
                 "`m44 pack` change too, which the next change completes)");
        }
        return true;
    }

    void check_vtoc() {
        std::size_t format0 = read_vtoc();
        std::map<std::string, Cchhr> names;
        for (const auto& [at, dscb] : m_vtoc) {
            check_dscb(at, dscb, names, format0);
        }
        check_orphan_format3s();
        check_format4_counts(format0);
    }

    // The DSCBs of the VTOC's tracks into m_vtoc; returns the F0 count its free slots make.
    std::size_t read_vtoc() {
        const Extent& vtoc = m_f4.vtoc_extent;
        std::size_t format0 = 0;
        for (TrackNumber t = vtoc.first_track(); t <= vtoc.last_track(); ++t) {
            if (!m_tracks[t]) {
                continue;
            }
            const auto& records = m_tracks[t]->records;
            if (records.size() > 26) {
                error(place(t), "", "a VTOC track holds more than 25 DSCBs", false);
            }
            for (std::size_t i = 1; i < records.size(); ++i) {
                const dev::CkdRecord& record = records[i];
                const Cchhr at = place(t, record.count.record);
                if (record.key.size() != dscb_key_bytes || record.data.size() != dscb_data_bytes) {
                    error(at, "", "a VTOC record is not a DSCB (KL 44, DL 96)");
                    continue;
                }
                DscbRecord dscb;
                std::copy(record.key.begin(), record.key.end(), dscb.key.begin());
                std::copy(record.data.begin(), record.data.end(), dscb.data.begin());
                m_vtoc.emplace_back(at, dscb);
            }
            format0 += 25 - std::min<std::size_t>(25, records.size() - 1);
        }
        return format0;
    }

    // One DSCB by its format; a good F1 becomes a dataset.
    void check_dscb(const Cchhr& at, const DscbRecord& dscb, std::map<std::string, Cchhr>& names,
                    std::size_t& format0) {
        switch (dscb.format()) {
        case DscbFormat::f0:
            if (!dscb.all_zero()) {
                error(at, "", "an F0 (unused) DSCB that is not all zeros");
            }
            ++format0;
            break;
        case DscbFormat::f1: {
            Dataset dataset{at, Format1Dscb::decode(dscb), {}, {}};
            if (names.contains(dataset.f1.dsname)) {
                error(at, dataset.f1.dsname,
                      "the name is also in the F1 at " + cchhr_text(names[dataset.f1.dsname]));
            }
            names[dataset.f1.dsname] = at;
            if (check_format1(dataset)) {
                m_datasets.push_back(dataset);
            }
            break;
        }
        case DscbFormat::f3:
            if (!std::all_of(dscb.key.begin(), dscb.key.begin() + 4,
                             [](auto b) { return b == 0x03; })) {
                error(at, "", "an F3 DSCB whose key does not begin with 4 x X'03'");
            }
            break;
        case DscbFormat::f4:
            if (at != m_label.vtoc) {
                error(at, "", "a second F4 DSCB");
            }
            break;
        case DscbFormat::f5:
            break;
        default:
            error(at, "", "a DSCB of unknown format X'" + hex(dscb.data[0]) + "'");
        }
    }

    void check_orphan_format3s() {
        for (const auto& [at, dscb] : m_vtoc) {
            if (dscb.format() != DscbFormat::f3) {
                continue;
            }
            const bool referenced = std::any_of(m_datasets.begin(), m_datasets.end(),
                                                [&](const Dataset& d) { return d.f1.next == at; });
            if (!referenced) {
                add(m_dos ? Finding::Severity::note : Finding::Severity::error, at, "",
                    m_dos ? "an F3 DSCB no F1 points at (left by an interrupted change)"
                          : "an F3 DSCB no F1 points at");
            }
        }
    }

    // DS4HPCHR against the last F1, DS4DSREC against the F0s counted.
    void check_format4_counts(std::size_t format0) {
        Cchhr highest{};
        for (const Dataset& dataset : m_datasets) {
            highest = std::max(highest, dataset.at);
        }
        if (m_f4.last_format1 < highest) {
            error(m_label.vtoc, "",
                  "F4 DS4HPCHR " + cchhr_text(m_f4.last_format1) + " is below the F1 DSCB at " +
                      cchhr_text(highest));
        } else if (m_f4.last_format1 != highest && !m_dos) {
            error(m_label.vtoc, "",
                  "F4 DS4HPCHR " + cchhr_text(m_f4.last_format1) + " is not the last F1 DSCB (" +
                      cchhr_text(highest) + ")");
        }
        if (m_f4.format0_count != format0) {
            add(m_dos ? Finding::Severity::note : Finding::Severity::error, m_label.vtoc, "",
                "F4 DS4DSREC is " + std::to_string(m_f4.format0_count) + "; the VTOC has " +
                    std::to_string(format0) + " F0 DSCBs");
        }
    }

    static std::string hex(std::uint8_t byte) { return emu::hex(byte, 2); }

    bool check_format1(Dataset& dataset) {
        const Format1Dscb& f1 = dataset.f1;
        const std::string& name = f1.dsname;
        bool usable = true;
        if (auto problem = dataset_name_problem(name)) {
            error(dataset.at, name, *problem);
        }
        if (f1.volser != m_label.volser) {
            error(dataset.at, name,
                  "DS1DSSN '" + f1.volser + "' is not the volume's '" + m_label.volser + "'");
        }
        if (auto problem = date_problem(f1.created)) {
            error(dataset.at, name, "creation date: " + *problem);
        }
        if (auto problem = date_problem(f1.expires)) {
            error(dataset.at, name, "expiry date: " + *problem);
        }
        const std::uint16_t org = f1.dsorg & static_cast<std::uint16_t>(~dsorg_unmovable);
        if (org == dsorg_ps || org == dsorg_po) {
            DatasetAttributes attributes{org, f1.recfm, f1.lrecl, f1.blksize};
            if (auto problem = attributes_problem(attributes)) {
                error(dataset.at, name, *problem);
            }
        } else {
            note(dataset.at, name, "DSORG " + dsorg_text(f1.dsorg) + ": its data is not checked");
        }
        if (f1.extent_count == 0 || f1.extent_count > Volume::max_extents) {
            error(dataset.at, name, "DS1NOEPV is " + std::to_string(f1.extent_count) + " (1-16)");
            return false;
        }
        const std::optional<std::vector<Extent>> extents = format1_extents(dataset);
        if (!extents) {
            return false;
        }
        for (std::size_t i = 0; i < extents->size(); ++i) {
            if (!check_extent(dataset, i, (*extents)[i])) {
                usable = false;
            }
        }
        return usable;
    }

    // The F1's three extents and, past three, its F3's thirteen; nothing when the F3 is missing.
    std::optional<std::vector<Extent>> format1_extents(const Dataset& dataset) {
        const Format1Dscb& f1 = dataset.f1;
        const std::string& name = f1.dsname;
        std::vector<Extent> extents(f1.extents.begin(), f1.extents.end());
        if (f1.extent_count > 3) {
            const auto f3 = std::find_if(m_vtoc.begin(), m_vtoc.end(),
                                         [&](const auto& s) { return s.first == f1.next; });
            if (f3 == m_vtoc.end() || f3->second.format() != DscbFormat::f3) {
                error(dataset.at, name,
                      "DS1PTRDS " + cchhr_text(f1.next) +
                          " does not lead to an F3 DSCB for extents 4-" +
                          std::to_string(f1.extent_count));
                return std::nullopt;
            }
            const Format3Dscb decoded = Format3Dscb::decode(f3->second);
            extents.insert(extents.end(), decoded.extents.begin(), decoded.extents.end());
        } else if (f1.next != Cchhr{}) {
            error(dataset.at, name,
                  "DS1PTRDS is set with only " + std::to_string(f1.extent_count) + " extents");
        }
        return extents;
    }

    // Extent i of a dataset: a good one adds its tracks; false when it makes the dataset
    // unusable.
    bool check_extent(Dataset& dataset, std::size_t i, const Extent& extent) {
        const Format1Dscb& f1 = dataset.f1;
        const std::string& name = f1.dsname;
        if (i >= f1.extent_count) {
            if (extent.used()) {
                error(dataset.at, name,
                      "extent " + std::to_string(i + 1) + " is set beyond DS1NOEPV " +
                          std::to_string(f1.extent_count));
            }
            return true;
        }
        const std::string which = "extent " + std::to_string(i + 1);
        if (extent.type != Extent::type_data && extent.type != Extent::type_cylinder_boundary) {
            error(dataset.at, name, which + " has type X'" + hex(extent.type) + "'");
            return false;
        }
        if (extent.sequence != i) {
            error(dataset.at, name,
                  which + " has sequence number " + std::to_string(extent.sequence));
        }
        if (extent.begin_head >= heads_2314 || extent.end_head >= heads_2314 ||
            extent.end_cylinder >= 200 || extent.first_track() > extent.last_track()) {
            error(dataset.at, name,
                  which + " (cyl " + std::to_string(extent.begin_cylinder) + " head " +
                      std::to_string(extent.begin_head) + " to cyl " +
                      std::to_string(extent.end_cylinder) + " head " +
                      std::to_string(extent.end_head) +
                      ") is not inside the volume's 200 cylinders");
            return false;
        }
        if (extent.type == Extent::type_cylinder_boundary &&
            (extent.begin_head != 0 || extent.end_head != heads_2314 - 1)) {
            error(dataset.at, name, which + " is marked on a cylinder boundary but is not");
        }
        dataset.extents.push_back(extent);
        for (TrackNumber t = extent.first_track(); t <= extent.last_track(); ++t) {
            dataset.tracks.push_back(t);
        }
        return true;
    }

    void check_space() {
        const std::vector<int> owner = track_owners();
        if (m_dos) {
            return;
        }
        const std::optional<std::vector<bool>> free = free_tracks();
        if (free) {
            report_space_runs(owner, *free);
        }
    }

    std::string owner_name(int who) const {
        return who == owner_label  ? std::string("the volume label track")
               : who == owner_vtoc ? std::string("the VTOC")
                                   : m_datasets[static_cast<std::size_t>(who)].f1.dsname;
    }

    // Who has each track: the label, the VTOC, a dataset (its index), or nobody.
    std::vector<int> track_owners() {
        std::vector<int> owner(volume_tracks, owner_free);
        owner[0] = owner_label;
        for (TrackNumber t = m_f4.vtoc_extent.first_track(); t <= m_f4.vtoc_extent.last_track();
             ++t) {
            owner[t] = owner_vtoc;
        }
        for (std::size_t d = 0; d < m_datasets.size(); ++d) {
            for (TrackNumber t : m_datasets[d].tracks) {
                if (owner[t] != owner_free) {
                    error(place(t), m_datasets[d].f1.dsname,
                          "the track is also allocated to " + owner_name(owner[t]), false);
                } else {
                    owner[t] = static_cast<int>(d);
                }
            }
        }
        return owner;
    }

    // The tracks the F5 chain says are free; nothing when the chain is broken.
    std::optional<std::vector<bool>> free_tracks() {
        std::vector<bool> free(volume_tracks, false);
        Cchhr next{m_label.vtoc.cylinder, m_label.vtoc.head,
                   static_cast<std::uint8_t>(m_label.vtoc.record + 1)};
        std::vector<Cchhr> chain;
        while (next != Cchhr{}) {
            const auto f5 = std::find_if(m_vtoc.begin(), m_vtoc.end(),
                                         [&](const auto& s) { return s.first == next; });
            if (f5 == m_vtoc.end() || f5->second.format() != DscbFormat::f5 ||
                std::find(chain.begin(), chain.end(), next) != chain.end()) {
                error(next, "",
                      chain.empty() ? "the DSCB after the F4 is not the F5 DSCB"
                                    : "the F5 chain leads to a DSCB that is not an F5");
                return std::nullopt;
            }
            if (!std::all_of(f5->second.key.begin(), f5->second.key.begin() + 4,
                             [](auto b) { return b == 0x05; })) {
                error(next, "", "an F5 DSCB whose key does not begin with 4 x X'05'");
            }
            chain.push_back(next);
            const Format5Dscb decoded = Format5Dscb::decode(f5->second);
            for (const FreeExtent& extent : decoded.extents) {
                mark_free(next, extent, free);
            }
            next = decoded.next;
        }
        for (const auto& [at, dscb] : m_vtoc) {
            if (dscb.format() == DscbFormat::f5 &&
                std::find(chain.begin(), chain.end(), at) == chain.end()) {
                error(at, "", "an F5 DSCB that is not on the F5 chain");
            }
        }
        return free;
    }

    // One free extent of the F5 at `at` marked in `free`.
    void mark_free(const Cchhr& at, const FreeExtent& extent, std::vector<bool>& free) {
        if (!extent.used()) {
            return;
        }
        const TrackNumber end = std::uint32_t{extent.relative_track} + extent.track_count();
        if (extent.tracks >= heads_2314 || end > volume_tracks || extent.track_count() == 0) {
            error(at, "",
                  "free extent at track " + std::to_string(extent.relative_track) + " (" +
                      std::to_string(extent.cylinders) + " cyl " + std::to_string(extent.tracks) +
                      " trk) is not inside the volume");
            return;
        }
        for (TrackNumber t = extent.relative_track; t < end; ++t) {
            if (free[t]) {
                error(place(t), "", "the track is in two F5 free extents", false);
            }
            free[t] = true;
        }
    }

    // Tracks both free and allocated, or neither, reported a run at a time.
    void report_space_runs(const std::vector<int>& owner, const std::vector<bool>& free) {
        for (TrackNumber t = 0; t < volume_tracks;) {
            const bool both = free[t] && owner[t] != owner_free;
            const bool neither = !free[t] && owner[t] == owner_free;
            if (!both && !neither) {
                ++t;
                continue;
            }
            TrackNumber end = t;
            while (end < volume_tracks && free[end] == free[t] && owner[end] == owner[t]) {
                ++end;
            }
            const std::string tracks = std::to_string(end - t) + " track(s) from here";
            if (both) {
                error(place(t), owner[t] >= 0 ? owner_name(owner[t]) : "",
                      tracks + " are free in the F5 and allocated to " + owner_name(owner[t]),
                      false);
            } else {
                error(place(t), "", tracks + " are neither free in the F5 nor allocated", false);
            }
            t = end;
        }
    }

    // The records of a dataset from (relative track, record) to its EOF; false when it has none.
    struct Walk {
        std::vector<std::pair<Ttr, const dev::CkdRecord*>> records; // before the EOF
        std::optional<Ttr> eof;
    };
    Walk walk(const Dataset& dataset, Ttr from, const std::string& what) {
        Walk walk;
        for (std::uint32_t relative = from.track; relative < dataset.tracks.size(); ++relative) {
            const TrackNumber t = dataset.tracks[relative];
            if (!m_tracks[t]) {
                error(place(t), dataset.f1.dsname, what + " runs onto a track that cannot be read",
                      false);
                return walk;
            }
            const auto& records = m_tracks[t]->records;
            const std::uint8_t start = relative == from.track ? from.record : 1;
            if (start >= records.size()) {
                error(place(t, start), dataset.f1.dsname,
                      what + ": no record " + std::to_string(start) + " on relative track " +
                          std::to_string(relative) + " (the data stops without an EOF)");
                return walk;
            }
            for (std::size_t i = start; i < records.size(); ++i) {
                const Ttr ttr{static_cast<std::uint16_t>(relative), records[i].count.record};
                if (records[i].count.data_length == 0) {
                    walk.eof = ttr;
                    return walk;
                }
                walk.records.emplace_back(ttr, &records[i]);
            }
        }
        error(std::nullopt, dataset.f1.dsname,
              what + ": no end-of-file record within its " + std::to_string(dataset.tracks.size()) +
                  " tracks");
        return walk;
    }

    void check_block(const Dataset& dataset, Ttr ttr, const dev::CkdRecord& record) {
        const Format1Dscb& f1 = dataset.f1;
        const TrackNumber t = dataset.tracks[ttr.track];
        const Cchhr at = place(t, ttr.record);
        const std::size_t length = record.data.size();
        if (record.key.size() != f1.keylen) {
            error(at, f1.dsname,
                  "block key length " + std::to_string(record.key.size()) + ", DS1KEYL is " +
                      std::to_string(f1.keylen));
        }
        if (length > f1.blksize) {
            error(at, f1.dsname,
                  "block of " + std::to_string(length) + " bytes exceeds BLKSIZE " +
                      std::to_string(f1.blksize));
            return;
        }
        const std::uint8_t format = f1.recfm & recfm_format_mask;
        if (format == recfm_f && f1.lrecl > 0) {
            if ((f1.recfm & recfm_blocked) == 0 ? length != f1.lrecl : length % f1.lrecl != 0) {
                error(at, f1.dsname,
                      "block of " + std::to_string(length) + " bytes in RECFM " +
                          recfm_text(f1.recfm) + " with LRECL " + std::to_string(f1.lrecl));
            }
        } else if (format == recfm_v) {
            const std::size_t bdw = length >= 4 ? get_u16(record.data) : 0;
            std::size_t at_byte = 4;
            while (bdw == length && at_byte + 4 <= length) {
                const std::size_t rdw = get_u16(std::span(record.data).subspan(at_byte, 2));
                if (rdw < 4) {
                    break;
                }
                at_byte += rdw;
            }
            if (bdw != length || at_byte != length) {
                error(at, f1.dsname,
                      "RECFM V block whose BDW/RDW lengths do not add up to its " +
                          std::to_string(length) + " bytes");
            }
        }
    }

    void check_last_used(const Dataset& dataset, const Walk& walk, bool pds) {
        const Ttr lstar = dataset.f1.last_used;
        const Ttr last = walk.records.empty() ? Ttr{} : walk.records.back().first;
        if (dataset.f1.track_balance > dev::Capacity2314::track_bytes) {
            error(std::nullopt, dataset.f1.dsname, "DS1TRBAL exceeds the 2314 track");
        }
        if (pds) {
            // The directory's EOF or the last member's: checked against the members.
            if (lstar < *walk.eof || lstar.track >= dataset.tracks.size()) {
                error(std::nullopt, dataset.f1.dsname,
                      "DS1LSTAR is not between the directory's "
                      "end and the end of the extents");
            }
            return;
        }
        if (lstar == last) {
            return;
        }
        if (lstar == *walk.eof) {
            note(std::nullopt, dataset.f1.dsname,
                 "DS1LSTAR points at the EOF record (dasdload's convention), not the last block");
        } else if (lstar > *walk.eof) {
            error(std::nullopt, dataset.f1.dsname,
                  "DS1LSTAR TTR " + std::to_string(lstar.track) + "/" +
                      std::to_string(lstar.record) + " lies beyond the end-of-file record at " +
                      std::to_string(walk.eof->track) + "/" + std::to_string(walk.eof->record));
        } else {
            note(std::nullopt, dataset.f1.dsname,
                 "DS1LSTAR lags the data (a rewrite interrupted before CLOSE)");
        }
    }

    void check_sequential(const Dataset& dataset) {
        const Walk data = walk(dataset, Ttr{0, 1}, "the data");
        if (!data.eof) {
            return;
        }
        for (const auto& [ttr, record] : data.records) {
            check_block(dataset, ttr, *record);
        }
        check_last_used(dataset, data, false);
    }

    // What reading the directory's blocks in order has found so far.
    struct DirectoryScan {
        bool ended = false; // the X'FF' entry seen
        std::optional<Bytes> previous;
        std::optional<Bytes> previous_entry;
        std::vector<std::pair<std::string, Ttr>> members;
    };

    void check_partitioned(const Dataset& dataset) {
        const std::string& name = dataset.f1.dsname;
        const Walk directory = walk(dataset, Ttr{0, 1}, "the directory");
        if (!directory.eof) {
            return;
        }
        DirectoryScan scan;
        for (const auto& [ttr, record] : directory.records) {
            if (!check_directory_block(dataset, place(dataset.tracks[ttr.track], ttr.record),
                                       *record, scan)) {
                return;
            }
        }
        if (!scan.ended) {
            error(std::nullopt, name, "the directory has no X'FF' last entry");
            return;
        }
        check_last_used(dataset, directory, true);
        check_members(dataset, *directory.eof, scan.members);
    }

    // One directory block; false when the directory cannot be read on.
    bool check_directory_block(const Dataset& dataset, const Cchhr& at,
                               const dev::CkdRecord& record, DirectoryScan& scan) {
        const std::string& name = dataset.f1.dsname;
        if (record.key.size() != 8 || record.data.size() != 256) {
            error(at, name, "a directory block is not KL 8, DL 256");
            return false;
        }
        const bool zero =
            std::all_of(record.data.begin(), record.data.end(), [](auto b) { return b == 0; }) &&
            std::all_of(record.key.begin(), record.key.end(), [](auto b) { return b == 0; });
        if (scan.ended) {
            if (!zero) {
                note(at, name,
                     "a directory block after the X'FF' entry holds entries "
                     "(left by an interrupted STOW; never read)");
            }
            return true;
        }
        const std::size_t used = get_u16(record.data);
        if (used < 2 || used > 256) {
            error(at, name, "directory block count " + std::to_string(used) + " (2-256)");
            return false;
        }
        const Bytes ff(8, 0xFF);
        std::size_t offset = 2;
        Bytes last_name;
        while (offset < used) {
            if (offset + 12 > used) {
                error(at, name, "a directory entry runs past the block's count");
                return false;
            }
            const Bytes entry_name(record.data.begin() + static_cast<std::ptrdiff_t>(offset),
                                   record.data.begin() + static_cast<std::ptrdiff_t>(offset + 8));
            const std::size_t size = 12 + 2u * (record.data[offset + 11] & 0x1F);
            const Bytes entry(record.data.begin() + static_cast<std::ptrdiff_t>(offset),
                              record.data.begin() + static_cast<std::ptrdiff_t>(
                                                        std::min<std::size_t>(offset + size, 256)));
            last_name = entry_name;
            if (entry_name == ff) {
                scan.ended = true;
                break;
            }
            check_directory_entry(at, name, entry_name, entry, scan);
            offset += size;
        }
        if (record.key != last_name) {
            error(at, name, "the directory block's key is not its last entry's name");
        }
        return true;
    }

    // A member's entry: in ascending order after the one before, its name good.
    void check_directory_entry(const Cchhr& at, const std::string& name, const Bytes& entry_name,
                               const Bytes& entry, DirectoryScan& scan) {
        if (scan.previous && entry_name <= *scan.previous) {
            if (scan.previous_entry && entry == *scan.previous_entry) {
                note(at, name,
                     "member " + text_field(entry_name) +
                         " is listed twice in a row (an interrupted STOW)");
            } else {
                error(at, name,
                      "directory entry " + text_field(entry_name) + " is not in ascending order");
            }
        } else {
            scan.members.emplace_back(text_field(entry_name),
                                      Ttr{get_u16(std::span(entry).subspan(8, 2)), entry[10]});
        }
        if (auto problem = member_name_problem(text_field(entry_name))) {
            error(at, name, *problem);
        }
        scan.previous = entry_name;
        scan.previous_entry = entry;
    }

    // Each member's data, between the directory's EOF and DS1LSTAR.
    void check_members(const Dataset& dataset, const Ttr& directory_eof,
                       const std::vector<std::pair<std::string, Ttr>>& members) {
        const std::string& name = dataset.f1.dsname;
        const Ttr lstar = dataset.f1.last_used;
        for (const auto& [member, ttr] : members) {
            const std::string what = "member " + member;
            if (ttr.track >= dataset.tracks.size() || ttr > lstar || ttr <= directory_eof) {
                error(std::nullopt, name,
                      what + " TTR " + std::to_string(ttr.track) + "/" +
                          std::to_string(ttr.record) +
                          " is not between the directory and DS1LSTAR");
                continue;
            }
            const Walk data = walk(dataset, ttr, what);
            if (!data.eof) {
                continue;
            }
            if (*data.eof > lstar) {
                error(std::nullopt, name, what + " ends beyond DS1LSTAR");
            }
            for (const auto& [block_ttr, record] : data.records) {
                check_block(dataset, block_ttr, *record);
            }
        }
    }

    const dev::CkdImage& m_image;
    CheckReport m_report;
    std::vector<std::optional<dev::CkdTrack>> m_tracks;
    Vol1Label m_label;
    DscbRecord m_f4_record;
    Format4Dscb m_f4;
    bool m_dos = false;
    std::vector<std::pair<Cchhr, DscbRecord>> m_vtoc;
    std::vector<Dataset> m_datasets;
};

} // namespace

std::string Finding::text() const {
    std::string out = severity == Severity::error ? "error: " : "note: ";
    if (cylinder) {
        out += "cyl " + std::to_string(*cylinder) + " head " + std::to_string(head.value_or(0));
        if (record) {
            out += " rec " + std::to_string(*record);
        }
        out += " ";
    }
    if (!dataset.empty()) {
        out += "(" + dataset + ") ";
    }
    return out + message;
}

std::size_t CheckReport::errors() const {
    return static_cast<std::size_t>(
        std::count_if(findings.begin(), findings.end(),
                      [](const Finding& f) { return f.severity == Finding::Severity::error; }));
}

CheckReport check_pack(const dev::CkdImage& image) {
    try {
        return Checker(image).run();
    } catch (const std::exception& problem) {
        CheckReport report;
        report.findings.push_back(Finding{Finding::Severity::error,
                                          {},
                                          {},
                                          {},
                                          "",
                                          std::string("checker stopped: ") + problem.what()});
        return report;
    }
}

} // namespace emu::dasd
