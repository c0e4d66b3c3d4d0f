// The UPIC array in core: thesis section 3 (l. 2063-2107, 2447-2490) and docs/layouts.md
// section 2. Coordinates are stored as short HFP rounded, as the FORTRAN library rounds typed and
// card input (layouts.md section 0); they are read back exactly. The x and y of an
// even-numbered row sit on a halfword boundary (10-byte rows from a doubleword), so they are
// fetched and stored as two halfwords, as LE/STE of a misaligned operand would be a
// specification exception.
#include "animsys/core/upic_array.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "emulator/core/error.h"
#include "emulator/hfp/hfp.h"

#include <algorithm>
#include <string>

namespace anim {

namespace {

constexpr int max_rows = 32'767; // NA is a halfword

// R-U4 defaults (layouts.md section 2, reconstructed).
constexpr int flesh_growth(int na) {
    return std::max(na / 2, 10);
}
constexpr int hinge_growth = 4;

// The kinds stored in UPIC form (layouts.md section 9).
constexpr bool upic_form(ArrayKind kind) {
    return kind == ArrayKind::upic || kind == ArrayKind::tcc || kind == ArrayKind::acc;
}

} // namespace

UpicArray UpicArray::create(ArrayArea& area, std::string_view a, std::string_view b,
                            std::uint16_t points, std::uint16_t hinges) {
    const Entry called(area, Group::array_io);
    return create(area, ArrayKind::upic, a, b, points, hinges);
}

UpicArray UpicArray::create(ArrayArea& area, ArrayKind kind, std::string_view a, std::string_view b,
                            std::uint16_t points, std::uint16_t hinges) {
    const Entry called(area, Group::array_io);
    if (!upic_form(kind)) {
        throw ArrayError(std::string("a ") + array_kind_name(kind) + " is not in UPIC form");
    }
    const int ha = std::max<int>(hinges, 1);
    const int na = 1 + ha + points;
    if (na > max_rows) {
        throw ArrayError("UPIC " + std::string(a) + "." + std::string(b) + " asks " +
                         std::to_string(na) + " rows; NA is a halfword (at most 32767)");
    }
    const ArrayHandle handle =
        area.allocate(kind, {.a = std::string(a), .b = std::string(b), .frame = 0},
                      static_cast<std::uint32_t>(na) * upic_row_bytes, upic_row_bytes);
    UpicArray upic(area, handle);
    // NU = HA + 1: the header, the pivot and the free hinge slots; flesh starts at HA + 2.
    upic.set_header(static_cast<std::uint16_t>(na), static_cast<std::uint16_t>(ha + 1),
                    static_cast<std::uint16_t>(ha), 1);
    upic.write_row(pivot_row, UpicPoint{}); // (0, 0), invisible
    return upic;
}

UpicArray::UpicArray(ArrayArea& area, ArrayHandle handle) : m_area(&area), m_handle(handle) {
    if (!upic_form(area.kind(handle))) {
        throw ArrayError("array " + area.name(handle) + " is not a UPIC, TCC or ACC");
    }
}

UpicArray UpicArray::load(ArrayArea& area, std::string_view a, std::string_view b,
                          std::span<const std::uint8_t> bytes, ArrayKind kind) {
    const Entry called(area, Group::array_io);
    std::string what = std::string(array_kind_name(kind)) + " " + std::string(a);
    if (!b.empty()) {
        what += "." + std::string(b);
    }
    check_item(bytes, kind, what);
    const int na = (bytes[0] << 8) | bytes[1];
    const ArrayHandle handle =
        area.allocate(kind, {.a = std::string(a), .b = std::string(b), .frame = 0},
                      static_cast<std::uint32_t>(na) * upic_row_bytes, upic_row_bytes);
    area.storage().store_bytes(area.address(handle), bytes);
    charges::copy_in(area, static_cast<std::uint32_t>(bytes.size()));
    area.set_flags(handle, flag_library_copy);
    return {area, handle};
}

void UpicArray::check_item(std::span<const std::uint8_t> bytes, ArrayKind kind,
                           const std::string& what) {
    if (!upic_form(kind)) {
        throw ArrayError(std::string("a ") + array_kind_name(kind) + " is not in UPIC form");
    }
    const auto half = [&](std::size_t offset) {
        return static_cast<int>((bytes[offset] << 8) | bytes[offset + 1]);
    };
    const auto bad = [&](int row, const std::string& field, const std::string& problem) {
        throw emu::InputError(what + ": " +
                              (row == 1 ? std::string("header") : "row " + std::to_string(row)) +
                              ", " + field + ": " + problem);
    };
    if (bytes.size() < 2U * upic_row_bytes || bytes.size() % upic_row_bytes != 0) {
        bad(1, "length",
            std::to_string(bytes.size()) +
                " bytes is not a header and a pivot in whole 10-byte rows");
    }
    const int na = half(0);
    const int nu = half(2);
    const int ha = half(4);
    const int hu = half(6);
    if (na > max_rows) {
        bad(1, "NA", std::to_string(na) + " is more than 32767");
    }
    if (static_cast<std::size_t>(nu) * upic_row_bytes != bytes.size()) {
        bad(1, "NU",
            std::to_string(nu) + " rows are not the item's " + std::to_string(bytes.size()) +
                " bytes");
    }
    if (nu > na) {
        bad(1, "NU", std::to_string(nu) + " is more than NA " + std::to_string(na));
    }
    if (ha < 1 || nu < ha + 1) {
        bad(1, "HA", std::to_string(ha) + " is not 1 to NU - 1");
    }
    if (hu < 1 || hu > ha) {
        bad(1, "HU", std::to_string(hu) + " is not 1 to HA " + std::to_string(ha));
    }
    if (kind != ArrayKind::upic && (ha != 1 || hu != 1)) {
        bad(1, "HA", "a control curve has HA = HU = 1");
    }
    if (half(8) != 0) {
        bad(1, "halfword 5", "not zero");
    }
    for (int row = 2; row <= nu; ++row) {
        const std::size_t at = static_cast<std::size_t>(row - 1) * upic_row_bytes;
        const auto intensity = static_cast<std::int16_t>(half(at + 8));
        if (row > hu + 1 && row <= ha + 1) {
            if (std::any_of(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                            bytes.begin() + static_cast<std::ptrdiff_t>(at + upic_row_bytes),
                            [](std::uint8_t v) { return v != 0; })) {
                bad(row, "X", "a free hinge slot is not zero");
            }
            continue;
        }
        for (std::size_t k = 0; k < 2; ++k) {
            const auto bits =
                static_cast<std::uint32_t>((half(at + 4 * k) << 16) | half(at + 4 * k + 2));
            const bool zero = (bits & emu::hfp_short_fraction_mask) == 0;
            if (zero ? bits != 0 : (bits & 0x00F0'0000U) == 0) {
                bad(row, k == 0 ? "X" : "Y", "not a normalised short floating-point number");
            }
        }
        const bool hinge = row <= ha + 1;
        if (hinge ? (intensity != 0 && intensity != 1) : intensity < 0) {
            bad(row, "I",
                std::to_string(intensity) +
                    (hinge ? " is not 0 or 1 for a hinge" : " is negative"));
        }
    }
}

std::vector<std::uint8_t> UpicArray::item_bytes() const {
    const Entry called(*m_area, Group::array_io);
    charges::copy_out(*m_area, std::uint32_t{rows_used()} * upic_row_bytes);
    const auto view = m_area->storage().view(m_area->address(m_handle),
                                             std::uint32_t{rows_used()} * upic_row_bytes);
    return {view.begin(), view.end()};
}

void UpicArray::move_item_to(std::uint32_t address) const {
    const Entry called(*m_area, Group::array_io);
    const std::uint32_t bytes = std::uint32_t{rows_used()} * upic_row_bytes;
    charges::copy_out(*m_area, bytes);
    emu::CoreStorage& core = m_area->storage();
    const auto from = core.view(m_area->address(m_handle), bytes);
    const std::vector<std::uint8_t> moving(from.begin(), from.end()); // the source may overlap
    core.store_bytes(address, moving);
}

std::uint16_t UpicArray::header(int offset) const {
    return m_area->storage().load_u16(m_area->address(m_handle) +
                                      static_cast<std::uint32_t>(offset));
}

std::uint16_t UpicArray::rows_allowed() const {
    return header(0);
}
std::uint16_t UpicArray::rows_used() const {
    return header(2);
}
std::uint16_t UpicArray::hinges_allowed() const {
    return header(4);
}
std::uint16_t UpicArray::hinges_used() const {
    return header(6);
}

void UpicArray::set_header(std::uint16_t na, std::uint16_t nu, std::uint16_t ha, std::uint16_t hu) {
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t base = m_area->address(m_handle);
    core.store_u16(base + 0, na);
    core.store_u16(base + 2, nu);
    core.store_u16(base + 4, ha);
    core.store_u16(base + 6, hu);
    core.store_u16(base + 8, 0); // "The fifth halfword is not used."
}

int UpicArray::point_count() const {
    return rows_used() - 1 - (hinges_allowed() - hinges_used());
}

int UpicArray::points_allowed() const {
    return rows_allowed() - 1 - (hinges_allowed() - hinges_used());
}

int UpicArray::flesh_count() const {
    return rows_used() - 1 - hinges_allowed();
}

std::uint32_t UpicArray::row_address(int row) const {
    if (row < 1 || row > rows_allowed()) {
        throw ArrayError("UPIC " + m_area->name(m_handle) + " has no row " + std::to_string(row));
    }
    return m_area->address(m_handle) + static_cast<std::uint32_t>(row - 1) * upic_row_bytes;
}

void UpicArray::check_in_use(int row) const {
    const int hu = hinges_used();
    const int ha = hinges_allowed();
    const bool hinge = row >= 2 && row <= hu + 1;
    const bool flesh = row >= ha + 2 && row <= rows_used();
    if (!hinge && !flesh) {
        throw ArrayError("UPIC " + m_area->name(m_handle) + ": row " + std::to_string(row) +
                         " holds no point (rows 2-" + std::to_string(hu + 1) + " and " +
                         std::to_string(ha + 2) + "-" + std::to_string(rows_used()) +
                         " are in use)");
    }
}

std::uint32_t UpicArray::load_e(std::uint32_t address) const {
    const emu::CoreStorage& core = m_area->storage();
    if (address % 4 == 0) {
        return core.load_u32(address);
    }
    return (std::uint32_t{core.load_u16(address)} << 16) | core.load_u16(address + 2);
}

void UpicArray::store_e(std::uint32_t address, std::uint32_t bits) {
    emu::CoreStorage& core = m_area->storage();
    if (address % 4 == 0) {
        core.store_u32(address, bits);
        return;
    }
    core.store_u16(address, static_cast<std::uint16_t>(bits >> 16));
    core.store_u16(address + 2, static_cast<std::uint16_t>(bits & 0xFFFFU));
}

UpicPoint UpicArray::point(int row) const {
    check_in_use(row);
    const std::uint32_t address = row_address(row);
    return UpicPoint{.x = emu::from_hfp_short(load_e(address)),
                     .y = emu::from_hfp_short(load_e(address + 4)),
                     .intensity =
                         static_cast<std::int16_t>(m_area->storage().load_u16(address + 8))};
}

UpicArray::PointE UpicArray::point_e(int row) const {
    check_in_use(row);
    const std::uint32_t address = row_address(row);
    return {emu::Real4::from_bits(load_e(address)), emu::Real4::from_bits(load_e(address + 4))};
}

void UpicArray::set_point_e(int row, PointE point) {
    check_in_use(row);
    const std::uint32_t address = row_address(row);
    store_e(address, point.x.to_bits());
    store_e(address + 4, point.y.to_bits());
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

void UpicArray::write_row(int row, const UpicPoint& point) {
    const bool hinge = row <= hinges_allowed() + 1;
    if (hinge ? (point.intensity != 0 && point.intensity != 1) : point.intensity < 0) {
        throw ArrayError("UPIC " + m_area->name(m_handle) + ": intensity " +
                         std::to_string(point.intensity) + " is not allowed for a " +
                         (hinge ? "hinge (0 or 1)" : "flesh point (0 or more)"));
    }
    const emu::HfpShort x = emu::to_hfp_short(point.x, emu::HfpRounding::round);
    const emu::HfpShort y = emu::to_hfp_short(point.y, emu::HfpRounding::round);
    for (const emu::HfpShort& v : {x, y}) {
        if (v.condition == emu::HfpCondition::exponent_overflow ||
            v.condition == emu::HfpCondition::not_finite) {
            throw ArrayError("UPIC " + m_area->name(m_handle) +
                             ": a coordinate is not a short floating-point number");
        }
    }
    const std::uint32_t address = row_address(row);
    store_e(address, x.bits);
    store_e(address + 4, y.bits);
    m_area->storage().store_u16(address + 8, static_cast<std::uint16_t>(point.intensity));
}

void UpicArray::set_point(int row, const UpicPoint& point) {
    check_in_use(row);
    write_row(row, point);
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

// Rows from_row.. (`rows` of them) to to_row..: the 360 moves them by the copy loop of
// array_area.cpp (charged); an upward move runs from the last row back, as it overlaps.
void UpicArray::move_rows(int from_row, int to_row, int rows) {
    if (rows <= 0) {
        return;
    }
    const std::uint32_t from = row_address(from_row);
    const std::uint32_t to = row_address(to_row);
    const std::uint32_t bytes = static_cast<std::uint32_t>(rows) * upic_row_bytes;
    m_area->supervisor().charge(ArrayArea::copy_profile(from, to, bytes));
    emu::CoreStorage& core = m_area->storage();
    const auto view = core.view(from, bytes);
    const std::vector<std::uint8_t> moved(view.begin(), view.end());
    core.store_bytes(to, moved);
}

int UpicArray::insert_point(int row, const UpicPoint& point) {
    const Entry called(*m_area, Group::array_io);
    const int nu = rows_used();
    if (row < first_flesh_row() || row > nu + 1) {
        throw ArrayError("UPIC " + m_area->name(m_handle) + ": a point cannot be inserted at row " +
                         std::to_string(row) + " (flesh rows " + std::to_string(first_flesh_row()) +
                         "-" + std::to_string(nu + 1) + ")");
    }
    // add_point checks the point, grows when needed and writes the new last row; the rows from
    // `row` on then move down over it, and the point goes into `row`.
    const int last = add_point(point);
    if (row == last) {
        return row;
    }
    move_rows(row, row + 1, last - row);
    write_row(row, point);
    return row;
}

void UpicArray::delete_point(int row) {
    const Entry called(*m_area, Group::array_io);
    if (row >= 2 && row <= hinges_used() + 1) {
        throw HingeDeletionRefused();
    }
    const int nu = rows_used();
    if (row < first_flesh_row() || row > nu) {
        throw ArrayError("UPIC " + m_area->name(m_handle) + ": row " + std::to_string(row) +
                         " is no flesh point (flesh rows " + std::to_string(first_flesh_row()) +
                         "-" + std::to_string(nu) + ")");
    }
    move_rows(row + 1, row, nu - row);
    const std::uint32_t last = row_address(nu);
    m_area->supervisor().charge(ArrayArea::clear_profile(last, upic_row_bytes));
    m_area->storage().fill(last, upic_row_bytes, 0);
    set_header(rows_allowed(), static_cast<std::uint16_t>(nu - 1), hinges_allowed(), hinges_used());
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

UpicArray UpicArray::copy(ArrayArea& area, const UpicArray& source, const ArrayName& name) {
    const Entry called(area, Group::array_io);
    const std::uint16_t nu = source.rows_used();
    const std::uint32_t bytes = std::uint32_t{nu} * upic_row_bytes;
    const ArrayHandle handle = area.allocate(ArrayKind::upic, name, bytes, upic_row_bytes);
    // The source's address is taken after the allocation, which may have compacted the area.
    const std::uint32_t from = area.address(source.handle());
    const std::uint32_t to = area.address(handle);
    area.supervisor().charge(ArrayArea::copy_profile(from, to, bytes));
    const auto view = area.storage().view(from, bytes);
    const std::vector<std::uint8_t> rows(view.begin(), view.end());
    area.storage().store_bytes(to, rows);
    area.storage().store_u16(to, nu); // NA = NU
    return {area, handle};
}

int UpicArray::add_point(const UpicPoint& point) {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::row_store(*m_area, upic_row_bytes);
    int na = rows_allowed();
    const int nu = rows_used();
    if (nu >= na) {
        // R-U4: copy into a larger array; every row keeps its number.
        const int new_na = na + flesh_growth(na);
        if (new_na > max_rows) {
            throw ArrayError("UPIC " + m_area->name(m_handle) + " cannot grow past 32767 rows");
        }
        const CopySegment all{0, 0, static_cast<std::uint32_t>(nu) * upic_row_bytes};
        m_area->grow(m_handle, static_cast<std::uint32_t>(new_na) * upic_row_bytes, {&all, 1});
        na = new_na;
        set_header(static_cast<std::uint16_t>(na), static_cast<std::uint16_t>(nu), hinges_allowed(),
                   hinges_used());
    }
    const int row = nu + 1;
    write_row(row, point);
    set_header(static_cast<std::uint16_t>(na), static_cast<std::uint16_t>(row), hinges_allowed(),
               hinges_used());
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
    return row;
}

int UpicArray::add_hinge(const UpicPoint& point) {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::row_store(*m_area, upic_row_bytes);
    int na = rows_allowed();
    int nu = rows_used();
    int ha = hinges_allowed();
    const int hu = hinges_used();
    if (hu >= ha) {
        // R-U4, the slow case: HA + 4, NA + 4. Rows 1..HU+1 keep their numbers, the free
        // slots grow, the flesh moves down by the hinge increase.
        const int new_na = na + hinge_growth;
        const int new_ha = ha + hinge_growth;
        if (new_na > max_rows) {
            throw ArrayError("UPIC " + m_area->name(m_handle) + " cannot grow past 32767 rows");
        }
        const std::uint32_t flesh_bytes = static_cast<std::uint32_t>(nu - ha - 1) * upic_row_bytes;
        const CopySegment plan[] = {
            {0, 0, static_cast<std::uint32_t>(hu + 1) * upic_row_bytes},
            {static_cast<std::uint32_t>(ha + 1) * upic_row_bytes,
             static_cast<std::uint32_t>(new_ha + 1) * upic_row_bytes, flesh_bytes},
        };
        m_area->grow(m_handle, static_cast<std::uint32_t>(new_na) * upic_row_bytes, plan);
        na = new_na;
        nu += hinge_growth;
        ha = new_ha;
        set_header(static_cast<std::uint16_t>(na), static_cast<std::uint16_t>(nu),
                   static_cast<std::uint16_t>(ha), static_cast<std::uint16_t>(hu));
    }
    const int row = hu + 2;
    write_row(row, point);
    set_header(static_cast<std::uint16_t>(na), static_cast<std::uint16_t>(nu),
               static_cast<std::uint16_t>(ha), static_cast<std::uint16_t>(hu + 1));
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
    return row;
}

void UpicArray::delete_hinge(int /*row*/) {
    throw HingeDeletionRefused();
}

} // namespace anim
