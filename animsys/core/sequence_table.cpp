// The sequence table: thesis chapter 3 section C (l. 2870-3338, the sequence types; l. 3297-3303,
// "a code word which will cause the appropriate interpretation ... of each column's contents")
// and docs/layouts.md section 5 (the 20-byte rows, the codes, P and the slot forms). An entry is
// checked against its code's slot forms both when it is encoded and when rows are decoded, so a
// row in core is always one the thesis's programs could interpret.
#include "animsys/core/sequence_table.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace anim {

namespace {

constexpr std::uint8_t continuation_mark = 0xFF;

// How a slot is read (layouts.md section 5, "Slot forms").
enum class Form { name, name_opt, pic_a, pic_b, frames, hinge, hinge_opt, blank };

enum class PRange { interpolation, j, count, ssrp_bits, zero };

struct CodeSpec {
    SequenceCode code;
    std::string_view mnemonic;
    int rows; // 0: a concatenation, 1 or 2 by its count
    PRange p;
    std::array<Form, 8> forms;
};

using F = Form;
// clang-format off
constexpr std::array<CodeSpec, 15> specs{{
    {SequenceCode::SA, "SA", 1, PRange::interpolation, {F::name, F::blank}},
    {SequenceCode::SL, "SL", 2, PRange::j, {F::pic_a, F::pic_b, F::pic_a, F::pic_b, F::blank}},
    {SequenceCode::SM, "SM", 1, PRange::zero, {F::pic_a, F::pic_b}},
    {SequenceCode::SPSS, "SPSS", 1, PRange::interpolation, {F::name, F::name_opt}},
    {SequenceCode::SPST, "SPST", 1, PRange::interpolation, {F::name, F::name}},
    {SequenceCode::SPSB, "SPSB", 2, PRange::interpolation,
     {F::name, F::name, F::name, F::blank, F::blank}},
    {SequenceCode::SSS, "SSS", 1, PRange::interpolation, {F::name, F::frames}},
    {SequenceCode::CSN, "CSN", 0, PRange::count, {}},
    {SequenceCode::CSC, "CSC", 0, PRange::count, {}},
    {SequenceCode::CSV, "CSV", 0, PRange::count, {}},
    {SequenceCode::SSDP, "SSDP", 2, PRange::zero, {F::name, F::name, F::frames, F::blank, F::blank}},
    {SequenceCode::SSAP, "SSAP", 3, PRange::zero,
     {F::name, F::name, F::pic_a, F::pic_b, F::frames, F::hinge, F::blank, F::blank}},
    {SequenceCode::SSRP, "SSRP", 3, PRange::ssrp_bits,
     {F::name, F::name, F::pic_a, F::pic_b, F::frames, F::name_opt, F::hinge_opt, F::blank}},
    {SequenceCode::SSRS, "SSRS", 3, PRange::zero,
     {F::name, F::name, F::name, F::name_opt, F::frames, F::hinge, F::blank, F::blank}},
    {SequenceCode::SSAS, "SSAS", 3, PRange::zero,
     {F::name, F::name, F::name, F::name, F::frames, F::hinge, F::blank, F::blank}},
}};
// clang-format on

const CodeSpec* spec_of(std::uint8_t code) {
    if (code < 1 || code > specs.size()) {
        return nullptr;
    }
    return &specs[code - 1U];
}

int slots_for_rows(int rows) {
    return rows == 1 ? 2 : rows == 2 ? 5 : 8;
}

// Slot s (1 first) lies in entry row 1 (S1, S2), 2 (S3-S5) or 3 (S6-S8), at this offset.
int row_of_slot(int slot) {
    return slot <= 2 ? 1 : slot <= 5 ? 2 : 3;
}
int offset_of_slot(int slot) {
    return slot <= 2 ? 8 + 6 * (slot - 1) : 2 + 6 * ((slot - 3) % 3);
}

std::array<Form, 8> forms_of(const CodeSpec& spec, int p) {
    if (spec.rows != 0) {
        return spec.forms;
    }
    std::array<Form, 8> forms{};
    forms.fill(Form::blank);
    for (int i = 0; i < p && i < 8; ++i) {
        forms[static_cast<std::size_t>(i)] = Form::name;
    }
    return forms;
}

std::uint8_t p_byte(int p) {
    return static_cast<std::uint8_t>(p & 0xFF);
}

int p_value(const CodeSpec& spec, std::uint8_t byte) {
    return spec.p == PRange::interpolation ? static_cast<std::int8_t>(byte) : int{byte};
}

std::string p_problem(const CodeSpec& spec, int p) {
    switch (spec.p) {
    case PRange::interpolation:
        return p < -128 || p > 127 ? "an interpolation factor is -128 to 127" : "";
    case PRange::j:
        return p < 0 || p > 255 ? "j is 0 to 255" : "";
    case PRange::count:
        return p < 2 || p > 5 ? "a concatenation has 2 to 5 names" : "";
    case PRange::ssrp_bits:
        return p < 0 || p > 3 ? "SSRP's option bits are X'01' and X'02'" : "";
    case PRange::zero:
        return p != 0 ? "P is 0 for this code" : "";
    }
    return "";
}

struct Where {
    std::string prefix; // "" or "sequence table SEQTAB: "
    int first_row = 1;  // the table row of the entry's primary row
};

[[noreturn]] void refuse(const Where& where, std::string_view name, int entry_row,
                         const std::string& field, const std::string& problem) {
    throw emu::InputError(where.prefix + "sequence " + std::string(name) + ": row " +
                          std::to_string(where.first_row + entry_row - 1) + ", " + field + ": " +
                          problem);
}

// Every slot against its form; the entry's name, code and P are already known good.
void check_slots(const SequenceEntry& e, const CodeSpec& spec, const Where& where) {
    const std::array<Form, 8> forms = forms_of(spec, e.p);
    const int count = static_cast<int>(e.slots.size());
    for (int s = 1; s <= count; ++s) {
        const C6& slot = e.slots[static_cast<std::size_t>(s - 1)];
        const std::string field = "S" + std::to_string(s);
        const int row = row_of_slot(s);
        switch (forms[static_cast<std::size_t>(s - 1)]) {
        case Form::name:
            if (!is_c6_name(slot, false)) {
                refuse(where, e.name, row, field, c6_display(slot) + " is not a name");
            }
            break;
        case Form::name_opt:
        case Form::pic_a:
            if (!is_c6_name(slot, true)) {
                refuse(where, e.name, row, field, c6_display(slot) + " is not a name or blank");
            }
            break;
        case Form::pic_b:
            if (!is_c6_name(slot, true)) {
                refuse(where, e.name, row, field, c6_display(slot) + " is not a name or blank");
            }
            if (is_blank_c6(slot) && is_blank_c6(e.slots[static_cast<std::size_t>(s - 2)])) {
                refuse(where, e.name, row, "S" + std::to_string(s - 1) + "-" + field,
                       "a picture needs a name");
            }
            break;
        case Form::frames:
            for (std::size_t k = 0; k < 3; ++k) {
                if (get_u16(slot, 2 * k) > 32'767) {
                    refuse(where, e.name, row,
                           field + (k == 0   ? " n0"
                                    : k == 1 ? " nf"
                                             : " NC"),
                           "a frame number is 0 to 32767");
                }
            }
            break;
        case Form::hinge:
        case Form::hinge_opt: {
            const int hinge = get_u16(slot, 0);
            const bool zero_ok = forms[static_cast<std::size_t>(s - 1)] == Form::hinge_opt;
            if (hinge > 32'767 || (hinge < 2 && !(zero_ok && hinge == 0))) {
                refuse(where, e.name, row, field + " HINGE",
                       std::to_string(hinge) + " is not a hinge row (2 or more" +
                           (zero_ok ? ", or 0)" : ")"));
            }
            if (get_u32(slot, 2) != 0) {
                refuse(where, e.name, row, field + " HINGE", "bytes 3-6 are not zero");
            }
            break;
        }
        case Form::blank:
            if (!is_blank_c6(slot)) {
                refuse(where, e.name, row, field, "not blank");
            }
            break;
        }
    }
}

// The entry's name, code, P and slot count, then its slots.
const CodeSpec& check_entry(const SequenceEntry& e, const Where& where) {
    const CodeSpec* spec = spec_of(static_cast<std::uint8_t>(e.code));
    if (spec == nullptr) {
        refuse(where, e.name, 1, "CODE",
               "X'" + std::to_string(static_cast<int>(e.code)) + "' is not a sequence code");
    }
    if (e.name.empty()) {
        refuse(where, e.name, 1, "NAME", "a sequence needs a name");
    }
    try {
        (void)c6_name(e.name);
    } catch (const ArrayError& error) {
        refuse(where, e.name, 1, "NAME", error.what());
    }
    const std::string p_bad = p_problem(*spec, e.p);
    if (!p_bad.empty()) {
        refuse(where, e.name, 1, "P", std::to_string(e.p) + ": " + p_bad);
    }
    const int rows = sequence_rows(e.code, e.p);
    if (static_cast<int>(e.slots.size()) != slots_for_rows(rows)) {
        refuse(where, e.name, 1, "slots",
               std::to_string(e.slots.size()) + " slots where " + std::string(spec->mnemonic) +
                   " has " + std::to_string(slots_for_rows(rows)));
    }
    check_slots(e, *spec, where);
    return *spec;
}

SequenceEntry decode_at(std::span<const std::uint8_t> rows, const Where& where) {
    if (rows.empty() || rows.size() % sequence_row_bytes != 0) {
        throw emu::InputError(where.prefix + "sequence rows: " + std::to_string(rows.size()) +
                              " bytes is not a whole number of 20-byte rows");
    }
    const auto primary = rows.first(sequence_row_bytes);
    SequenceEntry e;
    const C6 name = get_c6(primary, 0);
    e.name = c6_display(name);
    if (primary[0] == continuation_mark) {
        refuse(where, e.name, 1, "NAME", "a continuation row where a primary row belongs");
    }
    if (!is_c6_name(name, false)) {
        refuse(where, e.name, 1, "NAME", c6_display(name) + " is not a name");
    }
    const CodeSpec* spec = spec_of(primary[6]);
    if (spec == nullptr) {
        refuse(where, e.name, 1, "CODE",
               emu::hex_constant(primary[6], 2) + " is not a sequence code");
    }
    e.code = spec->code;
    e.p = p_value(*spec, primary[7]);
    const std::string p_bad = p_problem(*spec, e.p);
    if (!p_bad.empty()) {
        refuse(where, e.name, 1, "P", std::to_string(e.p) + ": " + p_bad);
    }
    const int want = sequence_rows(e.code, e.p);
    const int have = static_cast<int>(rows.size() / sequence_row_bytes);
    if (have != want) {
        refuse(where, e.name, 1, "CODE",
               std::string(spec->mnemonic) + " takes " + std::to_string(want) + " row(s), not " +
                   std::to_string(have));
    }
    for (int r = 2; r <= have; ++r) {
        const auto row =
            rows.subspan(static_cast<std::size_t>(r - 1) * sequence_row_bytes, sequence_row_bytes);
        if (row[0] != continuation_mark) {
            refuse(where, e.name, r, "byte 1", "not X'FF', the continuation mark");
        }
        if (row[1] != r - 1) {
            refuse(where, e.name, r, "ORD",
                   std::to_string(row[1]) + " where " + std::to_string(r - 1) + " is required");
        }
    }
    for (int s = 1; s <= slots_for_rows(want); ++s) {
        const auto row = rows.subspan(
            static_cast<std::size_t>(row_of_slot(s) - 1) * sequence_row_bytes, sequence_row_bytes);
        e.slots.push_back(get_c6(row, static_cast<std::size_t>(offset_of_slot(s))));
    }
    check_slots(e, *spec, where);
    return e;
}

void ensure_slot(SequenceEntry& e, int last) {
    if (last < 1 || last > 8) {
        throw ArrayError("sequence " + e.name + ": there is no slot S" + std::to_string(last));
    }
    while (static_cast<int>(e.slots.size()) < last) {
        e.slots.push_back(blank_c6());
    }
}

const C6& slot_ref(const SequenceEntry& e, int slot) {
    if (slot < 1 || slot > static_cast<int>(e.slots.size())) {
        throw ArrayError("sequence " + e.name + " has no slot S" + std::to_string(slot));
    }
    return e.slots[static_cast<std::size_t>(slot - 1)];
}

// A new entry with its code's blank slots.
SequenceEntry blank_entry(std::string_view name, SequenceCode code, int p) {
    SequenceEntry e{.name = std::string(name), .code = code, .p = p, .slots = {}};
    ensure_slot(e, slots_for_rows(sequence_rows(code, p)));
    return e;
}

} // namespace

