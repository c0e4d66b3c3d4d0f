// What the array routines charge for the work they do on headers and rows when the code does
// not read core through emu::ChargedCore: each a reconstructed instruction mix of the FORTRAN
// a 1972 routine would have been (docs/cost-model.md, "The array routines").
#pragma once

#include <cstdint>

namespace anim {

class ArrayArea;

namespace charges {

// A header's counts loaded and checked (NA, NU, HA/NKA, HU/NKU): 4 LH, 2 CH, 2 BC.
void header(const ArrayArea& area);
// A row of `bytes` written at a computed address (MH, AR, then the word loop of the move).
void row_store(const ArrayArea& area, std::uint32_t bytes);
// An array of `bytes` copied out of core into a buffer (the move, as the Model 44 has no MVC).
void copy_out(const ArrayArea& area, std::uint32_t bytes);
// `rows` rows compared by their six-character name: per row C, CH, two BC not taken and BXLE.
void name_search(const ArrayArea& area, std::uint64_t rows);
// `rows` rows each checked for one halfword field: per row LH, CH, BC not taken, BXLE.
void field_check(const ArrayArea& area, std::uint64_t rows);

} // namespace charges
} // namespace anim
