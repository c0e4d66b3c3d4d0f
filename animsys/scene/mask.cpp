// Masks over the lens: thesis chapter 3 section E, l. 3994-3998 (R-K2); see mask.h. Each
// statement is the REAL*4 FORTRAN it stands for, executed on the emulated unit; the loops' other
// instructions are charged as they go (scene_cost.h's profiles and the branches).
#include "animsys/scene/mask.h"

#include "animsys/core/routines.h"
#include "animsys/scene/scene_cost.h"
#include "emulator/core/error.h"

#include <sstream>

namespace anim::scene {

namespace {

using emu::HfpCompare;
using emu::Operand;
using Point = UpicArray::PointE;

std::string number(Real4 v) {
    std::ostringstream out;
    out << v.to_double();
    return out.str();
}

std::string point_text(Point p) {
    return "(" + number(p.x) + ", " + number(p.y) + ")";
}

bool same(Point a, Point b) {
    return a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits();
}

// A X B = AX*BY - AY*BX: LE, ME, LE, ME, SER.
Real4 cross(emu::Fpu& fpu, Real4 ax, Real4 ay, Real4 bx, Real4 by) {
    const Real4 l = fpu.multiply(fpu.load(ax), by, Operand::storage);
    const Real4 r = fpu.multiply(fpu.load(ay), bx, Operand::storage);
    return fpu.subtract(l, r);
}

// P + T D: LE, ME, AE, STE an axis.
Point along(emu::Fpu& fpu, Point p, Real4 dx, Real4 dy, Real4 t) {
    return {
        fpu.store(fpu.add(fpu.multiply(fpu.load(dx), t, Operand::storage), p.x, Operand::storage)),
        fpu.store(fpu.add(fpu.multiply(fpu.load(dy), t, Operand::storage), p.y, Operand::storage))};
}

// The crossing-number test: for each edge whose ends lie on either side of the line Y = MY
// (two CE and their branches), the edge's X there (LE, SE, ME, DE, AE) against MX (CE, BC).
bool inside(emu::Supervisor& supervisor, emu::Fpu& fpu, const MaskOutline& mask, Point m) {
    bool in = false;
    for (std::size_t k = 0; k + 1 < mask.corners.size(); ++k) {
        const Point a = mask.corners[k];
        const Point b = mask.corners[k + 1];
        const bool a_above = fpu.compare(fpu.load(a.y), m.y, Operand::storage) == HfpCompare::high;
        const bool b_above = fpu.compare(fpu.load(b.y), m.y, Operand::storage) == HfpCompare::high;
        supervisor.charge(std::vector<emu::OpCount>{{emu::Op::BC_not_taken, 2}, {emu::Op::BCT, 1}});
        if (a_above == b_above) {
            continue;
        }
        Real4 x = fpu.subtract(fpu.load(m.y), a.y, Operand::storage);
        x = fpu.multiply(x, fpu.subtract(fpu.load(b.x), a.x, Operand::storage));
        x = fpu.divide(x, fpu.subtract(fpu.load(b.y), a.y, Operand::storage));
        x = fpu.add(x, a.x, Operand::storage);
        const bool left = fpu.compare(fpu.load(m.x), x) == HfpCompare::low;
        supervisor.charge(left ? emu::Op::BC_not_taken : emu::Op::BC_taken);
        in = left ? !in : in;
    }
    return in;
}

} // namespace

void check_mask(ArrayArea& area, ArrayHandle mask, const std::string& where) {
    const Entry called(area, Group::scene);
    const UpicArray u(area, mask);
    emu::Supervisor& supervisor = area.supervisor();
    const std::string what = where + "MASK " + area.name(mask);
    const int first = u.first_flesh_row();
    const int nu = u.rows_used();
    supervisor.charge(
        std::vector<emu::OpCount>{{emu::Op::LH, 4}, {emu::Op::SR, 1}, {emu::Op::CH, 1}});
    if (nu - first + 1 < 4) {
        throw emu::InputError(what + ": HAS " + std::to_string(std::max(nu - first + 1, 0)) +
                              " POINTS; A CLOSED CURVE NEEDS 4 OR MORE (A TRIANGLE AND ITS "
                              "RETURN TO THE FIRST POINT)");
    }
    for (int row = first + 1; row <= nu; ++row) {
        supervisor.charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 1}, {emu::Op::LTR, 1}, {emu::Op::BC_not_taken, 1}, {emu::Op::BXLE, 1}});
        if (u.point(row).intensity == 0) {
            throw emu::InputError(what + ", ROW " + std::to_string(row) +
                                  ": A MOVE (I = 0); A MASK IS ONE CLOSED CURVE, EVERY POINT "
                                  "AFTER THE FIRST A LINE");
        }
    }
    // The last point against the first: CE, BC an axis.
    const Point p = u.point_e(first);
    const Point q = u.point_e(nu);
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    const bool closed = fpu.compare(fpu.load(q.x), p.x, Operand::storage) == HfpCompare::equal &&
                        fpu.compare(fpu.load(q.y), p.y, Operand::storage) == HfpCompare::equal;
    supervisor.charge(std::vector<emu::OpCount>{{emu::Op::BC_not_taken, 2}});
    if (!closed || !same(p, q)) {
        throw emu::InputError(
            what + ", ROW " + std::to_string(nu) + ": NOT CLOSED: ITS LAST POINT " + point_text(q) +
            " IS NOT ITS FIRST " + point_text(p) + " (ROW " + std::to_string(first) + ")");
    }
}

