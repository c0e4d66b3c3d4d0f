// A pack for the IBM 2314 Direct Access Storage Facility (a 2316 disk pack: 200 cylinders plus
// 3 alternates, 20 tracks a cylinder) held in a host file in Hercules' uncompressed CKD format
// ("CKD_P370"), as Hercules 3.13's dasdinit writes it (Hercules cckd.h, dasdutil.c), with the
// track capacity rule of Hercules capacity_calc, formula -2, checked against IBM's 2314 block
// tables. See docs/disk-2314.md ("Pack image", "Capacity rule") for the layout and for what
// "completed" means when a track is written.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace dev {

// The count area of one record: CCHHR, key length, data length (big-endian on the track).
struct CkdCount {
    std::uint16_t cylinder = 0;
    std::uint16_t head = 0;
    std::uint8_t record = 0;
    std::uint8_t key_length = 0;
    std::uint16_t data_length = 0;

    constexpr bool operator==(const CkdCount&) const = default;
};

// The home address: flag byte, CC, HH (big-endian on the track).
struct CkdHomeAddress {
    std::uint8_t flag = 0;
    std::uint16_t cylinder = 0;
    std::uint16_t head = 0;

    constexpr bool operator==(const CkdHomeAddress&) const = default;
};

// Field codecs, in their own namespace so that argument-dependent lookup from code that still
// has a copy of its own (emulator/datasets) does not make the calls ambiguous.
namespace ckd {

// The 8 bytes of a count as on the track: CC HH R KL DL DL, big-endian.
inline std::array<std::uint8_t, 8> encode_count(const CkdCount& count) {
    return {static_cast<std::uint8_t>(count.cylinder >> 8),
            static_cast<std::uint8_t>(count.cylinder),
            static_cast<std::uint8_t>(count.head >> 8),
            static_cast<std::uint8_t>(count.head),
            count.record,
            count.key_length,
            static_cast<std::uint8_t>(count.data_length >> 8),
            static_cast<std::uint8_t>(count.data_length)};
}
// The count in the first 8 bytes of bytes; throws std::length_error if there are fewer.
inline CkdCount decode_count(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < 8) {
        throw std::length_error("CKD count: 8 bytes needed, " + std::to_string(bytes.size()) +
                                " given");
    }
    return CkdCount{.cylinder = static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]),
                    .head = static_cast<std::uint16_t>((bytes[2] << 8) | bytes[3]),
                    .record = bytes[4],
                    .key_length = bytes[5],
                    .data_length = static_cast<std::uint16_t>((bytes[6] << 8) | bytes[7])};
}

// The 5 bytes of a home address as on the track: flag, CC, HH, big-endian.
inline std::array<std::uint8_t, 5> encode_home_address(const CkdHomeAddress& ha) {
    return {ha.flag, static_cast<std::uint8_t>(ha.cylinder >> 8),
            static_cast<std::uint8_t>(ha.cylinder), static_cast<std::uint8_t>(ha.head >> 8),
            static_cast<std::uint8_t>(ha.head)};
}
// The home address in the first 5 bytes of bytes; throws std::length_error if there are fewer.
inline CkdHomeAddress decode_home_address(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < 5) {
        throw std::length_error("CKD home address: 5 bytes needed, " +
                                std::to_string(bytes.size()) + " given");
    }
    return CkdHomeAddress{.flag = bytes[0],
                          .cylinder = static_cast<std::uint16_t>((bytes[1] << 8) | bytes[2]),
                          .head = static_cast<std::uint16_t>((bytes[3] << 8) | bytes[4])};
}

} // namespace ckd

struct CkdRecord {
    CkdCount count;
    std::vector<std::uint8_t> key;  // count.key_length bytes
    std::vector<std::uint8_t> data; // count.data_length bytes

    bool operator==(const CkdRecord&) const = default;
};

// One track: the home address (flag byte, CC, HH) and its records in order, R0 first. A track
// with no records at all is what a Write HA leaves.
struct CkdTrack {
    std::uint8_t flag = 0; // HA byte 0: zero in an uncompressed image
    std::uint16_t cylinder = 0;
    std::uint16_t head = 0;
    std::vector<CkdRecord> records;

    bool operator==(const CkdTrack&) const = default;
};

// The 2314's track capacity rule (docs/disk-2314.md, "Capacity rule"): a record that is not the
// last on its track costs 101 + (KL+DL)*2137/2048 bytes (integer division), plus 45 when it has a
// key; the last costs DL, or 45+KL+DL with a key; the records after R0 must sum to at most 7294.
struct Capacity2314 {
    static constexpr std::uint32_t track_bytes = 7294;
    static constexpr std::uint32_t record_overhead = 101;
    static constexpr std::uint32_t key_overhead = 45;
    static constexpr std::uint32_t tolerance_numerator = 2137;
    static constexpr std::uint32_t tolerance_denominator = 2048;

