// The VOL1 label and the Format-1/3/4/5 DSCBs, byte for byte; see dscb.h (IBM GC28-6628 via
// Hercules dasdblks.h; docs/volumes-2314.md, "Volume layout").
#include "emulator/dasd/dscb.h"

#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>

namespace emu::dasd {

namespace {

using Full = std::array<std::uint8_t, dscb_key_bytes + dscb_data_bytes>;

Full join(const DscbRecord& record) {
    Full full{};
    std::copy(record.key.begin(), record.key.end(), full.begin());
    std::copy(record.data.begin(), record.data.end(), full.begin() + dscb_key_bytes);
    return full;
}

DscbRecord split(const Full& full) {
    DscbRecord record;
    std::copy_n(full.begin(), dscb_key_bytes, record.key.begin());
    std::copy_n(full.begin() + dscb_key_bytes, dscb_data_bytes, record.data.begin());
    return record;
}

std::span<std::uint8_t> at(Full& full, std::size_t offset, std::size_t size) {
    return std::span<std::uint8_t>(full).subspan(offset, size);
}
std::span<const std::uint8_t> at(const Full& full, std::size_t offset, std::size_t size) {
    return std::span<const std::uint8_t>(full).subspan(offset, size);
}

void put_text(Full& full, std::size_t offset, std::size_t width, std::string_view text) {
    const Bytes field = ebcdic_field(text, width);
    std::copy(field.begin(), field.end(), full.begin() + static_cast<std::ptrdiff_t>(offset));
}

void put_cchhr(std::span<std::uint8_t> out, const Cchhr& where) {
    put_u16(out.subspan(0, 2), where.cylinder);
    put_u16(out.subspan(2, 2), where.head);
    out[4] = where.record;
}
Cchhr get_cchhr(std::span<const std::uint8_t> in) {
    return Cchhr{get_u16(in.subspan(0, 2)), get_u16(in.subspan(2, 2)), in[4]};
}

void put_date(std::span<std::uint8_t> out, const DasdDate& date) {
    out[0] = date.empty() ? 0 : static_cast<std::uint8_t>(date.year - 1900);
    put_u16(out.subspan(1, 2), static_cast<std::uint16_t>(date.day));
}
DasdDate get_date(std::span<const std::uint8_t> in) {
    const int day = get_u16(in.subspan(1, 2));
    if (in[0] == 0 && day == 0) {
        return {};
    }
    return DasdDate{1900 + in[0], day};
}

void put_extent(std::span<std::uint8_t> out, const Extent& extent) {
    out[0] = extent.type;
    out[1] = extent.sequence;
    put_u16(out.subspan(2, 2), extent.begin_cylinder);
    put_u16(out.subspan(4, 2), extent.begin_head);
    put_u16(out.subspan(6, 2), extent.end_cylinder);
    put_u16(out.subspan(8, 2), extent.end_head);
}
Extent get_extent(std::span<const std::uint8_t> in) {
    return Extent{in[0],
                  in[1],
                  get_u16(in.subspan(2, 2)),
                  get_u16(in.subspan(4, 2)),
                  get_u16(in.subspan(6, 2)),
                  get_u16(in.subspan(8, 2))};
}

void put_free(std::span<std::uint8_t> out, const FreeExtent& extent) {
    put_u16(out.subspan(0, 2), extent.relative_track);
    put_u16(out.subspan(2, 2), extent.cylinders);
    out[4] = extent.tracks;
}
FreeExtent get_free(std::span<const std::uint8_t> in) {
    return FreeExtent{get_u16(in.subspan(0, 2)), get_u16(in.subspan(2, 2)), in[4]};
}

bool is_letter(char c) {
    return c >= 'A' && c <= 'Z';
}
bool is_national(char c) {
    return c == '$' || c == '#' || c == '@';
}
bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

std::optional<std::string> simple_name_problem(std::string_view name, bool hyphen,
                                               std::string_view what) {
    if (name.empty()) {
        return std::string(what) + " is empty";
    }
    if (name.size() > 8) {
        return std::string(what) + " '" + std::string(name) + "' is longer than 8 characters";
    }
    if (!is_letter(name[0]) && !is_national(name[0])) {
        return std::string(what) + " '" + std::string(name) +
               "' must begin with a letter A-Z or one of $ # @";
    }
    for (const char c : name.substr(1)) {
        if (!is_letter(c) && !is_national(c) && !is_digit(c) && !(hyphen && c == '-')) {
            return std::string(what) + " '" + std::string(name) + "' has the character '" +
                   std::string(1, c) + "' (letters, digits, $ # @" + (hyphen ? ", -" : "") +
                   " only, upper case)";
        }
    }
    return std::nullopt;
}

} // namespace

void put_u16(std::span<std::uint8_t> out, std::uint16_t value) {
    out[0] = static_cast<std::uint8_t>(value >> 8);
    out[1] = static_cast<std::uint8_t>(value);
}
void put_u24(std::span<std::uint8_t> out, std::uint32_t value) {
    out[0] = static_cast<std::uint8_t>(value >> 16);
    out[1] = static_cast<std::uint8_t>(value >> 8);
    out[2] = static_cast<std::uint8_t>(value);
}
std::uint16_t get_u16(std::span<const std::uint8_t> in) {
    return static_cast<std::uint16_t>(in[0] << 8 | in[1]);
}
std::uint32_t get_u24(std::span<const std::uint8_t> in) {
    return std::uint32_t{in[0]} << 16 | std::uint32_t{in[1]} << 8 | in[2];
}

std::string cchhr_text(const Cchhr& where) {
    return "cyl " + std::to_string(where.cylinder) + " head " + std::to_string(where.head) +
           " rec " + std::to_string(where.record);
}

std::optional<std::string> date_problem(const DasdDate& date) {
    if (date.empty()) {
        return std::nullopt;
    }
    const bool leap = (date.year % 4 == 0 && date.year % 100 != 0) || date.year % 400 == 0;
    if (date.day < 1 || date.day > (leap ? 366 : 365)) {
        return "day " + std::to_string(date.day) + " of " + std::to_string(date.year) +
               " is not a day of the year (1-" + (leap ? "366" : "365") + ")";
    }
    return std::nullopt;
}

DasdDate date_after(const DasdDate& start, std::uint64_t days) {
    DasdDate date = start;
    auto year_days = [](int year) {
        const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
        return leap ? 366 : 365;
    };
    std::uint64_t left = days;
    while (left > 0) {
        const auto rest = static_cast<std::uint64_t>(year_days(date.year) - date.day);
        if (left <= rest) {
            date.day += static_cast<int>(left);
            break;
        }
        left -= rest + 1;
        ++date.year;
        date.day = 1;
    }
    return date;
}

Extent Extent::of_tracks(std::uint8_t type, std::uint8_t sequence, std::uint32_t first,
                         std::uint32_t count) {
    const std::uint32_t last = first + count - 1;
    return Extent{type,
                  sequence,
                  static_cast<std::uint16_t>(first / heads_2314),
                  static_cast<std::uint16_t>(first % heads_2314),
                  static_cast<std::uint16_t>(last / heads_2314),
                  static_cast<std::uint16_t>(last % heads_2314)};
}

bool DscbRecord::all_zero() const {
    return std::all_of(key.begin(), key.end(), [](std::uint8_t b) { return b == 0; }) &&
           std::all_of(data.begin(), data.end(), [](std::uint8_t b) { return b == 0; });
}

std::string dsorg_text(std::uint16_t dsorg) {
    const std::uint16_t org = dsorg & static_cast<std::uint16_t>(~dsorg_unmovable);
    std::string text = org == dsorg_ps   ? "PS"
                       : org == dsorg_po ? "PO"
                       : org == dsorg_da ? "DA"
                       : org == dsorg_is ? "IS"
                                         : "??";
    return (dsorg & dsorg_unmovable) != 0 ? text + "U" : text;
}

std::string recfm_text(std::uint8_t recfm) {
    std::string text;
    switch (recfm & recfm_format_mask) {
    case recfm_f:
        text = "F";
        break;
    case recfm_v:
        text = "V";
        break;
    case recfm_u:
        text = "U";
        break;
    default:
        text = "?";
        break;
    }
    if ((recfm & recfm_blocked) != 0) {
        text += "B";
    }
    if ((recfm & recfm_spanned) != 0) {
        text += "S";
    }
    if ((recfm & recfm_track_overflow) != 0) {
        text += "T";
    }
    if ((recfm & recfm_ansi) != 0) {
        text += "A";
    }
    if ((recfm & recfm_machine) != 0) {
        text += "M";
    }
    return text;
}

std::optional<std::uint8_t> parse_recfm(std::string_view text) {
    std::uint8_t control = 0;
    if (!text.empty() && (text.back() == 'A' || text.back() == 'M')) {
        control = text.back() == 'A' ? recfm_ansi : recfm_machine;
        text.remove_suffix(1);
    }
    if (text == "F") {
        return recfm_f | control;
    }
    if (text == "FB") {
        return recfm_f | recfm_blocked | control;
    }
    if (text == "V") {
        return recfm_v | control;
    }
    if (text == "VB") {
        return recfm_v | recfm_blocked | control;
    }
    if (text == "U") {
        return recfm_u | control;
    }
    return std::nullopt;
}

Bytes ebcdic_field(std::string_view text, std::size_t width) {
    Bytes field(width, 0x40);
    for (std::size_t i = 0; i < text.size() && i < width; ++i) {
        field[i] = emu::ascii_to_ebcdic(text[i]);
    }
    return field;
}

std::string text_field(std::span<const std::uint8_t> field) {
    std::string text = emu::ebcdic_to_latin1(field);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) {
        text.pop_back();
    }
    return text;
}

