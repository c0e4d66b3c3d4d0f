// R-Q5, measuring an angle table from a sequence's frames; see measure.h.
#include "animsys/sequence/measure.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/work_array.h"
#include "animsys/picture/short_math.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <string>

namespace anim {

namespace {

using emu::Operand;
using emu::Real4;

const Real4 half_turn = Real4::constant(180.0);
const Real4 minus_half_turn = Real4::constant(-180.0);
const Real4 turn = Real4::constant(360.0);

// A - B brought into (-180, 180], as a FORTRAN statement function compiled: LE F0,A ; SE F0,B ;
// then CE F0,=E'180' ; BC (and SE F0,=E'360' when above) ; CE F0,=E'-180' ; BC (and AE 360
// when not above); STE. Each branch is charged taken or not as it goes.
Real4 difference(emu::Supervisor& supervisor, emu::Fpu& fpu, Real4 a, Real4 b) {
    Real4 d = fpu.subtract(fpu.load(a), b, Operand::storage);
    while (fpu.compare(d, half_turn, Operand::storage) == emu::HfpCompare::high) {
        supervisor.charge(emu::Op::BC_taken);
        d = fpu.subtract(d, turn, Operand::storage);
    }
    supervisor.charge(emu::Op::BC_not_taken);
    while (fpu.compare(d, minus_half_turn, Operand::storage) != emu::HfpCompare::high) {
        supervisor.charge(emu::Op::BC_taken);
        d = fpu.add(d, turn, Operand::storage);
    }
    supervisor.charge(emu::Op::BC_not_taken);
    return fpu.store(d);
}

// The measure's work values in a work array of the array area (*MEAS, KIND X'0F'): for each
// UPIC node of the base SPIC in tree order, REST (its skeleton angle in the base) and PHI (its
// angle in the frame against REST), E each; then PX and PY, the pivot where the last column
// left it. Made after the table (so that freeing it leaves no hole in front of the result),
// freed on every path (work_array.h).
class MeasureWork {
public:
    static constexpr std::uint32_t node_bytes = 8;

    MeasureWork(ArrayArea& area, std::size_t nodes)
        : m_work(area, "*MEAS", static_cast<std::uint32_t>(node_bytes * nodes + 8)),
          m_pivot_at(static_cast<std::uint32_t>(node_bytes * nodes)) {}

    void set_rest(std::size_t k, Real4 v) { m_work.put_e(node(k), v); }
    Real4 rest(std::size_t k) const { return m_work.get_e(node(k)); }
    void set_phi(std::size_t k, Real4 v) { m_work.put_e(node(k) + 4, v); }
    Real4 phi(std::size_t k) const { return m_work.get_e(node(k) + 4); }
    void set_pivot(Real4 x, Real4 y) {
        m_work.put_e(m_pivot_at, x);
        m_work.put_e(m_pivot_at + 4, y);
    }
    Real4 px() const { return m_work.get_e(m_pivot_at); }
    Real4 py() const { return m_work.get_e(m_pivot_at + 4); }

private:
    static std::uint32_t node(std::size_t k) { return node_bytes * static_cast<std::uint32_t>(k); }

    WorkArray m_work;
    std::uint32_t m_pivot_at;
};

} // namespace

AngleTable measure_angle_table(ArrayArea& area, Libraries& libraries, std::string_view sequence,
                               const SpicArray& base, std::string_view table_name,
                               const std::vector<int>& frames, const AngleTable* states) {
    const Entry called(area, Group::measure);
    emu::Supervisor& supervisor = area.supervisor();
    SequenceFrames seq(area, libraries, sequence);
    std::vector<int> columns = frames;
    if (columns.empty()) {
        for (int k = 1; k <= seq.frame_count(); ++k) {
            columns.push_back(k);
        }
    }
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    std::vector<SpicNode> nodes;
    for (const SpicNode& n : base.nodes()) {
        if (n.kind == SpicRowKind::upic) {
            nodes.push_back(n);
        }
    }
    // A node's place in the work array (tree order, so an owner comes before its sons).
    auto slot = [&nodes](int row) {
        return static_cast<std::size_t>(
            std::find_if(nodes.begin(), nodes.end(),
                         [row](const SpicNode& n) { return n.row == row; }) -
            nodes.begin());
    };
    auto is_free = [&](const std::string& b) {
        if (!states) {
            return false;
        }
        const int r = states->find(b);
        return r != 0 && states->free_hinges(r);
    };
    AngleTable table = AngleTable::create(area, table_name, static_cast<int>(nodes.size()) + 2,
                                          static_cast<int>(columns.size()));
    try {
        MeasureWork w(area, nodes.size());
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            w.set_rest(k, geometry::given(upic_ops::skeleton_angle(
                                              spic_ops::node_upic(area, base, nodes[k].row)),
                                          "a skeleton angle"));
        }
        const UpicArray::PointE p0 =
            spic_ops::node_upic(area, base, SpicArray::principal_row).point_e(UpicArray::pivot_row);
        w.set_pivot(p0.x, p0.y);
        for (const SpicNode& n : nodes) {
            (void)table.add_row(n.name, is_free(n.name));
        }
        const int xrow = table.add_row("XAXIS");
        const int yrow = table.add_row("YAXIS");
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const int key = table.add_key_frame();
            SequenceFrame f = seq.frame(columns[c], "ZQMEAS");
            for (std::size_t k = 0; k < nodes.size(); ++k) {
                const SpicNode& n = nodes[k];
                const PicturePart* part = nullptr;
                for (const PicturePart& p : f.picture.parts) {
                    part = p.b == n.name ? &p : part;
                }
                // The frame's parts searched by name up to the node's (all of them if absent).
                charges::names_compared(
                    supervisor,
                    part == nullptr
                        ? f.picture.parts.size()
                        : static_cast<std::uint64_t>(part - f.picture.parts.data()) + 1);
                if (!part) {
                    free_picture(area, f.picture);
                    throw emu::InputError("MEASURE " + std::string(sequence) + ", FRAME " +
                                          std::to_string(columns[c]) + ": NODE " + n.name +
                                          " OF SPIC " + base.name() + " IS NOT IN THE FRAME");
                }
                const UpicArray u(area, part->handle);
                const Real4 angle =
                    geometry::given(upic_ops::skeleton_angle(u), "a skeleton angle");
                w.set_phi(k, difference(supervisor, fpu, angle, w.rest(k)));
                Real4 own = w.phi(k);
                if (n.row != SpicArray::principal_row) {
                    const int owner = spic_ops::hinge_owner(base, n.row);
                    if (!is_free(base.node(owner).name)) {
                        // An owner that is not measured (a frame-set node) counts as 0.
                        const std::size_t o = slot(owner);
                        own = difference(supervisor, fpu, w.phi(k),
                                         o < nodes.size() ? w.phi(o) : Real4{});
                    }
                }
                table.set_value_e(table.find(n.name), key, own);
                if (n.row == SpicArray::principal_row) {
                    // The pivot's move since the last column: LE ; SE ; STE for X and Y.
                    const UpicArray::PointE p = u.point_e(UpicArray::pivot_row);
                    table.set_value_e(
                        xrow, key,
                        fpu.store(fpu.subtract(fpu.load(p.x), w.px(), Operand::storage)));
                    table.set_value_e(
                        yrow, key,
                        fpu.store(fpu.subtract(fpu.load(p.y), w.py(), Operand::storage)));
                    w.set_pivot(p.x, p.y);
                }
            }
            free_picture(area, f.picture);
        }
    } catch (...) {
        area.free(table.handle());
        throw;
    }
    return table;
}

} // namespace anim
