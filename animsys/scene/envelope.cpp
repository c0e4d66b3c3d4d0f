// R-T1 (the frame shown) and R-T2 (the envelope E): thesis chapter 3 section D, l. 3420-3452,
// and chapter 2, l. 1591-1606; see envelope.h. The rectangle's loop is
// scene_cost.cpp's; its CE and their branches are executed and charged here as they go.
#include "animsys/scene/envelope.h"

#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "animsys/scene/scene_cost.h"

#include <algorithm>

namespace anim::scene {

namespace {

using emu::Operand;

const Real4 largest = Real4::from_bits(0x7FFF'FFFF);
const Real4 most_negative = Real4::from_bits(0xFFFF'FFFF);
const Real4 one_half = Real4::constant(0.5);

// IF (V .LT. LOW) LOW = V: CE, BC; the STE when the branch falls through.
void lower(emu::Supervisor& supervisor, emu::Fpu& fpu, Real4 v, Real4& bound) {
    if (fpu.compare(v, bound, Operand::storage) == emu::HfpCompare::low) {
        supervisor.charge(emu::Op::BC_not_taken);
        bound = fpu.store(v);
    } else {
        supervisor.charge(emu::Op::BC_taken);
    }
}

void raise(emu::Supervisor& supervisor, emu::Fpu& fpu, Real4 v, Real4& bound) {
    if (fpu.compare(v, bound, Operand::storage) == emu::HfpCompare::high) {
        supervisor.charge(emu::Op::BC_not_taken);
        bound = fpu.store(v);
    } else {
        supervisor.charge(emu::Op::BC_taken);
    }
}

Rectangle empty_rectangle(geometry::ShortMath& math) {
    emu::Fpu& fpu = math.fpu();
    Rectangle r;
    r.xmin = fpu.store(fpu.load(largest));
    r.ymin = fpu.store(fpu.load(largest));
    r.xmax = fpu.store(fpu.load(most_negative));
    r.ymax = fpu.store(fpu.load(most_negative));
    return r;
}

// The rectangle grown by the flesh points of every part of a picture in core.
void enclose(ArrayArea& area, geometry::ShortMath& math, const CompletedPicture& picture,
             Rectangle& bounds) {
    emu::Supervisor& supervisor = area.supervisor();
    emu::Fpu& fpu = math.fpu();
    for (const PicturePart& part : picture.parts) {
        const UpicArray u(area, part.handle);
        std::uint64_t aligned = 0;
        std::uint64_t halfword = 0;
        for (int row = u.first_flesh_row(); row <= u.rows_used(); ++row) {
            const UpicArray::PointE p = u.point_e(row);
            const Real4 x = fpu.load(p.x);
            lower(supervisor, fpu, x, bounds.xmin);
            raise(supervisor, fpu, x, bounds.xmax);
            const Real4 y = fpu.load(p.y);
            lower(supervisor, fpu, y, bounds.ymin);
            raise(supervisor, fpu, y, bounds.ymax);
            (row % 2 == 1 ? aligned : halfword) += 1;
        }
        supervisor.charge(rectangle_loop_profile(aligned, halfword));
    }
}

} // namespace

int sequence_frame(emu::Supervisor& supervisor, int i, int n, bool cyclic) {
    supervisor.charge(frame_choice_profile(cyclic));
    return cyclic ? i % n + 1 : std::min(i + 1, n);
}

Rectangle::Centre Rectangle::centre(geometry::ShortMath& math) const {
    emu::Fpu& fpu = math.fpu();
    const Real4 x = fpu.store(
        fpu.multiply(fpu.add(fpu.load(xmin), xmax, Operand::storage), one_half, Operand::storage));
    const Real4 y = fpu.store(
        fpu.multiply(fpu.add(fpu.load(ymin), ymax, Operand::storage), one_half, Operand::storage));
    return {x, y};
}

bool is_empty(const Rectangle& r) {
    return r.xmin.to_bits() == largest.to_bits();
}

Rectangle sequence_envelope(ArrayArea& area, SequenceFrames& frames,
                            std::string_view picture_name) {
    const Entry called(area, Group::scene);
    geometry::ShortMath math(area.supervisor());
    Rectangle e = empty_rectangle(math);
    for (int k = 1; k <= frames.frame_count(); ++k) {
        SequenceFrame f = frames.frame(k, picture_name);
        try {
            enclose(area, math, f.picture, e);
        } catch (...) {
            free_picture(area, f.picture);
            throw;
        }
        free_picture(area, f.picture);
    }
    return e;
}

} // namespace anim::scene