Bytes dsname_key(std::string_view dsname) {
    return ebcdic_field(dsname, dscb_key_bytes);
}

DscbRecord Format1Dscb::encode() const {
    Full full{};
    put_text(full, 0, 44, dsname);
    full[44] = static_cast<std::uint8_t>(DscbFormat::f1);
    put_text(full, 45, 6, volser);
    put_u16(at(full, 51, 2), volume_sequence);
    put_date(at(full, 53, 3), created);
    put_date(at(full, 56, 3), expires);
    full[59] = extent_count;
    full[60] = dir_bytes_used;
    put_text(full, 62, 13, system_code);
    put_u16(at(full, 82, 2), dsorg);
    full[84] = recfm;
    full[85] = optcd;
    put_u16(at(full, 86, 2), blksize);
    put_u16(at(full, 88, 2), lrecl);
    full[90] = keylen;
    put_u16(at(full, 91, 2), rkp);
    full[93] = dsind;
    full[94] = secondary_units;
    put_u24(at(full, 95, 3), secondary_quantity);
    put_u16(at(full, 98, 2), last_used.track);
    full[100] = last_used.record;
    put_u16(at(full, 101, 2), track_balance);
    for (std::size_t i = 0; i < extents.size(); ++i) {
        put_extent(at(full, 105 + 10 * i, 10), extents[i]);
    }
    put_cchhr(at(full, 135, 5), next);
    return split(full);
}

