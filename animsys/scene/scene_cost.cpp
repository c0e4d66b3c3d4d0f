// The activity interpreter's hand-charged instruction profiles (scene_cost.h), for thesis chapter
// 3 section D's activities and control curves (l. 3375-3740). Reconstructed:
// what the FORTRAN IV (G) compiler would have made of the obvious loops, general registers for
// counts and addresses, F0-F6 for REAL*4 values (docs/cost-model.md, "Charged by hand").
//
// R-T1, the frame of the sequence shown (K = F - F0 ...):
//       LH    R2,F          the scene frame
//       SH    R2,F0         K = F - F0
//   cyclic:  SRDA R2,32 ; D R2,N ; LA R3,1(R2)      MOD(K, N) + 1 (the remainder in R2)
//   frozen:  LA R3,1(R2) ; CH R3,N ; BC ; LH R3,N   MIN(K + 1, N)
//
// R-T2, the enclosing rectangle of a UPIC's rows (the flesh, HA+2..NU):
//   LOOP  LE    F0,0(R1)      X
//         CE    F0,XMIN ; BC ; (STE F0,XMIN)        and the same for XMAX, then Y:
//         LE    F2,4(R1) ...
//         LA    R1,10(R1)
//         BCT   R4,LOOP
// Each BC is charged taken (the store skipped) or not (the new bound stored), as it goes.
//
// R-C1, R-C2, a running sum over a curve (SER F0,F0 first):
//   LOOP  AE    F0,0(R1)      X (a TCC's DX, an RCC's Dtheta)
//         AE    F2,4(R1)      Y (a TCC only)
//         LA    R1,10(R1)     (4 for an RCC or SCC)
//         BCT   R4,LOOP
// An even-numbered TCC row's X and Y are moved through an aligned temporary first (two LH/STH
// pairs each), as the picture loops do (animsys/picture/geometry_cost.cpp).
#include "animsys/scene/scene_cost.h"

namespace anim::scene {

using emu::Op;

std::vector<emu::OpCount> frame_choice_profile(bool cyclic) {
    if (cyclic) {
        return {{Op::LH, 1}, {Op::SH, 1}, {Op::SRDA, 1}, {Op::D, 1}, {Op::LA, 1}};
    }
    // The BC is counted not taken and the LH of N with it: the longer path, taken as the one
    // charged so that the profile does not depend on the value.
    return {{Op::LH, 2}, {Op::SH, 1}, {Op::LA, 1}, {Op::CH, 1}, {Op::BC_not_taken, 1}};
}

std::vector<emu::OpCount> rectangle_loop_profile(std::uint64_t aligned_rows,
                                                 std::uint64_t halfword_rows) {
    const std::uint64_t rows = aligned_rows + halfword_rows;
    if (rows == 0) {
        return {};
    }
    std::vector<emu::OpCount> p{{Op::LM, 1}, {Op::LA, rows}, {Op::BCT, rows}};
    if (halfword_rows > 0) {
        // X and Y, each two LH and two STH into the aligned temporary.
        p.push_back({Op::LH, 4 * halfword_rows});
        p.push_back({Op::STH, 4 * halfword_rows});
    }
    return p;
}

std::vector<emu::OpCount> sum_loop_profile(std::uint64_t aligned_rows,
                                           std::uint64_t halfword_rows) {
    return rectangle_loop_profile(aligned_rows, halfword_rows);
}

std::vector<emu::OpCount> misaligned_profile(std::uint64_t rows) {
    if (rows == 0) {
        return {};
    }
    return {{Op::LH, 4 * rows}, {Op::STH, 4 * rows}};
}

std::vector<emu::OpCount> interval_profile(bool held) {
    if (held) {
        return {{Op::L, 1}, {Op::CR, 1}, {Op::BC_not_taken, 1}, {Op::LR, 1}};
    }
    return {{Op::L, 1}, {Op::CR, 1}, {Op::BC_taken, 1}};
}

std::vector<emu::OpCount> search_step_profile() {
    return {{Op::LA, 1}, {Op::C, 1}, {Op::BC_not_taken, 1}};
}

std::vector<emu::OpCount> activity_test_profile() {
    return {{Op::LH, 2}, {Op::CH, 2}, {Op::BC_not_taken, 2}, {Op::LA, 1}};
}

} // namespace anim::scene
