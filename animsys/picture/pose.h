// The frame computation: a SPIC and one key-frame column of an angle table make a completed
// picture (thesis chapter 3, fig 3.11 and fig 3.12, l. 2666-2829: R-A1-R-A4, R-A6) in
// emulated core, docs/layouts.md sections 4 and 6: one UPIC array per UPIC node of the SPIC,
// named A = the frame set, B = the node's B, FRAME = the frame number.
//
// Semantics (what fig 3.12 and its text were read to say):
// - A segment row's value for a node is the angle of the node's skeleton relative to its rest
//   position, the stored SPIC, applied as a rotation about the node's pivot ("treated as a
//   rotation of ANGT(I,J) degrees about the UPICS's pivot point", l. 2810-2812).
// - A row's STATE is that of the sub-picture's attachment hinges, the hinges its sons hang on
//   ("a given sub-picture's hinges (attachment hinges) are to be "locked" or "free"", l. 2730):
//   locked, "all the appended limbs will rotate about the same pivot as the designated limb and
//   through the same angle" - the sons' branches turn with it, a rigid joint; free, they "suffer
//   no rotation when the designated limb rotates" - they only move with the hinge. A node with
//   no row has no rotation of its own and is locked (the zero default, layouts.md section 4).
// - So a node turns by phi = (its father locked ? the father's phi : 0) + its own value; its
//   pivot is placed on the father's hinge as that hinge was placed (R-S2); the principal node's
//   pivot stays where it is stored. The thesis processes the rows in table order, rotating each
//   named limb (and, locked, its appended limbs); rotations of a limb and of its father about
//   their own pivots compose to the same picture in either order, so the tree is walked once.
// - Then the reserved rows (R-A2, R-A3) on the whole picture, about the principal node's stored
//   pivot P: x -> P + (DX, DY) + S R(DTHETA) (x - P), where DX, DY, DTHETA are the sums of the
//   XAXIS, YAXIS, ROTATE values over key frames 1..k and S the product of the SCALE values (each
//   value is a change since the previous key frame, layouts.md section 4).
// - A row naming no node of the SPIC, or naming a label (which has no pivot), is ignored (R-A6)
//   and reported. A SPIC whose UPIC nodes repeat a B name is refused: a frame's arrays are
//   named by B (layouts.md section 6).
// The arithmetic is REAL*4 as the 360/44 did it (short_math.h): every operation truncates, SIN
// and COS are the FORTRAN library's, and each instruction is charged as it is executed; the
// statements are written out in pose.cpp.
#pragma once

#include "animsys/core/angle_table.h"
#include "animsys/core/spic_array.h"
#include "animsys/picture/short_math.h"
#include "emulator/core/ticks.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

// One UPIC array of a completed picture.
struct PicturePart {
    int node_row = 0; // the SPIC row it was computed for
    std::string b;    // the node's B name
    ArrayHandle handle;
};

// A completed picture in core: its arrays are named A = name, FRAME = frame.
struct CompletedPicture {
    std::string name;
    std::uint16_t frame = 0;
    std::vector<PicturePart> parts; // in tree order
};

// A table row the frame computation did not use (R-A6).
struct IgnoredRow {
    int row = 0;
    std::string name;
    std::string reason;
};

struct FrameResult {
    CompletedPicture picture;
    std::vector<IgnoredRow> ignored;
    emu::Ticks cpu_ns = 0; // emulated CPU time charged by this computation
    int points = 0;        // rows transformed (hinges and flesh)
};

// The values one picture is computed from: V(k) of each table row (index row - 1; reserved
// rows unused) and the whole-SPIC totals since the stored position.
struct PoseValues {
    std::vector<emu::Real4> segment;
    emu::Real4 dx = geometry::short_zero;
    emu::Real4 dy = geometry::short_zero;
    emu::Real4 dtheta = geometry::short_zero;
    emu::Real4 scale = geometry::short_one;
};

// Column `key` of the table (1..NKU). Refused with ArrayError naming the table and the column
// when the column is past NKU, and naming the row too when a SCALE value is not above 0.
PoseValues column_values(ArrayArea& area, const AngleTable& table, int key);
// The linear interpolation of every value, a + t (b - a), t in [0, 1] (the angle-column way of
// R-A5), executed on the supervisor's unit.
PoseValues interpolate(emu::Supervisor& supervisor, const PoseValues& from, const PoseValues& to,
                       emu::Real4 t);

// R-A1-R-A4, R-A6: the completed picture of column `key`, named frame_set, FRAME = key.
FrameResult compute_frame(ArrayArea& area, const SpicArray& spic, const AngleTable& table, int key,
                          std::string_view frame_set);
// The same from values already taken from the table (an interpolated column), FRAME = frame.
// `column` names the values in messages.
FrameResult compute_pose(ArrayArea& area, const SpicArray& spic, const AngleTable& table,
                         const PoseValues& values, std::string_view frame_set, std::uint16_t frame,
                         const std::string& column);

// Frees every array of a completed picture.
void free_picture(ArrayArea& area, const CompletedPicture& picture);

} // namespace anim
