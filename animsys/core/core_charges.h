// What the array routines charge for the work they do on headers and rows when the code does
// not read core through emu::ChargedCore: each a reconstructed instruction mix of the FORTRAN
// a 1972 routine would have been (docs/cost-model.md, "The array routines").
#pragma once

#include <cstdint>

namespace emu {
class Supervisor;
}

namespace anim {

class ArrayArea;

namespace charges {

// A header's counts loaded and checked (NA, NU, HA/NKA, HU/NKU): 4 LH, 2 CH, 2 BC.
void header(const ArrayArea& area);
// A row of `bytes` written at a computed address (MH, AR, then the word loop of the move).
void row_store(const ArrayArea& area, std::uint32_t bytes);
// An array of `bytes` copied out of core into a buffer (the move, as the Model 44 has no MVC).
void copy_out(const ArrayArea& area, std::uint32_t bytes);
// An item of `bytes` moved from the library's I/O buffer into its array (the same move).
void copy_in(const ArrayArea& area, std::uint32_t bytes);
// `rows` rows compared by their six-character name: per row C, CH, two BC not taken and BXLE.
void name_search(const ArrayArea& area, std::uint64_t rows);
// `rows` rows each checked for one halfword field: per row LH, CH, BC not taken, BXLE.
void field_check(const ArrayArea& area, std::uint64_t rows);

// The work of the routines that handle host copies of core data (docs/cost-model.md, "The rest
// of the animation system's work"); each charges `supervisor` the named mix scaled by its count.

// A sequence entry of `rows` rows (1-3) decoded into the program's fields, every field checked:
// CODE and P (IC, IC), NAME tested for X'FF' (CLI), the code table (SLL, L, LTR), the row count
// (CH), 4 BC not taken; per continuation row X'FF' and ORD (2 CLI, 2 BC not taken); per slot
// (3 rows - 1) L, LH, ST, STH and its CLI, BC not taken.
void sequence_decode(emu::Supervisor& supervisor, std::uint64_t rows);
// The same entry encoded into its rows: STC of CODE and P, IC, the code table (L, LTR), the
// row count (CH), 3 BC not taken; per continuation row MVI X'FF' and STC of ORD; per slot as
// the decode.
void sequence_encode(emu::Supervisor& supervisor, std::uint64_t rows);
// `names` six-character names compared with one held in registers: C, CH, 2 BC not taken, BXLE
// a name (the array routines' name search).
void names_compared(emu::Supervisor& supervisor, std::uint64_t names);
// `rows` rows whose kind byte is tested and, for `kept` of them, the name moved into a list:
// per row IC, CLI, BC not taken, BXLE; per name kept L, LH, ST, STH.
void rows_listed(emu::Supervisor& supervisor, std::uint64_t rows, std::uint64_t kept);

// What a check of an item read from a library examined (FrameSetDirectory::check_item, a UPIC
// array's UpicArray::check_item).
struct ItemExamined {
    std::uint64_t frames = 0;    // directory entries (OFF(k)) and frames' lengths checked
    std::uint64_t headers = 0;   // structured frames' headers (TREE, NUP)
    std::uint64_t trees = 0;     // SPIC arrays (NA, NU, CP)
    std::uint64_t tree_rows = 0; // their rows' KIND tested
    std::uint64_t arrays = 0;    // UPIC arrays' headers (NA, NU, HA, HU, halfword 5)
    std::uint64_t upic_rows = 0; // their rows (X and Y normalised, I)
};
// The check's mix: a directory header (when there are frames) 2 LH, L, 3 CH, 2 CR, 5 BC not
// taken; a frame L, 2 CLR, 3 BC not taken, LR, CR, BXLE; a frame header 2 LH, 2 CH, 2 BC not
// taken; a tree 2 LH, L, 2 CR, LTR, 4 BC not taken; a tree row IC, CLI, BC not taken, BXLE; a
// UPIC header 5 LH, 7 CH, LTR, 8 BC not taken; a UPIC row 2 L, 4 N, LH, CH, 6 BC not taken,
// BXLE.
void item_check(emu::Supervisor& supervisor, const ItemExamined& examined);

} // namespace charges
} // namespace anim
