// Cutting a line segment to an upright rectangle (Liang and Barsky, "A New Concept and Method
// for Line Clipping", ACM TOG 3(1), 1984) as the 2250 and CalComp packages' FORTRAN computes it:
// in REAL*4 on the Model 44's unit (real4.h), each instruction charged as it runs, each
// comparison's branch charged by its outcome (docs/cost-model.md, "The packages' arithmetic").
//
// Decisions (reconstructed): an endpoint is recomputed only when its parameter moved (t0 > 0
// or t1 < 1), as a programmer counting instructions would write it, so an endpoint inside the
// rectangle keeps its image bit for bit (X0 + 1.0 * (X1 - X0) need not be X1 in truncating
// arithmetic). A parameter is q / p by DER; the cut point X0 + T * DX by MER and AER.
#pragma once

#include "emulator/hfp/real4.h"

namespace emu {

struct ShortRect {
    Real4 left;
    Real4 bottom;
    Real4 right;
    Real4 top;
    // The rectangle of four REAL*4 constants (rounded as the compiler rounds).
    static ShortRect constant(double left, double bottom, double right, double top);
};

struct ShortPoint {
    Real4 x;
    Real4 y;
    friend constexpr bool operator==(ShortPoint, ShortPoint) = default;
};

// Whether the point is inside or on the edge: four CE (storage operands) and their branches.
bool short_inside(Fpu& fpu, const ShortRect& rect, ShortPoint p);

// Cuts a-b to the rectangle in place; false when nothing of it is inside.
bool short_clip_segment(Fpu& fpu, const ShortRect& rect, ShortPoint& a, ShortPoint& b);

} // namespace emu