std::string_view sequence_mnemonic(SequenceCode code) {
    const CodeSpec* spec = spec_of(static_cast<std::uint8_t>(code));
    return spec == nullptr ? "?" : spec->mnemonic;
}

std::optional<SequenceCode> sequence_code_of(std::string_view mnemonic) {
    for (const CodeSpec& spec : specs) {
        if (spec.mnemonic == mnemonic) {
            return spec.code;
        }
    }
    return std::nullopt;
}

int sequence_rows(SequenceCode code, int p) {
    const CodeSpec* spec = spec_of(static_cast<std::uint8_t>(code));
    if (spec == nullptr) {
        return 1;
    }
    if (spec->rows == 0) {
        return p <= 2 ? 1 : 2;
    }
    return spec->rows;
}

void SequenceEntry::set_name(int slot, std::string_view text) {
    ensure_slot(*this, slot);
    slots[static_cast<std::size_t>(slot - 1)] = text.empty() ? blank_c6() : c6_name(text);
}

void SequenceEntry::set_pic(int slot, const PicName& pic) {
    ensure_slot(*this, slot + 1);
    set_name(slot, pic.a);
    set_name(slot + 1, pic.b);
}

void SequenceEntry::set_frames(int slot, const SequenceRange& frames) {
    ensure_slot(*this, slot);
    C6& s = slots[static_cast<std::size_t>(slot - 1)];
    put_u16(s, 0, frames.n0);
    put_u16(s, 2, frames.nf);
    put_u16(s, 4, frames.nc);
}

