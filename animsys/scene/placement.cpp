// The four operations of an activity's frame and its map: thesis chapter 3 section D, l.
// 3447-3714 (R-T2, R-T3, R-C1-R-C3); see placement.h. Each statement is the REAL*4 FORTRAN it
// stands for, executed on the emulated unit; branches and loop counters are charged as they go
// (scene_cost.h).
#include "animsys/scene/placement.h"

#include "animsys/core/routines.h"
#include "animsys/scene/control_paths.h"
#include "animsys/scene/scene_cost.h"

namespace anim::scene {

namespace {

using emu::Operand;

constexpr std::size_t dx_at = 0, dy_at = 1, theta_at = 2, scale_at = 3;

// T = FLOAT(I) / FLOAT(F - 1), or 0 for a one-frame activity.
Real4 fraction(emu::Supervisor& supervisor, emu::Fpu& fpu, int i, int frames) {
    if (frames <= 1) {
        supervisor.charge(emu::Op::BC_taken);
        return fpu.store(fpu.load(geometry::short_zero));
    }
    supervisor.charge(emu::Op::BC_not_taken);
    const Real4 top = fpu.float_of(i);
    return fpu.store(fpu.divide(top, fpu.float_of(frames - 1)));
}

// V0 + T (VF - V0): LE F0,VF ; SE F0,V0 ; ME F0,T ; AE F0,V0 ; STE.
Real4 linear(emu::Fpu& fpu, Real4 v0, Real4 vf, Real4 t) {
    Real4 v = fpu.subtract(fpu.load(vf), v0, Operand::storage);
    v = fpu.multiply(v, t, Operand::storage);
    return fpu.store(fpu.add(v, v0, Operand::storage));
}

// The map C + D + S R(THETA) (x - C): A = S*COS, C' = S*SIN (LE, ME, STE each), B = -C' (LCER,
// STE), E = CX + DX and F = CY + DY (LE, AE, STE each), after the SIN/COS sequence.
Affine base_map(geometry::ShortMath& math, const Placement& p) {
    emu::Fpu& fpu = math.fpu();
    const geometry::SinCos sc = math.sin_cos_degrees(p.dtheta);
    const Real4 a = fpu.store(fpu.multiply(fpu.load(p.scale), sc.cos, Operand::storage));
    const Real4 c = fpu.store(fpu.multiply(fpu.load(p.scale), sc.sin, Operand::storage));
    const Real4 b = fpu.store(fpu.negate(c));
    const Real4 e = fpu.store(fpu.add(fpu.load(p.pivot.x), p.dx, Operand::storage));
    const Real4 f = fpu.store(fpu.add(fpu.load(p.pivot.y), p.dy, Operand::storage));
    return {.a = a, .b = b, .c = c, .d = a, .u = p.pivot.x, .v = p.pivot.y, .e = e, .f = f};
}

struct Vector {
    Real4 x, y;
};

// (B - A): LE, SE, STE twice.
Vector minus(emu::Fpu& fpu, Real4 bx, Real4 by, Real4 ax, Real4 ay) {
    return {fpu.store(fpu.subtract(fpu.load(bx), ax, Operand::storage)),
            fpu.store(fpu.subtract(fpu.load(by), ay, Operand::storage))};
}

// U.V: LE, ME, LE, ME, AER, STE.
Real4 dot(emu::Fpu& fpu, Vector u, Vector v) {
    const Real4 xx = fpu.multiply(fpu.load(u.x), v.x, Operand::storage);
    const Real4 yy = fpu.multiply(fpu.load(u.y), v.y, Operand::storage);
    return fpu.store(fpu.add(xx, yy));
}

// R-C3 on the TCC itself (fig 3.20 (a)): the first point ahead of Q on the curve at distance R
// from Q, R^2 = R2. The intervals are walked from the frame's own, S the interval's first point
// and B = S + DP its last, until |B - Q| reaches R; on that interval's line the far root of
// |S + s DP - Q|^2 = R^2 is taken, s = (SQRT(b*b - a*c) - b) / a with a = DP.DP, b = W.DP,
// c = W.W - R2, W = S - Q. The root exists: Q lies on the first interval's line, and every
// later interval starts inside the circle. Past the curve's last point the last interval is
// extended (s > 1): the road goes on as it ended. An interval of no length is passed over.
// Returns false when the curve from Q on has no length at all.
bool point_ahead(ArrayArea& area, geometry::ShortMath& math, const ControlPathCurve& curve,
                 const PathPoint& q, Real4 r2, Vector& out) {
    emu::Supervisor& supervisor = area.supervisor();
    emu::Fpu& fpu = math.fpu();
    const UpicArray& u = curve.upic();
    const int intervals = curve.point_count() - 1;
    Real4 sx = q.start_x;
    Real4 sy = q.start_y;
    for (int j = q.place.k + 1; j <= intervals; ++j) {
        supervisor.charge(search_step_profile());
        const int row = u.first_flesh_row() + j - 1;
        supervisor.charge(misaligned_profile(row % 2 == 0 ? 1 : 0));
        const UpicArray::PointE dp = u.point_e(row);
        const Vector d{dp.x, dp.y};
        const Real4 bx = fpu.store(fpu.add(fpu.load(sx), dp.x, Operand::storage));
        const Real4 by = fpu.store(fpu.add(fpu.load(sy), dp.y, Operand::storage));
        const Real4 a = dot(fpu, d, d);
        if (fpu.compare(fpu.load(a), geometry::short_zero, Operand::storage) ==
            emu::HfpCompare::equal) {
            supervisor.charge(emu::Op::BC_taken);
            sx = bx;
            sy = by;
            continue;
        }
        supervisor.charge(emu::Op::BC_not_taken);
        const Vector qb = minus(fpu, bx, by, q.x, q.y);
        const bool reached =
            fpu.compare(fpu.load(dot(fpu, qb, qb)), r2, Operand::storage) != emu::HfpCompare::low;
        supervisor.charge(reached ? emu::Op::BC_taken : emu::Op::BC_not_taken);
        if (!reached && j < intervals) {
            sx = bx;
            sy = by;
            continue;
        }
        const Vector w = minus(fpu, sx, sy, q.x, q.y);
        const Real4 b = dot(fpu, w, d);
        const Real4 c = fpu.store(fpu.subtract(fpu.load(dot(fpu, w, w)), r2, Operand::storage));
        // DISC = B*B - A*C: LE, MER, LE, ME, SER, STE; then SQRT, SE B, DE A, STE.
        const Real4 bb = fpu.multiply(fpu.load(b), b, Operand::fpr);
        const Real4 ac = fpu.multiply(fpu.load(a), c, Operand::storage);
        const Real4 disc = fpu.store(fpu.subtract(bb, ac));
        const Real4 root = math.sqrt(disc);
        const Real4 s =
            fpu.store(fpu.divide(fpu.subtract(root, b, Operand::storage), a, Operand::storage));
        // X = S + s*DP: LE, ME, AE, STE twice.
        out.x = fpu.store(
            fpu.add(fpu.multiply(fpu.load(d.x), s, Operand::storage), sx, Operand::storage));
        out.y = fpu.store(
            fpu.add(fpu.multiply(fpu.load(d.y), s, Operand::storage), sy, Operand::storage));
        return true;
    }
    return false;
}

} // namespace

Placement place(ArrayArea& area, const ActivityPlan& plan, int i, int frames) {
    const Entry called(area, Group::scene);
    if (plan.tied && plan.tcc == nullptr) {
        throw ArrayError("a tie-down point keeps E on a TCC, and the plan has none");
    }
    emu::Supervisor& supervisor = area.supervisor();
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    Placement p;
    p.pivot = plan.centre;
    const Real4 t = fraction(supervisor, fpu, i, frames);
    // The curves named (the CONT row's columns 7-12), each tested: L, LTR, BC.
    supervisor.charge(
        std::vector<emu::OpCount>{{emu::Op::L, 4}, {emu::Op::LTR, 4}, {emu::Op::BC_not_taken, 4}});
    PathPoint q;
    if (plan.tcc != nullptr) {
        // Ef's x and y are "ignored ... and determined by the TCC" (l. 3586-3590).
        q = path_point(area, *plan.tcc, math, i, frames);
        p.dx = fpu.store(fpu.add(fpu.load(plan.e0[dx_at]), q.tx, Operand::storage));
        p.dy = fpu.store(fpu.add(fpu.load(plan.e0[dy_at]), q.ty, Operand::storage));
    } else {
        p.dx = linear(fpu, plan.e0[dx_at], plan.ef[dx_at], t);
        p.dy = linear(fpu, plan.e0[dy_at], plan.ef[dy_at], t);
    }
    if (plan.rcc != nullptr) {
        p.dtheta = rcc_angle(area, *plan.rcc, math, plan.e0[theta_at], i, frames);
    } else if (plan.tied) {
        // The tie-down point sets the attitude: "the function of the RCC is implicit in this use
        // of the TCC plus the TD point" (l. 3700-3703).
        p.dtheta = fpu.store(fpu.load(plan.e0[theta_at]));
    } else {
        p.dtheta = linear(fpu, plan.e0[theta_at], plan.ef[theta_at], t);
    }
    if (plan.scc != nullptr) {
        p.scale = scc_scale(area, *plan.scc, math, plan.e0[scale_at], i, frames);
    } else {
        p.scale = linear(fpu, plan.e0[scale_at], plan.ef[scale_at], t);
    }
    p.map = base_map(math, p);
    if (!plan.tied) {
        return p;
    }
    p.tied = true;
    p.qx = q.x;
    p.qy = q.y;
    // Where the frame's map puts TD, its distance from Q, and the point it must turn to: on the
    // ACC at the frame's place (fig 3.20 (b)), or on the TCC ahead of Q (fig 3.20 (a)).
    const UpicArray::PointE td = p.map.apply(fpu, plan.tie_down);
    const Vector w = minus(fpu, td.x, td.y, q.x, q.y);
    const Real4 r2 = dot(fpu, w, w);
    Vector target{};
    bool found = false;
    if (fpu.compare(fpu.load(r2), geometry::short_zero, Operand::storage) !=
        emu::HfpCompare::equal) {
        supervisor.charge(emu::Op::BC_not_taken);
        if (plan.acc != nullptr) {
            const PathPoint a = path_point(area, *plan.acc, math, i, frames);
            target = {a.x, a.y};
            found = true;
        } else {
            found = point_ahead(area, math, *plan.tcc, q, r2, target);
        }
    } else {
        supervisor.charge(emu::Op::BC_taken);
    }
    const Vector to = found ? minus(fpu, target.x, target.y, q.x, q.y) : Vector{};
    const bool turns = found && (to.x.to_double() != 0.0 || to.y.to_double() != 0.0);
    if (!turns) {
        // TD on Q itself, a curve of no length ahead, or an ACC point on Q: not turned.
        p.phi = geometry::short_zero;
        return p;
    }
    // PHI = ATAN2(TO) - ATAN2(W), degrees; the turn about Q composed after the frame's map.
    const Real4 want = math.atan2_degrees(to.y, to.x);
    const Real4 have = math.atan2_degrees(w.y, w.x);
    p.phi = fpu.store(fpu.subtract(fpu.load(want), have, Operand::storage));
    const Affine turn = Affine::rotation(fpu, math.sin_cos_degrees(p.phi), q.x, q.y);
    p.map = compose(fpu, turn, p.map);
    return p;
}

UpicArray::PointE tie_down_at_rest(ArrayArea& area, const ShortEnvelope& e0,
                                   const Rectangle::Centre& centre, UpicArray::PointE td) {
    const Entry called(area, Group::scene);
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    // W = TD - C - D0: LE, SE, SE, STE twice.
    const Real4 wx = fpu.store(fpu.subtract(
        fpu.subtract(fpu.load(td.x), centre.x, Operand::storage), e0[dx_at], Operand::storage));
    const Real4 wy = fpu.store(fpu.subtract(
        fpu.subtract(fpu.load(td.y), centre.y, Operand::storage), e0[dy_at], Operand::storage));
    // R(-THETA0) W / S0 + C: X = (COS*WX + SIN*WY) / S0 + CX, Y = (COS*WY - SIN*WX) / S0 + CY.
    const geometry::SinCos sc = math.sin_cos_degrees(e0[theta_at]);
    Real4 x = fpu.add(fpu.multiply(fpu.load(sc.cos), wx, Operand::storage),
                      fpu.multiply(fpu.load(sc.sin), wy, Operand::storage));
    Real4 y = fpu.subtract(fpu.multiply(fpu.load(sc.cos), wy, Operand::storage),
                           fpu.multiply(fpu.load(sc.sin), wx, Operand::storage));
    x = fpu.store(
        fpu.add(fpu.divide(x, e0[scale_at], Operand::storage), centre.x, Operand::storage));
    y = fpu.store(
        fpu.add(fpu.divide(y, e0[scale_at], Operand::storage), centre.y, Operand::storage));
    return {x, y};
}

} // namespace anim::scene
