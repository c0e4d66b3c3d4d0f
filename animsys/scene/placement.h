// Where an activity's frame goes: thesis chapter 3 section D, l. 3447-3480 (R-T2, R-T3: the
// envelope E "must be mapped by four operations (Dtheta, Dx, Dy, Scale) onto some rectangle Ei
// required by the activity"; E0 and Ef "given in terms of changes ... required to go from their
// state as read from the sequence library"; linear interpolation when the continuation pointer
// is null), l. 3486-3672 (R-C1, R-C2: independent non-linear transformations by control curves)
// and l. 3675-3714 (R-C3: the tie-down point, "rotate E about the current point in the TCC so
// that the tie-down point, TD, remains on (or in practice very close to) the TCC"; the ACC
// controlling "the 'attitude' or angle of the envelope as it moves along the TCC").
// docs/scenes.md gives every rule and what is reconstructed.
//
// Frame i (0 = f0) of an activity of F frames is mapped by
//   x' = C + (DX, DY) + S R(DTHETA) (x - C)         C the centre of E (the pivot)
// and, with a tie-down point, then turned by PHI about the TCC's point Q of the frame. DX, DY
// come from the TCC (E0's plus the TCC's displacement) or linearly from E0 to Ef; DTHETA from
// the RCC (theta(0) = E0's), from E0 alone when tied, or linearly; S from the SCC (SIZE(0) =
// E0's) or linearly. REAL*4 throughout, on the emulated unit, charged.
#pragma once

#include "animsys/core/control_curve.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/scene/envelope.h"

#include <array>

namespace anim::scene {

// E0 or Ef as short values: DX, DY, DTHETA, S (the row's images, docs/layouts.md section 7).
using ShortEnvelope = std::array<Real4, 4>;

// What placing an activity's frames needs, checked by the interpreter (scene_frames.cpp).
struct ActivityPlan {
    ShortEnvelope e0{};
    ShortEnvelope ef{};
    Rectangle::Centre centre{}; // of the sequence's E
    const ControlPathCurve* tcc = nullptr;
    const RotationScaleCurve* rcc = nullptr;
    const RotationScaleCurve* scc = nullptr;
    const ControlPathCurve* acc = nullptr;
    bool tied = false;            // a tie-down point (needs the TCC)
    UpicArray::PointE tie_down{}; // TD in E's own coordinates (tie_down_at_rest)
};

// The four operations of frame i, the pivot, and the tie-down turn.
struct Placement {
    Real4 dx, dy, dtheta, scale;
    Rectangle::Centre pivot{};
    bool tied = false;
    Real4 qx, qy; // R-C3: the TCC's point of the frame, the centre of the turn
    Real4 phi;    // the turn, degrees counterclockwise
    Affine map;   // the whole map, in R-U6's form
};

// Frame i of F. Routine of the SCENE segment.
Placement place(ArrayArea& area, const ActivityPlan& plan, int i, int frames);

// R-C3: the tie-down point given on E0 (table coordinates, the continuation row's columns 10
// and 11) taken back to E's own coordinates, x = C + R(-DTHETA0) (TD - C - (DX0, DY0)) / S0, so
// that each frame carries it with its map. Routine of the SCENE segment.
UpicArray::PointE tie_down_at_rest(ArrayArea& area, const ShortEnvelope& e0,
                                   const Rectangle::Centre& centre, UpicArray::PointE td);

} // namespace anim::scene
