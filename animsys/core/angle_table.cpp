// The angle table in core: thesis fig 3.11 and l. 2645-2829 (R-A1, R-A2), docs/layouts.md
// section 4. Values are short HFP rounded, as typed input is (layouts.md section 0);
// every value sits on a fullword boundary (8-byte header, rows of 8 + 4 NKA bytes), so it is
// fetched and stored as one fullword. A new key frame widens every row, so the copy into the
// larger array (R-U4) moves each row to its new offset.
#include "animsys/core/angle_table.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "emulator/core/error.h"
#include "emulator/hfp/hfp.h"

#include <algorithm>
#include <array>

namespace anim {

namespace {

constexpr int max_count = 32'767;
constexpr int max_keys = 8'000; // a row of 8 + 4 NKA bytes stays within a halfword WIDTH

struct Reserved {
    std::string_view word;
    AngleRowKind kind;
};
constexpr std::array<Reserved, 4> reserved{{{"XAXIS", AngleRowKind::xaxis},
                                            {"YAXIS", AngleRowKind::yaxis},
                                            {"ROTATE", AngleRowKind::rotate},
                                            {"SCALE", AngleRowKind::scale}}};

std::uint32_t default_value(AngleRowKind kind) {
    return kind == AngleRowKind::scale ? 0x4110'0000U : 0U; // 1.0 : true zero
}

std::uint32_t width_of(int keys) {
    return 8U + 4U * static_cast<std::uint32_t>(keys);
}

} // namespace

AngleRowKind angle_row_kind(std::string_view name) {
    for (const Reserved& r : reserved) {
        if (r.word == name) {
            return r.kind;
        }
    }
    return AngleRowKind::segment;
}

AngleTable AngleTable::create(ArrayArea& area, std::string_view name, int rows, int keys) {
    const Entry called(area, Group::array_io);
    const std::string what = "angle table " + std::string(name);
    if (rows < 1 || rows > max_count) {
        throw ArrayError(what + ": NA " + std::to_string(rows) + " is not 1 to 32767 rows");
    }
    if (keys < 1 || keys > max_keys) {
        throw ArrayError(what + ": NKA " + std::to_string(keys) + " is not 1 to 8000 key frames");
    }
    const std::uint32_t width = width_of(keys);
    const ArrayHandle handle = area.allocate(
        ArrayKind::angle_table, {.a = std::string(name), .b = "", .frame = 0},
        8U + static_cast<std::uint32_t>(rows) * width, static_cast<std::uint16_t>(width));
    emu::CoreStorage& core = area.storage();
    const std::uint32_t base = area.address(handle);
    core.store_u16(base + 0, static_cast<std::uint16_t>(rows));
    core.store_u16(base + 2, 0);
    core.store_u16(base + 4, static_cast<std::uint16_t>(keys));
    core.store_u16(base + 6, 0);
    return {area, handle};
}

AngleTable::AngleTable(ArrayArea& area, ArrayHandle handle) : m_area(&area), m_handle(handle) {
    if (area.kind(handle) != ArrayKind::angle_table) {
        throw ArrayError("array " + area.name(handle) + " is not an angle table");
    }
}

AngleTable AngleTable::load(ArrayArea& area, std::string_view name,
                            std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const std::string what = "angle table " + std::string(name);
    (void)c6_field(name, false, what, "name");
    if (bytes.size() < 8) {
        throw emu::InputError(what + ": header: the item is " + std::to_string(bytes.size()) +
                              " bytes, shorter than its 8-byte header");
    }
    const int na = get_u16(bytes, 0);
    const int nu = get_u16(bytes, 2);
    const int nka = get_u16(bytes, 4);
    const int nku = get_u16(bytes, 6);
    if (na < 1 || na > max_count) {
        throw emu::InputError(what + ": header, NA: " + std::to_string(na) +
                              " is not 1 to 32767 rows");
    }
    if (nu > na) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) +
                              " rows used is more than NA " + std::to_string(na));
    }
    if (nka < 1 || nka > max_keys) {
        throw emu::InputError(what + ": header, NKA: " + std::to_string(nka) +
                              " is not 1 to 8000 key frames");
    }
    if (nku > nka) {
        throw emu::InputError(what + ": header, NKU: " + std::to_string(nku) +
                              " key frames used is more than NKA " + std::to_string(nka));
    }
    const std::uint32_t width = width_of(nka);
    if (bytes.size() != 8U + width * static_cast<std::uint32_t>(nu)) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) + " rows of " +
                              std::to_string(width) + " bytes need " +
                              std::to_string(8U + width * static_cast<std::uint32_t>(nu)) +
                              " bytes; the item is " + std::to_string(bytes.size()));
    }
    std::vector<C6> names;
    for (int r = 1; r <= nu; ++r) {
        const auto row = bytes.subspan(8U + width * static_cast<std::uint32_t>(r - 1), width);
        const std::string at = what + ": row " + std::to_string(r) + ", ";
        const C6 c6 = get_c6(row, 0);
        if (!is_c6_name(c6, false)) {
            throw emu::InputError(at + "NAME: " + c6_display(c6) + " is not a name");
        }
        if (std::find(names.begin(), names.end(), c6) != names.end()) {
            throw emu::InputError(at + "NAME: " + c6_text(c6) + " is in the table twice");
        }
        names.push_back(c6);
        const AngleRowKind kind = angle_row_kind(c6_text(c6));
        if (row[7] != static_cast<std::uint8_t>(kind)) {
            throw emu::InputError(at + "RKIND: " + std::to_string(row[7]) + " where NAME " +
                                  c6_text(c6) + " says " + std::to_string(static_cast<int>(kind)));
        }
        const bool state_ok = kind == AngleRowKind::segment
                                  ? row[6] == angle_state_locked || row[6] == angle_state_free
                                  : row[6] == 0;
        if (!state_ok) {
            throw emu::InputError(at + "STATE: " + std::to_string(row[6]) +
                                  (kind == AngleRowKind::segment
                                       ? " is neither X'00' (locked) nor X'80' (free)"
                                       : " where a reserved row has 0"));
        }
        for (int k = 1; k <= nka; ++k) {
            const std::uint32_t bits = get_u32(row, 8U + 4U * static_cast<std::uint32_t>(k - 1));
            if (k <= nku && !is_stored_e(bits)) {
                throw emu::InputError(at + "V(" + std::to_string(k) +
                                      "): not a normalised short floating-point number");
            }
            if (k > nku && bits != 0) {
                throw emu::InputError(at + "V(" + std::to_string(k) + "): past NKU " +
                                      std::to_string(nku) + " and not zero");
            }
        }
    }
    const ArrayHandle handle = area.allocate(
        ArrayKind::angle_table, {.a = std::string(name), .b = "", .frame = 0},
        8U + static_cast<std::uint32_t>(na) * width, static_cast<std::uint16_t>(width));
    area.storage().store_bytes(area.address(handle), bytes);
    charges::copy_in(area, static_cast<std::uint32_t>(bytes.size()));
    area.set_flags(handle, flag_library_copy);
    return {area, handle};
}