MaskOutline read_mask(ArrayArea& area, ArrayHandle mask) {
    const Entry called(area, Group::scene);
    const UpicArray u(area, mask);
    MaskOutline out;
    std::uint64_t aligned = 0;
    std::uint64_t halfword = 0;
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    // The corners into the routine's local array: LE, STE an axis, the loop.
    for (int row = u.first_flesh_row(); row <= u.rows_used(); ++row) {
        const Point p = u.point_e(row);
        out.corners.push_back({fpu.store(fpu.load(p.x)), fpu.store(fpu.load(p.y))});
        (row % 2 == 1 ? aligned : halfword) += 1;
    }
    area.supervisor().charge(rectangle_loop_profile(aligned, halfword));
    return out;
}

std::vector<MaskPiece> clip_segment(ArrayArea& area, const MaskOutline& mask, Point a, Point b) {
    const Entry called(area, Group::scene);
    emu::Supervisor& supervisor = area.supervisor();
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    const Real4 zero = geometry::short_zero;
    const Real4 one = geometry::short_one;
    // D = B - A.
    const Real4 dx = fpu.store(fpu.subtract(fpu.load(b.x), a.x, Operand::storage));
    const Real4 dy = fpu.store(fpu.subtract(fpu.load(b.y), a.y, Operand::storage));
    // The crossings: for each edge C-E of the mask, DEN = D X (E - C); none when 0 (parallel);
    // W = C - A, T = (W X (E - C)) / DEN along the segment, U = (W X D) / DEN along the edge;
    // a crossing when 0 < T < 1 and 0 <= U < 1 (an edge's end belongs to the next edge).
    std::vector<Real4> ts{zero};
    for (std::size_t k = 0; k + 1 < mask.corners.size(); ++k) {
        const Point c = mask.corners[k];
        const Point e = mask.corners[k + 1];
        supervisor.charge(std::vector<emu::OpCount>{{emu::Op::LA, 1}, {emu::Op::BCT, 1}});
        const Real4 ex = fpu.store(fpu.subtract(fpu.load(e.x), c.x, Operand::storage));
        const Real4 ey = fpu.store(fpu.subtract(fpu.load(e.y), c.y, Operand::storage));
        const Real4 den = fpu.store(cross(fpu, dx, dy, ex, ey));
        const bool parallel = fpu.compare(fpu.test(den), zero) == HfpCompare::equal;
        supervisor.charge(parallel ? emu::Op::BC_taken : emu::Op::BC_not_taken);
        if (parallel) {
            continue;
        }
        const Real4 wx = fpu.store(fpu.subtract(fpu.load(c.x), a.x, Operand::storage));
        const Real4 wy = fpu.store(fpu.subtract(fpu.load(c.y), a.y, Operand::storage));
        const Real4 t = fpu.store(fpu.divide(cross(fpu, wx, wy, ex, ey), den, Operand::storage));
        const Real4 u = fpu.store(fpu.divide(cross(fpu, wx, wy, dx, dy), den, Operand::storage));
        const bool hit = fpu.compare(fpu.load(t), zero, Operand::storage) == HfpCompare::high &&
                         fpu.compare(t, one, Operand::storage) == HfpCompare::low &&
                         fpu.compare(fpu.load(u), zero, Operand::storage) != HfpCompare::low &&
                         fpu.compare(u, one, Operand::storage) == HfpCompare::low;
        supervisor.charge(std::vector<emu::OpCount>{{emu::Op::BC_not_taken, 4}});
        if (!hit) {
            continue;
        }
        // Into the sorted list (insertion: CE and BC a place passed, the moves L, ST).
        std::size_t at = ts.size();
        while (at > 1 &&
               fpu.compare(fpu.load(t), ts[at - 1], Operand::storage) == HfpCompare::low) {
            supervisor.charge(std::vector<emu::OpCount>{
                {emu::Op::BC_not_taken, 1}, {emu::Op::L, 1}, {emu::Op::ST, 1}});
            --at;
        }
        supervisor.charge(emu::Op::BC_taken);
        ts.insert(ts.begin() + static_cast<std::ptrdiff_t>(at), t);
    }
    ts.push_back(one);
    // Each piece between two crossings, kept when its midpoint M = A + (T0 + T1) * 0.5 D is
    // inside; a piece of no length (two crossings at one place, a corner) is passed over.
    std::vector<MaskPiece> out;
    const Real4 half = Real4::from_bits(0x4080'0000);
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
        const Real4 t0 = ts[k];
        const Real4 t1 = ts[k + 1];
        const bool empty = fpu.compare(fpu.load(t0), t1, Operand::storage) == HfpCompare::equal;
        supervisor.charge(empty ? emu::Op::BC_taken : emu::Op::BC_not_taken);
        if (empty) {
            continue;
        }
        const Real4 tm = fpu.store(
            fpu.multiply(fpu.add(fpu.load(t0), t1, Operand::storage), half, Operand::storage));
        if (!inside(supervisor, fpu, mask, along(fpu, a, dx, dy, tm))) {
            continue;
        }
        const Point from = k == 0 ? a : along(fpu, a, dx, dy, t0);
        const Point to = k + 2 == ts.size() ? b : along(fpu, a, dx, dy, t1);
        if (!out.empty() && same(out.back().to, from)) {
            out.back().t1 = t1; // the two pieces meet at a corner touched: one line
            out.back().to = to;
            continue;
        }
        out.push_back({t0, t1, from, to});
    }
    return out;
}