Format1Dscb Format1Dscb::decode(const DscbRecord& record) {
    const Full full = join(record);
    Format1Dscb f1;
    f1.dsname = text_field(at(full, 0, 44));
    f1.volser = text_field(at(full, 45, 6));
    f1.volume_sequence = get_u16(at(full, 51, 2));
    f1.created = get_date(at(full, 53, 3));
    f1.expires = get_date(at(full, 56, 3));
    f1.extent_count = full[59];
    f1.dir_bytes_used = full[60];
    f1.system_code = text_field(at(full, 62, 13));
    f1.dsorg = get_u16(at(full, 82, 2));
    f1.recfm = full[84];
    f1.optcd = full[85];
    f1.blksize = get_u16(at(full, 86, 2));
    f1.lrecl = get_u16(at(full, 88, 2));
    f1.keylen = full[90];
    f1.rkp = get_u16(at(full, 91, 2));
    f1.dsind = full[93];
    f1.secondary_units = full[94];
    f1.secondary_quantity = get_u24(at(full, 95, 3));
    f1.last_used = Ttr{get_u16(at(full, 98, 2)), full[100]};
    f1.track_balance = get_u16(at(full, 101, 2));
    for (std::size_t i = 0; i < f1.extents.size(); ++i) {
        f1.extents[i] = get_extent(at(full, 105 + 10 * i, 10));
    }
    f1.next = get_cchhr(at(full, 135, 5));
    return f1;
}

