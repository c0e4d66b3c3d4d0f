// Control curves resampled to an activity's frames: thesis chapter 3 section D, l. 3595-3672 and
// fig 3.21 (R-C1, R-C2); see control_paths.h. Each
// statement is the REAL*4 FORTRAN it stands for, executed on the emulated unit; the loops'
// other instructions are scene_cost.h's profiles.
#include "animsys/scene/control_paths.h"

#include "animsys/core/routines.h"
#include "animsys/scene/scene_cost.h"

namespace anim::scene {

namespace {

using emu::Operand;

// U = FLOAT(I*M) / FLOAT(F-1) ; K = IFIX(U), held to M - 1 ; S = U - FLOAT(K). The product is
// formed in a register (L, MR) so that FLOAT sees an exact integer.
CurvePlace curve_place(emu::Supervisor& supervisor, geometry::ShortMath& math, int i, int frames,
                       int intervals) {
    emu::Fpu& fpu = math.fpu();
    supervisor.charge(std::vector<emu::OpCount>{{emu::Op::L, 2}, {emu::Op::MR, 1}});
    Real4 u = geometry::short_zero;
    if (frames > 1) {
        const Real4 top = fpu.float_of(i * intervals);
        const Real4 bottom = fpu.float_of(frames - 1);
        u = fpu.store(fpu.divide(top, bottom));
    } else {
        supervisor.charge(emu::Op::BC_taken); // F = 1: U = 0 (the STE of the constant)
        u = fpu.store(fpu.load(geometry::short_zero));
    }
    int k = fpu.ifix(u);
    const bool held = k > intervals - 1;
    supervisor.charge(interval_profile(held));
    if (held) {
        k = intervals - 1;
    }
    const Real4 s = fpu.store(fpu.subtract(fpu.load(u), fpu.float_of(k), Operand::fpr));
    return {k, s};
}

} // namespace

PathPoint path_point(ArrayArea& area, const ControlPathCurve& curve, geometry::ShortMath& math,
                     int i, int frames) {
    const Entry called(area, Group::scene);
    emu::Supervisor& supervisor = area.supervisor();
    emu::Fpu& fpu = math.fpu();
    const UpicArray& u = curve.upic();
    const int intervals = curve.point_count() - 1;
    PathPoint out;
    out.place = curve_place(supervisor, math, i, frames, intervals);
    const int first = u.first_flesh_row(); // DP1
    // SER F0,F0 ; SER F2,F2 ; then AE F0,DX(J) ; AE F2,DY(J) for J = 1..K.
    Real4 tx = fpu.subtract(geometry::short_zero, geometry::short_zero);
    Real4 ty = fpu.subtract(geometry::short_zero, geometry::short_zero);
    std::uint64_t aligned = 0;
    std::uint64_t halfword = 0;
    for (int j = 1; j <= out.place.k; ++j) {
        const int row = first + j - 1;
        const UpicArray::PointE dp = u.point_e(row);
        tx = fpu.add(tx, dp.x, Operand::storage);
        ty = fpu.add(ty, dp.y, Operand::storage);
        (row % 2 == 1 ? aligned : halfword) += 1;
    }
    supervisor.charge(sum_loop_profile(aligned, halfword));
    const UpicArray::PointE p1 = u.point_e(UpicArray::pivot_row);
    // The interval's first point: LE F4,P1X ; AER F4,F0 ; STE (and Y).
    out.start_x = fpu.store(fpu.add(fpu.load(p1.x), tx));
    out.start_y = fpu.store(fpu.add(fpu.load(p1.y), ty));
    // The fraction of the next difference: LE F4,DX(K+1) ; ME F4,S ; AER F0,F4 ; STE (and Y).
    const int next = first + out.place.k;
    const UpicArray::PointE dp = u.point_e(next);
    // P1 is row 2 and DP(K+1) may be an even row too: their X and Y are moved through the
    // aligned temporary, once each.
    supervisor.charge(misaligned_profile(next % 2 == 0 ? 2 : 1));
    out.tx = fpu.store(fpu.add(tx, fpu.multiply(fpu.load(dp.x), out.place.s, Operand::storage)));
    out.ty = fpu.store(fpu.add(ty, fpu.multiply(fpu.load(dp.y), out.place.s, Operand::storage)));
    // The point: LE P1X ; AE TX ; STE (and Y).
    out.x = fpu.store(fpu.add(fpu.load(p1.x), out.tx, Operand::storage));
    out.y = fpu.store(fpu.add(fpu.load(p1.y), out.ty, Operand::storage));
    return out;
}

namespace {

Real4 curve_value(ArrayArea& area, const RotationScaleCurve& curve, int n) {
    return Real4::from_bits(area.storage().load_u32(curve.row_address(n)));
}

} // namespace

Real4 rcc_angle(ArrayArea& area, const RotationScaleCurve& curve, geometry::ShortMath& math,
                Real4 theta0, int i, int frames) {
    const Entry called(area, Group::scene);
    emu::Supervisor& supervisor = area.supervisor();
    emu::Fpu& fpu = math.fpu();
    const CurvePlace place = curve_place(supervisor, math, i, frames, curve.rows_used());
    // LE F0,THETA0 ; AE F0,V(J) for J = 1..K ; LE F2,V(K+1) ; ME F2,S ; AER F0,F2 ; STE.
    Real4 theta = fpu.load(theta0);
    for (int j = 1; j <= place.k; ++j) {
        theta = fpu.add(theta, curve_value(area, curve, j), Operand::storage);
    }
    supervisor.charge(sum_loop_profile(static_cast<std::uint64_t>(place.k), 0));
    const Real4 step =
        fpu.multiply(fpu.load(curve_value(area, curve, place.k + 1)), place.s, Operand::storage);
    return fpu.store(fpu.add(theta, step));
}

Real4 scc_scale(ArrayArea& area, const RotationScaleCurve& curve, geometry::ShortMath& math,
                Real4 size0, int i, int frames) {
    const Entry called(area, Group::scene);
    emu::Supervisor& supervisor = area.supervisor();
    emu::Fpu& fpu = math.fpu();
    const CurvePlace place = curve_place(supervisor, math, i, frames, curve.rows_used());
    // SCALE(0) is 1, the compiler's constant: LE F0,V(K+1) ; SE F0,V(K) ; ME F0,S ; AE F0,V(K) ;
    // ME F0,SIZE0 ; STE.
    const Real4 before = place.k == 0 ? geometry::short_one : curve_value(area, curve, place.k);
    const Real4 after = curve_value(area, curve, place.k + 1);
    supervisor.charge(
        std::vector<emu::OpCount>{{emu::Op::L, 1}, {emu::Op::LTR, 1}, {emu::Op::BC_not_taken, 1}});
    Real4 scale = fpu.subtract(fpu.load(after), before, Operand::storage);
    scale = fpu.multiply(scale, place.s, Operand::storage);
    scale = fpu.add(scale, before, Operand::storage);
    return fpu.store(fpu.multiply(scale, size0, Operand::storage));
}

} // namespace anim::scene
