// The frame an activity shows and the envelope of its sequence: thesis chapter 3 section D
// (l. 3420-3428, R-T1: "Frames from a sequence will be used cyclicly by an activity if the
// motion is repetetive (i.e., cyclic) and will freeze or remain on the sequence's last frame
// for non-cyclic sequence motion"; l. 3447-3452 and chapter 2, l. 1591-1606, R-T2: "An envelope
// E is the maximum of all the minimum enclosing rectangles of the frames of a given sequence")
// and docs/scenes.md.
#pragma once

#include "animsys/picture/pose.h"
#include "animsys/picture/short_math.h"
#include "animsys/sequence/sequence_frames.h"

#include <string_view>

namespace anim::scene {

using emu::Real4;

// R-T1: the sequence frame (1..n) shown at activity frame i (0 = the scene frame f0): cyclic,
// MOD(i, n) + 1; otherwise MIN(i + 1, n), frozen on the last. Charged (scene_cost.h). A few
// statements of the caller's routine, not a routine of its own (no Entry), as are
// Rectangle::centre and is_empty.
int sequence_frame(emu::Supervisor& supervisor, int i, int n, bool cyclic);

// R-T2: an axis-parallel rectangle on the table, in the sequence's own coordinates (its frames
// as the library makes them), short HFP.
struct Rectangle {
    Real4 xmin, ymin, xmax, ymax;
    // Its centre, ((XMIN + XMAX) * 0.5, (YMIN + YMAX) * 0.5): LE, AE, ME, STE twice. ME rather
    // than HER: the 360's HER does not normalise its result (emu::HfpHalveRule), and a stored
    // E is normalised (docs/layouts.md section 0).
    struct Centre {
        Real4 x, y;
    };
    Centre centre(geometry::ShortMath& math) const;
};

// The rectangle the loop starts from is XMIN = YMIN = the largest short number, XMAX = YMAX its
// negative; still so after the loop when the frames had no flesh point.
bool is_empty(const Rectangle& r);

// R-T2: E of a sequence, every frame computed into core (named `picture_name`), its flesh points
// (rows HA+2..NU of every part) read from core and compared with CE against the four bounds (the
// loop of scene_cost.h), and the frame freed. The hinges are not drawn at scene level (R-U3:
// invisible by default), so they do not count. Routine of the SCENE segment.
Rectangle sequence_envelope(ArrayArea& area, SequenceFrames& frames, std::string_view picture_name);

} // namespace anim::scene
