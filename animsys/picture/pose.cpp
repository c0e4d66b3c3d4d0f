// The frame computation of R-A1-R-A4 and R-A6 (thesis chapter 3, fig 3.11, fig 3.12, l. 2666-
// 2829; docs/layouts.md sections 4 and 6); the semantics are written out in pose.h. Everything
// is found and checked first (the principal node, every node's UPIC in core, the hinges, the
// names of the arrays to be made, every new coordinate), then the arrays are allocated (all of
// them, or none: a CORE FULL frees those already made) and written.
#include "animsys/picture/pose.h"

#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "animsys/core/work_array.h"
#include "animsys/picture/geometry_cost.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"

#include <algorithm>
#include <optional>

namespace anim {

namespace {

bool upic_node(SpicRowKind kind) {
    return kind == SpicRowKind::upic || kind == SpicRowKind::frame_set;
}

std::string table_text(ArrayArea& area, const AngleTable& table) {
    return "angle table " + area.name(table.handle());
}

using emu::Operand;
using emu::Real4;

// One part to be made: the node, its stored UPIC, its rows in use, and where the new
// coordinates of the first are in the work array (the rest follow).
struct Planned {
    int row = 0;
    std::string b;
    UpicArray source;
    std::vector<int> rows;
    std::size_t first_point = 0;
};

// The pose's work array in the array area (KIND X'0F', named *POSE), where the statements
// store what they compute, so that it takes core as a 1972 program's work arrays did: for
// each SPIC row 9 E (a node's map A, B, C, D, U, V, E, F and its PHI), then X and Y of every
// row in use of every part, in plan order. Made before the frame's arrays, freed after them.
class PoseWork {
public:
    static constexpr std::uint32_t node_bytes = 36;

    PoseWork(ArrayArea& area, std::size_t rows, std::size_t points)
        : m_work(
              area, "*POSE",
              static_cast<std::uint32_t>(node_bytes * rows + 8 * std::max<std::size_t>(points, 1))),
          m_points_at(static_cast<std::uint32_t>(node_bytes * rows)) {}

    void set_map(std::size_t row, const Affine& m) {
        std::uint32_t at = node(row);
        for (const Real4 v : {m.a, m.b, m.c, m.d, m.u, m.v, m.e, m.f}) {
            m_work.put_e(at, v);
            at += 4;
        }
    }
    Affine map(std::size_t row) const {
        const std::uint32_t at = node(row);
        return {.a = m_work.get_e(at),
                .b = m_work.get_e(at + 4),
                .c = m_work.get_e(at + 8),
                .d = m_work.get_e(at + 12),
                .u = m_work.get_e(at + 16),
                .v = m_work.get_e(at + 20),
                .e = m_work.get_e(at + 24),
                .f = m_work.get_e(at + 28)};
    }
    void set_phi(std::size_t row, Real4 v) { m_work.put_e(node(row) + 32, v); }
    Real4 phi(std::size_t row) const { return m_work.get_e(node(row) + 32); }
    void set_point(std::size_t k, UpicArray::PointE p) {
        m_work.put_e(point(k), p.x);
        m_work.put_e(point(k) + 4, p.y);
    }
    UpicArray::PointE point_at(std::size_t k) const {
        return {m_work.get_e(point(k)), m_work.get_e(point(k) + 4)};
    }

private:
    static std::uint32_t node(std::size_t row) {
        return node_bytes * static_cast<std::uint32_t>(row);
    }
    std::uint32_t point(std::size_t k) const {
        return m_points_at + 8 * static_cast<std::uint32_t>(k);
    }