DscbRecord Format3Dscb::encode() const {
    Full full{};
    std::fill_n(full.begin(), 4, std::uint8_t{0x03});
    for (std::size_t i = 0; i < 4; ++i) {
        put_extent(at(full, 4 + 10 * i, 10), extents[i]);
    }
    full[44] = static_cast<std::uint8_t>(DscbFormat::f3);
    for (std::size_t i = 4; i < extents.size(); ++i) {
        put_extent(at(full, 45 + 10 * (i - 4), 10), extents[i]);
    }
    put_cchhr(at(full, 135, 5), next);
    return split(full);
}

Format3Dscb Format3Dscb::decode(const DscbRecord& record) {
    const Full full = join(record);
    Format3Dscb f3;
    for (std::size_t i = 0; i < 4; ++i) {
        f3.extents[i] = get_extent(at(full, 4 + 10 * i, 10));
    }
    for (std::size_t i = 4; i < f3.extents.size(); ++i) {
        f3.extents[i] = get_extent(at(full, 45 + 10 * (i - 4), 10));
    }
    f3.next = get_cchhr(at(full, 135, 5));
    return f3;
}

Format4Dscb Format4Dscb::for_2314(const Extent& vtoc, std::uint16_t alternate_tracks) {
    Format4Dscb f4;
    f4.alternate_cylinder = 200;
    f4.alternate_head = 0;
    f4.alternate_tracks = alternate_tracks;
    f4.device_cylinders = 200;
    f4.device_heads = 20;
    f4.track_length = 7294;
    f4.keyed_overhead = 146;
    f4.last_keyed_overhead = 45;
    f4.keyless_difference = 45;
    f4.device_flags = 0x01;
    f4.tolerance = 534;
    f4.dscbs_per_track = 25;
    f4.dir_blocks_per_track = 17;
    f4.vtoc_extent = vtoc;
    return f4;
}

DscbRecord Format4Dscb::encode() const {
    Full full{};
    std::fill_n(full.begin(), 44, std::uint8_t{0x04});
    full[44] = static_cast<std::uint8_t>(DscbFormat::f4);
    put_cchhr(at(full, 45, 5), last_format1);
    put_u16(at(full, 50, 2), format0_count);
    put_u16(at(full, 52, 2), alternate_cylinder);
    put_u16(at(full, 54, 2), alternate_head);
    put_u16(at(full, 56, 2), alternate_tracks);
    full[58] = vtoc_indicators;
    full[59] = vtoc_extents;
    put_u16(at(full, 62, 2), device_cylinders);
    put_u16(at(full, 64, 2), device_heads);
    put_u16(at(full, 66, 2), track_length);
    full[68] = keyed_overhead;
    full[69] = last_keyed_overhead;
    full[70] = keyless_difference;
    full[71] = device_flags;
    put_u16(at(full, 72, 2), tolerance);
    full[74] = dscbs_per_track;
    full[75] = dir_blocks_per_track;
    put_extent(at(full, 105, 10), vtoc_extent);
    return split(full);
}

Format4Dscb Format4Dscb::decode(const DscbRecord& record) {
    const Full full = join(record);
    Format4Dscb f4;
    f4.last_format1 = get_cchhr(at(full, 45, 5));
    f4.format0_count = get_u16(at(full, 50, 2));
    f4.alternate_cylinder = get_u16(at(full, 52, 2));
    f4.alternate_head = get_u16(at(full, 54, 2));
    f4.alternate_tracks = get_u16(at(full, 56, 2));
    f4.vtoc_indicators = full[58];
    f4.vtoc_extents = full[59];
    f4.device_cylinders = get_u16(at(full, 62, 2));
    f4.device_heads = get_u16(at(full, 64, 2));
    f4.track_length = get_u16(at(full, 66, 2));
    f4.keyed_overhead = full[68];
    f4.last_keyed_overhead = full[69];
    f4.keyless_difference = full[70];
    f4.device_flags = full[71];
    f4.tolerance = get_u16(at(full, 72, 2));
    f4.dscbs_per_track = full[74];
    f4.dir_blocks_per_track = full[75];
    f4.vtoc_extent = get_extent(at(full, 105, 10));
    return f4;
}

