// The shared base of the fixed-row tables: docs/layouts.md section 0 (C6, E, big-endian fields,
// the library form "header and NU rows, packed"), section 13 (growth by copying, R-U4) and the
// 8-byte table header of sections 5, 7, 8, 9 and 10. Every field of a table lives in core.
#include "animsys/core/row_table.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "emulator/hfp/hfp.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <cstdio>

namespace anim {

namespace {

constexpr std::uint8_t blank = 0x40;
constexpr int max_rows = 32'767; // NA is a halfword

} // namespace

C6 blank_c6() {
    C6 c6{};
    c6.fill(blank);
    return c6;
}

bool is_blank_c6(std::span<const std::uint8_t> bytes) {
    return bytes.size() == 6 &&
           std::all_of(bytes.begin(), bytes.end(), [](std::uint8_t b) { return b == blank; });
}

bool is_c6_name(std::span<const std::uint8_t> bytes, bool blank_ok, bool system_ok) {
    if (bytes.size() != 6) {
        return false;
    }
    if (is_blank_c6(bytes)) {
        return blank_ok;
    }
    // The name must read back to the same bytes: only letters, digits (and '*') then blanks.
    const std::string text = c6_text(bytes);
    try {
        const C6 again = c6_name(text, system_ok);
        return std::equal(again.begin(), again.end(), bytes.begin());
    } catch (const ArrayError&) {
        return false;
    }
}

C6 c6_field(std::string_view name, bool blank_ok, const std::string& what,
            const std::string& field) {
    if (name.empty()) {
        if (!blank_ok) {
            throw ArrayError(what + ": " + field + ": a name is required");
        }
        return blank_c6();
    }
    try {
        return c6_name(name);
    } catch (const ArrayError& e) {
        throw ArrayError(what + ": " + field + ": " + e.what());
    }
}

std::uint32_t e_bits(double value, const std::string& what, const std::string& field) {
    const emu::HfpShort e = emu::to_hfp_short(value, emu::HfpRounding::round);
    if (e.condition == emu::HfpCondition::exponent_overflow ||
        e.condition == emu::HfpCondition::not_finite) {
        throw ArrayError(what + ": " + field + ": " + std::to_string(value) +
                         " is not a short floating-point number");
    }
    return e.bits;
}

bool is_stored_e(std::uint32_t bits) {
    if ((bits & emu::hfp_short_fraction_mask) == 0) {
        return bits == 0; // a true zero
    }
    return (bits & 0x00F0'0000U) != 0; // the leading hex digit of the fraction
}

std::uint16_t get_u16(std::span<const std::uint8_t> row, std::size_t offset) {
    return static_cast<std::uint16_t>((row[offset] << 8) | row[offset + 1]);
}

std::uint32_t get_u32(std::span<const std::uint8_t> row, std::size_t offset) {
    return (std::uint32_t{get_u16(row, offset)} << 16) | get_u16(row, offset + 2);
}

void put_u16(std::span<std::uint8_t> row, std::size_t offset, std::uint16_t value) {
    row[offset] = static_cast<std::uint8_t>(value >> 8);
    row[offset + 1] = static_cast<std::uint8_t>(value & 0xFFU);
}

void put_u32(std::span<std::uint8_t> row, std::size_t offset, std::uint32_t value) {
    put_u16(row, offset, static_cast<std::uint16_t>(value >> 16));
    put_u16(row, offset + 2, static_cast<std::uint16_t>(value & 0xFFFFU));
}

void put_c6(std::span<std::uint8_t> row, std::size_t offset, const C6& name) {
    std::copy(name.begin(), name.end(), row.begin() + static_cast<std::ptrdiff_t>(offset));
}

C6 get_c6(std::span<const std::uint8_t> row, std::size_t offset) {
    C6 c6{};
    std::copy_n(row.begin() + static_cast<std::ptrdiff_t>(offset), 6, c6.begin());
    return c6;
}

std::string c6_display(std::span<const std::uint8_t> bytes) {
    if (is_blank_c6(bytes)) {
        return "blank";
    }
    if (is_c6_name(bytes, true, true)) {
        return c6_text(bytes);
    }
    return "X'" + emu::hex(bytes) + "'";
}

std::string item_what(ArrayKind kind, const ArrayName& name) {
    std::string text = std::string(array_kind_name(kind)) + " " + name.a;
    if (!name.b.empty()) {
        text += "." + name.b;
    }
    return text;
}

RowTable::RowTable(ArrayArea& area, ArrayHandle handle, ArrayKind kind, std::uint16_t width)
    : m_area(&area), m_handle(handle), m_width(width) {
    if (area.kind(handle) != kind) {
        throw ArrayError("array " + area.name(handle) + " is not a " + array_kind_name(kind));
    }
}

ArrayHandle RowTable::create_table(ArrayArea& area, ArrayKind kind, const ArrayName& name, int rows,
                                   std::uint16_t width, std::uint16_t third) {
    const Entry called(area, Group::array_io);
    if (rows < 1 || rows > max_rows) {
        throw ArrayError(item_what(kind, name) + ": NA " + std::to_string(rows) +
                         " rows; a table has 1 to 32767 rows");
    }
    const ArrayHandle handle = area.allocate(
        kind, name, table_header_bytes + static_cast<std::uint32_t>(rows) * width, width);
    emu::CoreStorage& core = area.storage();
    const std::uint32_t base = area.address(handle);
    core.store_u16(base + 0, static_cast<std::uint16_t>(rows));
    core.store_u16(base + 2, 0);
    core.store_u16(base + 4, third);
    core.store_u16(base + 6, 0);
    return handle;
}

int RowTable::check_item_header(std::span<const std::uint8_t> bytes, std::uint16_t third,
                                const char* third_field, const std::string& what) {
    if (bytes.size() < table_header_bytes) {
        throw emu::InputError(what + ": header: the item is " + std::to_string(bytes.size()) +
                              " bytes, shorter than its 8-byte header");
    }
    const int na = get_u16(bytes, 0);
    const int nu = get_u16(bytes, 2);
    if (na < 1 || na > max_rows) {
        throw emu::InputError(what + ": header, NA: " + std::to_string(na) +
                              " is not 1 to 32767 rows");
    }
    if (nu > na) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) +
                              " rows used is more than NA " + std::to_string(na));
    }
    if (get_u16(bytes, 4) != third) {
        throw emu::InputError(what + ": header, " + third_field + ": " +
                              std::to_string(get_u16(bytes, 4)) + " where " +
                              std::to_string(third) + " is required");
    }
    if (get_u16(bytes, 6) != 0) {
        throw emu::InputError(what + ": header, halfword 4: not zero");
    }
    return nu;
}

