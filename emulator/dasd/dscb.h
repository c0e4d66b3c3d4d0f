// The OS/360 volume labels on a 2314 pack, byte for byte: the VOL1 label and the Format-1, -3,
// -4 and -5 DSCBs (44-byte key + 96-byte data). Offsets follow IBM OS/360 System Control Blocks
// (GC28-6628, "DSCB formats") as transcribed in Hercules dasdblks.h (struct FORMAT1_DSCB ...
// FORMAT5_DSCB, DSXTENT, F5AVEXT; docs/volumes-2314.md, "Volume layout" and "Datasets"); each
// field below names its absolute offset in the 140-byte DSCB (key at 0-43, data at 44-139).
// Dataset and member name rules: see dataset_name_problem below.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace emu::dasd {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint32_t dscb_key_bytes = 44;
inline constexpr std::uint32_t dscb_data_bytes = 96;
inline constexpr std::uint32_t vol1_bytes = 80;
inline constexpr std::uint16_t heads_2314 = 20;

// Format identifiers: byte 44 of the DSCB (the first data byte), EBCDIC '1', '3', '4', '5'.
enum class DscbFormat : std::uint8_t { f0 = 0x00, f1 = 0xF1, f3 = 0xF3, f4 = 0xF4, f5 = 0xF5 };

struct Cchhr {
    std::uint16_t cylinder = 0;
    std::uint16_t head = 0;
    std::uint8_t record = 0;
    auto operator<=>(const Cchhr&) const = default;
};

// A relative track address within a dataset: TT (tracks from the start of the first extent),
// R (record on that track).
struct Ttr {
    std::uint16_t track = 0;
    std::uint8_t record = 0;
    auto operator<=>(const Ttr&) const = default;
    std::uint32_t packed() const { return std::uint32_t{track} << 8 | record; }
};

// A date as OS/360 keeps it in a DSCB: byte 0 year - 1900, bytes 1-2 the day of the year
// (1-366). year 0 with day 0 is "no date" (an expiry date that is not set).
struct DasdDate {
    int year = 0; // e.g. 1972
    int day = 0;  // 1..366
    bool empty() const { return year == 0 && day == 0; }
    bool operator==(const DasdDate&) const = default;
};
// A problem with a date read from a DSCB (day 0, day 366 of a common year, ...), or nothing.
std::optional<std::string> date_problem(const DasdDate& date);
// The date days after start (the machine's calendar runs on emulated time; only the command
// line's operator utilities read the host's clock).
DasdDate date_after(const DasdDate& start, std::uint64_t days);
// The installation's calendar starts here when nobody sets it (reconstructed: the thesis's
// own time; a volume made online is dated by emulated time from this day).
inline constexpr DasdDate installation_epoch{1972, 1};

// A 10-byte extent description (DSXTENT): type, sequence number, begin CCHH, end CCHH.
struct Extent {
    static constexpr std::uint8_t type_unused = 0x00;
    static constexpr std::uint8_t type_data = 0x01;
    static constexpr std::uint8_t type_cylinder_boundary = 0x81;
    static constexpr std::uint8_t type_user_labels = 0x40;

    std::uint8_t type = type_unused;
    std::uint8_t sequence = 0;
    std::uint16_t begin_cylinder = 0;
    std::uint16_t begin_head = 0;
    std::uint16_t end_cylinder = 0;
    std::uint16_t end_head = 0;

    bool used() const { return type != type_unused; }
    // Absolute track numbers (cylinder * 20 + head) of the first and the last track.
    std::uint32_t first_track() const {
        return std::uint32_t{begin_cylinder} * heads_2314 + begin_head;
    }
    std::uint32_t last_track() const { return std::uint32_t{end_cylinder} * heads_2314 + end_head; }
    std::uint32_t tracks() const { return last_track() + 1 - first_track(); }
    static Extent of_tracks(std::uint8_t type, std::uint8_t sequence, std::uint32_t first,
                            std::uint32_t count);
    bool operator==(const Extent&) const = default;
};

// A free extent in a Format-5 DSCB (F5AVEXT): relative track of its first track, whole
// cylinders, extra tracks.
struct FreeExtent {
    std::uint16_t relative_track = 0;
    std::uint16_t cylinders = 0;
    std::uint8_t tracks = 0;
    bool used() const { return relative_track != 0 || cylinders != 0 || tracks != 0; }
    std::uint32_t track_count() const { return std::uint32_t{cylinders} * heads_2314 + tracks; }
    bool operator==(const FreeExtent&) const = default;
};

