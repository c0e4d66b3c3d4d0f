// The angle table, a typed view over its bytes in emulated core: thesis chapter 3 (fig 3.11, fig
// 3.12; l. 2645-2829: segment names, key-frame columns, the reserved words XAXIS, YAXIS, ROTATE,
// SCALE, the hinge state) and docs/layouts.md section 4 (R-A1, R-A2). Header H NA, H NU, H NKA,
// H NKU; row r at 8 + (r - 1)(8 + 4 NKA): NAME C6, STATE X (X'00' locked, X'80' free), RKIND X,
// then one short HFP value per key frame (degrees, inches or a factor).
#pragma once

#include "animsys/core/row_table.h"
#include "emulator/hfp/real4.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

// RKIND, byte 7 of a row (layouts.md section 4, project's addition).
enum class AngleRowKind : std::uint8_t { segment = 0, xaxis = 1, yaxis = 2, rotate = 3, scale = 4 };

inline constexpr std::uint8_t angle_state_locked = 0x00;
inline constexpr std::uint8_t angle_state_free = 0x80;

// The row kind NAME gives: a reserved word, or a segment (a B name).
AngleRowKind angle_row_kind(std::string_view name);

class AngleTable {
public:
    // A new table of `rows` rows (NA) and `keys` key-frame columns allowed (NKA); NU = NKU = 0.
    static AngleTable create(ArrayArea& area, std::string_view name, int rows, int keys);
    AngleTable(ArrayArea& area, ArrayHandle handle);
    // The library form (header and NU rows of 8 + 4 NKA bytes) back into core; every field is
    // checked before anything is written.
    static AngleTable load(ArrayArea& area, std::string_view name,
                           std::span<const std::uint8_t> bytes);

    ArrayHandle handle() const { return m_handle; }
    std::uint16_t rows_allowed() const;       // NA
    std::uint16_t rows_used() const;          // NU
    std::uint16_t key_frames_allowed() const; // NKA
    std::uint16_t key_frames_used() const;    // NKU
    std::uint32_t row_width() const { return 8U + 4U * key_frames_allowed(); }

    // A row for a segment (B name) or a reserved word; RKIND is set from the name. Free is
    // refused for a reserved row (its STATE is 0), and so is a name already in the table. The
    // new row's values are 0 (1.0 in a SCALE row: no change). Grows by copy when NU = NA.
    int add_row(std::string_view name, bool free_hinges = false);
    // A key-frame column after the last (NKU + 1): 0 in every row, 1.0 in SCALE rows. When NKU
    // = NKA the table is copied with NKA' = NKA + max(NKA / 2, 4): every row is re-laid.
    int add_key_frame();
    // The row of a name; 0 when it has none.
    int find(std::string_view name) const;

    std::string name(int row) const;
    AngleRowKind row_kind(int row) const;
    bool free_hinges(int row) const;
    void set_free_hinges(int row, bool free_hinges);
    // V(k), k = 1..NKU: stored rounded; read back exactly.
    double value(int row, int key) const;
    // The same as the short image in core, for the REAL*4 arithmetic.
    emu::Real4 value_e(int row, int key) const;
    void set_value(int row, int key, double value);
    // A computed value (a measured angle, R-Q5) stored as the arithmetic left it.
    void set_value_e(int row, int key, emu::Real4 value);

    std::uint32_t row_address(int row) const;
    // The library form: the header and rows 1..NU, packed.
    std::vector<std::uint8_t> item_bytes() const;

private:
    std::uint32_t value_address(int row, int key) const;
    void check_row(int row) const;
    std::string what() const;
    void grow(int rows, int keys);
    void mark_modified();

    ArrayArea* m_area;
    ArrayHandle m_handle;
};

} // namespace anim