void SequenceEntry::set_hinge(int slot, std::uint16_t row) {
    ensure_slot(*this, slot);
    C6& s = slots[static_cast<std::size_t>(slot - 1)];
    s.fill(0);
    put_u16(s, 0, row);
}

std::string SequenceEntry::name_at(int slot) const {
    return c6_text(slot_ref(*this, slot));
}

PicName SequenceEntry::pic_at(int slot) const {
    return {name_at(slot), name_at(slot + 1)};
}

SequenceRange SequenceEntry::frames_at(int slot) const {
    const C6& s = slot_ref(*this, slot);
    return {get_u16(s, 0), get_u16(s, 2), get_u16(s, 4)};
}

std::uint16_t SequenceEntry::hinge_at(int slot) const {
    return get_u16(slot_ref(*this, slot), 0);
}

SequenceEntry SequenceEntry::sa(std::string_view name, std::string_view frame_set,
                                int interpolation) {
    SequenceEntry e = blank_entry(name, SequenceCode::SA, interpolation);
    e.set_name(1, frame_set);
    return e;
}

SequenceEntry SequenceEntry::sl(std::string_view name, const PicName& x, const PicName& y, int j) {
    SequenceEntry e = blank_entry(name, SequenceCode::SL, j);
    e.set_pic(1, x);
    e.set_pic(3, y);
    return e;
}

