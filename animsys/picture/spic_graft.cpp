// Appending a SPIC and transposing a branch; see spic_graft.h.
#include "animsys/picture/spic_graft.h"

#include "animsys/core/routines.h"
#include "animsys/picture/geometry_cost.h"
#include "animsys/picture/short_math.h"
#include "animsys/picture/spic_ops.h"

#include <map>

namespace anim::spic_ops {

namespace {

bool is_upic(SpicRowKind kind) {
    return kind == SpicRowKind::upic || kind == SpicRowKind::frame_set;
}

std::string where(const SpicArray& spic, int row) {
    return "SPIC " + spic.name() + ", row " + std::to_string(row);
}

// The hinge a graft's root hangs on: row `hinge_row` of the UPIC of father_row's nearest UPIC
// node (father_row itself, or the first UPIC ancestor of a label).
UpicArray::PointE graft_hinge(ArrayArea& area, const SpicArray& target, int father_row, int hinge_row) {
    int owner = father_row;
    while (owner != 0 && !is_upic(target.node(owner).kind)) {
        owner = target.node(owner).father;
    }
    if (owner == 0) {
        throw ArrayError(where(target, father_row) +
                         ": no UPIC node above it has a hinge to attach to");
    }
    const UpicArray u = node_upic(area, target, owner);
    if (hinge_row < UpicArray::pivot_row || hinge_row > u.hinges_used() + 1) {
        throw ArrayError(where(target, owner) + ", field HFN: row " + std::to_string(hinge_row) +
                         " is no hinge in use of its UPIC (rows 2-" +
                         std::to_string(u.hinges_used() + 1) + ")");
    }
    return u.point_e(hinge_row);
}

// Copies the branch under source_row into target as a son of father_row (the root's HFN
// hinge_row; the others keep theirs), then translates it onto the hinge. Returns the root's row.
int graft(ArrayArea& area, SpicArray& target, int father_row, int hinge_row,
          const SpicArray& source, int source_row) {
    const UpicArray::PointE hinge = graft_hinge(area, target, father_row, hinge_row);
    if (!is_upic(source.node(source_row).kind)) {
        throw ArrayError(where(source, source_row) +
                         " is a label; a branch is grafted by a UPIC node");
    }
    // Every UPIC of the branch must be in core before anything is copied.
    const std::vector<int> rows = branch_rows(source, source_row);
    for (const int r : rows) {
        if (is_upic(source.node(r).kind)) {
            (void)node_upic(area, source, r);
        }
    }
    std::map<int, int> renumbered; // source row -> target row
    int root = 0;
    try {
        for (const int r : rows) {
            const SpicNode n = source.node(r);
            const int father = r == source_row ? father_row : renumbered.at(n.father);
            const int hfn = r == source_row ? hinge_row : n.hinge;
            int made = 0;
            if (n.kind == SpicRowKind::label) {
                made = target.add_label(father, n.name);
            } else if (c6_text(c6_name(n.a_name)).empty()) {
                made = target.add_standalone_son(father, n.name, hfn);
            } else {
                made = target.add_son(father, n.name, n.a_name, hfn);
            }
            renumbered[r] = made;
            root = root == 0 ? made : root;
            area.supervisor().charge(geometry::node_profile());
        }
        // DX = HX - PX, DY = HY - PY, then the branch moved onto the hinge.
        const UpicArray::PointE pivot = node_upic(area, target, root).point_e(UpicArray::pivot_row);
        geometry::ShortMath math(area.supervisor());
        translate_branch(area, target, root, math.difference(hinge.x, pivot.x),
                         math.difference(hinge.y, pivot.y));
    } catch (...) {
        if (root != 0) {
            target.delete_branch(root);
        }
        throw;
    }
    return root;
}

} // namespace

int append_spic(ArrayArea& area, SpicArray& spic, int father_row, const SpicArray& other,
                int hinge_row) {
    const Entry called(area, Group::spic_ops);
    if (other.handle() == spic.handle()) {
        throw ArrayError("SPIC " + spic.name() + " cannot be appended to itself");
    }
    (void)graft_hinge(area, spic, father_row, hinge_row); // checked before the label is made
    const int label = spic.add_label(father_row, other.name());
    try {
        (void)graft(area, spic, label, hinge_row, other, SpicArray::principal_row);
    } catch (...) {
        spic.delete_branch(label);
        throw;
    }
    return label;
}

int transpose(ArrayArea& area, SpicArray& from, int row, SpicArray& to, int father_row,
              int hinge_row) {
    const Entry called(area, Group::spic_ops);
    if (from.handle() == to.handle()) {
        throw ArrayError("SPIC " + from.name() +
                         ": a branch is transposed to another SPIC; within one, detach and attach");
    }
    if (row == SpicArray::principal_row) {
        throw ArrayError(where(from, row) +
                         " is the principal node; append the whole SPIC instead");
    }
    const int root = graft(area, to, father_row, hinge_row, from, row);
    from.delete_branch(row);
    return root;
}

} // namespace anim::spic_ops
