// The operations on an unstructured picture: thesis chapter 3 section A (R-U3, R-U5, R-U6:
// "add/delete points, add/delete lines, move point, add hinge, hinges visible/invisible";
// "every rotation translates the centre of rotation to the origin first"), FMT4's buttons (4
// add points, 5 delete points, 6 add lines, 8 move point, 12 add hinge, 13/14 hinges visible /
// invisible; fig A.5) and docs/layouts.md section 2. Every operation works on the UPIC array
// in emulated core through UpicArray and charges its loop on the cost model (geometry_cost.h).
// Coordinates the user gives are rounded to short HFP (input conversion); coordinates the
// program computes are truncated (the 360's arithmetic; layouts.md section 0).
#pragma once

#include "animsys/core/upic_array.h"
#include "animsys/picture/geometry_cost.h"
#include "animsys/picture/short_math.h"

#include <utility>
#include <vector>

namespace anim {

using emu::Real4;

// A map of the table in R-U6's form: the centre (u, v) to the origin, the linear part, then to
// (e, f): x' = a(x-u) + b(y-v) + e, y' = c(x-u) + d(y-v) + f, every element a short number.
struct Affine {
    Real4 a = geometry::short_one, b = geometry::short_zero;
    Real4 c = geometry::short_zero, d = geometry::short_one;
    Real4 u = geometry::short_zero, v = geometry::short_zero;
    Real4 e = geometry::short_zero, f = geometry::short_zero;

    // One point through the map, the statements of `loop` executed (geometry_cost.cpp lists
    // them): transform_in_place the general form; translate_in_place x + e, y + f (a map made
    // by translation()); scale_in_place a(x-u) + e, d(y-v) + f (a map made by scaling()).
    UpicArray::PointE
    apply(emu::Fpu& fpu, UpicArray::PointE p,
          geometry::PointLoop loop = geometry::PointLoop::transform_in_place) const;
    // A rotation counterclockwise about (cx, cy) by the angle whose SIN and COS are given: the
    // matrix (C, -S; S, C), -S by LCER.
    static Affine rotation(emu::Fpu& fpu, const geometry::SinCos& sc, Real4 cx, Real4 cy);
    // A scale by `factor` about (cx, cy).
    static Affine scaling(Real4 factor, Real4 cx, Real4 cy);
    static Affine translation(Real4 dx, Real4 dy);
};

// outer after inner, in the same form (the centre is inner's): the product of the matrices
// (ME, ME, AER for each element) and inner's (e, f) through outer.
Affine compose(emu::Fpu& fpu, const Affine& outer, const Affine& inner);

namespace upic_ops {

// FMT4 button 5 (R-U5): a flesh point goes; the rows below move up. A hinge row is refused
// (HingeDeletionRefused, R-S8).
void delete_flesh_point(UpicArray& upic, int row);
// FMT4 buttons 4 and 6 (R-U1, R-U5): a point inserted at flesh row `row` (HA+2..NU+1), the beam
// on (a line from the previous point, I = 1) or off (a move, I = 0). Returns the row.
int insert_point(UpicArray& upic, int row, double x, double y, bool beam_on);
// FMT4 button 8: a flesh point or a hinge moved; its row and intensity are kept.
void move_point(UpicArray& upic, int row, double x, double y);
// FMT4 button 12 (R-U3): a hinge (an attachment point) in row HU+2, not shown (I = 0).
int add_hinge(UpicArray& upic, double x, double y);
// FMT4 buttons 13 and 14: every hinge row, the pivot included, I = 1 (shown) or 0.
void set_hinges_visible(UpicArray& upic, bool visible);

// R-U3: the skeleton as vectors, (pivot row, attachment row) for each attachment hinge (rows
// 3..HU+1). An end limb (HU = 1) with flesh has the one vector its skeleton angle is measured
// on, pivot to the first flesh row (layouts.md section 2); without flesh, none.
std::vector<std::pair<int, int>> skeleton(const UpicArray& upic);
// The vector the angle table measures (layouts.md section 4): row 2 to row 3, or row 2 to row
// HA+2 for an end limb. ArrayError when the UPIC has neither.
std::pair<int, int> skeleton_reference(const UpicArray& upic);
// Its direction in degrees, counterclockwise from +x, in (-180, 180].
// ATAN2 of the vector, in degrees (the library's ATAN2 and a multiply by 180/pi).
double skeleton_angle(const UpicArray& upic);

// R-U6: rotation by `degrees` counterclockwise about (cx, cy), every row in use (hinges and
// flesh): the centre translated to the origin, rotated, translated back.
void rotate(UpicArray& upic, double degrees, double cx, double cy);
void translate(UpicArray& upic, double dx, double dy);
// The same by a computed move (short results of the arithmetic, taken as they are).
void translate(UpicArray& upic, Real4 dx, Real4 dy);
// A scale about (cx, cy); a factor that is not above 0 is refused.
void scale(UpicArray& upic, double factor, double cx, double cy);
// Any map, every row in use, computed as `loop` (an in-place loop). Every new coordinate is
// computed and checked before the first is stored.
void transform(UpicArray& upic, const Affine& map,
               geometry::PointLoop loop = geometry::PointLoop::transform_in_place);

// The two halves of transform, for a move of several arrays that must all be checked before
// any is stored: every row in use through the map, the loop charged, an exponent overflow
// refused with ArrayError naming the UPIC, the row and the coordinate; then the stores.
struct Moved {
    std::vector<int> rows;
    std::vector<UpicArray::PointE> points;
};
Moved transformed(const UpicArray& upic, const Affine& map, geometry::PointLoop loop,
                  geometry::ShortMath& math);
void store(UpicArray& upic, const Moved& moved);

// The rows in use: the pivot and the hinges (2..HU+1), then the flesh (HA+2..NU).
std::vector<int> rows_in_use(const UpicArray& upic);

} // namespace upic_ops
} // namespace anim
