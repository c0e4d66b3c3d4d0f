// System/360 floating-point instructions on bit images (A22-6821, "Floating-Point
// Arithmetic"); the rules are in hfp_arith.h. Short and long share one template: the
// fraction is FractionBits wide (24 or 56) and the guard-digit intermediate 4 bits wider, which
// fits a 64-bit integer in both cases.
#include "emulator/hfp/hfp_arith.h"

namespace emu {
namespace {

constexpr int bias = 64;
constexpr int max_characteristic = 127;

// An operand taken apart; the characteristic is an int so that prenormalization may take it
// below 0 without wrapping (no underflow is signalled for that).
struct Operand {
    bool negative = false;
    int characteristic = 0;
    std::uint64_t fraction = 0;
};

template <int FractionBits> Operand split(std::uint64_t bits) {
    constexpr std::uint64_t fraction_mask = (std::uint64_t{1} << FractionBits) - 1;
    return {((bits >> (FractionBits + 7)) & 1) != 0,
            static_cast<int>((bits >> FractionBits) & 0x7F), bits & fraction_mask};
}

template <int FractionBits>
std::uint64_t join(bool negative, int characteristic, std::uint64_t fraction) {
    return (std::uint64_t{negative ? 1U : 0U} << (FractionBits + 7)) |
           (static_cast<std::uint64_t>(characteristic & 0x7F) << FractionBits) | fraction;
}

// Shift leading zero digits out of a non-zero fraction (prenormalization).
template <int FractionBits> void prenormalize(Operand& op) {
    constexpr std::uint64_t top_digit = std::uint64_t{0xF} << (FractionBits - 4);
    while ((op.fraction & top_digit) == 0) {
        op.fraction <<= 4;
        --op.characteristic;
    }
}

std::uint8_t sign_cc(bool negative) {
    return negative ? 1 : 2;
}

struct Packed {
    std::uint64_t bits = 0;
    HfpCondition condition = HfpCondition::ok;
    std::uint8_t cc = hfp_cc_unchanged;
};

// Packs a result whose characteristic may be out of range: overflow keeps sign and fraction
// and makes the characteristic 128 smaller; underflow (mask off) gives a true zero.
template <int FractionBits>
Packed finish(bool negative, int characteristic, std::uint64_t fraction, bool overflow_cc3) {
    if (characteristic > max_characteristic) {
        return {join<FractionBits>(negative, characteristic - 128, fraction),
                HfpCondition::exponent_overflow,
                overflow_cc3 ? std::uint8_t{3} : sign_cc(negative)};
    }
    if (characteristic < 0) {
        return {0, HfpCondition::exponent_underflow, 0};
    }
    return {join<FractionBits>(negative, characteristic, fraction), HfpCondition::ok,
            sign_cc(negative)};
}

// The aligned, guard-digit signed-magnitude sum of a and b (b's sign already inverted for a
// subtraction). Returns the intermediate fraction (FractionBits + 4 bits, possibly with a
// carry above) and its sign and characteristic.
struct Intermediate {
    bool negative = false;
    int characteristic = 0;
    std::uint64_t fraction = 0;
};

template <int FractionBits> Intermediate align_and_add(Operand a, Operand b) {
    constexpr int digits_with_guard = FractionBits / 4 + 1;
    std::uint64_t xa = a.fraction << 4; // room for the guard digit
    std::uint64_t xb = b.fraction << 4;
    int characteristic = a.characteristic;
    if (a.characteristic < b.characteristic) {
        const int shift = b.characteristic - a.characteristic;
        xa = shift >= digits_with_guard ? 0 : xa >> (4 * shift);
        characteristic = b.characteristic;
    } else if (b.characteristic < a.characteristic) {
        const int shift = a.characteristic - b.characteristic;
        xb = shift >= digits_with_guard ? 0 : xb >> (4 * shift);
    }
    if (a.negative == b.negative) {
        return {a.negative, characteristic, xa + xb};
    }
    if (xa >= xb) {
        return {a.negative, characteristic, xa - xb};
    }
    return {b.negative, characteristic, xb - xa};
}

template <int FractionBits>
Packed add(std::uint64_t a_bits, std::uint64_t b_bits, bool subtract,
           HfpNormalization normalization) {
    constexpr int wide_bits = FractionBits + 4;
    constexpr std::uint64_t top_digit = std::uint64_t{0xF} << (wide_bits - 4);
    Operand a = split<FractionBits>(a_bits);
    Operand b = split<FractionBits>(b_bits);
    if (subtract) {
        b.negative = !b.negative;
    }
    Intermediate sum = align_and_add<FractionBits>(a, b);
    if (sum.fraction == 0) {
        return {0, HfpCondition::significance, 0}; // mask off: a true zero
    }
    if ((sum.fraction >> wide_bits) != 0) {
        // Carry: one digit right; the guard digit and the lowest digit before it go.
        return finish<FractionBits>(sum.negative, sum.characteristic + 1, sum.fraction >> 8, true);
    }
    if (normalization == HfpNormalization::unnormalized) {
        const std::uint64_t fraction = sum.fraction >> 4; // drop the guard digit
        if (fraction == 0) {
            return {0, HfpCondition::significance, 0};
        }
        return finish<FractionBits>(sum.negative, sum.characteristic, fraction, true);
    }
    while ((sum.fraction & top_digit) == 0) {
        sum.fraction <<= 4; // the guard digit first, then zeros
        --sum.characteristic;
    }
    return finish<FractionBits>(sum.negative, sum.characteristic, sum.fraction >> 4, true);
}

template <int FractionBits> std::uint8_t compare(std::uint64_t a_bits, std::uint64_t b_bits) {
    Operand a = split<FractionBits>(a_bits);
    Operand b = split<FractionBits>(b_bits);
    b.negative = !b.negative;
    const Intermediate difference = align_and_add<FractionBits>(a, b);
    if (difference.fraction == 0) {
        return 0;
    }
    return difference.negative ? 1 : 2;
}

template <int FractionBits> Packed load_sign(std::uint64_t bits, int rule) {
    Operand op = split<FractionBits>(bits);
    switch (rule) {
    case 0: // complement
        op.negative = !op.negative;
        break;
    case 1: // positive
        op.negative = false;
        break;
    case 2: // negative
        op.negative = true;
        break;
    default: // test
        break;
    }
    const std::uint8_t cc = op.fraction == 0 ? std::uint8_t{0} : sign_cc(op.negative);
    return {join<FractionBits>(op.negative, op.characteristic, op.fraction), HfpCondition::ok, cc};
}

HfpShortResult to_short(const Packed& p) {
    return {static_cast<std::uint32_t>(p.bits), p.condition, p.cc};
}

HfpLongResult to_long(const Packed& p) {
    return {p.bits, p.condition, p.cc};
}

// 64 x 64 -> 128-bit product as (high, low).
struct Wide {
    std::uint64_t high = 0;
    std::uint64_t low = 0;
};

Wide multiply_wide(std::uint64_t a, std::uint64_t b) {
    const std::uint64_t a_lo = a & 0xFFFF'FFFFU;
    const std::uint64_t a_hi = a >> 32;
    const std::uint64_t b_lo = b & 0xFFFF'FFFFU;
    const std::uint64_t b_hi = b >> 32;
    const std::uint64_t lo_lo = a_lo * b_lo;
    const std::uint64_t hi_lo = a_hi * b_lo;
    const std::uint64_t lo_hi = a_lo * b_hi;
    const std::uint64_t hi_hi = a_hi * b_hi;
    const std::uint64_t middle = (lo_lo >> 32) + (hi_lo & 0xFFFF'FFFFU) + (lo_hi & 0xFFFF'FFFFU);
    return {hi_hi + (hi_lo >> 32) + (lo_hi >> 32) + (middle >> 32),
            (middle << 32) | (lo_lo & 0xFFFF'FFFFU)};
}

} // namespace

HfpShortResult hfp_add_short(std::uint32_t a, std::uint32_t b, HfpNormalization normalization) {
    return to_short(add<24>(a, b, false, normalization));
}

HfpShortResult hfp_subtract_short(std::uint32_t a, std::uint32_t b,
                                  HfpNormalization normalization) {
    return to_short(add<24>(a, b, true, normalization));
}

HfpLongResult hfp_multiply_short(std::uint32_t a_bits, std::uint32_t b_bits) {
    Operand a = split<24>(a_bits);
    Operand b = split<24>(b_bits);
    if (a.fraction == 0 || b.fraction == 0) {
        return {}; // a true zero; multiply never signals significance
    }
    prenormalize<24>(a);
    prenormalize<24>(b);
    int characteristic = a.characteristic + b.characteristic - bias;
    std::uint64_t product = a.fraction * b.fraction; // exact: 12 digits, 48 bits
    if ((product >> 44) == 0) {
        product <<= 4;
        --characteristic;
    }
    // 12 digits in a 14-digit long fraction: the two rightmost digits are zero.
    const Packed p = finish<56>(a.negative != b.negative, characteristic, product << 8, false);
    return {p.bits, p.condition, hfp_cc_unchanged};
}

HfpShortResult hfp_divide_short(std::uint32_t a_bits, std::uint32_t b_bits) {
    Operand a = split<24>(a_bits);
    Operand b = split<24>(b_bits);
    if (b.fraction == 0) {
        return {a_bits, HfpCondition::floating_point_divide, hfp_cc_unchanged}; // suppressed
    }
    if (a.fraction == 0) {
        return {};
    }
    prenormalize<24>(a);
    prenormalize<24>(b);
    int characteristic = a.characteristic - b.characteristic + bias;
    std::uint64_t quotient = 0;
    if (a.fraction >= b.fraction) {
        // The dividend is shifted right one digit first, so the quotient is a fraction.
        quotient = (a.fraction << 20) / b.fraction;
        ++characteristic;
    } else {
        quotient = (a.fraction << 24) / b.fraction;
    }
    const Packed p = finish<24>(a.negative != b.negative, characteristic, quotient, false);
    return {static_cast<std::uint32_t>(p.bits), p.condition, hfp_cc_unchanged};
}

std::uint8_t hfp_compare_short(std::uint32_t a, std::uint32_t b) {
    return compare<24>(a, b);
}

HfpShortResult hfp_halve_short(std::uint32_t bits, HfpHalveRule rule) {
    Operand op = split<24>(bits);
    if (rule == HfpHalveRule::shift_only_1964) {
        // One bit right; sign and characteristic kept, the bit shifted out lost.
        return {
            static_cast<std::uint32_t>(join<24>(op.negative, op.characteristic, op.fraction >> 1)),
            HfpCondition::ok, hfp_cc_unchanged};
    }
    if (op.fraction == 0) {
        return {};
    }
    // System/370: the quotient is normalized. A leading digit of 2 or more stays normalized
    // after one bit right; otherwise three bits left (one digit down) loses nothing.
    if ((op.fraction & 0xE0'0000U) != 0) {
        op.fraction >>= 1;
    } else {
        op.fraction <<= 3;
        --op.characteristic;
        prenormalize<24>(op);
    }
    const Packed p = finish<24>(op.negative, op.characteristic, op.fraction, false);
    return {static_cast<std::uint32_t>(p.bits), p.condition, hfp_cc_unchanged};
}

HfpShortResult hfp_load_complement_short(std::uint32_t a) {
    return to_short(load_sign<24>(a, 0));
}

HfpShortResult hfp_load_positive_short(std::uint32_t a) {
    return to_short(load_sign<24>(a, 1));
}

HfpShortResult hfp_load_negative_short(std::uint32_t a) {
    return to_short(load_sign<24>(a, 2));
}

HfpShortResult hfp_load_and_test_short(std::uint32_t a) {
    return to_short(load_sign<24>(a, 3));
}

HfpLongResult hfp_add_long(std::uint64_t a, std::uint64_t b, HfpNormalization normalization) {
    return to_long(add<56>(a, b, false, normalization));
}

HfpLongResult hfp_subtract_long(std::uint64_t a, std::uint64_t b, HfpNormalization normalization) {
    return to_long(add<56>(a, b, true, normalization));
}

HfpLongResult hfp_multiply_long(std::uint64_t a_bits, std::uint64_t b_bits) {
    Operand a = split<56>(a_bits);
    Operand b = split<56>(b_bits);
    if (a.fraction == 0 || b.fraction == 0) {
        return {};
    }
    prenormalize<56>(a);
    prenormalize<56>(b);
    int characteristic = a.characteristic + b.characteristic - bias;
    // 112-bit product; normalize by at most one digit, then keep the left 14 digits.
    Wide p = multiply_wide(a.fraction, b.fraction);
    if ((p.high >> 44) == 0) {
        p.high = (p.high << 4) | (p.low >> 60);
        p.low <<= 4;
        --characteristic;
    }
    const std::uint64_t fraction = (p.high << 8) | (p.low >> 56);
    const Packed r = finish<56>(a.negative != b.negative, characteristic, fraction, false);
    return {r.bits, r.condition, hfp_cc_unchanged};
}

std::uint8_t hfp_compare_long(std::uint64_t a, std::uint64_t b) {
    return compare<56>(a, b);
}

HfpLongResult hfp_load_complement_long(std::uint64_t a) {
    return to_long(load_sign<56>(a, 0));
}

HfpLongResult hfp_load_positive_long(std::uint64_t a) {
    return to_long(load_sign<56>(a, 1));
}

} // namespace emu
