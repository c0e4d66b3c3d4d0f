// The SPIC operations of R-S1, R-S2, R-S4, R-S6, R-S10 (thesis chapter 3 section B; FMT8) on
// the SPIC array and the UPIC arrays in emulated core (docs/layouts.md sections 2, 3 and 13).
// Each operation finds and checks every array it will touch before it writes one, so a refused
// one leaves core as it was.
#include "animsys/picture/spic_ops.h"

#include "animsys/core/routines.h"
#include "animsys/picture/geometry_cost.h"

#include <algorithm>
#include <string>

namespace anim::spic_ops {

namespace {

bool upic_node(SpicRowKind kind) {
    return kind == SpicRowKind::upic || kind == SpicRowKind::frame_set;
}

std::string spic_text(const SpicArray& spic) {
    return "SPIC " + spic.name();
}

std::string row_text(const SpicArray& spic, int row) {
    return spic_text(spic) + ", row " + std::to_string(row) + " (" + spic.node(row).name + ")";
}

// The distinct UPIC arrays of a branch's UPIC nodes, in tree order (a UPIC used twice is
// transformed once, R-S10); every one must be in core.
std::vector<UpicArray> branch_upics(ArrayArea& area, const SpicArray& spic, int row) {
    std::vector<UpicArray> upics;
    for (const int r : branch_rows(spic, row)) {
        if (!upic_node(spic.node(r).kind)) {
            continue;
        }
        UpicArray u = node_upic(area, spic, r);
        if (std::none_of(upics.begin(), upics.end(),
                         [&](const UpicArray& v) { return v.handle() == u.handle(); })) {
            upics.push_back(u);
        }
    }
    return upics;
}

UpicArray::PointE centre_of(ArrayArea& area, const SpicArray& spic, int row, const Centre& centre) {
    if (centre) {
        return {geometry::given(centre->first, "centre X"),
                geometry::given(centre->second, "centre Y")};
    }
    if (!upic_node(spic.node(row).kind)) {
        throw ArrayError(row_text(spic, row) +
                         " is a label, which has no pivot: give the centre of the move");
    }
    return node_upic(area, spic, row).point_e(UpicArray::pivot_row);
}

// Every UPIC of the branch through one map. The new points of every array are computed and
// checked before the first is stored (an exponent overflow in any refuses the whole move).
void move_branch(ArrayArea& area, SpicArray& spic, int row, const Affine& map,
                 geometry::PointLoop loop, geometry::ShortMath& math) {
    std::vector<UpicArray> upics = branch_upics(area, spic, row);
    const auto nodes = static_cast<std::uint64_t>(branch_rows(spic, row).size());
    for (std::uint64_t k = 0; k < nodes; ++k) {
        area.supervisor().charge(geometry::node_profile());
    }
    std::vector<upic_ops::Moved> moved;
    for (const UpicArray& u : upics) {
        try {
            moved.push_back(upic_ops::transformed(u, map, loop, math));
        } catch (const ArrayError& e) {
            throw ArrayError(row_text(spic, row) + ": " + e.what());
        }
    }
    for (std::size_t k = 0; k < upics.size(); ++k) {
        upic_ops::store(upics[k], moved[k]);
    }
}

} // namespace

std::optional<ArrayHandle> find_upic(ArrayArea& area, const ArrayName& name) {
    const Entry called(area, Group::spic_ops);
    const auto a = c6_name(name.a);
    const auto b = c6_name(name.b);
    const emu::CoreStorage& core = area.storage();
    std::uint64_t walked = 0;
    std::uint64_t candidates = 0;
    std::optional<ArrayHandle> found;
    for (const BlockInfo& block : area.blocks()) {
        ++walked;
        if (block.kind != ArrayKind::upic) {
            continue;
        }
        ++candidates;
        const auto na = core.view(block.origin + 8, 6);
        const auto nb = core.view(block.origin + 14, 6);
        if (std::equal(a.begin(), a.end(), na.begin()) &&
            std::equal(b.begin(), b.end(), nb.begin()) &&
            core.load_u16(block.origin + 20) == name.frame) {
            found = area.handle_at(block.origin + block_header_bytes);
            break;
        }
    }
    area.supervisor().charge(geometry::lookup_profile(walked, candidates));
    return found;
}

UpicArray node_upic(ArrayArea& area, const SpicArray& spic, int row) {
    const Entry called(area, Group::spic_ops);
    const SpicNode n = spic.node(row);
    if (!upic_node(n.kind)) {
        throw ArrayError(spic_text(spic) + ", row " + std::to_string(row) + " (" + n.name +
                         ") is " + spic_row_kind_name(n.kind) + ", not a UPIC node");
    }
    const ArrayName name = spic.upic_name(row);
    const std::optional<ArrayHandle> h = find_upic(area, name);
    if (!h) {
        throw ArrayError(spic_text(spic) + ", row " + std::to_string(row) + " (" + n.name +
                         "): UPIC " + (name.a.empty() ? "" : name.a) + "." + name.b +
                         (name.frame != 0 ? "(" + std::to_string(name.frame) + ")" : "") +
                         " is not in core");
    }
    return {area, *h};
}

int hinge_owner(const SpicArray& spic, int row) {
    int f = spic.node(row).father;
    while (f != 0 && !upic_node(spic.node(f).kind)) {
        f = spic.node(f).father;
    }
    return f;
}

std::vector<int> branch_rows(const SpicArray& spic, int row) {
    const std::vector<SpicNode> all = spic.nodes();
    const auto start =
        std::find_if(all.begin(), all.end(), [row](const SpicNode& n) { return n.row == row; });
    if (start == all.end()) {
        throw ArrayError(spic_text(spic) + ": row " + std::to_string(row) +
                         " is not a node of the tree");
    }
    // In pre-order a branch is contiguous: the node, then everything whose father is in it.
    std::vector<int> rows{row};
    for (auto it = start + 1; it != all.end(); ++it) {
        if (std::find(rows.begin(), rows.end(), it->father) == rows.end()) {
            break;
        }
        rows.push_back(it->row);
    }
    return rows;
}

int attach(ArrayArea& area, SpicArray& spic, int father_row, std::string_view b_name,
           std::string_view a_name, int hinge_row) {
    const Entry called(area, Group::spic_ops);
    const SpicNode father = spic.node(father_row);
    const int owner = upic_node(father.kind) ? father_row : hinge_owner(spic, father_row);
    if (owner == 0) {
        throw ArrayError(spic_text(spic) + ", row " + std::to_string(father_row) +
                         ": no UPIC ancestor holds a hinge for " + std::string(b_name));
    }
    UpicArray father_upic = node_upic(area, spic, owner);
    const std::string a = a_name.empty() ? spic.name() : std::string(a_name);
    const std::optional<ArrayHandle> son_handle =
        find_upic(area, {.a = a, .b = std::string(b_name), .frame = 0});
    if (!son_handle) {
        throw ArrayError(spic_text(spic) + ": UPIC " + a + "." + std::string(b_name) +
                         " is not in core, so it cannot be attached to row " +
                         std::to_string(father_row));
    }
    UpicArray son(area, *son_handle);
    if (son.handle() == father_upic.handle()) {
        throw ArrayError(spic_text(spic) + ": UPIC " + a + "." + std::string(b_name) +
                         " cannot be attached to a hinge of itself");
    }
    if (hinge_row < 2 || hinge_row > father_upic.hinges_used() + 1) {
        throw ArrayError(row_text(spic, owner) + ": HFN " + std::to_string(hinge_row) +
                         " is not a hinge of UPIC " + area.name(father_upic.handle()) +
                         " (rows 2-" + std::to_string(father_upic.hinges_used() + 1) + ")");
    }
    const UpicArray::PointE hinge = father_upic.point_e(hinge_row);
    const UpicArray::PointE pivot = son.point_e(UpicArray::pivot_row);
    const int row = spic.add_son(father_row, b_name, a_name, hinge_row);
    area.supervisor().charge(geometry::node_profile());
    // R-S2: the son's pivot is affixed to the hinge: DX = HX - PX, DY = HY - PY (LE, SE, STE
    // each), then the translation loop.
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    const Real4 dx = fpu.store(fpu.subtract(fpu.load(hinge.x), pivot.x, emu::Operand::storage));
    const Real4 dy = fpu.store(fpu.subtract(fpu.load(hinge.y), pivot.y, emu::Operand::storage));
    upic_ops::transform(son, Affine::translation(dx, dy), geometry::PointLoop::translate_in_place);
    return row;
}

SpicArray detach(ArrayArea& area, SpicArray& spic, int row, std::string_view new_name) {
    const Entry called(area, Group::spic_ops);
    if (row == SpicArray::principal_row) {
        throw ArrayError(spic_text(spic) + ": row 2 is the principal node; the whole SPIC is " +
                         "already a SPIC of its own");
    }
    const std::vector<int> rows = branch_rows(spic, row);
    if (!upic_node(spic.node(row).kind)) {
        throw ArrayError(row_text(spic, row) +
                         " is a label; the principal node of a SPIC must be a UPIC node");
    }
    const SpicNode root = spic.node(row);
    if (c6_text(c6_name(root.a_name)).empty()) {
        throw ArrayError(row_text(spic, row) +
                         " shows a standalone UPIC, which cannot be a principal node");
    }
    const auto estimate =
        static_cast<std::uint16_t>(std::min<std::size_t>(rows.size() * 2 + 1, 32'767));
    SpicArray branch = SpicArray::create(area, new_name, estimate);
    try {
        std::vector<std::pair<int, int>> renumbered; // old row, new row
        const auto new_row = [&](int old) {
            for (const auto& [o, n] : renumbered) {
                if (o == old) {
                    return n;
                }
            }
            return 0;
        };
        for (const int r : rows) {
            const SpicNode n = spic.node(r);
            int made = 0;
            if (r == row) {
                branch.set_principal(n.name, n.a_name);
                made = SpicArray::principal_row;
            } else if (n.kind == SpicRowKind::label) {
                made = branch.add_label(new_row(n.father), n.name);
            } else if (c6_text(c6_name(n.a_name)).empty()) {
                made = branch.add_standalone_son(new_row(n.father), n.name, n.hinge);
            } else {
                made = branch.add_son(new_row(n.father), n.name, n.a_name, n.hinge);
            }
            renumbered.emplace_back(r, made);
            area.supervisor().charge(geometry::node_profile());
        }
    } catch (...) {
        branch.free_arrays();
        throw;
    }
    spic.delete_branch(row);
    return branch;
}

void relocate_pivot(ArrayArea& area, SpicArray& spic, int row, double x, double y) {
    const Entry called(area, Group::spic_ops);
    UpicArray own = node_upic(area, spic, row);
    std::vector<std::pair<UpicArray, int>> moves{{own, UpicArray::pivot_row}};
    if (row != SpicArray::principal_row) {
        const int owner = hinge_owner(spic, row);
        const int hinge = spic.node(row).hinge;
        UpicArray father = node_upic(area, spic, owner);
        father.point(hinge); // a hinge in use, or ArrayError naming the UPIC and the row
        moves.emplace_back(father, hinge);
        for (const SpicNode& n : spic.nodes()) {
            if (n.row != row && upic_node(n.kind) && n.hinge == hinge &&
                hinge_owner(spic, n.row) == owner) {
                moves.emplace_back(node_upic(area, spic, n.row), UpicArray::pivot_row);
            }
        }
    }
    for (auto& [upic, r] : moves) {
        upic_ops::move_point(upic, r, x, y);
    }
}

void rotate_branch(ArrayArea& area, SpicArray& spic, int row, double degrees, Centre centre) {
    const Entry called(area, Group::spic_ops);
    const UpicArray::PointE c = centre_of(area, spic, row, centre);
    geometry::ShortMath math(area.supervisor());
    const geometry::SinCos sc = math.sin_cos_degrees(geometry::given(degrees, "rotation angle"));
    move_branch(area, spic, row, Affine::rotation(math.fpu(), sc, c.x, c.y),
                geometry::PointLoop::transform_in_place, math);
}

void scale_branch(ArrayArea& area, SpicArray& spic, int row, double factor, Centre centre) {
    const Entry called(area, Group::spic_ops);
    if (!(factor > 0.0)) {
        throw ArrayError(row_text(spic, row) + ": scale factor " + std::to_string(factor) +
                         " is not above 0");
    }
    const UpicArray::PointE c = centre_of(area, spic, row, centre);
    geometry::ShortMath math(area.supervisor());
    move_branch(area, spic, row, Affine::scaling(geometry::given(factor, "scale factor"), c.x, c.y),
                geometry::PointLoop::scale_in_place, math);
}

void translate_branch(ArrayArea& area, SpicArray& spic, int row, double dx, double dy) {
    const Entry called(area, Group::spic_ops);
    geometry::ShortMath math(area.supervisor());
    move_branch(area, spic, row,
                Affine::translation(geometry::given(dx, "DX"), geometry::given(dy, "DY")),
                geometry::PointLoop::translate_in_place, math);
}

void translate_branch(ArrayArea& area, SpicArray& spic, int row, Real4 dx, Real4 dy) {
    const Entry called(area, Group::spic_ops);
    geometry::ShortMath math(area.supervisor());
    move_branch(area, spic, row, Affine::translation(dx, dy),
                geometry::PointLoop::translate_in_place, math);
}

namespace {

void need_principal(const SpicArray& spic) {
    if (spic.last_row() < SpicArray::principal_row) {
        throw ArrayError(spic_text(spic) + " has no principal node (row 2)");
    }
}

} // namespace

void rotate_spic(ArrayArea& area, SpicArray& spic, double degrees, Centre centre) {
    const Entry called(area, Group::spic_ops);
    need_principal(spic);
    rotate_branch(area, spic, SpicArray::principal_row, degrees, centre);
}

void scale_spic(ArrayArea& area, SpicArray& spic, double factor, Centre centre) {
    const Entry called(area, Group::spic_ops);
    need_principal(spic);
    scale_branch(area, spic, SpicArray::principal_row, factor, centre);
}

void translate_spic(ArrayArea& area, SpicArray& spic, double dx, double dy) {
    const Entry called(area, Group::spic_ops);
    need_principal(spic);
    translate_branch(area, spic, SpicArray::principal_row, dx, dy);
}

std::vector<JointGap> joint_gaps(ArrayArea& area, const SpicArray& spic) {
    const Entry called(area, Group::spic_ops);
    std::vector<JointGap> gaps;
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    for (const SpicNode& n : spic.nodes()) {
        if (n.row == SpicArray::principal_row || !upic_node(n.kind)) {
            continue;
        }
        const UpicArray::PointE pivot = node_upic(area, spic, n.row).point_e(UpicArray::pivot_row);
        const UpicArray::PointE hinge =
            node_upic(area, spic, hinge_owner(spic, n.row)).point_e(n.hinge);
        // LE ; SE for X and Y, then SQRT(DX*DX + DY*DY); LTER and BC on the length.
        const Real4 dx = fpu.subtract(fpu.load(pivot.x), hinge.x, emu::Operand::storage);
        const Real4 dy = fpu.subtract(fpu.load(pivot.y), hinge.y, emu::Operand::storage);
        const Real4 d = fpu.test(math.length(dx, dy));
        area.supervisor().charge(emu::Op::BC_not_taken);
        if (d.to_double() != 0.0) {
            gaps.push_back({n.row, d.to_double()});
        }
    }
    return gaps;
}

} // namespace anim::spic_ops
