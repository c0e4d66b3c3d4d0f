// The instruction profiles of the picture geometry (geometry_cost.h). Every loop below is
// reconstructed: the thesis gives no code. They are what the FORTRAN IV (G) compiler would have
// made of the obvious REAL*4 loops, with the floating-point registers F0-F6 and the operands in
// storage (RX form: LE, AE, SE, ME, STE). The Model 44 has no MVC (cost_model.h), so nothing is
// moved by a storage-to-storage instruction.
//
// The general point loop, x' = a(x-u) + b(y-v) + e, y' = c(x-u) + d(y-v) + f: R-U6's "translate
// the centre of rotation to the origin, rotate, translate back", the same code for a rotation,
// a scale about a centre and a frame's placement of a limb. A frame's UPIC is first a copy of
// the stored one (the fullword loop of array_area.cpp, which also brings the header and every I
// along), then this loop runs over the copy's rows in use. R1 = row, R4 = rows:
// LOOP  LE    F0,0(R1)         x
//       SE    F0,U             x - u
//       LE    F2,4(R1)         y
//       SE    F2,V             y - v
//       LER   F4,F0
//       ME    F4,A             a(x - u)
//       LER   F6,F2
//       ME    F6,B             b(y - v)
//       AER   F4,F6
//       AE    F4,E             x'
//       ME    F0,C             c(x - u)
//       ME    F2,D             d(y - v)
//       AER   F0,F2
//       AE    F0,F             y'
//       STE   F4,0(R1)
//       STE   F0,4(R1)
//       LA    R1,10(R1)
//       BCT   R4,LOOP          (timed as taken; the one fall-through is not told apart)
// The translation alone is LE, AE, STE for x and for y, LA, BCT; the scale about (u, v) is LE,
// SE, ME, AE, STE for each, LA, BCT. Interpolation runs over a copy of the first picture: for
// x and for y LE F0,XB; SE F0,XA; ME F0,T; AE F0,XA; STE F0,XA; then two LA (the copy's row and
// the second picture's), BCT.
//
// Misaligned rows: in an even-numbered row x and y sit on halfword boundaries, and an RX
// floating-point operand that is not on a fullword boundary is a specification exception. Each
// E operand of such a row is moved through an aligned temporary by LH R0,X; STH R0,T; LH
// R0,X+2; STH R0,T+2 (two LH and two STH), before the load or after the store. In the
// interpolation an operand used twice (XA) is moved once.
//
// SIN and COS are the FORTRAN library's routines (emulator/hfp/fortran_library.h), run on the
// emulated unit with their calling sequences; short_math.cpp gives the caller's statements.
//
// A node of the tree walk: LH FN, SN, BN and HFN; CLI KIND; two branches; BAL and BCR for the
// walk. A frame's node also places its hinge and builds its matrix, executed on the unit
// (pose.cpp gives the statements).
#include "animsys/picture/geometry_cost.h"

