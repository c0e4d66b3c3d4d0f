// R-Q5, measuring an angle table from a sequence's frames; see measure.h.
#include "animsys/sequence/measure.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/error.h"

#include <array>
#include <cmath>
#include <map>
#include <string>

namespace anim {

namespace {

// An angle brought into (-180, 180] by a FORTRAN routine: the difference formed (SE), tested
// against 180 and -180 (2 CE, 2 BC not taken, the usual case needing no turn).
constexpr std::array<emu::OpCount, 3> normalise_profile{
    {{emu::Op::SE, 1}, {emu::Op::CE, 2}, {emu::Op::BC_not_taken, 2}}};

double normalised(double degrees) {
    while (degrees > 180.0) {
        degrees -= 360.0;
    }
    while (degrees <= -180.0) {
        degrees += 360.0;
    }
    return degrees;
}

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
    std::vector<SpicNode> nodes;
    std::map<int, double> rest;
    for (const SpicNode& n : base.nodes()) {
        if (n.kind == SpicRowKind::upic) {
            nodes.push_back(n);
            rest[n.row] = upic_ops::skeleton_angle(spic_ops::node_upic(area, base, n.row));
        }
    }
    const UpicPoint p0 =
        spic_ops::node_upic(area, base, SpicArray::principal_row).point(UpicArray::pivot_row);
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
        for (const SpicNode& n : nodes) {
            (void)table.add_row(n.name, is_free(n.name));
        }
        const int xrow = table.add_row("XAXIS");
        const int yrow = table.add_row("YAXIS");
        double px = p0.x;
        double py = p0.y;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const int key = table.add_key_frame();
            SequenceFrame f = seq.frame(columns[c], "ZQMEAS");
            std::map<int, double> phi;
            for (const SpicNode& n : nodes) {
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
                supervisor.charge(normalise_profile);
                if (!part) {
                    free_picture(area, f.picture);
                    throw emu::InputError("MEASURE " + std::string(sequence) + ", FRAME " +
                                          std::to_string(columns[c]) + ": NODE " + n.name +
                                          " OF SPIC " + base.name() + " IS NOT IN THE FRAME");
                }
                const UpicArray u(area, part->handle);
                phi[n.row] = normalised(upic_ops::skeleton_angle(u) - rest[n.row]);
                double own = phi[n.row];
                if (n.row != SpicArray::principal_row) {
                    const int owner = spic_ops::hinge_owner(base, n.row);
                    if (!is_free(base.node(owner).name)) {
                        supervisor.charge(normalise_profile);
                        own = normalised(phi[n.row] - phi[owner]);
                    }
                }
                table.set_value(table.find(n.name), key, own);
                if (n.row == SpicArray::principal_row) {
                    const UpicPoint p = u.point(UpicArray::pivot_row);
                    table.set_value(xrow, key, p.x - px);
                    table.set_value(yrow, key, p.y - py);
                    px = p.x;
                    py = p.y;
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
