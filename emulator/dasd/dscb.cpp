// The VOL1 label and the Format-1/3/4/5 DSCBs, byte for byte; see dscb.h (IBM GC28-6628 via
// Hercules dasdblks.h; docs/volumes-2314.md, "Volume layout").
#include "emulator/dasd/dscb.h"

#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>

namespace emu::dasd {

namespace {

using Full = std::array<std::uint8_t, dscb_key_bytes + dscb_data_bytes>;

// One description of a label's fields serves both directions, as serialize(StateArchive&)
// does for snapshots: encoding, each call puts the value at its offset; decoding, it reads the
// value from there. Constants (format identifiers, key fill) are put and not read back.
class FieldCodec {
public:
    explicit FieldCodec(std::span<std::uint8_t> out) : m_out(out), m_in(out) {}
    explicit FieldCodec(std::span<const std::uint8_t> in) : m_in(in) {}

    void constant(std::size_t offset, std::size_t count, std::uint8_t byte) {
        if (encoding()) {
            std::fill_n(m_out.begin() + static_cast<std::ptrdiff_t>(offset), count, byte);
        }
    }
    void field(std::size_t offset, std::uint8_t& value) {
        if (encoding()) {
            m_out[offset] = value;
        } else {
            value = m_in[offset];
        }
    }
    void field(std::size_t offset, std::uint16_t& value) {
        if (encoding()) {
            put_u16(m_out.subspan(offset, 2), value);
        } else {
            value = get_u16(m_in.subspan(offset, 2));
        }
    }
    void u24(std::size_t offset, std::uint32_t& value) {
        if (encoding()) {
            put_u24(m_out.subspan(offset, 3), value);
        } else {
            value = get_u24(m_in.subspan(offset, 3));
        }
    }
    // Blank-padded EBCDIC, trailing blanks trimmed when read.
    void text(std::size_t offset, std::size_t width, std::string& value) {
        if (encoding()) {
            const Bytes field = ebcdic_field(value, width);
            std::copy(field.begin(), field.end(),
                      m_out.begin() + static_cast<std::ptrdiff_t>(offset));
        } else {
            value = text_field(m_in.subspan(offset, width));
        }
    }
    void field(std::size_t offset, Cchhr& where) {
        field(offset, where.cylinder);
        field(offset + 2, where.head);
        field(offset + 4, where.record);
    }
    void field(std::size_t offset, Ttr& where) {
        field(offset, where.track);
        field(offset + 2, where.record);
    }
    // Year - 1900 and the day of the year; all zero is no date.
    void field(std::size_t offset, DasdDate& date) {
        std::uint8_t year = date.empty() ? 0 : static_cast<std::uint8_t>(date.year - 1900);
        auto day = static_cast<std::uint16_t>(date.day);
        field(offset, year);
        field(offset + 1, day);
        if (!encoding()) {
            date = year == 0 && day == 0 ? DasdDate{} : DasdDate{1900 + year, day};
        }
    }
    void field(std::size_t offset, Extent& extent) {
        field(offset, extent.type);
        field(offset + 1, extent.sequence);
        field(offset + 2, extent.begin_cylinder);
        field(offset + 4, extent.begin_head);
        field(offset + 6, extent.end_cylinder);
        field(offset + 8, extent.end_head);
    }
    void field(std::size_t offset, FreeExtent& extent) {
        field(offset, extent.relative_track);
        field(offset + 2, extent.cylinders);
        field(offset + 4, extent.tracks);
    }

private:
    bool encoding() const { return !m_out.empty(); }

