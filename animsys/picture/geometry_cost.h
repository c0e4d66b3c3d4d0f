// What the picture geometry costs on the Model 44: the instruction profiles of the loops that
// transform UPIC points, walk SPIC trees and call the FORTRAN library's SIN and COS, charged on
// the cost model (emulator/cpu/cost_model.h, docs/cost-model.md) through the supervisor, so that
// a frame's emulated CPU time is a measured figure. The thesis gives no code for its geometry
// (chapter 3, "treated as a rotation of ANGT(I,J) degrees about the UPICS's pivot point",
// l. 2810-2812); the loops are reconstructed, each written out in geometry_cost.cpp as the
// FORTRAN IV (G) compiler would have left it. The floating-point instructions of each loop are
// not in these profiles: they are executed on the emulated unit (short_math.h), which charges
// each as it runs; the profiles hold the rest (addresses, counts, branches, halfword moves).
#pragma once

#include "emulator/cpu/cost_model.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <vector>

namespace anim::geometry {

// The point loops. Each handles one 10-byte UPIC row (x, y, I).
enum class PointLoop : std::uint8_t {
    transform_in_place,   // x' = a(x-u) + b(y-v) + e, y' = c(x-u) + d(y-v) + f (R-U6)
    translate_in_place,   // x' = x + dx, y' = y + dy
    scale_in_place,       // x' = u + s(x-u), y' = v + s(y-v)
    interpolate_in_place, // p = pa + t(pb - pa), pa in place (a copy of the first picture)
};

// The loop's own instructions for `aligned_rows` odd-numbered rows (x and y on fullword
// boundaries) and `halfword_rows` even-numbered rows (x and y on halfword boundaries: every E
// operand goes through an aligned temporary by two LH/STH pairs, as upic_array.cpp explains):
// the set-up, LA and BCT, and those moves.
std::vector<emu::OpCount> point_loop_profile(PointLoop loop, std::uint64_t aligned_rows,
                                             std::uint64_t halfword_rows);
// The floating-point instructions of one row of the loop, as listed in geometry_cost.cpp: what
// the emulated unit executes for it (a test holds the two to each other).
std::vector<emu::OpCount> point_fp_profile(PointLoop loop);
// Rows 2..nu of a UPIC of HA hinges allowed and HU used, the free hinge slots skipped: the
// profile of `loop` over every row in use.
std::vector<emu::OpCount> upic_loop_profile(PointLoop loop, int nu, int ha, int hu);

// One node of a SPIC tree walk: FN, SN, BN and HFN fetched, KIND tested, the walk's BAL and
// BCR (a node's arithmetic, where it has any, is executed on the unit).
std::vector<emu::OpCount> node_profile();
// One compare of a 6-byte name (a table row against a node row): L, C, LH, CH and a branch.
std::vector<emu::OpCount> name_compare_profile(std::uint64_t compares);
// The search of the array area's chain for an array by kind and name: per block walked L LEN,
// CLI KIND and a branch; per block of the kind asked for, the 12 name bytes and the frame.
std::vector<emu::OpCount> lookup_profile(std::uint64_t blocks, std::uint64_t candidates);
// A reserved row's running total over key frames 1..k: LA and BCT per column (the AE or ME
// of each is executed on the unit).
std::vector<emu::OpCount> column_sum_profile(std::uint64_t columns);

} // namespace anim::geometry
