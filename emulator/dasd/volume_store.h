// The record-level interface the OS/360 volume code (volume.h) runs on, so that the same VTOC
// and dataset code works offline over a pack image (ImageVolumeStore) and online through
// channel programs to a Disk2314 (a ChannelVolumeStore, written later). Each call is one
// operation of OS/360 EXCP-level DASD access (IBM OS/360 Data Management for System
// Programmers GC28-6550, "Direct-access channel programs"; CCW codes in docs/disk-2314.md).
// Every call either does all it says or throws and changes nothing it has not said it changes.
#pragma once

#include "devices/disk_2314/ckd_image.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace emu::dasd {

// An absolute track: cylinder * 20 + head.
using TrackNumber = std::uint32_t;

// A record found by a key search.
struct FoundRecord {
    dev::CkdCount count;
    std::vector<std::uint8_t> key;
    std::vector<std::uint8_t> data;
};

class VolumeStore {
public:
    virtual ~VolumeStore() = default;

    // Cylinders on the pack (200, or 203 with the alternates). Channel: known from the mounted
    // drive (the volume code never seeks beyond cylinder 199 except to read).
    virtual std::uint16_t cylinders() const = 0;

    // Every record of the track, R0 first, as the drive holds it. Channel: Seek BBCCHH, Read
    // HA (1A), Read R0 (16), then Read Count Key and Data (1E) chained until the index point
    // (no record found ends the chain). Throws emu::InputError naming cylinder, head and
    // record when the track cannot be read (a bad track in the image, a data check).
    virtual dev::CkdTrack read_track(std::uint16_t cylinder, std::uint16_t head) = 0;

    // The first record, R1 onwards, whose key equals key on the tracks first..last (absolute,
    // inclusive), or nothing. Channel: Seek to first, Search Key Equal multitrack (A9) + TIC
    // *-8, then Read Data (06) of the found record and Read Count (12) of the next to learn its
    // place (or Read HA after the search); an end of cylinder goes on with a Seek to the next.
    virtual std::optional<FoundRecord> search_key(TrackNumber first, TrackNumber last,
                                                  std::span<const std::uint8_t> key) = 0;

    // Replaces key and data of the existing record (cylinder, head, record) in place. key and
    // data must have the lengths the record's count gives (the count is not changed). Channel:
    // Seek, Set File Mask X'00' (writes allowed), Search ID Equal CCHHR + TIC *-8,
    // Write Key and Data (0D). Throws emu::InputError when there is no such record or the
    // lengths differ; nothing is written then.
    virtual void write_key_data(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record,
                                std::span<const std::uint8_t> key,
                                std::span<const std::uint8_t> data) = 0;

    // Format write: keeps records R0..R(from_record-1) of the track, replaces everything from
    // from_record on with records (their counts give CCHHR, KL, DL: CCHH must be the track's,
    // record numbers from_record, from_record+1, ...) and erases the rest of the track.
    // from_record 0 rewrites R0 too (records[0] is then the new R0). Channel: Seek, Search ID
    // Equal R(from_record-1) + TIC *-8 (or Search HA Equal for from_record 0, then Write R0,
    // 15), then one Write CKD (1D) a record, command-chained. Throws emu::InputError (track
    // over the capacity rule, missing record from_record-1, bad counts): nothing is written.
    virtual void write_records(std::uint16_t cylinder, std::uint16_t head, std::uint8_t from_record,
                               std::span<const dev::CkdRecord> records) = 0;

    // Durability point: every write issued before this call is on stable storage when it
    // returns. Image: fdatasync. Channel: nothing to do for the 2314 itself (it writes the
    // image before device end); the online store calls the image's sync for its pack.
    virtual void sync() = 0;
};

} // namespace emu::dasd
