// Control curves resampled to an activity's frames: thesis chapter 3 section D, l. 3595-3672
// (R-C1: a TCC stored as P1 and the differences, "the point density will be inversely
// proportional to the resulting velocity"; an RCC's angular changes; an SCC's scale values;
// fig 3.21, SIZE(n) = SIZE(0) x SCALE(n), theta(n) = theta(n-1) + Dtheta(n)) and l. 3655-3672
// (R-C2: "the number of frame changes the user has allowed for in the control curve differs
// ... from the number of frames actually called for by the activity ... the computer is best
// left to compute the exact number of frames"). docs/scenes.md, "Resampling".
//
// The rule (reconstructed, docs/scenes.md): a curve is a sequence of states 0..M (a TCC or ACC
// of n points: its points, M = n - 1; an RCC or SCC of M values: the initial state and the M
// after each value) reached at equal steps of time; frame i of an activity of F frames (i = 0
// first) lies at U = i M / (F - 1) on that scale, and the state there is interpolated linearly
// between states K = IFIX(U) and K + 1. Resampling by point index keeps what the user drew: a
// stretch of dense points still takes as many frames for its points as a sparse one, so it is
// slow (arc length would make every stretch equally fast, against l. 3582).
//
// Everything is REAL*4 on the emulated unit, read from the curve's array in core. Each function
// is a routine of the SCENE segment (an Entry of Group::scene). The caller has checked the
// curve (two states at least, SCALE above 0: scene_frames.cpp).
#pragma once

#include "animsys/core/control_curve.h"
#include "animsys/picture/short_math.h"

namespace anim::scene {

using emu::Real4;

// Where frame i of F falls on a curve of M intervals: interval K (0 first, K <= M - 1) and the
// fraction S of it (S = 1 only at the last frame). F = 1: U = 0.
struct CurvePlace {
    int k = 0;
    Real4 s = geometry::short_zero;
};

// A TCC's or ACC's point at frame i of F: T = DP1 + ... + DPK + S DP(K+1), the point P1 + T.
// `start` is P1 + DP1 + ... + DPK, the first point of the interval the frame lies in.
struct PathPoint {
    Real4 x, y;             // the point on the curve
    Real4 tx, ty;           // its displacement from P1
    Real4 start_x, start_y; // the interval's first point
    CurvePlace place;
};
PathPoint path_point(ArrayArea& area, const ControlPathCurve& curve, geometry::ShortMath& math,
                     int i, int frames);

// An RCC's angle at frame i of F: theta(0) + Dtheta(1) + ... + Dtheta(K) + S Dtheta(K+1), with
// theta(0) the activity's E0 Dtheta.
Real4 rcc_angle(ArrayArea& area, const RotationScaleCurve& curve, geometry::ShortMath& math,
                Real4 theta0, int i, int frames);
// An SCC's size at frame i of F: SIZE(0) x (SCALE(K) + S (SCALE(K+1) - SCALE(K))), SCALE(0) = 1
// and SIZE(0) the activity's E0 scale.
Real4 scc_scale(ArrayArea& area, const RotationScaleCurve& curve, geometry::ShortMath& math,
                Real4 size0, int i, int frames);

} // namespace anim::scene
