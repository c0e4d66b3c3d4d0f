// What the LOAD job's own checks and builds execute besides the routines they call (the index
// searches, the views' row stores): each a reconstructed instruction mix of the FORTRAN the 1972
// loader would have been, scaled by the real count (docs/cost-model.md, "The rest of the
// animation system's work", the rows of the deck loader). Internal to animsys/batch.
#pragma once

#include <cstdint>

namespace emu {
class Supervisor;
}

namespace anim::batch::loader_charges {

// `entries` entries of the program's table of items checked (index code, NAME, NAME2), or of an
// item's list of references, compared with the one asked for: CLI, 2 C, 2 CH, 3 BC not taken
// and BXLE an entry.
void items_compared(emu::Supervisor& s, std::uint64_t entries);
// An entry written into that table (a deck item, an index row found, or a search that found
// nothing): STC of the index, 2 ST and 2 STH of the names, 2 STC (in the deck, KIND), 4 STH
// (HU, NF, NKU, last frame), ST of the index row, then the count LH, AH, STH.
void entry_written(emu::Supervisor& s);
// `kinds` allowed kinds compared with the referee's KIND, up to the one it is: CLI, BC not
// taken, BXLE a kind.
void kinds_compared(emu::Supervisor& s, std::uint64_t kinds);
// A reference added to the item's list: STC, 2 ST, 2 STH, then the count LH, AH, STH.
void reference_listed(emu::Supervisor& s);
// An item of the same name found in the library and checked for replacing: TM (in the deck),
// CLI (the REPLACE option), CLI (KIND), TM (on tape), LH and LTR of REFS, 6 BC not taken, and
// MVI marking the entry free.
void replace_checked(emu::Supervisor& s);
// `fields` one-byte fields or flags tested (a name slot blank, a node a label, a picture's
// form): CLI, BC not taken each.
void fields_tested(emu::Supervisor& s, std::uint64_t fields);
// `hinges` hinge rows checked against the father's HU + 1: 2 LH, LA, AR, CR, BC not taken each.
void hinges_checked(emu::Supervisor& s, std::uint64_t hinges);
// `halfwords` index-specific halfwords filled from the array's header when the item is filed:
// LH, STH each.
void specific_filled(emu::Supervisor& s, std::uint64_t halfwords);
// `rows` film rows' frame counts summed (the film's total frames): LH, AR, BXLE each.
void frames_summed(emu::Supervisor& s, std::uint64_t rows);
// `names` six-character names kept in a list (a scene's activities so far): L, LH, ST, STH each.
void names_kept(emu::Supervisor& s, std::uint64_t names);
// `values` converted card values (E bits) stored at their computed place in an array (an angle
// table's V(k), a value curve's V(n)): L, MH, AR, ST each.
void values_stored(emu::Supervisor& s, std::uint64_t values);

} // namespace anim::batch::loader_charges
