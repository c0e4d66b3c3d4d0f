// The shared base of the thesis's fixed-row tables in core: docs/layouts.md sections 5, 7, 8, 9
// (RCC/SCC) and 10 - an 8-byte header (H NA, H NU, H third, H 0) and NA rows of one width, in an
// array of the array area (section 13). The third halfword is the row width (sequence, activity,
// camera and film tables) or the curve KIND (RCC, SCC). The library form is the header and rows
// 1..NU, packed (section 0, "on disk"). Also the field helpers every table view uses: C6 names
// and short HFP values (section 0), always read and written in emulated core.
#pragma once

#include "animsys/core/array_area.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

using C6 = std::array<std::uint8_t, 6>;

inline constexpr std::uint32_t table_header_bytes = 8;

// C6 of six blanks (X'40'), the "none" of every optional name field.
C6 blank_c6();
bool is_blank_c6(std::span<const std::uint8_t> bytes);
// True when the six bytes are a name c6_name would write (A-Z first, then A-Z or 0-9, blank
// padded); `blank_ok` admits six blanks, `system_ok` a leading '*'.
bool is_c6_name(std::span<const std::uint8_t> bytes, bool blank_ok, bool system_ok = false);
// c6_name, or six blanks for an empty name when blank_ok. The ArrayError of c6_name is rethrown
// naming the item and field: "<what>: <field>: NAME ... IS LONGER THAN 6 CHARACTERS".
C6 c6_field(std::string_view name, bool blank_ok, const std::string& what,
            const std::string& field);

// Short HFP, rounded as typed and card input is (layouts.md section 0). A value that
// overflows the short format (or is not finite) is refused with an ArrayError naming the field.
std::uint32_t e_bits(double value, const std::string& what, const std::string& field);
// Stored E as the layouts require: normalised, or a true zero (all 32 bits 0).
bool is_stored_e(std::uint32_t bits);

// Big-endian field access in a host row (library form or a row built before it is stored).
std::uint16_t get_u16(std::span<const std::uint8_t> row, std::size_t offset);
std::uint32_t get_u32(std::span<const std::uint8_t> row, std::size_t offset);
void put_u16(std::span<std::uint8_t> row, std::size_t offset, std::uint16_t value);
void put_u32(std::span<std::uint8_t> row, std::size_t offset, std::uint32_t value);
void put_c6(std::span<std::uint8_t> row, std::size_t offset, const C6& name);
C6 get_c6(std::span<const std::uint8_t> row, std::size_t offset);
// C6 as text for a message: the name, or X'..' hex when the bytes are not characters.
std::string c6_display(std::span<const std::uint8_t> bytes);

// A picture named in a table: a UPIC as A, B (A blank for a standalone UPIC), or a SPIC or frame
// set as name, blank (layouts.md sections 1 and 5). Also the camera mask, a UPIC (section 8).
struct PicName {
    std::string a{};
    std::string b{};
    friend bool operator==(const PicName&, const PicName&) = default;
};

// The 8-byte-header table. A view: the array area holds every byte; this holds the handle.
class RowTable {
public:
    ArrayHandle handle() const { return m_handle; }
    std::uint16_t rows_allowed() const; // NA
    std::uint16_t rows_used() const;    // NU
    std::uint16_t row_width() const { return m_width; }
    // The core address of row r (1 first, 1 <= r <= NA); valid until the next allocation.
    std::uint32_t row_address(int row) const;
    // The library form: the 8-byte header and rows 1..NU, packed.
    std::vector<std::uint8_t> item_bytes() const;

protected:
    RowTable(ArrayArea& area, ArrayHandle handle, ArrayKind kind, std::uint16_t width);
    // A new table of `rows` rows (NA), NU = 0, the third halfword `third`.
    static ArrayHandle create_table(ArrayArea& area, ArrayKind kind, const ArrayName& name,
                                    int rows, std::uint16_t width, std::uint16_t third);
    // Checks a library form's header (NA, NU, the third halfword, the zero halfword, the
    // length) and throws emu::InputError naming `what`; returns NU. Nothing is written.
    static int check_item_header(std::span<const std::uint8_t> bytes, std::uint16_t third,
                                 const char* third_field, const std::string& what);
    // Allocates the table with the item's NA and copies the item into it (after the caller has
    // validated every row). The block is flagged "a library copy exists".
    static ArrayHandle store_item(ArrayArea& area, ArrayKind kind, const ArrayName& name,
                                  std::span<const std::uint8_t> bytes, std::uint16_t width);

    std::vector<std::uint8_t> row_bytes(int row) const;
    // Rows 1..n of the table (n <= NU) as one host string, to re-lay the table.
    std::vector<std::uint8_t> rows_bytes(int first, int count) const;
    // Writes whole rows from `first`; the rows must lie within NA.
    void write_rows(int first, std::span<const std::uint8_t> rows);
    // Copies into a larger array (R-U4) when fewer than `rows` rows are allowed:
    // NA' = max(NA + max(NA / 2, 4), rows); the header and rows 1..NU keep their offsets.
    void make_room(int rows);
    void set_rows_used(int nu);
    // Zeroes rows from..NA (what a table leaves past NU).
    void clear_rows_from(int from);
    // The table's rows become `rows` (whole rows): room made, written, NU set, the rest zeroed.
    void replace_rows(std::span<const std::uint8_t> rows);
    void mark_modified();
    std::string what() const; // "ACTIVITY TABLE SCENE1"
    ArrayArea& area() const { return *m_area; }

private:
    ArrayArea* m_area;
    ArrayHandle m_handle;
    std::uint16_t m_width;
};

// "ACTIVITY TABLE SCENE1": the item as messages name it.
std::string item_what(ArrayKind kind, const ArrayName& name);

} // namespace anim
