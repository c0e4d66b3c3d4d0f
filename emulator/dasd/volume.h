// An OS/360 volume on a 2314 pack: the IPL records and VOL1 label, the VTOC (Format-4, -5, -1,
// -3 and -0 DSCBs), space allocation (DADSM: IBM OS/360 System Programmer's Guide GC28-6550,
// "DADSM"; DSCB layouts in dscb.h), sequential datasets (BSAM/QSAM layout: blocks R1..Rn on each
// track, an end-of-file record with data length 0) and partitioned datasets (BPAM: a directory
// of 256-byte blocks with 8-byte keys, then the members, each ended by an EOF; IBM OS/360
// Data Management Services GC26-3746 "Partitioned organization"; Hercules dasdblks.h PDSDIR).
// Runs on a VolumeStore, so the same code serves the offline `m44 pack` commands and, later,
// the online dataset services. Layout, write order and crash safety: docs/volumes-2314.md.
#pragma once

#include "emulator/dasd/dscb.h"
#include "emulator/dasd/volume_store.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace emu::dasd {

enum class SpaceUnit : std::uint8_t { tracks, cylinders };

struct SpaceRequest {
    SpaceUnit unit = SpaceUnit::tracks;
    std::uint32_t primary = 0;          // in units; 0: just what the data (or directory) needs
    std::uint32_t secondary = 0;        // in units; 0: no secondary extents
    std::uint32_t directory_blocks = 0; // PO only
};

struct DatasetAttributes {
    std::uint16_t dsorg = dsorg_ps;
    std::uint8_t recfm = recfm_f | recfm_blocked;
    std::uint16_t lrecl = 80;
    std::uint16_t blksize = 3520;
};
// A problem with the attributes (BLKSIZE not a multiple of LRECL for FB, over a track, ...).
std::optional<std::string> attributes_problem(const DatasetAttributes& attributes);

// A run of absolute tracks.
struct TrackRun {
    TrackNumber first = 0;
    std::uint32_t count = 0;
    bool operator==(const TrackRun&) const = default;
};

struct DatasetInfo {
    Cchhr dscb; // where the Format-1 DSCB is
    Format1Dscb f1;
    std::optional<Cchhr> f3;     // where the Format-3 DSCB is
    std::vector<Extent> extents; // all of them, in sequence order
    std::uint32_t tracks() const;
};

struct MemberInfo {
    std::string name;
    Ttr ttr;
    std::uint8_t indicator = 0;
    Bytes user_data;
};

class Volume {
public:
    // The VTOC on cylinder 0 from head 1: 19 tracks, the rest of cylinder 0 (docs).
    static constexpr std::uint16_t default_vtoc_tracks = 19;
    static constexpr std::uint32_t max_extents = 16;
    static constexpr std::uint32_t max_primary_extents = 5;

    // Writes a new volume on a pack whose tracks are formatted (HA + R0, as CkdImage::create
    // leaves them): IPL1, IPL2 and VOL1 on cylinder 0 track 0 as dasdinit writes them, then the
    // VTOC: F4, F5 (all free space, DOS bit clear), F0 in every other slot. Throws
    // emu::ConfigError for a bad volser or VTOC size.
    static void init(VolumeStore& store, std::string_view volser, std::string_view owner,
                     std::uint16_t vtoc_tracks = default_vtoc_tracks);

    // Reads VOL1 and the F4 DSCB; throws emu::InputError naming the place when the pack holds
    // no OS/360 volume.
    explicit Volume(VolumeStore& store);

    // The creation date of new datasets (default: today's host date).
    void set_today(const DasdDate& date) { m_today = date; }

    const Vol1Label& label() const { return m_label; }
    Format4Dscb format4();
    std::vector<DatasetInfo> datasets();
    std::optional<DatasetInfo> find(std::string_view dsname);
    // Free space: from the F5 chain, or (DOS bit set) computed from the extents.
    std::vector<TrackRun> free_space();
    std::uint32_t free_tracks();