int clip_upic(ArrayArea& area, const MaskOutline& mask, ArrayHandle handle) {
    const Entry called(area, Group::scene);
    UpicArray u(area, handle);
    struct Row {
        Point p;
        std::int16_t intensity;
    };
    std::vector<Row> rows;
    int cut = 0;
    const int first = u.first_flesh_row();
    const int nu = u.rows_used();
    Point pen{};
    for (int row = first; row <= nu; ++row) {
        const UpicPoint stored = u.point(row);
        const Point q = u.point_e(row);
        area.supervisor().charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 1}, {emu::Op::LTR, 1}, {emu::Op::BC_not_taken, 1}, {emu::Op::BXLE, 1}});
        area.supervisor().charge(misaligned_profile(row % 2 == 0 ? 1 : 0));
        if (row == first || stored.intensity == 0) {
            pen = q;
            continue;
        }
        const std::vector<MaskPiece> pieces = clip_segment(area, mask, pen, q);
        const bool whole = pieces.size() == 1 && same(pieces[0].from, pen) && same(pieces[0].to, q);
        cut += whole ? 0 : 1;
        for (const MaskPiece& piece : pieces) {
            if (rows.empty() || !same(rows.back().p, piece.from)) {
                rows.push_back({piece.from, 0});
            }
            rows.push_back({piece.to, stored.intensity});
        }
        pen = q;
    }
    // The flesh rewritten: the rows there are overwritten, then added or deleted from the end.
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const UpicPoint p{.x = rows[k].p.x.to_double(),
                          .y = rows[k].p.y.to_double(),
                          .intensity = rows[k].intensity};
        const int row = first + static_cast<int>(k);
        if (row <= nu) {
            u.set_point(row, p);
        } else {
            (void)u.add_point(p);
        }
    }
    for (int row = nu; row >= first + static_cast<int>(rows.size()); --row) {
        u.delete_point(row);
    }
    return cut;
}

} // namespace anim::scene