    static constexpr std::uint32_t non_last_bytes(std::uint32_t key_length,
                                                  std::uint32_t data_length) {
        return record_overhead + (key_length > 0 ? key_overhead : 0) +
               (key_length + data_length) * tolerance_numerator / tolerance_denominator;
    }
    static constexpr std::uint32_t last_bytes(std::uint32_t key_length, std::uint32_t data_length) {
        return key_length > 0 ? key_overhead + key_length + data_length : data_length;
    }
    // Bytes the records take by the rule. R0 is included in the 2314's 7294 when it is the
    // standard 8-byte, keyless R0; a larger R0 costs what it takes beyond that (reconstructed).
    static std::uint64_t bytes_used(std::span<const CkdCount> counts);
    static bool fits(std::span<const CkdCount> counts) { return bytes_used(counts) <= track_bytes; }
    // How many records of this size fit a track after a standard R0 (0 if not even one).
    static std::uint32_t records_per_track(std::uint32_t key_length, std::uint32_t data_length);
    // The largest data length for records_per_track equal records a track (0 if none fit).
    static std::uint32_t max_block_bytes(std::uint32_t records_per_track,
                                         std::uint32_t key_length = 0);
};

class CkdImage {
public:
    static constexpr std::uint32_t header_bytes = 512;
    static constexpr std::uint16_t heads = 20;
    static constexpr std::uint32_t track_slot_bytes = 7680;
    static constexpr std::uint16_t primary_cylinders = 200;
    static constexpr std::uint16_t cylinders_with_alternates = 203;
    static constexpr std::uint8_t device_type = 0x14;
    static constexpr std::uint32_t home_address_bytes = 5;
    static constexpr std::uint32_t count_bytes = 8;
    static constexpr std::uint32_t end_marker_bytes = 8;

    enum class Access : std::uint8_t { read_write, read_only };
    // When a written track is flushed to stable storage (see docs/disk-2314.md, "Crash safety").
    enum class SyncPolicy : std::uint8_t {
        on_sync,     // write_track() leaves the slot in the host's page cache; sync() flushes
        every_track, // write_track() also flushes before it returns
    };

    // Writes a new pack like `dasdinit -r`: every track HA + standard R0 (8 zero bytes) + end
    // marker. cylinders is 200, or 203 with the alternates. The file is built beside path as
    // PATH.partial, flushed and renamed, so a failure leaves no half pack; an existing file is
    // refused. Throws emu::ConfigError.
    static CkdImage create(const std::filesystem::path& path,
                           std::uint16_t cylinders = primary_cylinders);
    // Opens and checks the device header and the file size. Throws emu::InputError naming the
    // file and the field.
    static CkdImage open(const std::filesystem::path& path, Access access = Access::read_write);

    CkdImage(CkdImage&& other) noexcept;
    CkdImage& operator=(CkdImage&& other) noexcept;
    CkdImage(const CkdImage&) = delete;
    CkdImage& operator=(const CkdImage&) = delete;
    ~CkdImage();

    const std::filesystem::path& path() const { return m_path; }
    std::uint16_t cylinders() const { return m_cylinders; }
    bool read_only() const { return m_access == Access::read_only; }
    void set_sync_policy(SyncPolicy policy) { m_policy = policy; }
    SyncPolicy sync_policy() const { return m_policy; }

    // Reads and checks one track: the HA must name its own slot, every record must lie inside
    // the slot and be followed by the end-of-track marker, the first record must be R0, and the
    // records must satisfy the capacity rule. Throws emu::InputError naming the file, cylinder,
    // head and record.
    CkdTrack read_track(std::uint16_t cylinder, std::uint16_t head) const;
    // Checks the track as read_track would and writes the whole 7680-byte slot in place with one
    // pwrite (zero after the end marker); with SyncPolicy::every_track, fdatasync follows.
    // Throws emu::InputError (a track that breaks the rules: nothing is written) or
    // emu::ConfigError (the host refused the write or the image is read-only).
    void write_track(const CkdTrack& track);
    // fdatasync: every track written before this call is on stable storage when it returns.
    void sync();
    // Reads every track; the first bad one throws. For `check`-style tools and tests.
    void verify() const;

    // The bytes of a slot as a track would be stored (for tests and tools).
    static std::vector<std::uint8_t> encode_track(const CkdTrack& track);
    // Parses and checks a slot; where names the file for messages.
    static CkdTrack decode_track(std::span<const std::uint8_t> slot, std::uint16_t cylinder,
                                 std::uint16_t head, const std::string& where);
    // A problem with the track's own structure (nothing about its place), or nothing.
    static std::optional<std::string> structure_problem(const CkdTrack& track);
    static std::uint64_t file_bytes(std::uint16_t cylinders) {
        return header_bytes + std::uint64_t{cylinders} * heads * track_slot_bytes;
    }

private:
    CkdImage(std::filesystem::path path, int fd, std::uint16_t cylinders, Access access);
    std::uint64_t slot_offset(std::uint16_t cylinder, std::uint16_t head) const {
        return header_bytes + (std::uint64_t{cylinder} * heads + head) * track_slot_bytes;
    }
    void check_address(std::uint16_t cylinder, std::uint16_t head) const;
    void close();

    std::filesystem::path m_path;
    int m_fd = -1;
    std::uint16_t m_cylinders = 0;
    Access m_access = Access::read_write;
    SyncPolicy m_policy = SyncPolicy::on_sync;
};

} // namespace dev