SequenceEntry SequenceEntry::sm(std::string_view name, const PicName& picture) {
    SequenceEntry e = blank_entry(name, SequenceCode::SM, 0);
    e.set_pic(1, picture);
    return e;
}

SequenceEntry SequenceEntry::spss(std::string_view name, std::string_view frame_set,
                                  std::string_view spic, int interpolation) {
    SequenceEntry e = blank_entry(name, SequenceCode::SPSS, interpolation);
    e.set_name(1, frame_set);
    e.set_name(2, spic);
    return e;
}

SequenceEntry SequenceEntry::spst(std::string_view name, std::string_view spic,
                                  std::string_view angle_table, int interpolation) {
    SequenceEntry e = blank_entry(name, SequenceCode::SPST, interpolation);
    e.set_name(1, spic);
    e.set_name(2, angle_table);
    return e;
}

SequenceEntry SequenceEntry::spsb(std::string_view name, std::string_view frame_set,
                                  std::string_view spic, std::string_view angle_table,
                                  int interpolation) {
    SequenceEntry e = blank_entry(name, SequenceCode::SPSB, interpolation);
    e.set_name(1, frame_set);
    e.set_name(2, spic);
    e.set_name(3, angle_table);
    return e;
}

SequenceEntry SequenceEntry::sss(std::string_view name, std::string_view sub_sequence,
                                 const SequenceRange& frames, int interpolation) {
    SequenceEntry e = blank_entry(name, SequenceCode::SSS, interpolation);
    e.set_name(1, sub_sequence);
    e.set_frames(2, frames);
    return e;
}

