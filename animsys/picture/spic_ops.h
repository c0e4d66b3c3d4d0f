// The operations on a structured picture: thesis chapter 3 section B (R-S1 "moving a node moves
// its branch"; R-S2 "the pivot of a son is affixed to a hinge of the father ... A whole SPIC
// rotates about a user-chosen pivot"; R-S4 labels; R-S6 "relocate pivot points, attach/detach
// ... move (rotate, translate, scale, pivot-rotate)"; R-S10 sharing), FMT8, and docs/layouts.md
// section 3. The tree is the SPIC array in core (SpicArray); the points are the UPIC arrays its
// nodes name, found in the array area by name (A.B, frame).
//
// Attachment MOVES the son's stored points: attach translates the son's UPIC so that its pivot
// lies on the father's hinge. The stored SPIC is then the rest position the angle table's
// angles are measured from (layouts.md section 4; R-Q5 measures tables against it), and FMT8
// draws a SPIC by drawing its UPICs as they are stored. The frame computation (pose.h) also
// places every son's pivot on its father's hinge, so a frame is joined even where a stored
// pivot was later moved off its hinge (translate_branch, or a shared UPIC moved by another SPIC).
//
// Sharing (R-S10): a UPIC used by several nodes or SPICs is one array. Every operation here
// changes the UPIC arrays themselves, so every node and every SPIC that uses such a UPIC sees the
// change (a UPIC appearing twice in one branch is transformed once). The thesis's rule, COPY
// then modify when the item is used (R-S7), is the library layer's: it refuses to store the
// changed UPIC over one whose reference count is above 0 unless the user asks for a shared
// change. These views do not know reference counts.
#pragma once

#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/picture/upic_ops.h"

#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace anim::spic_ops {

// The UPIC array of that name (kind UPIC) in core, found by walking the chain of blocks (the
// chain is the directory, layouts.md section 13); charged as the search.
std::optional<ArrayHandle> find_upic(ArrayArea& area, const ArrayName& name);
// The UPIC array a UPIC node shows. ArrayError naming the SPIC, the row and the UPIC when the
// row is no UPIC node or its UPIC is not in core.
UpicArray node_upic(ArrayArea& area, const SpicArray& spic, int row);
// The nearest UPIC ancestor of a node: the UPIC its HFN is a row of (a label passes it on).
// 0 for the principal node.
int hinge_owner(const SpicArray& spic, int row);
// The rows of the branch under `row` (the row first), in tree order.
std::vector<int> branch_rows(const SpicArray& spic, int row);

// R-S2: the UPIC a_name.b_name (a_name empty: the SPIC's own) becomes the youngest son of
// father_row, its pivot on hinge `hinge_row` of the nearest UPIC ancestor; the son's UPIC is
// translated so that its pivot lies on that hinge. Returns the son's row. Everything is checked
// (both UPICs in core, the hinge in use, not the father's own UPIC) before anything is written.
int attach(ArrayArea& area, SpicArray& spic, int father_row, std::string_view b_name,
           std::string_view a_name, int hinge_row);
// R-S6: the branch under `row` becomes a SPIC of its own, `new_name`, whose principal node is
// `row` (a UPIC node). Its nodes keep their UPICs (now foreign to it: a prefix row holds the old
// SPIC's name), their HFN and their places on the table; the branch is deleted from `spic`.
SpicArray detach(ArrayArea& area, SpicArray& spic, int row, std::string_view new_name);
// R-S6: the joint of a node moved to (x, y): the node's pivot, and for a son the father's hinge
// it is affixed to and the pivot of every other son on that hinge. Flesh does not move.
void relocate_pivot(ArrayArea& area, SpicArray& spic, int row, double x, double y);

// R-S1, R-S6: every UPIC of the branch under `row` rotated, scaled or translated; the centre is
// the node's own pivot unless one is given (a label has none, so one must be given).
using Centre = std::optional<std::pair<double, double>>;
void rotate_branch(ArrayArea& area, SpicArray& spic, int row, double degrees, Centre centre = {});
void scale_branch(ArrayArea& area, SpicArray& spic, int row, double factor, Centre centre = {});
void translate_branch(ArrayArea& area, SpicArray& spic, int row, double dx, double dy);
// The same by a computed move (short results of the arithmetic, taken as they are).
void translate_branch(ArrayArea& area, SpicArray& spic, int row, emu::Real4 dx, emu::Real4 dy);
// R-S2: the whole SPIC about the principal node's pivot (or a centre the user chooses).
void rotate_spic(ArrayArea& area, SpicArray& spic, double degrees, Centre centre = {});
void scale_spic(ArrayArea& area, SpicArray& spic, double factor, Centre centre = {});
void translate_spic(ArrayArea& area, SpicArray& spic, double dx, double dy);

// Nodes whose pivot is not on their hinge (after a translate_branch, or a shared UPIC moved
// elsewhere): the row and the distance in inches.
struct JointGap {
    int row = 0;
    double distance = 0.0;
};
std::vector<JointGap> joint_gaps(ArrayArea& area, const SpicArray& spic);

} // namespace anim::spic_ops