// One DSCB as it sits on the track: key and data.
struct DscbRecord {
    std::array<std::uint8_t, dscb_key_bytes> key{};
    std::array<std::uint8_t, dscb_data_bytes> data{};
    DscbFormat format() const { return static_cast<DscbFormat>(data[0]); }
    bool all_zero() const;
    bool operator==(const DscbRecord&) const = default;
};

// DSORG (offset 82, 2 bytes) and RECFM (offset 84) bits, as dasdblks.h.
inline constexpr std::uint16_t dsorg_is = 0x8000;
inline constexpr std::uint16_t dsorg_ps = 0x4000;
inline constexpr std::uint16_t dsorg_da = 0x2000;
inline constexpr std::uint16_t dsorg_po = 0x0200;
inline constexpr std::uint16_t dsorg_unmovable = 0x0100;
inline constexpr std::uint8_t recfm_f = 0x80;
inline constexpr std::uint8_t recfm_v = 0x40;
inline constexpr std::uint8_t recfm_u = 0xC0;
inline constexpr std::uint8_t recfm_format_mask = 0xC0;
inline constexpr std::uint8_t recfm_track_overflow = 0x20;
inline constexpr std::uint8_t recfm_blocked = 0x10;
inline constexpr std::uint8_t recfm_spanned = 0x08;
inline constexpr std::uint8_t recfm_ansi = 0x04;
inline constexpr std::uint8_t recfm_machine = 0x02;
// DS1SCALO byte 0 (offset 94) units; DS1DSIND (offset 93) bits.
inline constexpr std::uint8_t scalo_tracks = 0x80;
inline constexpr std::uint8_t scalo_cylinders = 0xC0;
inline constexpr std::uint8_t dsind_last_volume = 0x80;
inline constexpr std::uint8_t dsind_blksize_multiple_of_8 = 0x20;
// DS4VTOCI (offset 58): the "DOS bit", Format-5 DSCBs not valid.
inline constexpr std::uint8_t vtoci_dos = 0x80;

std::string dsorg_text(std::uint16_t dsorg);                    // "PS", "PO", "DA", "IS", "??"
std::string recfm_text(std::uint8_t recfm);                     // "F", "FB", "VBS", "U", "FBA", ...
std::optional<std::uint8_t> parse_recfm(std::string_view text); // F FB V VB U (+A/M)

struct Format1Dscb {
    std::string dsname;                   // 0: key, 44 bytes EBCDIC blank-padded
    std::string volser;                   // 45 (6)
    std::uint16_t volume_sequence = 1;    // 51 (2)
    DasdDate created;                     // 53 (3)
    DasdDate expires;                     // 56 (3)
    std::uint8_t extent_count = 0;        // 59 DS1NOEPV
    std::uint8_t dir_bytes_used = 0;      // 60 DS1NOBDB (PO: bytes used in the last dir block)
    std::string system_code;              // 62 (13) EBCDIC blank-padded
    std::uint16_t dsorg = dsorg_ps;       // 82 (2)
    std::uint8_t recfm = 0;               // 84
    std::uint8_t optcd = 0;               // 85
    std::uint16_t blksize = 0;            // 86 (2)
    std::uint16_t lrecl = 0;              // 88 (2)
    std::uint8_t keylen = 0;              // 90
    std::uint16_t rkp = 0;                // 91 (2)
    std::uint8_t dsind = 0;               // 93
    std::uint8_t secondary_units = 0;     // 94 (DS1SCALO byte 0)
    std::uint32_t secondary_quantity = 0; // 95 (3)
    Ttr last_used;                        // 98 (3) DS1LSTAR
    std::uint16_t track_balance = 0;      // 101 (2) DS1TRBAL
    std::array<Extent, 3> extents{};      // 105, 115, 125
    Cchhr next;                           // 135 (5): the Format-3 DSCB, or zero

    DscbRecord encode() const;
    static Format1Dscb decode(const DscbRecord& record);
};

struct Format3Dscb {
    std::array<Extent, 13> extents{}; // 4 in the key (4..43), 9 in the data (45..134)
    Cchhr next;                       // 135 (5): the next Format-3 DSCB, or zero
    DscbRecord encode() const;        // key 0..3 = 4 x X'03', 44 = X'F3'
    static Format3Dscb decode(const DscbRecord& record);
};