namespace anim::geometry {

namespace {

using emu::Op;

void add(std::vector<emu::OpCount>& profile, Op op, std::uint64_t count) {
    if (count == 0) {
        return;
    }
    for (emu::OpCount& c : profile) {
        if (c.op == op) {
            c.count += count;
            return;
        }
    }
    profile.push_back({op, count});
}

struct LoopBody {
    std::vector<emu::OpCount> ops;
    std::uint64_t e_accesses = 0; // E operands in the row(s), each moved by two LH/STH pairs
};

LoopBody body(PointLoop loop) {
    switch (loop) {
    case PointLoop::transform_in_place:
        return {{{Op::LE, 2},
                 {Op::SE, 2},
                 {Op::LER, 2},
                 {Op::ME, 4},
                 {Op::AER, 2},
                 {Op::AE, 2},
                 {Op::STE, 2},
                 {Op::LA, 1},
                 {Op::BCT, 1}},
                4};
    case PointLoop::translate_in_place:
        return {{{Op::LE, 2}, {Op::AE, 2}, {Op::STE, 2}, {Op::LA, 1}, {Op::BCT, 1}}, 4};
    case PointLoop::scale_in_place:
        return {{{Op::LE, 2},
                 {Op::SE, 2},
                 {Op::ME, 2},
                 {Op::AE, 2},
                 {Op::STE, 2},
                 {Op::LA, 1},
                 {Op::BCT, 1}},
                4};
    case PointLoop::interpolate_in_place:
        return {{{Op::LE, 2},
                 {Op::SE, 2},
                 {Op::ME, 2},
                 {Op::AE, 2},
                 {Op::STE, 2},
                 {Op::LA, 2},
                 {Op::BCT, 1}},
                6};
    }
    return {};
}

bool floating_point(Op op) {
    switch (op) {
    case Op::LE:
    case Op::LER:
    case Op::STE:
    case Op::AE:
    case Op::AER:
    case Op::SE:
    case Op::SER:
    case Op::ME:
    case Op::MER:
        return true;
    default:
        return false;
    }
}

} // namespace

std::vector<emu::OpCount> point_fp_profile(PointLoop loop) {
    std::vector<emu::OpCount> profile;
    for (const emu::OpCount& c : body(loop).ops) {
        if (floating_point(c.op)) {
            add(profile, c.op, c.count);
        }
    }
    return profile;
}

std::vector<emu::OpCount> point_loop_profile(PointLoop loop, std::uint64_t aligned_rows,
                                             std::uint64_t halfword_rows) {
    std::vector<emu::OpCount> profile;
    const LoopBody b = body(loop);
    const std::uint64_t rows = aligned_rows + halfword_rows;
    if (rows == 0) {
        return profile;
    }
    add(profile, Op::LM, 1); // the loop's set-up: addresses and count
    for (const emu::OpCount& c : b.ops) {
        if (!floating_point(c.op)) {
            add(profile, c.op, c.count * rows);
        }
    }
    add(profile, Op::LH, 2 * b.e_accesses * halfword_rows);
    add(profile, Op::STH, 2 * b.e_accesses * halfword_rows);
    return profile;
}

std::vector<emu::OpCount> upic_loop_profile(PointLoop loop, int nu, int ha, int hu) {
    std::uint64_t aligned = 0;
    std::uint64_t halfword = 0;
    for (int row = 2; row <= nu; ++row) {
        if (row > hu + 1 && row <= ha + 1) {
            continue; // a free hinge slot: skipped by a second loop over the flesh
        }
        (row % 2 == 1 ? aligned : halfword) += 1;
    }
    return point_loop_profile(loop, aligned, halfword);
}

std::vector<emu::OpCount> node_profile() {
    return {{Op::LH, 4}, {Op::CLI, 1}, {Op::BC_taken, 2}, {Op::BAL, 1}, {Op::BCR_taken, 1}};
}

std::vector<emu::OpCount> name_compare_profile(std::uint64_t compares) {
    if (compares == 0) {
        return {};
    }
    return {{Op::L, compares},
            {Op::C, compares},
            {Op::LH, compares},
            {Op::CH, compares},
            {Op::BC_not_taken, compares}};
}

std::vector<emu::OpCount> lookup_profile(std::uint64_t blocks, std::uint64_t candidates) {
    std::vector<emu::OpCount> profile;
    add(profile, Op::L, blocks + 3 * candidates);
    add(profile, Op::CLI, blocks);
    add(profile, Op::BC_not_taken, blocks + 4 * candidates);
    add(profile, Op::A, blocks);
    add(profile, Op::C, 3 * candidates);
    add(profile, Op::LH, candidates);
    add(profile, Op::CH, candidates);
    return profile;
}

std::vector<emu::OpCount> column_sum_profile(std::uint64_t columns) {
    if (columns == 0) {
        return {};
    }
    return {{Op::LA, columns}, {Op::BCT, columns}};
}

} // namespace anim::geometry