std::uint16_t AngleTable::rows_allowed() const {
    return m_area->storage().load_u16(m_area->address(m_handle));
}
std::uint16_t AngleTable::rows_used() const {
    return m_area->storage().load_u16(m_area->address(m_handle) + 2);
}
std::uint16_t AngleTable::key_frames_allowed() const {
    return m_area->storage().load_u16(m_area->address(m_handle) + 4);
}
std::uint16_t AngleTable::key_frames_used() const {
    return m_area->storage().load_u16(m_area->address(m_handle) + 6);
}

std::string AngleTable::what() const {
    return "angle table " + m_area->name(m_handle);
}

std::uint32_t AngleTable::row_address(int row) const {
    if (row < 1 || row > rows_allowed()) {
        throw ArrayError(what() + " has no row " + std::to_string(row));
    }
    return m_area->address(m_handle) + 8U + static_cast<std::uint32_t>(row - 1) * row_width();
}

void AngleTable::check_row(int row) const {
    if (row < 1 || row > rows_used()) {
        throw ArrayError(what() + ": row " + std::to_string(row) + " is not in use (rows 1-" +
                         std::to_string(rows_used()) + ")");
    }
}

std::uint32_t AngleTable::value_address(int row, int key) const {
    check_row(row);
    if (key < 1 || key > key_frames_used()) {
        throw ArrayError(what() + ": row " + std::to_string(row) + ": no key frame " +
                         std::to_string(key) + " (key frames 1-" +
                         std::to_string(key_frames_used()) + ")");
    }
    return row_address(row) + 8U + 4U * static_cast<std::uint32_t>(key - 1);
}