SequenceEntry SequenceEntry::concatenation(SequenceCode code, std::string_view name,
                                           const std::vector<std::string>& names) {
    if (code != SequenceCode::CSN && code != SequenceCode::CSC && code != SequenceCode::CSV) {
        throw ArrayError("sequence " + std::string(name) + ": " +
                         std::string(sequence_mnemonic(code)) + " is not a concatenation");
    }
    const int count = static_cast<int>(names.size());
    if (count < 2 || count > 5) {
        throw emu::InputError("sequence " + std::string(name) + ": row 1, P: " +
                              std::to_string(count) + ": a concatenation has 2 to 5 names");
    }
    SequenceEntry e = blank_entry(name, code, count);
    for (int i = 0; i < count; ++i) {
        e.set_name(i + 1, names[static_cast<std::size_t>(i)]);
    }
    return e;
}

SequenceEntry SequenceEntry::ssdp(std::string_view name, std::string_view sequence,
                                  std::string_view node, const SequenceRange& frames) {
    SequenceEntry e = blank_entry(name, SequenceCode::SSDP, 0);
    e.set_name(1, sequence);
    e.set_name(2, node);
    e.set_frames(3, frames);
    return e;
}

SequenceEntry SequenceEntry::ssap(std::string_view name, std::string_view sequence,
                                  std::string_view node_x, const PicName& added,
                                  const SequenceRange& frames, std::uint16_t hinge) {
    SequenceEntry e = blank_entry(name, SequenceCode::SSAP, 0);
    e.set_name(1, sequence);
    e.set_name(2, node_x);
    e.set_pic(3, added);
    e.set_frames(5, frames);
    e.set_hinge(6, hinge);
    return e;
}

SequenceEntry SequenceEntry::ssrp(std::string_view name, std::string_view sequence,
                                  std::string_view node_x, const PicName& replacement,
                                  const SequenceRange& frames, std::string_view node_y,
                                  std::uint16_t hinge, int bits) {
    SequenceEntry e = blank_entry(name, SequenceCode::SSRP, bits);
    e.set_name(1, sequence);
    e.set_name(2, node_x);
    e.set_pic(3, replacement);
    e.set_frames(5, frames);
    e.set_name(6, node_y);
    e.set_hinge(7, hinge);
    return e;
}

SequenceEntry SequenceEntry::ssrs(std::string_view name, std::string_view seq_sv,
                                  std::string_view branch_x, std::string_view seq_y,
                                  std::string_view branch_y, const SequenceRange& frames,
                                  std::uint16_t hinge) {
    SequenceEntry e = blank_entry(name, SequenceCode::SSRS, 0);
    e.set_name(1, seq_sv);
    e.set_name(2, branch_x);
    e.set_name(3, seq_y);
    e.set_name(4, branch_y);
    e.set_frames(5, frames);
    e.set_hinge(6, hinge);
    return e;
}

SequenceEntry SequenceEntry::ssas(std::string_view name, std::string_view seq_sv,
                                  std::string_view node_x, std::string_view seq_y,
                                  std::string_view branch_y, const SequenceRange& frames,
                                  std::uint16_t hinge) {
    SequenceEntry e = ssrs(name, seq_sv, node_x, seq_y, branch_y, frames, hinge);
    e.code = SequenceCode::SSAS;
    return e;
}

