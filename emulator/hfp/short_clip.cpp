// The REAL*4 Liang-Barsky cut; see short_clip.h for the decisions.
#include "emulator/hfp/short_clip.h"

#include <array>

namespace emu {

namespace {

constexpr Real4 zero = Real4::from_bits(0x0000'0000);
constexpr Real4 one = Real4::from_bits(0x4110'0000);

// A conditional branch on the last condition code, charged by its outcome.
bool branch(Fpu& fpu, bool taken) {
    fpu.account().charge(taken ? Op::BC_taken : Op::BC_not_taken);
    return taken;
}

bool low(Fpu& fpu, Real4 a, Real4 b, Operand src) {
    return branch(fpu, fpu.compare(a, b, src) == HfpCompare::low);
}

bool high(Fpu& fpu, Real4 a, Real4 b, Operand src) {
    return branch(fpu, fpu.compare(a, b, src) == HfpCompare::high);
}

// LTER: the sign of a value as the condition code gives it (0 zero, 1 minus, 2 plus).
HfpCompare sign_of(Fpu& fpu, Real4 a) {
    fpu.test(a);
    return static_cast<HfpCompare>(fpu.last().cc);
}

} // namespace

ShortRect ShortRect::constant(double left, double bottom, double right, double top) {
    return ShortRect{.left = Real4::constant(left),
                     .bottom = Real4::constant(bottom),
                     .right = Real4::constant(right),
                     .top = Real4::constant(top)};
}

bool short_inside(Fpu& fpu, const ShortRect& rect, ShortPoint p) {
    return !low(fpu, p.x, rect.left, Operand::storage) &&
           !high(fpu, p.x, rect.right, Operand::storage) &&
           !low(fpu, p.y, rect.bottom, Operand::storage) &&
           !high(fpu, p.y, rect.top, Operand::storage);
}

bool short_clip_segment(Fpu& fpu, const ShortRect& rect, ShortPoint& a, ShortPoint& b) {
    const Real4 dx = fpu.subtract(fpu.load(b.x), a.x, Operand::storage);
    const Real4 dy = fpu.subtract(fpu.load(b.y), a.y, Operand::storage);
    // Edge by edge: p the parameter's denominator, q its numerator (left, right, bottom, top).
    const std::array<Real4, 4> p{fpu.negate(dx), dx, fpu.negate(dy), dy};
    const std::array<Real4, 4> q{fpu.subtract(fpu.load(a.x), rect.left, Operand::storage),
                                 fpu.subtract(fpu.load(rect.right), a.x, Operand::storage),
                                 fpu.subtract(fpu.load(a.y), rect.bottom, Operand::storage),
                                 fpu.subtract(fpu.load(rect.top), a.y, Operand::storage)};
    Real4 t0 = zero;
    Real4 t1 = one;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const HfpCompare sign = sign_of(fpu, p[i]);
        if (branch(fpu, sign == HfpCompare::equal)) {
            if (branch(fpu, sign_of(fpu, q[i]) == HfpCompare::low)) {
                return false; // parallel to this edge and outside it
            }
            continue;
        }
        const Real4 t = fpu.divide(fpu.load(q[i], Operand::fpr), p[i]);
        if (branch(fpu, sign == HfpCompare::low)) {
            if (high(fpu, t, t0, Operand::fpr)) {
                t0 = fpu.load(t, Operand::fpr);
            }
        } else if (low(fpu, t, t1, Operand::fpr)) {
            t1 = fpu.load(t, Operand::fpr);
        }
        if (high(fpu, t0, t1, Operand::fpr)) {
            return false;
        }
    }
    const ShortPoint start = a;
    if (high(fpu, t0, zero, Operand::fpr)) {
        a.x = fpu.store(fpu.add(fpu.multiply(t0, dx), start.x, Operand::storage));
        a.y = fpu.store(fpu.add(fpu.multiply(t0, dy), start.y, Operand::storage));
    }
    if (low(fpu, t1, one, Operand::fpr)) {
        b.x = fpu.store(fpu.add(fpu.multiply(t1, dx), start.x, Operand::storage));
        b.y = fpu.store(fpu.add(fpu.multiply(t1, dy), start.y, Operand::storage));
    }
    return true;
}

} // namespace emu