void AngleTable::mark_modified() {
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

// R-U4: a copy into a larger array, each used row re-laid at its new width.
void AngleTable::grow(int rows, int keys) {
    const Entry called(*m_area, Group::array_io);
    const int nu = rows_used();
    const std::uint32_t old_width = row_width();
    const std::uint32_t new_width = width_of(keys);
    const std::uint32_t used = 8U + 4U * key_frames_used();
    std::vector<CopySegment> plan{{0, 0, 8}};
    for (int r = 1; r <= nu; ++r) {
        const auto i = static_cast<std::uint32_t>(r - 1);
        plan.push_back({8U + i * old_width, 8U + i * new_width, used});
    }
    m_area->grow(m_handle, 8U + static_cast<std::uint32_t>(rows) * new_width, plan);
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t base = m_area->address(m_handle);
    core.store_u16(base + 0, static_cast<std::uint16_t>(rows));
    core.store_u16(base + 4, static_cast<std::uint16_t>(keys));
    // The block header's WIDTH follows the row width (layouts.md section 13: 8 + 4 NKA).
    m_area->set_width(m_handle, static_cast<std::uint16_t>(new_width));
}

int AngleTable::add_row(std::string_view name, bool free_hinges) {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::name_search(*m_area, rows_used());
    charges::row_store(*m_area, row_width());
    const C6 c6 = c6_field(name, false, what(), "NAME");
    const AngleRowKind kind = angle_row_kind(name);
    if (kind != AngleRowKind::segment && free_hinges) {
        throw ArrayError(what() + ": NAME " + std::string(name) +
                         ": a reserved row has no hinge state; free is refused");
    }
    if (find(name) != 0) {
        throw ArrayError(what() + ": NAME " + std::string(name) + " is already in row " +
                         std::to_string(find(name)));
    }
    const int nu = rows_used();
    const int na = rows_allowed();
    if (nu >= na) {
        const int new_na = na + std::max(na / 2, 4);
        if (new_na > max_count) {
            throw ArrayError(what() + " cannot grow past 32767 rows");
        }
        grow(new_na, key_frames_allowed());
    }
    const int row = nu + 1;
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t address = row_address(row);
    core.store_bytes(address, c6);
    core.store_u8(address + 6, free_hinges ? angle_state_free : angle_state_locked);
    core.store_u8(address + 7, static_cast<std::uint8_t>(kind));
    for (int k = 1; k <= key_frames_used(); ++k) {
        core.store_u32(address + 8U + 4U * static_cast<std::uint32_t>(k - 1), default_value(kind));
    }
    core.store_u16(m_area->address(m_handle) + 2, static_cast<std::uint16_t>(row));
    mark_modified();
    return row;
}

int AngleTable::add_key_frame() {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::field_check(*m_area, rows_used()); // each row's kind, then its default stored
    const int nku = key_frames_used();
    const int nka = key_frames_allowed();
    if (nku >= nka) {
        const int new_nka = nka + std::max(nka / 2, 4);
        if (new_nka > max_keys) {
            throw ArrayError(what() + " cannot grow past 8000 key frames");
        }
        grow(rows_allowed(), new_nka);
    }
    const int key = nku + 1;
    emu::CoreStorage& core = m_area->storage();
    core.store_u16(m_area->address(m_handle) + 6, static_cast<std::uint16_t>(key));
    for (int r = 1; r <= rows_used(); ++r) {
        core.store_u32(value_address(r, key), default_value(row_kind(r)));
    }
    mark_modified();
    return key;
}

int AngleTable::find(std::string_view name) const {
    C6 key{};
    try {
        key = c6_name(name);
    } catch (const ArrayError&) {
        return 0; // no row can hold a name that is not a name
    }
    const emu::CoreStorage& core = m_area->storage();
    for (int r = 1; r <= rows_used(); ++r) {
        const auto bytes = core.view(row_address(r), 6);
        if (std::equal(bytes.begin(), bytes.end(), key.begin())) {
            return r;
        }
    }
    return 0;
}

std::string AngleTable::name(int row) const {
    check_row(row);
    return c6_text(m_area->storage().view(row_address(row), 6));
}

AngleRowKind AngleTable::row_kind(int row) const {
    check_row(row);
    return static_cast<AngleRowKind>(m_area->storage().load_u8(row_address(row) + 7));
}

bool AngleTable::free_hinges(int row) const {
    check_row(row);
    return m_area->storage().load_u8(row_address(row) + 6) == angle_state_free;
}

void AngleTable::set_free_hinges(int row, bool free_hinges) {
    if (row_kind(row) != AngleRowKind::segment && free_hinges) {
        throw ArrayError(what() + ": row " + std::to_string(row) + ", STATE: " + name(row) +
                         " is a reserved row; free is refused");
    }
    m_area->storage().store_u8(row_address(row) + 6,
                               free_hinges ? angle_state_free : angle_state_locked);
    mark_modified();
}

double AngleTable::value(int row, int key) const {
    return emu::from_hfp_short(m_area->storage().load_u32(value_address(row, key)));
}

emu::Real4 AngleTable::value_e(int row, int key) const {
    return emu::Real4::from_bits(m_area->storage().load_u32(value_address(row, key)));
}

void AngleTable::set_value_e(int row, int key, emu::Real4 value) {
    m_area->storage().store_u32(value_address(row, key), value.to_bits());
    mark_modified();
}

void AngleTable::set_value(int row, int key, double value) {
    const std::uint32_t address = value_address(row, key);
    const std::uint32_t bits =
        e_bits(value, what(), "row " + std::to_string(row) + ", V(" + std::to_string(key) + ")");
    m_area->storage().store_u32(address, bits);
    mark_modified();
}

std::vector<std::uint8_t> AngleTable::item_bytes() const {
    const Entry called(*m_area, Group::array_io);
    charges::copy_out(*m_area, 8U + row_width() * rows_used());
    const auto view =
        m_area->storage().view(m_area->address(m_handle), 8U + row_width() * rows_used());
    return {view.begin(), view.end()};
}

} // namespace anim