std::vector<std::uint8_t> encode(const SequenceEntry& entry) {
    check_entry(entry, Where{});
    const int rows = sequence_rows(entry.code, entry.p);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(rows) * sequence_row_bytes, 0);
    put_c6(bytes, 0, c6_name(entry.name));
    bytes[6] = static_cast<std::uint8_t>(entry.code);
    bytes[7] = p_byte(entry.p);
    for (int r = 2; r <= rows; ++r) {
        const std::size_t base = static_cast<std::size_t>(r - 1) * sequence_row_bytes;
        bytes[base] = continuation_mark;
        bytes[base + 1] = static_cast<std::uint8_t>(r - 1);
    }
    for (int s = 1; s <= static_cast<int>(entry.slots.size()); ++s) {
        const std::size_t base = static_cast<std::size_t>(row_of_slot(s) - 1) * sequence_row_bytes;
        put_c6(bytes, base + static_cast<std::size_t>(offset_of_slot(s)),
               entry.slots[static_cast<std::size_t>(s - 1)]);
    }
    return bytes;
}

SequenceEntry decode(std::span<const std::uint8_t> rows) {
    return decode_at(rows, Where{});
}

SequenceTable SequenceTable::create(ArrayArea& area, std::string_view name, int rows) {
    const Entry called(area, Group::array_io);
    return {area, create_table(area, ArrayKind::sequence_table,
                               {.a = std::string(name), .b = "", .frame = 0}, rows,
                               sequence_row_bytes, sequence_row_bytes)};
}

SequenceTable::SequenceTable(ArrayArea& area, ArrayHandle handle)
    : RowTable(area, handle, ArrayKind::sequence_table, sequence_row_bytes) {}

SequenceTable SequenceTable::load(ArrayArea& area, std::string_view name,
                                  std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const ArrayName array_name{.a = std::string(name), .b = "", .frame = 0};
    const std::string what = item_what(ArrayKind::sequence_table, array_name);
    (void)c6_field(name, false, what, "name");
    const int nu = check_item_header(bytes, sequence_row_bytes, "row width", what);
    if (bytes.size() != table_header_bytes + std::size_t{sequence_row_bytes} * nu) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) + " rows need " +
                              std::to_string(table_header_bytes + sequence_row_bytes * nu) +
                              " bytes; the item is " + std::to_string(bytes.size()));
    }
    const auto rows = bytes.subspan(table_header_bytes);
    std::vector<std::string> names;
    for (int r = 1; r <= nu;) {
        const auto primary = rows.subspan(static_cast<std::size_t>(r - 1) * sequence_row_bytes);
        const CodeSpec* spec = spec_of(primary[6]);
        int k = 1;
        if (primary[0] != continuation_mark && spec != nullptr) {
            k = sequence_rows(spec->code, p_value(*spec, primary[7]));
        }
        k = std::min(k, nu - r + 1); // decode_at reports a short entry as a wrong row count
        const Where where{.prefix = what + ": ", .first_row = r};
        const SequenceEntry e =
            decode_at(primary.first(static_cast<std::size_t>(k) * sequence_row_bytes), where);
        if (std::find(names.begin(), names.end(), e.name) != names.end()) {
            refuse(where, e.name, 1, "NAME", "the name is in the table twice");
        }
        names.push_back(e.name);
        r += k;
    }
    return {area,
            store_item(area, ArrayKind::sequence_table, array_name, bytes, sequence_row_bytes)};
}

int SequenceTable::insert(const SequenceEntry& entry) {
    const Entry called(area(), Group::array_io);
    charges::header(area());
    charges::name_search(area(), rows_used());
    const std::vector<std::uint8_t> rows = encode(entry);
    charges::sequence_encode(area().supervisor(), rows.size() / sequence_row_bytes);
    charges::row_store(area(), static_cast<std::uint32_t>(rows.size()));
    if (row_of(entry.name) != 0) {
        throw ArrayError(what() + ": sequence " + entry.name + " is already in the table");
    }
    const int k = static_cast<int>(rows.size() / sequence_row_bytes);
    const int first = rows_used() + 1;
    make_room(rows_used() + k);
    write_rows(first, rows);
    set_rows_used(first + k - 1);
    mark_modified();
    return first;
}

