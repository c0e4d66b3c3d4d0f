// System/360 hexadecimal floating point (HFP) conversions.
// Follows IBM System/360 Principles of Operation, A22-6821, "Floating-Point Arithmetic",
// and, for hfp_long_truncate_precision, the Model 44 variable-precision feature
// (IBM System/360 Model 44 Functional Characteristics, A22-6875).
//
// Formats (host integers; bit 0 of the 360 is the integer's most significant bit):
//   short: S | 7-bit excess-64 characteristic | 24-bit fraction   (std::uint32_t)
//   long:  S | 7-bit excess-64 characteristic | 56-bit fraction   (std::uint64_t)
//   value = (-1)^S * 0.fraction * 16^(characteristic - 64)
//
// Rounding: the 360's floating-point arithmetic truncates; IBM's assembler (E/D/L constants)
// and FORTRAN compiler round constants, and the FORTRAN library rounds numbers read from data
// cards. So:
//   HfpRounding::truncate - results of emulated arithmetic, i.e. what the hardware leaves;
//   HfpRounding::round    - constants produced by the assembler or compiler and data-card
//                           conversion by the FORTRAN library.
// Rounding is round-half-away-from-zero on the magnitude (the 360 is sign-magnitude), applied
// to the exact binary value of the host double, not to its original decimal text.
//
// Exceptional results (what the 360 leaves when the condition is raised):
//   exponent_overflow  - sign and normalised fraction are correct and the characteristic is
//                        128 smaller than the correct one (POO, "Exponent-Overflow
//                        Exception"); for host doubles beyond anything the hardware can
//                        produce the characteristic is the correct one modulo 128.
//   exponent_underflow - true zero, as with the exponent-underflow mask bit off.
//   not_finite         - NaN or infinity on the host side (no 360 counterpart); true zero.
// The arithmetic of hfp_arith.h adds two more:
//   significance           - an add or subtract whose intermediate fraction is zero; true zero
//                            (the significance mask bit off), code 0x000E;
//   floating_point_divide  - a divisor with a zero fraction; the operation is suppressed,
//                            code 0x000F.
#pragma once

#include <cstdint>

namespace emu {

enum class HfpCondition {
    ok,
    exponent_overflow,
    exponent_underflow,
    not_finite,
    significance,
    floating_point_divide,
};

enum class HfpRounding { truncate, round };

struct HfpShort {
    std::uint32_t bits = 0;
    HfpCondition condition = HfpCondition::ok;
};

struct HfpLong {
    std::uint64_t bits = 0;
    HfpCondition condition = HfpCondition::ok;
};

inline constexpr std::uint32_t hfp_short_sign_mask = 0x8000'0000U;
inline constexpr std::uint32_t hfp_short_characteristic_mask = 0x7F00'0000U;
inline constexpr std::uint32_t hfp_short_fraction_mask = 0x00FF'FFFFU;
inline constexpr std::uint64_t hfp_long_sign_mask = 0x8000'0000'0000'0000ULL;
inline constexpr std::uint64_t hfp_long_characteristic_mask = 0x7F00'0000'0000'0000ULL;
inline constexpr std::uint64_t hfp_long_fraction_mask = 0x00FF'FFFF'FFFF'FFFFULL;

// Program-interruption codes: 0x000C exponent overflow, 0x000D exponent underflow, 0x000E
// significance, 0x000F floating-point divide (A22-6821, "Program Interruption").
// not_finite is a host-side failure with no interruption of its own, so it maps to 0.
constexpr std::uint16_t program_interruption_code(HfpCondition condition) {
    switch (condition) {
    case HfpCondition::exponent_overflow:
        return 0x000C;
    case HfpCondition::exponent_underflow:
        return 0x000D;
    case HfpCondition::significance:
        return 0x000E;
    case HfpCondition::floating_point_divide:
        return 0x000F;
    case HfpCondition::ok:
    case HfpCondition::not_finite:
        break;
    }
    return 0;
}

// Host double -> normalised HFP. 0.0 and -0.0 give a true zero (all bits 0): the 360 makes
// zero results positive true zeros. Every normal double is exactly representable in the long
// format's 56-bit fraction, so to_hfp_long is exact (and the rounding mode has no effect)
// whenever the value is in range.
HfpShort to_hfp_short(double value, HfpRounding rounding);
HfpLong to_hfp_long(double value, HfpRounding rounding);

// HFP -> host double. Unnormalised operands are valid. Every short value is exact. A long
// fraction with more than 53 significant bits loses up to its 3 low bits, rounded to nearest
// (ties to even). A zero fraction gives 0.0, or -0.0 when the sign bit is set.
double from_hfp_short(std::uint32_t bits);
double from_hfp_long(std::uint64_t bits);

// Long -> short. truncate keeps the left half of the long operand, as the 360 does when a
// short instruction uses a register that holds a long value. round adds one at fraction bit
// position 32 (the first bit dropped) as System/370 LOAD ROUNDED does: no normalisation, and a
// carry out of the fraction shifts it right one digit and raises the characteristic, which can
// overflow. The unchecked form returns the bits the hardware leaves (see above).
HfpShort hfp_long_to_short_checked(std::uint64_t bits,
                                   HfpRounding rounding = HfpRounding::truncate);
std::uint32_t hfp_long_to_short(std::uint64_t bits, HfpRounding rounding = HfpRounding::truncate);

// Short -> long: exact, the low 32 fraction bits become zero.
constexpr std::uint64_t hfp_short_to_long(std::uint32_t bits) {
    return static_cast<std::uint64_t>(bits) << 32;
}

// Normalisation of stored (possibly unnormalised) data: leading zero hex digits are shifted
// out and the characteristic lowered by one per digit. A zero fraction gives a true zero, and
// a characteristic that would fall below 0 gives exponent underflow and a true zero. The
// unchecked forms return just the bits.
HfpShort hfp_normalize_short_checked(std::uint32_t bits);
HfpLong hfp_normalize_long_checked(std::uint64_t bits);
std::uint32_t hfp_normalize_short(std::uint32_t bits);
std::uint64_t hfp_normalize_long(std::uint64_t bits);

// Model 44 variable precision: a console rotary switch sets the long fraction to 32, 40, 48
// or 56 bits; the storage format stays 64 bits and long operations ignore the fraction bits
// beyond the setting. This zeroes those bits (56 leaves the value unchanged). Any other width
// throws std::invalid_argument naming the width.
std::uint64_t hfp_long_truncate_precision(std::uint64_t bits, int fraction_bits);

} // namespace emu
