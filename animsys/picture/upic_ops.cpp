// The UPIC operations of R-U3, R-U5, R-U6 (thesis chapter 3 section A; FMT4) on the array in
// emulated core (docs/layouts.md section 2). A transformation reads every row in use, computes
// and checks every new coordinate (a result beyond short HFP's range would be an exponent
// overflow on the 360), and only then stores them, truncated; so a refused one leaves core as it
// was. The loop each one stands for is charged once per call (geometry_cost.cpp).
#include "animsys/picture/upic_ops.h"

#include "animsys/core/routines.h"
#include "emulator/hfp/hfp.h"

#include <cmath>
#include <numbers>
#include <string>

namespace anim {

using emu::Operand;

UpicArray::PointE Affine::apply(emu::Fpu& fpu, UpicArray::PointE p,
                                geometry::PointLoop loop) const {
    switch (loop) {
    case geometry::PointLoop::translate_in_place: {
        // LE F0,X ; AE F0,E ; STE F0,X and the same for Y.
        const Real4 x = fpu.store(fpu.add(fpu.load(p.x), e, Operand::storage));
        const Real4 y = fpu.store(fpu.add(fpu.load(p.y), f, Operand::storage));
        return {x, y};
    }
    case geometry::PointLoop::scale_in_place: {
        // LE F0,X ; SE F0,U ; ME F0,A ; AE F0,E ; STE F0,X and the same for Y with V, D, F.
        const Real4 dx = fpu.subtract(fpu.load(p.x), u, Operand::storage);
        const Real4 x =
            fpu.store(fpu.add(fpu.multiply(dx, a, Operand::storage), e, Operand::storage));
        const Real4 dy = fpu.subtract(fpu.load(p.y), v, Operand::storage);
        const Real4 y =
            fpu.store(fpu.add(fpu.multiply(dy, d, Operand::storage), f, Operand::storage));
        return {x, y};
    }
    case geometry::PointLoop::transform_in_place:
    case geometry::PointLoop::interpolate_in_place:
        break;
    }
    // The general loop (geometry_cost.cpp): LE F0,X ; SE F0,U ; LE F2,Y ; SE F2,V ; LER F4,F0 ;
    // ME F4,A ; LER F6,F2 ; ME F6,B ; AER F4,F6 ; AE F4,E ; ME F0,C ; ME F2,D ; AER F0,F2 ;
    // AE F0,F ; STE F4,X ; STE F0,Y.
    const Real4 dx = fpu.subtract(fpu.load(p.x), u, Operand::storage);
    const Real4 dy = fpu.subtract(fpu.load(p.y), v, Operand::storage);
    const Real4 ax = fpu.multiply(fpu.load(dx, Operand::fpr), a, Operand::storage);
    const Real4 by = fpu.multiply(fpu.load(dy, Operand::fpr), b, Operand::storage);
    const Real4 x = fpu.add(fpu.add(ax, by), e, Operand::storage);
    const Real4 cx = fpu.multiply(dx, c, Operand::storage);
    const Real4 dy2 = fpu.multiply(dy, d, Operand::storage);
    const Real4 y = fpu.add(fpu.add(cx, dy2), f, Operand::storage);
    return {fpu.store(x), fpu.store(y)};
}

Affine Affine::rotation(emu::Fpu& fpu, const geometry::SinCos& sc, Real4 cx, Real4 cy) {
    // B = -S: LE ; LCER ; STE (the LE is the register the SIN call left).
    const Real4 minus_sin = fpu.store(fpu.negate(sc.sin));
    return {
        .a = sc.cos, .b = minus_sin, .c = sc.sin, .d = sc.cos, .u = cx, .v = cy, .e = cx, .f = cy};
}

Affine Affine::scaling(Real4 factor, Real4 cx, Real4 cy) {
    return {.a = factor,
            .b = geometry::short_zero,
            .c = geometry::short_zero,
            .d = factor,
            .u = cx,
            .v = cy,
            .e = cx,
            .f = cy};
}

Affine Affine::translation(Real4 dx, Real4 dy) {
    return {.a = geometry::short_one,
            .b = geometry::short_zero,
            .c = geometry::short_zero,
            .d = geometry::short_one,
            .u = geometry::short_zero,
            .v = geometry::short_zero,
            .e = dx,
            .f = dy};
}

namespace {

// One element of a matrix product: LE F0,P ; ME F0,Q ; LE F2,R ; ME F2,S ; AER F0,F2 ; STE.
Real4 dot(emu::Fpu& fpu, Real4 p, Real4 q, Real4 r, Real4 s) {
    const Real4 pq = fpu.multiply(fpu.load(p), q, Operand::storage);
    const Real4 rs = fpu.multiply(fpu.load(r), s, Operand::storage);
    return fpu.store(fpu.add(pq, rs));
}

} // namespace

Affine compose(emu::Fpu& fpu, const Affine& outer, const Affine& inner) {
    // outer(inner(p)) = M2 (M1 (p - u1) + t1 - u2) + t2.
    const UpicArray::PointE t = outer.apply(fpu, {inner.e, inner.f});
    return {.a = dot(fpu, outer.a, inner.a, outer.b, inner.c),
            .b = dot(fpu, outer.a, inner.b, outer.b, inner.d),
            .c = dot(fpu, outer.c, inner.a, outer.d, inner.c),
            .d = dot(fpu, outer.c, inner.b, outer.d, inner.d),
            .u = inner.u,
            .v = inner.v,
            .e = t.x,
            .f = t.y};
}

namespace upic_ops {

namespace {

std::string what(const UpicArray& upic) {
    return "UPIC " + upic.area().name(upic.handle());
}

void touch(UpicArray& upic) {
    ArrayArea& area = upic.area();
    area.set_flags(upic.handle(),
                   static_cast<std::uint8_t>(area.flags(upic.handle()) | flag_modified));
}

} // namespace

std::vector<int> rows_in_use(const UpicArray& upic) {
    std::vector<int> rows;
    const int hu = upic.hinges_used();
    const int nu = upic.rows_used();
    for (int r = 2; r <= hu + 1; ++r) {
        rows.push_back(r);
    }
    for (int r = upic.first_flesh_row(); r <= nu; ++r) {
        rows.push_back(r);
    }
    return rows;
}

void delete_flesh_point(UpicArray& upic, int row) {
    const Entry called(upic.area(), Group::upic_ops);
    upic.delete_point(row);
}

int insert_point(UpicArray& upic, int row, double x, double y, bool beam_on) {
    const Entry called(upic.area(), Group::upic_ops);
    return upic.insert_point(
        row, UpicPoint{.x = x, .y = y, .intensity = static_cast<std::int16_t>(beam_on ? 1 : 0)});
}

void move_point(UpicArray& upic, int row, double x, double y) {
    const Entry called(upic.area(), Group::upic_ops);
    const UpicPoint old = upic.point(row);
    upic.set_point(row, UpicPoint{.x = x, .y = y, .intensity = old.intensity});
    // The typed point: two rounded E values stored into the row (LE, STE each), by the loop's
    // code for one row.
    geometry::ShortMath math(upic.area().supervisor());
    const UpicArray::PointE p = upic.point_e(row);
    math.fpu().store(math.fpu().load(p.x));
    math.fpu().store(math.fpu().load(p.y));
    upic.area().supervisor().charge(geometry::point_loop_profile(
        geometry::PointLoop::translate_in_place, row % 2, 1 - row % 2));
}

int add_hinge(UpicArray& upic, double x, double y) {
    const Entry called(upic.area(), Group::upic_ops);
    return upic.add_hinge(UpicPoint{.x = x, .y = y, .intensity = 0});
}

void set_hinges_visible(UpicArray& upic, bool visible) {
    const Entry called(upic.area(), Group::upic_ops);
    const int hu = upic.hinges_used();
    const auto intensity = static_cast<std::int16_t>(visible ? 1 : 0);
    for (int r = 2; r <= hu + 1; ++r) {
        UpicPoint p = upic.point(r);
        p.intensity = intensity;
        upic.set_point(r, p);
    }
    // LA/BCT over the hinge rows, one STH of I each.
    const auto n = static_cast<std::uint64_t>(hu);
    upic.area().supervisor().charge(std::vector<emu::OpCount>{
        {emu::Op::LM, 1}, {emu::Op::STH, n}, {emu::Op::LA, n}, {emu::Op::BCT, n}});
    touch(upic);
}

std::vector<std::pair<int, int>> skeleton(const UpicArray& upic) {
    std::vector<std::pair<int, int>> vectors;
    const int hu = upic.hinges_used();
    for (int r = 3; r <= hu + 1; ++r) {
        vectors.emplace_back(UpicArray::pivot_row, r);
    }
    if (hu == 1 && upic.flesh_count() > 0) {
        vectors.emplace_back(UpicArray::pivot_row, upic.first_flesh_row());
    }
    return vectors;
}

std::pair<int, int> skeleton_reference(const UpicArray& upic) {
    if (upic.hinges_used() >= 2) {
        return {UpicArray::pivot_row, 3};
    }
    if (upic.flesh_count() > 0) {
        return {UpicArray::pivot_row, upic.first_flesh_row()};
    }
    throw ArrayError(what(upic) +
                     " has no skeleton: no attachment hinge (row 3) and no flesh point");
}

double skeleton_angle(const UpicArray& upic) {
    const Entry called(upic.area(), Group::upic_ops);
    const auto [from, to] = skeleton_reference(upic);
    const UpicArray::PointE p = upic.point_e(from);
    const UpicArray::PointE q = upic.point_e(to);
    geometry::ShortMath math(upic.area().supervisor());
    emu::Fpu& fpu = math.fpu();
    // LE F0,QY ; SE F0,PY ; STE F0,DY ; LE F0,QX ; SE F0,PX ; STE F0,DX ; CALL ATAN2
    const Real4 dy = fpu.store(fpu.subtract(fpu.load(q.y), p.y, Operand::storage));
    const Real4 dx = fpu.store(fpu.subtract(fpu.load(q.x), p.x, Operand::storage));
    if (dx.to_double() == 0.0 && dy.to_double() == 0.0) {
        throw ArrayError(what(upic) + ": its skeleton, row " + std::to_string(from) + " to row " +
                         std::to_string(to) + ", has no length, so it has no angle");
    }
    return math.atan2_degrees(dy, dx).to_double();
}

Moved transformed(const UpicArray& upic, const Affine& map, geometry::PointLoop loop,
                  geometry::ShortMath& math) {
    Moved moved;
    moved.rows = rows_in_use(upic);
    moved.points.reserve(moved.rows.size());
    upic.area().supervisor().charge(geometry::upic_loop_profile(
        loop, upic.rows_used(), upic.hinges_allowed(), upic.hinges_used()));
    for (const int r : moved.rows) {
        const std::uint64_t overflows = math.overflows();
        moved.points.push_back(map.apply(math.fpu(), upic.point_e(r), loop));
        if (math.overflows() != overflows) {
            throw ArrayError(what(upic) + ": row " + std::to_string(r) +
                             ": the new X or Y is beyond short floating point (an exponent "
                             "overflow)");
        }
    }
    return moved;
}

void store(UpicArray& upic, const Moved& moved) {
    for (std::size_t k = 0; k < moved.rows.size(); ++k) {
        upic.set_point_e(moved.rows[k], moved.points[k]);
    }
    touch(upic);
}

void transform(UpicArray& upic, const Affine& map, geometry::PointLoop loop) {
    const Entry called(upic.area(), Group::upic_ops);
    geometry::ShortMath math(upic.area().supervisor());
    store(upic, transformed(upic, map, loop, math));
}

void rotate(UpicArray& upic, double degrees, double cx, double cy) {
    const Entry called(upic.area(), Group::upic_ops);
    geometry::ShortMath math(upic.area().supervisor());
    const geometry::SinCos sc = math.sin_cos_degrees(geometry::given(degrees, "rotation angle"));
    transform(upic,
              Affine::rotation(math.fpu(), sc, geometry::given(cx, "centre X"),
                               geometry::given(cy, "centre Y")),
              geometry::PointLoop::transform_in_place);
}

void translate(UpicArray& upic, double dx, double dy) {
    const Entry called(upic.area(), Group::upic_ops);
    transform(upic, Affine::translation(geometry::given(dx, "DX"), geometry::given(dy, "DY")),
              geometry::PointLoop::translate_in_place);
}

void translate(UpicArray& upic, Real4 dx, Real4 dy) {
    const Entry called(upic.area(), Group::upic_ops);
    transform(upic, Affine::translation(dx, dy), geometry::PointLoop::translate_in_place);
}

void scale(UpicArray& upic, double factor, double cx, double cy) {
    const Entry called(upic.area(), Group::upic_ops);
    if (!(factor > 0.0)) {
        throw ArrayError(what(upic) + ": scale factor " + std::to_string(factor) +
                         " is not above 0");
    }
    transform(upic,
              Affine::scaling(geometry::given(factor, "scale factor"),
                              geometry::given(cx, "centre X"), geometry::given(cy, "centre Y")),
              geometry::PointLoop::scale_in_place);
}

} // namespace upic_ops
} // namespace anim