DscbRecord Format5Dscb::encode() const {
    Full full{};
    std::fill_n(full.begin(), 4, std::uint8_t{0x05});
    for (std::size_t i = 0; i < 8; ++i) {
        put_free(at(full, 4 + 5 * i, 5), extents[i]);
    }
    full[44] = static_cast<std::uint8_t>(DscbFormat::f5);
    for (std::size_t i = 8; i < extents.size(); ++i) {
        put_free(at(full, 45 + 5 * (i - 8), 5), extents[i]);
    }
    put_cchhr(at(full, 135, 5), next);
    return split(full);
}

Format5Dscb Format5Dscb::decode(const DscbRecord& record) {
    const Full full = join(record);
    Format5Dscb f5;
    for (std::size_t i = 0; i < 8; ++i) {
        f5.extents[i] = get_free(at(full, 4 + 5 * i, 5));
    }
    for (std::size_t i = 8; i < f5.extents.size(); ++i) {
        f5.extents[i] = get_free(at(full, 45 + 5 * (i - 8), 5));
    }
    f5.next = get_cchhr(at(full, 135, 5));
    return f5;
}

Bytes Vol1Label::encode() const {
    Bytes label(vol1_bytes, 0x40);
    const Bytes id = ebcdic_field("VOL1", 4);
    std::copy(id.begin(), id.end(), label.begin());
    const Bytes serial = ebcdic_field(volser, 6);
    std::copy(serial.begin(), serial.end(), label.begin() + 4);
    label[10] = security;
    put_cchhr(std::span<std::uint8_t>(label).subspan(11, 5), vtoc);
    const Bytes who = ebcdic_field(owner, 14);
    std::copy(who.begin(), who.end(), label.begin() + 37);
    return label;
}

Vol1Label Vol1Label::decode(std::span<const std::uint8_t> data) {
    if (data.size() < vol1_bytes) {
        throw emu::InputError("VOL1 label is " + std::to_string(data.size()) + " bytes, not 80");
    }
    if (text_field(data.subspan(0, 4)) != "VOL1") {
        throw emu::InputError("volume label does not begin with 'VOL1'");
    }
    Vol1Label label;
    label.volser = text_field(data.subspan(4, 6));
    label.security = data[10];
    label.vtoc = get_cchhr(data.subspan(11, 5));
    label.owner = text_field(data.subspan(37, 14));
    return label;
}

std::optional<std::string> dataset_name_problem(std::string_view name) {
    if (name.empty()) {
        return std::string("dataset name is empty");
    }
    if (name.size() > 44) {
        return "dataset name '" + std::string(name) + "' is longer than 44 characters";
    }
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = name.find('.', start);
        const std::string_view qualifier = name.substr(
            start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
        if (auto problem = simple_name_problem(qualifier, true, "qualifier")) {
            return "dataset name '" + std::string(name) + "': " + *problem;
        }
        if (dot == std::string_view::npos) {
            return std::nullopt;
        }
        start = dot + 1;
    }
}

std::optional<std::string> member_name_problem(std::string_view name) {
    return simple_name_problem(name, false, "member name");
}

std::optional<std::string> volser_problem(std::string_view volser) {
    if (volser.empty() || volser.size() > 6) {
        return "volume serial '" + std::string(volser) + "' must be 1-6 characters";
    }
    for (const char c : volser) {
        if (!is_letter(c) && !is_digit(c) && !is_national(c)) {
            return "volume serial '" + std::string(volser) + "' has the character '" +
                   std::string(1, c) + "' (letters, digits, $ # @ only, upper case)";
        }
    }
    return std::nullopt;
}

} // namespace emu::dasd