    WorkArray m_work;
    std::uint32_t m_points_at;
};

// What every phase of compute_pose reads: the SPIC, its nodes in pre-order, its last row, and
// the unit the arithmetic runs on.
struct PoseContext {
    ArrayArea& area;
    const SpicArray& spic;
    const std::vector<SpicNode>& nodes;
    const std::string& spic_text;
    std::size_t last;
    geometry::ShortMath& math;
    PoseWork* work = nullptr;
};

// An exponent overflow since `before` (a result beyond short floating point) refused, naming
// the node and what was being computed.
void check_range(const PoseContext& pose, std::uint64_t before, const SpicNode& n,
                 const std::string& what) {
    if (pose.math.overflows() != before) {
        throw ArrayError(pose.spic_text + ", row " + std::to_string(n.row) + " (" + n.name + "), " +
                         what + " would leave short floating point (an exponent " + "overflow)");
    }
}

// Every node's UPIC in core (by row); B names that can name the frame's arrays.
std::vector<std::optional<UpicArray>> node_upics(const PoseContext& pose,
                                                 std::string_view frame_set, std::uint16_t frame) {
    std::vector<std::optional<UpicArray>> upic(pose.last + 1);
    for (const SpicNode& n : pose.nodes) {
        if (!upic_node(n.kind)) {
            continue;
        }
        for (const SpicNode& m : pose.nodes) {
            if (m.row != n.row && upic_node(m.kind) && m.name == n.name && upic[m.row]) {
                throw ArrayError(pose.spic_text + ": rows " + std::to_string(m.row) + " and " +
                                 std::to_string(n.row) + " are both " + n.name +
                                 "; the arrays of a frame are named by B, so B names must differ");
            }
        }
        upic[n.row] = spic_ops::node_upic(pose.area, pose.spic, n.row);
        const ArrayName out{.a = std::string(frame_set), .b = n.name, .frame = frame};
        if (spic_ops::find_upic(pose.area, out)) {
            throw ArrayError("UPIC " + out.a + "." + out.b + "(" + std::to_string(frame) +
                             ") is already in core; frame " + std::to_string(frame) + " of " +
                             out.a + " would replace it");
        }
    }
    return upic;
}

// Each node's own angle and whether its hinges are free, by row.
struct RowValues {
    std::vector<Real4> own;
    std::vector<bool> free_hinges;
};

// The table's rows (R-A1, R-A6): each segment row names nodes, or is ignored.
RowValues table_row_values(const PoseContext& pose, const AngleTable& table,
                           const PoseValues& values, std::vector<IgnoredRow>& ignored) {
    RowValues out{std::vector<Real4>(pose.last + 1, geometry::short_zero),
                  std::vector<bool>(pose.last + 1, false)};
    const int nu = table.rows_used();
    for (int r = 1; r <= nu; ++r) {
        if (table.row_kind(r) != AngleRowKind::segment) {
            continue;
        }
        pose.area.supervisor().charge(geometry::name_compare_profile(pose.nodes.size()));
        const std::string name = table.name(r);
        bool named = false;
        bool label = false;
        for (const SpicNode& n : pose.nodes) {
            if (n.name != name) {
                continue;
            }
            if (!upic_node(n.kind)) {
                label = true;
                continue;
            }
            named = true;
            out.own[n.row] = values.segment[static_cast<std::size_t>(r - 1)];
            out.free_hinges[n.row] = table.free_hinges(r);
        }
        if (!named) {
            ignored.push_back({r, name,
                               label ? "names a label of " + pose.spic_text + ", which has no pivot"
                                     : pose.spic_text + " has no node " + name});
        }
    }
    return out;
}

// Each node's map (R-A1-R-A4), pre-order, so a father is placed before its sons. The whole
// picture's move (R-A2, R-A3) is folded into every node's map, so that a son's pivot lands on
// the very point its father's hinge was computed to (a product of two truncated maps would miss
// it by a digit): a node's points go to Q + S R(PHI + DTHETA) (x - its stored pivot), where Q is
// P + (DX, DY) for the principal node and the father's hinge through the father's map for any
// other. The statements for a node: the hinge through the father's map (the general point
// statements) or QX = PX + DX, QY = PY + DY (LE, AE, STE each); PHI = PHI(F) + V (LE, AE, STE;
// PHI(F) is 0 under free hinges); T = PHI + DTHETA (LE, AE, STE); SIN and COS of T;
// A = D = S*C, C = S*SIN (LE, ME, STE each), B = -C (LCER, STE).
void node_maps(const PoseContext& pose, const std::vector<std::optional<UpicArray>>& upic,
               const RowValues& values, const PoseValues& whole) {
    emu::Supervisor& sup = pose.area.supervisor();
    emu::Fpu& fpu = pose.math.fpu();
    PoseWork& work = *pose.work;
    const auto statement = [&fpu](Real4 a, Real4 b) {
        return fpu.store(fpu.add(fpu.load(a), b, Operand::storage));
    };
    for (const SpicNode& n : pose.nodes) {
        sup.charge(geometry::node_profile());
        if (!upic_node(n.kind)) {
            continue;
        }
        const std::uint64_t overflows = pose.math.overflows();
        const UpicArray::PointE pivot = upic[n.row]->point_e(UpicArray::pivot_row);
        UpicArray::PointE q;
        Real4 inherited = geometry::short_zero;
        if (n.row == SpicArray::principal_row) {
            q = {statement(pivot.x, whole.dx), statement(pivot.y, whole.dy)};
        } else {
            const int owner = spic_ops::hinge_owner(pose.spic, n.row);
            const auto father_row = static_cast<std::size_t>(owner);
            const UpicArray& father = *upic[father_row];
            if (n.hinge < 2 || n.hinge > father.hinges_used() + 1) {
                throw ArrayError(pose.spic_text + ", row " + std::to_string(n.row) + " (" + n.name +
                                 "), HFN: " + std::to_string(n.hinge) + " is not a hinge of UPIC " +
                                 pose.area.name(father.handle()) + " (rows 2-" +
                                 std::to_string(father.hinges_used() + 1) + ")");
            }
            q = work.map(father_row).apply(fpu, father.point_e(n.hinge));
            inherited =
                values.free_hinges[father_row] ? geometry::short_zero : work.phi(father_row);
        }
        const Real4 phi = statement(inherited, values.own[n.row]);
        work.set_phi(n.row, phi);
        const geometry::SinCos sc = pose.math.sin_cos_degrees(statement(phi, whole.dtheta));
        const Real4 s_cos =
            fpu.store(fpu.multiply(fpu.load(whole.scale), sc.cos, Operand::storage));
        const Real4 s_sin =
            fpu.store(fpu.multiply(fpu.load(whole.scale), sc.sin, Operand::storage));
        work.set_map(n.row, Affine{.a = s_cos,
                                   .b = fpu.store(fpu.negate(s_sin)),
                                   .c = s_sin,
                                   .d = s_cos,
                                   .u = pivot.x,
                                   .v = pivot.y,
                                   .e = q.x,
                                   .f = q.y});
        check_range(pose, overflows, n, "its map");
    }
}

// Every part's rows in use, in plan order (the work array's points).
std::vector<Planned> parts_of(const PoseContext& pose,
                              const std::vector<std::optional<UpicArray>>& upic) {
    std::vector<Planned> plan;
    std::size_t points = 0;
    for (const SpicNode& n : pose.nodes) {
        if (!upic_node(n.kind)) {
            continue;
        }
        Planned part{
            .row = n.row, .b = n.name, .source = *upic[n.row], .rows = {}, .first_point = points};
        part.rows = upic_ops::rows_in_use(part.source);
        points += part.rows.size();
        plan.push_back(std::move(part));
    }
    return plan;
}

// Every new coordinate, checked before anything is allocated: the general point statements
// for each row in use, through the node's map, into the work array.
void plan_parts(const PoseContext& pose, const std::vector<Planned>& plan,
                const std::string& column) {
    emu::Fpu& fpu = pose.math.fpu();
    for (const Planned& part : plan) {
        const Affine map = pose.work->map(static_cast<std::size_t>(part.row));
        const SpicNode n = pose.spic.node(part.row);
        for (std::size_t i = 0; i < part.rows.size(); ++i) {
            const std::uint64_t overflows = pose.math.overflows();
            pose.work->set_point(part.first_point + i,
                                 map.apply(fpu, part.source.point_e(part.rows[i])));
            check_range(pose, overflows, n, column + ": UPIC row " + std::to_string(part.rows[i]));
        }
    }
}

// All the arrays, or none; then their points written.
void make_arrays(const PoseContext& pose, const std::vector<Planned>& plan,
                 std::string_view frame_set, std::uint16_t frame, FrameResult& result) {
    result.picture.name = c6_text(c6_name(frame_set));
    result.picture.frame = frame;
    std::vector<UpicArray> made;
    try {
        for (const Planned& part : plan) {
            made.push_back(
                UpicArray::copy(pose.area, part.source,
                                {.a = std::string(frame_set), .b = part.b, .frame = frame}));
            result.picture.parts.push_back({part.row, part.b, made.back().handle()});
        }
    } catch (...) {
        for (const UpicArray& u : made) {
            pose.area.free(u.handle());
        }
        throw;
    }
    for (std::size_t k = 0; k < plan.size(); ++k) {
        UpicArray& out = made[k];
        pose.area.supervisor().charge(
            geometry::upic_loop_profile(geometry::PointLoop::transform_in_place, out.rows_used(),
                                        out.hinges_allowed(), out.hinges_used()));
        for (std::size_t i = 0; i < plan[k].rows.size(); ++i) {
            out.set_point_e(plan[k].rows[i], pose.work->point_at(plan[k].first_point + i));
        }
        result.points += static_cast<int>(plan[k].rows.size());
    }
}

} // namespace

PoseValues column_values(ArrayArea& area, const AngleTable& table, int key) {
    const Entry called(area, Group::pose);
    const int nku = table.key_frames_used();
    if (key < 1 || key > nku) {
        throw ArrayError(table_text(area, table) + ": column " + std::to_string(key) +
                         (key < 1 ? " is not a key-frame column (1 first)"
                                  : " is past NKU " + std::to_string(nku)) +
                         " (key frames 1-" + std::to_string(nku) + ")");
    }
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    PoseValues values;
    const int nu = table.rows_used();
    values.segment.assign(static_cast<std::size_t>(nu), geometry::short_zero);
    for (int r = 1; r <= nu; ++r) {
        const AngleRowKind kind = table.row_kind(r);
        if (kind == AngleRowKind::segment) {
            values.segment[static_cast<std::size_t>(r - 1)] = table.value_e(r, key);
            continue;
        }
        // A reserved row: the changes since the previous key frame, summed (a product for
        // SCALE) over key frames 1..k in a register: LE the total; AE (ME) each V(J); STE.
        area.supervisor().charge(geometry::column_sum_profile(static_cast<std::uint64_t>(key)));
        Real4* total = nullptr;
        switch (kind) {
        case AngleRowKind::xaxis:
            total = &values.dx;
            break;
        case AngleRowKind::yaxis:
            total = &values.dy;
            break;
        case AngleRowKind::rotate:
            total = &values.dtheta;
            break;
        case AngleRowKind::scale:
            total = &values.scale;
            break;
        case AngleRowKind::segment:
            continue;
        }
        Real4 sum = fpu.load(*total);
        for (int j = 1; j <= key; ++j) {
            const Real4 v = table.value_e(r, j);
            if (kind != AngleRowKind::scale) {
                sum = fpu.add(sum, v, Operand::storage);
                continue;
            }
            // IF (V(J) .LE. 0.) GO TO error: LE F2,V ; LTER F2,F2 ; BC.
            fpu.test(fpu.load(v));
            area.supervisor().charge(emu::Op::BC_not_taken);
            if (v.to_double() <= 0.0) {
                throw ArrayError(table_text(area, table) + ", row " + std::to_string(r) +
                                 " (SCALE), column " + std::to_string(j) + ": " +
                                 std::to_string(v.to_double()) + " is not above 0");
            }
            sum = fpu.multiply(sum, v, Operand::storage);
        }
        *total = fpu.store(sum);
    }
    return values;
}

PoseValues interpolate(emu::Supervisor& supervisor, const PoseValues& from, const PoseValues& to,
                       Real4 t) {
    if (from.segment.size() != to.segment.size()) {
        throw ArrayError("the two columns to interpolate come from tables of different rows");
    }
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    // V = A + T*(B - A): LE F0,B ; SE F0,A ; ME F0,T ; AE F0,A ; STE F0,V; LA and BCT a value.
    const auto lerp = [&](Real4 a, Real4 b) {
        const Real4 d = fpu.subtract(fpu.load(b), a, Operand::storage);
        supervisor.charge(emu::Op::LA);
        supervisor.charge(emu::Op::BCT);
        return fpu.store(fpu.add(fpu.multiply(d, t, Operand::storage), a, Operand::storage));
    };
    PoseValues v;
    for (std::size_t k = 0; k < from.segment.size(); ++k) {
        v.segment.push_back(lerp(from.segment[k], to.segment[k]));
    }
    v.dx = lerp(from.dx, to.dx);
    v.dy = lerp(from.dy, to.dy);
    v.dtheta = lerp(from.dtheta, to.dtheta);
    v.scale = lerp(from.scale, to.scale);
    return v;
}

FrameResult compute_frame(ArrayArea& area, const SpicArray& spic, const AngleTable& table, int key,
                          std::string_view frame_set) {
    const Entry called(area, Group::pose);
    const emu::Ticks before = area.supervisor().cpu().total_ns();
    const PoseValues values = column_values(area, table, key);
    FrameResult result =
        compute_pose(area, spic, table, values, frame_set, static_cast<std::uint16_t>(key),
                     "column " + std::to_string(key));
    result.cpu_ns = area.supervisor().cpu().total_ns() - before;
    return result;
}

FrameResult compute_pose(ArrayArea& area, const SpicArray& spic, const AngleTable& table,
                         const PoseValues& values, std::string_view frame_set, std::uint16_t frame,
                         const std::string& column) {
    const Entry called(area, Group::pose);
    emu::Supervisor& sup = area.supervisor();
    const emu::Ticks before = sup.cpu().total_ns();
    const std::string spic_text = "SPIC " + spic.name();
    if (spic.last_row() < SpicArray::principal_row) {
        throw ArrayError(spic_text + " has no principal node (row 2): " + table_text(area, table) +
                         ", " + column + " cannot be applied to it");
    }
    c6_name(frame_set); // the frame set's name is a name
    if (values.segment.size() != table.rows_used()) {
        throw ArrayError(table_text(area, table) + ", " + column + ": the values do not match " +
                         "the table's rows");
    }
    const std::vector<SpicNode> nodes = spic.nodes();
    geometry::ShortMath math(sup);
    PoseContext pose{area, spic, nodes, spic_text, static_cast<std::size_t>(spic.last_row()), math};
    const std::vector<std::optional<UpicArray>> upic = node_upics(pose, frame_set, frame);
    FrameResult result;
    const RowValues own = table_row_values(pose, table, values, result.ignored);
    const std::vector<Planned> plan = parts_of(pose, upic);
    const std::size_t points = plan.empty() ? 0 : plan.back().first_point + plan.back().rows.size();
    PoseWork work(area, pose.last + 1, points);
    pose.work = &work;
    node_maps(pose, upic, own, values);
    plan_parts(pose, plan, column);
    make_arrays(pose, plan, frame_set, frame, result);
    result.cpu_ns = sup.cpu().total_ns() - before;
    return result;
}

void free_picture(ArrayArea& area, const CompletedPicture& picture) {
    const Entry called(area, Group::pose);
    for (const PicturePart& part : picture.parts) {
        if (area.live(part.handle)) {
            area.free(part.handle);
        }
    }
}

} // namespace anim