    // A new, empty dataset: PS with an EOF at R1 of its first track, PO with its directory.
    // Throws emu::InputError (bad name or attributes, duplicate name, no space, VTOC full).
    DatasetInfo allocate(std::string_view dsname, const DatasetAttributes& attributes,
                         const SpaceRequest& space);
    // A new sequential dataset holding blocks, all or nothing: the data tracks are written in
    // free space before any DSCB names them. space.primary 0: just the tracks the data needs.
    DatasetInfo put_sequential(std::string_view dsname, const DatasetAttributes& attributes,
                               const SpaceRequest& space, const std::vector<Bytes>& blocks);
    // Rewrites an existing sequential dataset (from its start), extending by its secondary
    // quantity as needed. A kill part way leaves it empty or partly rewritten, never broken.
    void write_sequential(std::string_view dsname, const std::vector<Bytes>& blocks);
    std::vector<Bytes> read_sequential(std::string_view dsname);
    // One more extent of tracks (0: the secondary quantity). Throws when 16 are used.
    DatasetInfo extend(std::string_view dsname, std::uint32_t tracks = 0);
    // Frees the dataset's space back to the F5 and turns its DSCBs into F0.
    void remove(std::string_view dsname);
    // Rewrites DS1LSTAR and DS1TRBAL of the Format-1 DSCB at `at` (which must be dsname's) in
    // place, one Write Key and Data, then syncs. For block appends (the dataset services): the
    // caller has written the blocks and their end-of-file record before.
    void set_end_of_data(const Cchhr& at, std::string_view dsname, Ttr last_used,
                         std::uint16_t track_balance);

    // Adds or replaces a member (STOW): the data after the last used record, then DS1LSTAR,
    // then the directory.
    void put_member(std::string_view dsname, std::string_view member,
                    const std::vector<Bytes>& blocks);
    std::vector<MemberInfo> members(std::string_view dsname);
    std::vector<Bytes> read_member(std::string_view dsname, std::string_view member);

private:
    struct Slot {
        Cchhr at;
        DscbRecord dscb;
    };
    struct DscbWrite {
        Cchhr at;
        DscbRecord dscb;
    };
    struct Placed; // a track's worth of blocks, see volume_data.cpp

    std::vector<Slot> read_vtoc();
    DatasetInfo dataset_at(const std::vector<Slot>& vtoc, const Slot& slot);
    DatasetInfo require(std::string_view dsname);
    std::vector<bool> allocated_map(const std::vector<Slot>& vtoc);
    std::vector<bool> allocated_map(const std::vector<Slot>& vtoc, const Format4Dscb& f4);
    // Refuses (InputError naming the track and its owners) a volume whose tracks have two
    // owners, or whose free map calls an owned track free: checked before space is taken.
    void check_space(const std::vector<Slot>& vtoc, const Format4Dscb& f4,
                     const std::vector<bool>& free);
    std::vector<bool> free_map(const std::vector<Slot>& vtoc);
    std::vector<TrackRun> take_space(std::vector<bool>& free, std::uint32_t tracks, SpaceUnit unit,
                                     std::uint32_t max_runs, std::string_view dsname);
    // The DOS-bit protocol: see docs/volumes-2314.md "Write order".
    void commit(std::vector<DscbWrite> writes, const std::vector<TrackRun>& allocated,
                const std::vector<TrackRun>& freed);
    void write_dscb(const Cchhr& at, const DscbRecord& dscb);
    // commit's step 2 (the DSCBs given, orphan F3s cleared) and step 3 (the F5s; their slots).
    void write_dataset_dscbs(const std::vector<DscbWrite>& writes, std::vector<Slot>& vtoc);
    std::vector<Cchhr> write_format5_chain(const std::vector<bool>& free,
                                           const std::vector<Slot>& vtoc);
    std::vector<DscbWrite> extent_writes(const DatasetInfo& dataset, std::vector<Slot>& vtoc);
    std::vector<Extent> make_extents(const std::vector<TrackRun>& runs, std::uint8_t first_sequence,
                                     SpaceUnit unit);
    std::vector<TrackNumber> track_list(const DatasetInfo& dataset) const;
    void write_layout(const std::vector<TrackNumber>& tracks, const std::vector<Placed>& layout);
    Format1Dscb new_format1(std::string_view dsname, const DatasetAttributes& attributes,
                            const SpaceRequest& space);
    std::vector<Bytes> read_chain(const std::vector<TrackNumber>& tracks, Ttr from,
                                  std::string_view what);
    std::vector<MemberInfo> read_directory(const DatasetInfo& dataset,
                                           const std::vector<TrackNumber>& tracks);

    VolumeStore& m_store;
    Vol1Label m_label;
    Cchhr m_format4_at;
    DasdDate m_today;
};

} // namespace emu::dasd