std::vector<std::vector<std::uint8_t>> SequenceTable::entry_rows(std::string_view name,
                                                                 int* row) const {
    const emu::CoreStorage& core = area().storage();
    charges::header(area());
    const int r = row_of(name);
    if (r == 0) {
        throw ArrayError(what() + ": sequence " + std::string(name) + " is not in the table");
    }
    charges::name_search(area(), static_cast<std::uint64_t>(r));
    int k = 1;
    std::uint64_t tested = 0;
    while (r + k <= rows_used() && k < 3) {
        ++tested;
        if (core.load_u8(row_address(r + k)) != continuation_mark) {
            break;
        }
        ++k;
    }
    // Each row after it tested for the mark: CLI, BC not taken.
    area().supervisor().charge(
        std::vector<emu::OpCount>{{emu::Op::CLI, tested}, {emu::Op::BC_not_taken, tested}});
    charges::copy_out(area(), static_cast<std::uint32_t>(k) * sequence_row_bytes);
    std::vector<std::vector<std::uint8_t>> rows;
    for (int i = 0; i < k; ++i) {
        std::vector<std::uint8_t> bytes(sequence_row_bytes);
        core.load_bytes(row_address(r + i), bytes);
        rows.push_back(std::move(bytes));
    }
    if (row != nullptr) {
        *row = r;
    }
    return rows;
}

std::vector<std::vector<std::uint8_t>> rows_made_in_core(ArrayArea& area,
                                                         const SequenceEntry& entry) {
    const Entry called(area, Group::array_io);
    SequenceTable scratch = SequenceTable::create(area, "ZQFILE", 3);
    try {
        scratch.insert(entry);
        std::vector<std::vector<std::uint8_t>> rows = scratch.entry_rows(entry.name);
        area.free(scratch.handle());
        return rows;
    } catch (...) {
        area.free(scratch.handle());
        throw;
    }
}

int SequenceTable::row_of(std::string_view name) const {
    C6 key{};
    try {
        key = c6_name(name);
    } catch (const ArrayError&) {
        return 0; // no row can hold a name that is not a name
    }
    emu::CoreStorage& core = area().storage();
    for (int r = 1; r <= rows_used(); ++r) {
        const auto bytes = core.view(row_address(r), 6);
        if (std::equal(bytes.begin(), bytes.end(), key.begin())) {
            return r;
        }
    }
    return 0;
}

std::optional<SequenceEntry> SequenceTable::find(std::string_view name) const {
    const Entry called(area(), Group::array_io);
    charges::header(area());
    charges::name_search(area(), rows_used());
    const int r = row_of(name);
    if (r == 0) {
        return std::nullopt;
    }
    const std::uint8_t code = area().storage().load_u8(row_address(r) + 6);
    const std::uint8_t p = area().storage().load_u8(row_address(r) + 7);
    const CodeSpec* spec = spec_of(code);
    const int k = std::min(spec == nullptr ? 1 : sequence_rows(spec->code, p_value(*spec, p)),
                           rows_used() - r + 1);
    charges::sequence_decode(area().supervisor(), static_cast<std::uint64_t>(k));
    return decode_at(rows_bytes(r, k), Where{.prefix = what() + ": ", .first_row = r});
}

void SequenceTable::remove(std::string_view name) {
    const Entry called(area(), Group::array_io);
    const std::optional<SequenceEntry> e = find(name);
    if (!e) {
        throw ArrayError(what() + ": sequence " + std::string(name) + " is not in the table");
    }
    const int r = row_of(name);
    const int k = sequence_rows(e->code, e->p);
    const int nu = rows_used();
    const std::vector<std::uint8_t> after = rows_bytes(r + k, nu - (r + k) + 1);
    write_rows(r, after);
    set_rows_used(nu - k);
    clear_rows_from(nu - k + 1);
    mark_modified();
}

std::vector<SequenceEntry> SequenceTable::entries() const {
    const Entry called(area(), Group::array_io);
    std::vector<SequenceEntry> list;
    for (int r = 1; r <= rows_used();) {
        const std::uint8_t code = area().storage().load_u8(row_address(r) + 6);
        const std::uint8_t p = area().storage().load_u8(row_address(r) + 7);
        const CodeSpec* spec = spec_of(code);
        const int k = std::min(spec == nullptr ? 1 : sequence_rows(spec->code, p_value(*spec, p)),
                               rows_used() - r + 1);
        charges::sequence_decode(area().supervisor(), static_cast<std::uint64_t>(k));
        list.push_back(decode_at(rows_bytes(r, k), Where{.prefix = what() + ": ", .first_row = r}));
        r += k;
    }
    return list;
}

int SequenceTable::entry_count() const {
    return static_cast<int>(entries().size());
}

} // namespace anim
