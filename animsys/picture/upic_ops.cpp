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

Affine Affine::rotation(const geometry::SinCos& sc, double cx, double cy) {
    return {
        .a = sc.cos, .b = -sc.sin, .c = sc.sin, .d = sc.cos, .u = cx, .v = cy, .e = cx, .f = cy};
}

Affine Affine::scaling(double factor, double cx, double cy) {
    return {.a = factor, .b = 0.0, .c = 0.0, .d = factor, .u = cx, .v = cy, .e = cx, .f = cy};
}

Affine Affine::translation(double dx, double dy) {
    return {.a = 1.0, .b = 0.0, .c = 0.0, .d = 1.0, .u = 0.0, .v = 0.0, .e = dx, .f = dy};
}

Affine compose(const Affine& outer, const Affine& inner) {
    // outer(inner(p)) = M2 (M1 (p - u1) + t1 - u2) + t2.
    const auto [e, f] = outer.apply(inner.e, inner.f);
    return {.a = outer.a * inner.a + outer.b * inner.c,
            .b = outer.a * inner.b + outer.b * inner.d,
            .c = outer.c * inner.a + outer.d * inner.c,
            .d = outer.c * inner.b + outer.d * inner.d,
            .u = inner.u,
            .v = inner.v,
            .e = e,
            .f = f};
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

// A computed coordinate must be a short HFP number (no exponent overflow).
void check_e(const UpicArray& upic, int row, const char* field, double value) {
    const emu::HfpShort e = emu::to_hfp_short(value, emu::HfpRounding::truncate);
    if (e.condition == emu::HfpCondition::exponent_overflow ||
        e.condition == emu::HfpCondition::not_finite) {
        throw ArrayError(what(upic) + ": row " + std::to_string(row) + ", " + field + ": " +
                         std::to_string(value) + " is beyond short floating point");
    }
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
    // The typed point: two rounded E values stored into the row.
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
    const UpicPoint p = upic.point(from);
    const UpicPoint q = upic.point(to);
    return std::atan2(q.y - p.y, q.x - p.x) * 180.0 / std::numbers::pi;
}

void transform(UpicArray& upic, const Affine& map, geometry::PointLoop loop) {
    const Entry called(upic.area(), Group::upic_ops);
    const std::vector<int> rows = rows_in_use(upic);
    std::vector<UpicPoint> moved;
    moved.reserve(rows.size());
    for (const int r : rows) {
        UpicPoint p = upic.point(r);
        const auto [x, y] = map.apply(p.x, p.y);
        check_e(upic, r, "X", x);
        check_e(upic, r, "Y", y);
        p.x = x;
        p.y = y;
        moved.push_back(p);
    }
    // Checked; now charged and stored.
    upic.area().supervisor().charge(geometry::upic_loop_profile(
        loop, upic.rows_used(), upic.hinges_allowed(), upic.hinges_used()));
    for (std::size_t k = 0; k < rows.size(); ++k) {
        upic.set_point(rows[k], moved[k], emu::HfpRounding::truncate);
    }
    touch(upic);
}

void rotate(UpicArray& upic, double degrees, double cx, double cy) {
    const Entry called(upic.area(), Group::upic_ops);
    const geometry::SinCos sc = geometry::fortran_sin_cos(upic.area().supervisor(), degrees);
    transform(upic, Affine::rotation(sc, cx, cy), geometry::PointLoop::transform_in_place);
}

void translate(UpicArray& upic, double dx, double dy) {
    const Entry called(upic.area(), Group::upic_ops);
    transform(upic, Affine::translation(dx, dy), geometry::PointLoop::translate_in_place);
}

void scale(UpicArray& upic, double factor, double cx, double cy) {
    const Entry called(upic.area(), Group::upic_ops);
    if (!(factor > 0.0)) {
        throw ArrayError(what(upic) + ": scale factor " + std::to_string(factor) +
                         " is not above 0");
    }
    transform(upic, Affine::scaling(factor, cx, cy), geometry::PointLoop::scale_in_place);
}

} // namespace upic_ops
} // namespace anim