    std::span<std::uint8_t> m_out;
    std::span<const std::uint8_t> m_in;
};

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

// Each DSCB's fields at their absolute offsets (key 0-43, data 44-139).
void describe(FieldCodec& c, Format1Dscb& f1) {
    c.text(0, 44, f1.dsname);
    c.constant(44, 1, static_cast<std::uint8_t>(DscbFormat::f1));
    c.text(45, 6, f1.volser);
    c.field(51, f1.volume_sequence);
    c.field(53, f1.created);
    c.field(56, f1.expires);
    c.field(59, f1.extent_count);
    c.field(60, f1.dir_bytes_used);
    c.text(62, 13, f1.system_code);
    c.field(82, f1.dsorg);
    c.field(84, f1.recfm);
    c.field(85, f1.optcd);
    c.field(86, f1.blksize);
    c.field(88, f1.lrecl);
    c.field(90, f1.keylen);
    c.field(91, f1.rkp);
    c.field(93, f1.dsind);
    c.field(94, f1.secondary_units);
    c.u24(95, f1.secondary_quantity);
    c.field(98, f1.last_used);
    c.field(101, f1.track_balance);
    for (std::size_t i = 0; i < f1.extents.size(); ++i) {
        c.field(105 + 10 * i, f1.extents[i]);
    }
    c.field(135, f1.next);
}

void describe(FieldCodec& c, Format3Dscb& f3) {
    c.constant(0, 4, 0x03);
    for (std::size_t i = 0; i < 4; ++i) {
        c.field(4 + 10 * i, f3.extents[i]);
    }
    c.constant(44, 1, static_cast<std::uint8_t>(DscbFormat::f3));
    for (std::size_t i = 4; i < f3.extents.size(); ++i) {
        c.field(45 + 10 * (i - 4), f3.extents[i]);
    }
    c.field(135, f3.next);
}

void describe(FieldCodec& c, Format4Dscb& f4) {
    c.constant(0, 44, 0x04);
    c.constant(44, 1, static_cast<std::uint8_t>(DscbFormat::f4));
    c.field(45, f4.last_format1);
    c.field(50, f4.format0_count);
    c.field(52, f4.alternate_cylinder);
    c.field(54, f4.alternate_head);
    c.field(56, f4.alternate_tracks);
    c.field(58, f4.vtoc_indicators);
    c.field(59, f4.vtoc_extents);
    c.field(62, f4.device_cylinders);
    c.field(64, f4.device_heads);
    c.field(66, f4.track_length);
    c.field(68, f4.keyed_overhead);
    c.field(69, f4.last_keyed_overhead);
    c.field(70, f4.keyless_difference);
    c.field(71, f4.device_flags);
    c.field(72, f4.tolerance);
    c.field(74, f4.dscbs_per_track);
    c.field(75, f4.dir_blocks_per_track);
    c.field(105, f4.vtoc_extent);
}

void describe(FieldCodec& c, Format5Dscb& f5) {
    c.constant(0, 4, 0x05);
    for (std::size_t i = 0; i < 8; ++i) {
        c.field(4 + 5 * i, f5.extents[i]);
    }
    c.constant(44, 1, static_cast<std::uint8_t>(DscbFormat::f5));
    for (std::size_t i = 8; i < f5.extents.size(); ++i) {
        c.field(45 + 5 * (i - 8), f5.extents[i]);
    }
    c.field(135, f5.next);
}

// The VOL1 label's 80 bytes ('VOL1' itself is checked by decode before the fields are read).
void describe(FieldCodec& c, Vol1Label& label) {
    std::string id = "VOL1";
    c.text(0, 4, id);
    c.text(4, 6, label.volser);
    c.field(10, label.security);
    c.field(11, label.vtoc);
    c.text(37, 14, label.owner);
}

// Both directions of a DSCB through its one description.
template <typename Dscb> DscbRecord encode_dscb(Dscb dscb) {
    Full full{};
    FieldCodec codec{std::span<std::uint8_t>(full)};
    describe(codec, dscb);
    return split(full);
}
template <typename Dscb> Dscb decode_dscb(const DscbRecord& record) {
    const Full full = join(record);
    FieldCodec codec{std::span<const std::uint8_t>(full)};
    Dscb dscb;
    describe(codec, dscb);
    return dscb;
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
    return encode_dscb(*this);
}

Format1Dscb Format1Dscb::decode(const DscbRecord& record) {
    return decode_dscb<Format1Dscb>(record);
}

DscbRecord Format3Dscb::encode() const {
    return encode_dscb(*this);
}

Format3Dscb Format3Dscb::decode(const DscbRecord& record) {
    return decode_dscb<Format3Dscb>(record);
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
    return encode_dscb(*this);
}

Format4Dscb Format4Dscb::decode(const DscbRecord& record) {
    return decode_dscb<Format4Dscb>(record);
}

DscbRecord Format5Dscb::encode() const {
    return encode_dscb(*this);
}

Format5Dscb Format5Dscb::decode(const DscbRecord& record) {
    return decode_dscb<Format5Dscb>(record);
}

Bytes Vol1Label::encode() const {
    Bytes label(vol1_bytes, 0x40);
    Vol1Label fields = *this;
    FieldCodec codec{std::span<std::uint8_t>(label)};
    describe(codec, fields);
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
    FieldCodec codec{data.first(vol1_bytes)};
    describe(codec, label);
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