ArrayHandle RowTable::store_item(ArrayArea& area, ArrayKind kind, const ArrayName& name,
                                 std::span<const std::uint8_t> bytes, std::uint16_t width) {
    const Entry called(area, Group::array_io);
    const int na = get_u16(bytes, 0);
    const ArrayHandle handle = area.allocate(
        kind, name, table_header_bytes + static_cast<std::uint32_t>(na) * width, width);
    // The item's bytes come through the library's I/O buffer: the move into the new array.
    charges::copy_in(area, static_cast<std::uint32_t>(bytes.size()));
    area.storage().store_bytes(area.address(handle), bytes);
    area.set_flags(handle, flag_library_copy);
    return handle;
}

std::uint16_t RowTable::rows_allowed() const {
    return m_area->storage().load_u16(m_area->address(m_handle));
}

std::uint16_t RowTable::rows_used() const {
    return m_area->storage().load_u16(m_area->address(m_handle) + 2);
}

std::uint32_t RowTable::row_address(int row) const {
    if (row < 1 || row > rows_allowed()) {
        throw ArrayError(what() + " has no row " + std::to_string(row));
    }
    return m_area->address(m_handle) + table_header_bytes +
           static_cast<std::uint32_t>(row - 1) * m_width;
}

std::vector<std::uint8_t> RowTable::item_bytes() const {
    // The move out of core, as UpicArray's and AngleTable's item_bytes charge it.
    const Entry called(*m_area, Group::array_io);
    charges::copy_out(*m_area, table_header_bytes + rows_used() * std::uint32_t{m_width});
    const auto view = m_area->storage().view(m_area->address(m_handle),
                                             table_header_bytes + rows_used() * m_width);
    return {view.begin(), view.end()};
}

std::vector<std::uint8_t> RowTable::row_bytes(int row) const {
    return rows_bytes(row, 1);
}

std::vector<std::uint8_t> RowTable::rows_bytes(int first, int count) const {
    if (count <= 0) {
        return {};
    }
    (void)row_address(first + count - 1); // the last row exists
    const auto view =
        m_area->storage().view(row_address(first), static_cast<std::uint32_t>(count) * m_width);
    return {view.begin(), view.end()};
}

void RowTable::write_rows(int first, std::span<const std::uint8_t> rows) {
    if (rows.empty()) {
        return;
    }
    const int count = static_cast<int>(rows.size() / m_width);
    (void)row_address(first + count - 1);
    m_area->storage().store_bytes(row_address(first), rows);
}

void RowTable::make_room(int rows) {
    const int na = rows_allowed();
    if (rows <= na) {
        return;
    }
    const int new_na = std::max(na + std::max(na / 2, 4), rows);
    if (new_na > max_rows) {
        throw ArrayError(what() + " cannot grow past 32767 rows");
    }
    const CopySegment all{0, 0, table_header_bytes + rows_used() * std::uint32_t{m_width}};
    m_area->grow(m_handle, table_header_bytes + static_cast<std::uint32_t>(new_na) * m_width,
                 {&all, 1});
    m_area->storage().store_u16(m_area->address(m_handle), static_cast<std::uint16_t>(new_na));
}

void RowTable::set_rows_used(int nu) {
    m_area->storage().store_u16(m_area->address(m_handle) + 2, static_cast<std::uint16_t>(nu));
}

void RowTable::clear_rows_from(int from) {
    const int na = rows_allowed();
    if (from > na) {
        return;
    }
    m_area->storage().fill(row_address(from), static_cast<std::uint32_t>(na - from + 1) * m_width,
                           0);
}

void RowTable::replace_rows(std::span<const std::uint8_t> rows) {
    const int nu = static_cast<int>(rows.size() / row_width());
    const int old_nu = rows_used();
    make_room(nu);
    write_rows(1, rows);
    set_rows_used(nu);
    if (nu < old_nu) {
        clear_rows_from(nu + 1);
    }
    mark_modified();
}

void RowTable::mark_modified() {
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

std::string RowTable::what() const {
    return std::string(array_kind_name(m_area->kind(m_handle))) + " " + m_area->name(m_handle);
}

} // namespace anim
