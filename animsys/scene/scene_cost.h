// What the activity interpreter's loops cost on the Model 44 besides their floating-point
// instructions (thesis chapter 3 section D, l. 3375-3740; docs/scenes.md, docs/cost-model.md
// "Charged by hand"). The thesis gives no code; each loop is written out in scene_cost.cpp as
// the FORTRAN IV (G) compiler would have left it. The floating-point instructions are executed
// on the emulated unit (animsys/picture/short_math.h), which charges each as it runs; these
// profiles hold the rest: addresses, counts, branches and the halfword moves of misaligned E
// operands (the even-numbered rows of a UPIC, TCC or ACC, docs/layouts.md section 0).
#pragma once

#include "emulator/cpu/cost_model.h"

#include <cstdint>
#include <vector>

namespace anim::scene {

// R-T1: the sequence frame an activity shows, K = F - F0 then MOD(K, N) + 1 (cyclic) or
// MIN(K + 1, N) (frozen on the last frame).
std::vector<emu::OpCount> frame_choice_profile(bool cyclic);
// R-T2: the enclosing-rectangle loop over the rows of one UPIC, `aligned_rows` odd-numbered and
// `halfword_rows` even-numbered: set-up, LA and BCT a row, the moves of X and Y of an
// even-numbered row. The four CE and their BC are charged as they go.
std::vector<emu::OpCount> rectangle_loop_profile(std::uint64_t aligned_rows,
                                                 std::uint64_t halfword_rows);
// R-C1, R-C2: a running sum over a curve's stored values (a TCC's or ACC's differences, X and Y
// each; an RCC's steps): set-up, LA and BCT a value, the moves of a misaligned row.
std::vector<emu::OpCount> sum_loop_profile(std::uint64_t aligned_rows, std::uint64_t halfword_rows);
// The X and Y of `rows` even-numbered rows used outside a loop, moved through the aligned
// temporary: two LH and two STH each.
std::vector<emu::OpCount> misaligned_profile(std::uint64_t rows);
// R-C2: K = IFIX(U) held to the last interval: L, CR, BC and, when held, LR.
std::vector<emu::OpCount> interval_profile(bool held);
// R-C3: one step of the search along the TCC for the tie-down point's place: the interval's
// counter and the branches around the CE (charged as it goes): LA, C, BC.
std::vector<emu::OpCount> search_step_profile();
// One activity of the table looked at for a frame: F0 and FF against the frame (LH, CH, BC
// twice) and the row's address moved on (LA).
std::vector<emu::OpCount> activity_test_profile();

} // namespace anim::scene