struct Format4Dscb {
    Cchhr last_format1;                   // 45 DS4HPCHR: highest CCHHR holding an F1
    std::uint16_t format0_count = 0;      // 50 DS4DSREC
    std::uint16_t alternate_cylinder = 0; // 52 DS4HCCHH: next alternate track
    std::uint16_t alternate_head = 0;
    std::uint16_t alternate_tracks = 0;    // 56 DS4NOATK
    std::uint8_t vtoc_indicators = 0;      // 58 DS4VTOCI
    std::uint8_t vtoc_extents = 1;         // 59 DS4NOEXT
    std::uint16_t device_cylinders = 0;    // 62 DS4DEVSZ
    std::uint16_t device_heads = 0;        // 64
    std::uint16_t track_length = 0;        // 66 DS4DEVTK
    std::uint8_t keyed_overhead = 0;       // 68 DS4DEVI
    std::uint8_t last_keyed_overhead = 0;  // 69 DS4DEVL
    std::uint8_t keyless_difference = 0;   // 70 DS4DEVK
    std::uint8_t device_flags = 0;         // 71 DS4DEVFG
    std::uint16_t tolerance = 0;           // 72 DS4DEVTL
    std::uint8_t dscbs_per_track = 0;      // 74 DS4DEVDT
    std::uint8_t dir_blocks_per_track = 0; // 75 DS4DEVDB
    Extent vtoc_extent;                    // 105 DS4VTOCE

    // The 2314 device constants, as dasdload writes them [V] (volumes-2314.md, "Volume layout").
    static Format4Dscb for_2314(const Extent& vtoc, std::uint16_t alternate_tracks);
    DscbRecord encode() const; // key 44 x X'04'
    static Format4Dscb decode(const DscbRecord& record);
};

struct Format5Dscb {
    static constexpr std::size_t extents_per_dscb = 26;
    std::array<FreeExtent, extents_per_dscb> extents{}; // 8 in the key (4..43), 18 in the data
    Cchhr next;                                         // 135: the next Format-5, or zero
    DscbRecord encode() const;                          // key 0..3 = 4 x X'05', 44 = X'F5'
    static Format5Dscb decode(const DscbRecord& record);
};

struct Vol1Label {
    std::string volser;           // 4 (6)
    std::uint8_t security = 0x40; // 10 (Hercules 3.13 writes X'40')
    Cchhr vtoc;                   // 11 (5): the Format-4 DSCB
    std::string owner;            // 37 (14)
    Bytes encode() const;         // 80 bytes: 'VOL1', blanks elsewhere
    static Vol1Label decode(std::span<const std::uint8_t> data); // throws emu::InputError
};

// Blank-padded EBCDIC of Latin-1 text (truncated to width) and back (trailing blanks trimmed).
Bytes ebcdic_field(std::string_view text, std::size_t width);
std::string text_field(std::span<const std::uint8_t> field);
Bytes dsname_key(std::string_view dsname); // 44 bytes

// Dataset names by the OS/360 rule (IBM OS/360 Job Control Language Reference GC28-6704,
// "DSNAME parameter: qualified names"; the same rule is in the z/OS MVS JCL Reference):
// 1-44 characters; one or more qualifiers of 1-8 characters joined by periods; each qualifier
// begins with a letter A-Z or a national character $ # @ and continues with letters, digits
// 0-9, national characters or the hyphen. Upper case only (the names are EBCDIC capitals).
// The problem in words, or nothing when the name is good.
std::optional<std::string> dataset_name_problem(std::string_view name);
// Member names: 1-8 characters, the first a letter or national character, the rest letters,
// digits or national characters (the same rule for a simple name; no hyphen, no period).
std::optional<std::string> member_name_problem(std::string_view name);
// Volume serials: 1-6 letters, digits or national characters (IBM IEHDASDR / dasdinit).
std::optional<std::string> volser_problem(std::string_view volser);

// Big-endian field helpers.
void put_u16(std::span<std::uint8_t> at, std::uint16_t value);
void put_u24(std::span<std::uint8_t> at, std::uint32_t value);
std::uint16_t get_u16(std::span<const std::uint8_t> at);
std::uint32_t get_u24(std::span<const std::uint8_t> at);

std::string cchhr_text(const Cchhr& at); // "cyl 0 head 1 rec 3"

} // namespace emu::dasd
