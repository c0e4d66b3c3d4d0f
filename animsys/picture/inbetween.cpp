// In-betweening, R-A5 (thesis chapter 3, l. 2684-2690): linear interpolation of completed
// pictures, the thesis's way, and interpolation of angle columns with the pictures computed
// again, the other way (inbetween.h). Each in-between is a copy of the first picture with every
// point moved in place (the loop of geometry_cost.cpp, charged).
#include "animsys/picture/inbetween.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "animsys/picture/geometry_cost.h"
#include "animsys/picture/short_math.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"

#include <string>

namespace anim {

namespace {

std::string picture_text(const CompletedPicture& p) {
    return "picture " + p.name + "(" + std::to_string(p.frame) + ")";
}

// Same parts, same B names, same NU, HA and HU.
void check_same_structure(ArrayArea& area, const CompletedPicture& a, const CompletedPicture& b) {
    if (a.parts.size() != b.parts.size()) {
        throw ArrayError(picture_text(a) + " has " + std::to_string(a.parts.size()) + " UPICs, " +
                         picture_text(b) + " " + std::to_string(b.parts.size()) +
                         ": not the same structure");
    }
    for (std::size_t k = 0; k < a.parts.size(); ++k) {
        const UpicArray ua(area, a.parts[k].handle);
        const UpicArray ub(area, b.parts[k].handle);
        const bool same = a.parts[k].b == b.parts[k].b && ua.rows_used() == ub.rows_used() &&
                          ua.hinges_allowed() == ub.hinges_allowed() &&
                          ua.hinges_used() == ub.hinges_used();
        if (!same) {
            throw ArrayError(picture_text(a) + " part " + std::to_string(k + 1) + " (" +
                             a.parts[k].b + ", NU " + std::to_string(ua.rows_used()) + ") and " +
                             picture_text(b) + " part " + std::to_string(k + 1) + " (" +
                             b.parts[k].b + ", NU " + std::to_string(ub.rows_used()) +
                             ") are not the same UPIC shape");
        }
    }
}

void check_count(int n, std::uint16_t first_frame, const char* what) {
    if (n < 0 || first_frame < 1 || first_frame + n - 1 > 32'767) {
        throw ArrayError(std::string(what) + ": " + std::to_string(n) + " in-betweens from frame " +
                         std::to_string(first_frame) + " do not fit frames 1-32767");
    }
}

} // namespace

emu::Real4 inbetween_fraction(emu::Supervisor& supervisor, int i, int n) {
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    // L R2,I ; FLOAT ; L R2,N ; LA R2,1(R2) ; FLOAT ; DER F0,F2 ; STE F0,T
    const emu::Real4 fi = fpu.float_of(i);
    supervisor.charge(emu::Op::LA);
    const emu::Real4 fn = fpu.float_of(n + 1);
    return fpu.store(fpu.divide(fi, fn));
}

InbetweenPicture inbetween_at(ArrayArea& area, const CompletedPicture& from,
                              const CompletedPicture& to, emu::Real4 t, std::string_view name,
                              std::uint16_t frame) {
    const Entry called(area, Group::inbetween);
    emu::Supervisor& sup = area.supervisor();
    geometry::ShortMath math(sup);
    emu::Fpu& fpu = math.fpu();
    using emu::Operand;
    // LE F0,XB ; SE F0,XA ; ME F0,T ; AE F0,XA ; STE F0,XA (geometry_cost.cpp), for X and Y.
    const auto lerp = [&](emu::Real4 pa, emu::Real4 pb) {
        const emu::Real4 d = fpu.subtract(fpu.load(pb), pa, Operand::storage);
        return fpu.store(fpu.add(fpu.multiply(d, t, Operand::storage), pa, Operand::storage));
    };
    InbetweenPicture made{.picture = {.name = std::string(name), .frame = frame, .parts = {}}};
    try {
        for (std::size_t k = 0; k < from.parts.size(); ++k) {
            const UpicArray a(area, from.parts[k].handle);
            const UpicArray b(area, to.parts[k].handle);
            UpicArray out = UpicArray::copy(
                area, a, {.a = std::string(name), .b = from.parts[k].b, .frame = frame});
            made.picture.parts.push_back({from.parts[k].node_row, from.parts[k].b, out.handle()});
            sup.charge(geometry::upic_loop_profile(geometry::PointLoop::interpolate_in_place,
                                                   out.rows_used(), out.hinges_allowed(),
                                                   out.hinges_used()));
            for (const int r : upic_ops::rows_in_use(out)) {
                const UpicArray::PointE pa = a.point_e(r);
                const UpicArray::PointE pb = b.point_e(r);
                out.set_point_e(r, {lerp(pa.x, pb.x), lerp(pa.y, pb.y)});
                ++made.points;
            }
        }
    } catch (...) {
        free_picture(area, made.picture);
        throw;
    }
    return made;
}

std::vector<CompletedPicture> inbetween_points(ArrayArea& area, const CompletedPicture& from,
                                               const CompletedPicture& to, int n,
                                               std::string_view name, std::uint16_t first_frame) {
    const Entry called(area, Group::inbetween);
    charges::header(area); // the counts of the two pictures compared
    check_count(n, first_frame, "in-betweening");
    check_same_structure(area, from, to);
    c6_name(name);
    for (int i = 1; i <= n; ++i) {
        for (const PicturePart& part : from.parts) {
            const ArrayName out{.a = std::string(name),
                                .b = part.b,
                                .frame = static_cast<std::uint16_t>(first_frame + i - 1)};
            if (spic_ops::find_upic(area, out)) {
                throw ArrayError("UPIC " + out.a + "." + out.b + "(" + std::to_string(out.frame) +
                                 ") is already in core");
            }
        }
    }
    std::vector<CompletedPicture> pictures;
    try {
        for (int i = 1; i <= n; ++i) {
            InbetweenPicture made =
                inbetween_at(area, from, to, inbetween_fraction(area.supervisor(), i, n), name,
                             static_cast<std::uint16_t>(first_frame + i - 1));
            made.picture.name = c6_text(c6_name(name));
            pictures.push_back(std::move(made.picture));
        }
    } catch (...) {
        for (const CompletedPicture& p : pictures) {
            free_picture(area, p);
        }
        throw;
    }
    return pictures;
}

std::vector<CompletedPicture> inbetween_angles(ArrayArea& area, const SpicArray& spic,
                                               const AngleTable& table, int key_from, int key_to,
                                               int n, std::string_view name,
                                               std::uint16_t first_frame) {
    const Entry called(area, Group::inbetween);
    check_count(n, first_frame, "in-betweening");
    if (key_from >= key_to) {
        throw ArrayError("angle table " + area.name(table.handle()) + ": column " +
                         std::to_string(key_from) + " does not come before column " +
                         std::to_string(key_to));
    }
    const PoseValues a = column_values(area, table, key_from);
    const PoseValues b = column_values(area, table, key_to);
    std::vector<CompletedPicture> pictures;
    try {
        for (int i = 1; i <= n; ++i) {
            const emu::Real4 t = inbetween_fraction(area.supervisor(), i, n);
            const auto frame = static_cast<std::uint16_t>(first_frame + i - 1);
            pictures.push_back(compute_pose(area, spic, table,
                                            interpolate(area.supervisor(), a, b, t), name, frame,
                                            "columns " + std::to_string(key_from) + "-" +
                                                std::to_string(key_to) + " at " +
                                                std::to_string(i) + "/" + std::to_string(n + 1))
                                   .picture);
        }
    } catch (...) {
        for (const CompletedPicture& p : pictures) {
            free_picture(area, p);
        }
        throw;
    }
    return pictures;
}

PointDistance max_point_distance(ArrayArea& area, const CompletedPicture& a,
                                 const CompletedPicture& b) {
    const Entry called(area, Group::inbetween);
    check_same_structure(area, a, b);
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    using emu::Operand;
    PointDistance worst;
    emu::Real4 largest = geometry::short_zero;
    for (std::size_t k = 0; k < a.parts.size(); ++k) {
        const UpicArray ua(area, a.parts[k].handle);
        const UpicArray ub(area, b.parts[k].handle);
        for (const int r : upic_ops::rows_in_use(ua)) {
            const UpicArray::PointE p = ua.point_e(r);
            const UpicArray::PointE q = ub.point_e(r);
            const emu::Real4 dx = fpu.subtract(fpu.load(p.x), q.x, Operand::storage);
            const emu::Real4 dy = fpu.subtract(fpu.load(p.y), q.y, Operand::storage);
            const emu::Real4 d = math.length(dx, dy);
            if (fpu.compare(d, largest, Operand::storage) == emu::HfpCompare::high) {
                largest = fpu.store(d);
                worst = {d.to_double(), a.parts[k].b, r};
            }
        }
    }
    return worst;
}

} // namespace anim
