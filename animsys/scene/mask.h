// Masks over the lens: thesis chapter 3 section E, l. 3994-3998 (R-K2: "the possibility of
// inserting a "mask" over the lens (any portion of the mask outside the envelope is of course
// wasted or unused) and this is simply any closed curve (a UPIC) - the name of which is stored in
// the continuation row at column 6 - which can act as a window", fig 3.24 lost). docs/scenes.md,
// "Masks", gives the rules and their limits.
//
// Reconstructed: the mask is one closed polygon in lens inches (the rest window's coordinates,
// so it moves, turns and scales with the camera); a line is clipped to it as a 1972 package
// without a clipping display would have done it in FORTRAN, for any polygon, convex or not: the
// segment's crossings with every edge of the mask (the parametric intersection, two cross
// products and a DE each), sorted, and each piece between two crossings kept when its midpoint is
// inside (the crossing-number test, a ray towards +x). REAL*4 on the unit, charged.
#pragma once

#include "animsys/core/upic_array.h"
#include "animsys/picture/short_math.h"

#include <string>
#include <vector>

namespace anim::scene {

using emu::Real4;

// A mask is closed: at least four flesh points (a triangle and its return), the first a move
// and every later one a line (one curve), the last point the first one, image for image.
// emu::InputError `where` + "MASK A.B, ROW r: ..." otherwise. Routine of the SCENE segment.
void check_mask(ArrayArea& area, ArrayHandle mask, const std::string& where);

// One piece of a segment inside the mask, as fractions of it (0 <= t0 < t1 <= 1) and its ends.
struct MaskPiece {
    Real4 t0, t1;
    UpicArray::PointE from, to;
};

// The mask's corners (its flesh points in order, the last the first), read once from core.
struct MaskOutline {
    std::vector<UpicArray::PointE> corners;
};
MaskOutline read_mask(ArrayArea& area, ArrayHandle mask);

// R-K2: the pieces of segment a-b inside the mask, in order along it. A piece along an edge of
// the mask (parallel to it) is kept or dropped by its midpoint: the boundary's points count as
// the test finds them. Routine of the SCENE segment.
std::vector<MaskPiece> clip_segment(ArrayArea& area, const MaskOutline& mask, UpicArray::PointE a,
                                    UpicArray::PointE b);

// Every line of the UPIC's flesh clipped to the mask, the UPIC rewritten in place: each kept
// piece drawn (I as its line's), a move before a piece that does not start where the last one
// ended. Returns the lines cut or dropped. Routine of the SCENE segment.
int clip_upic(ArrayArea& area, const MaskOutline& mask, ArrayHandle upic);

} // namespace anim::scene
