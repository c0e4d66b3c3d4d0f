// The UPIC array, a typed view over its bytes in emulated core: thesis section 3 (the UPIC array,
// l. 2063-2107: the header row of halfwords, the 10-byte point rows, the copy rule; l. 2447-2490:
// slow hinge addition, hinges never deleted) and docs/layouts.md section 2 (R-U1-R-U4, R-S8).
// Row 1 is the header (NA, NU, HA, HU, 0), row 2 the pivot, rows 3..HU+1 the attachment
// points, rows HU+2..HA+1 free hinge slots, flesh from row HA+2. Nothing is kept on the host:
// every count and every point is read from and written to core through the array area.
#pragma once

#include "animsys/core/array_area.h"
#include "emulator/hfp/hfp.h"
#include "emulator/hfp/real4.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

inline constexpr std::uint16_t upic_row_bytes = 10;

// R-S8: "never allow him to delete a hinge" (l. 2490); FMT4 button 11's answer.
class HingeDeletionRefused : public std::runtime_error {
public:
    HingeDeletionRefused() : std::runtime_error("HINGES ARE NEVER DELETED") {}
};

struct UpicPoint {
    double x = 0.0; // inches
    double y = 0.0;
    std::int16_t intensity = 0;
};

class UpicArray {
public:
    // A new UPIC A.B with room for `points` flesh points and `hinges` hinges, the pivot
    // included (HA = max(hinges, 1)); NA = 1 + HA + points. The pivot is (0, 0), HU = 1.
    static UpicArray create(ArrayArea& area, std::string_view a, std::string_view b,
                            std::uint16_t points, std::uint16_t hinges);
    // The same for an array in UPIC form of another kind: a TCC or an ACC (layouts.md section
    // 9, "TCC's are stored in the same form as UPIC'S", l. 3738-3740).
    static UpicArray create(ArrayArea& area, ArrayKind kind, std::string_view a, std::string_view b,
                            std::uint16_t points, std::uint16_t hinges);
    // A view over a UPIC, TCC or ACC already in the area.
    UpicArray(ArrayArea& area, ArrayHandle handle);
    // The library form (rows 1..NU, packed; layouts.md section 0) back into core. Checked before
    // anything is written (emu::InputError naming the array, the row and the field): the length
    // against NU, NU <= NA, 1 <= HU <= HA (HA = HU = 1 for a TCC or ACC), the zero halfword,
    // intensities (hinges 0 or 1, flesh 0 or more), free hinge slots zero, normalised E.
    static UpicArray load(ArrayArea& area, std::string_view a, std::string_view b,
                          std::span<const std::uint8_t> bytes, ArrayKind kind = ArrayKind::upic);
    // The checks of load alone, for an array inside a larger item (a frame set's frame);
    // `what` names it in the messages.
    static void check_item(std::span<const std::uint8_t> bytes, ArrayKind kind,
                           const std::string& what);
    // The library form: rows 1..NU.
    std::vector<std::uint8_t> item_bytes() const;

    ArrayHandle handle() const { return m_handle; }
    ArrayArea& area() const { return *m_area; }

    // The header row (row 1), read from core.
    std::uint16_t rows_allowed() const;   // NA
    std::uint16_t rows_used() const;      // NU
    std::uint16_t hinges_allowed() const; // HA
    std::uint16_t hinges_used() const;    // HU

    // FMT2/FMT8 counts (layouts.md section 2): NU - 1 - (HA - HU) and NA - 1 - (HA - HU).
    int point_count() const;
    int points_allowed() const;
    int flesh_count() const; // NU - 1 - HA
    static constexpr int pivot_row = 2;
    int first_flesh_row() const { return hinges_allowed() + 2; }

    // A row in use (the pivot, a used hinge or a flesh row). Refused for the header, a free
    // hinge slot or a row past NU.
    UpicPoint point(int row) const;
    // The same row's X and Y as the short images in core, for the REAL*4 arithmetic.
    struct PointE {
        emu::Real4 x;
        emu::Real4 y;
    };
    PointE point_e(int row) const;
    // Stores a computed X and Y (the results of the arithmetic, images as they are) into a
    // row in use; its I is kept.
    void set_point_e(int row, PointE point);
    // Moves a point or a hinge in place (R-U4, "move a point or a hinge"): the row is kept.
    // The point is typed or card input, rounded to short (layouts.md section 0); a computed
    // coordinate is stored as the arithmetic left it, by set_point_e.
    void set_point(int row, const UpicPoint& point);

    // A flesh point after the last one; grows the array (R-U4) when NU = NA. Returns its row.
    int add_point(const UpicPoint& point);
    // A hinge into row HU+2; grows the array (HA + 4, NA + 4) when HU = HA. No hinge row moves.
    // Returns its row.
    int add_hinge(const UpicPoint& point);
    // A flesh point into row `row` (HA+2..NU+1): the flesh rows from `row` on move down one row
    // (nothing refers to a flesh row by number); grows (R-U4) when NU = NA. Returns the row.
    int insert_point(int row, const UpicPoint& point);
    // Deletes flesh row `row`: the rows below move up one, the old last row is cleared, NU - 1.
    // A hinge row is refused with HingeDeletionRefused (R-S8), any other row with ArrayError.
    void delete_point(int row);
    // A new array `name` (kind UPIC) holding rows 1..NU of `source` with NA = NU: the COPY
    // that precedes a modification (R-S7) and the start of a computed frame. The move is
    // charged as ArrayArea::copy_profile.
    static UpicArray copy(ArrayArea& area, const UpicArray& source, const ArrayName& name);
    // The library form (rows 1..NU) moved to `address` in core (an item being assembled there),
    // charged as item_bytes's move out.
    void move_item_to(std::uint32_t address) const;
    // R-S8: always refused.
    [[noreturn]] void delete_hinge(int row);

    // The core address of a row (1 first); valid until the next allocation in the area.
    std::uint32_t row_address(int row) const;

private:
    void check_in_use(int row) const;
    void write_row(int row, const UpicPoint& point);
    void move_rows(int from_row, int to_row, int rows);
    void set_header(std::uint16_t na, std::uint16_t nu, std::uint16_t ha, std::uint16_t hu);
    std::uint16_t header(int offset) const;
    std::uint32_t load_e(std::uint32_t address) const;
    void store_e(std::uint32_t address, std::uint32_t bits);

    ArrayArea* m_area;
    ArrayHandle m_handle;
};

} // namespace anim
