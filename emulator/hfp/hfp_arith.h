// System/360 floating-point instructions on bit images, uncharged and bit-exact.
// Follows IBM System/360 Principles of Operation, A22-6821, "Floating-Point Arithmetic":
// ADD NORMALIZED (AE, AER, AD, ADR), ADD UNNORMALIZED (AU, AUR, AW, AWR), SUBTRACT (the same
// with the second operand's sign inverted), COMPARE (CE, CER), HALVE (HER), MULTIPLY (ME, MER,
// MD, MDR), DIVIDE (DE, DER), and the sign-control loads (LCER, LPER, LNER, LTER and the long
// LCDR, LPDR). The rules, as read in shared/reference/hfp-fortran.md section 1:
//
//   * add/subtract: the fraction with the smaller characteristic is shifted right by the
//     difference, keeping ONE guard digit (anything beyond it is lost); the magnitudes are
//     added or subtracted; a carry shifts right one digit (characteristic + 1); a zero
//     intermediate fraction, guard digit included, is a significance exception; otherwise the
//     normalized forms shift the guard digit and zeros in from the right and drop what is
//     left of the guard digit: truncation, never rounding. Zero operands align like any other
//     number, so a zero fraction with a large characteristic can wipe out the other operand.
//   * the exceptions are taken as with the program-mask bits for exponent underflow and
//     significance OFF (the FORTRAN library's setting for significance; the brief's choice for
//     underflow): both leave a true zero. Exponent overflow is not maskable: the sign and
//     fraction are kept and the characteristic is made 128 smaller.
//   * multiply: both operands are prenormalized (no underflow is signalled for that), the
//     product is developed exactly (short: 12 digits, all of them kept in a 14-digit long
//     result whose last two digits are 0; a REAL*4 user sees only the left 6, so REAL*4
//     products are truncated), and a leading zero digit is shifted out once.
//   * divide: a zero divisor fraction is a floating-point-divide exception and the operation
//     is suppressed (the first operand is left unchanged); a zero dividend fraction gives a
//     true zero; otherwise both are prenormalized and the quotient truncated to 6 digits.
//   * the zero result of an operation that signals significance or underflow is a true zero
//     with a plus sign; the sign-control loads do not normalize and may leave a minus zero.
//
// Long add, subtract and multiply follow the later A22-6821 editions (after IBM's 1966-67
// change to all System/360s): a guard digit for the long add and subtract, and a long product
// developed from prenormalized operands and truncated after normalization. See
// docs/faithfulness.md ("Floating-point arithmetic") for why.
#pragma once

#include "emulator/hfp/hfp.h"

#include <cstdint>

namespace emu {

// The condition code an instruction sets (0, 1, 2, 3), or none (multiply, divide, halve and the
// loads LER/LDR leave it unchanged).
inline constexpr std::uint8_t hfp_cc_unchanged = 0xFF;

struct HfpShortResult {
    std::uint32_t bits = 0;
    HfpCondition condition = HfpCondition::ok;
    std::uint8_t cc = hfp_cc_unchanged;
};

struct HfpLongResult {
    std::uint64_t bits = 0;
    HfpCondition condition = HfpCondition::ok;
    std::uint8_t cc = hfp_cc_unchanged;
};

enum class HfpNormalization { normalized, unnormalized };

// HALVE: the 1964 A22-6821 shifts the fraction right one bit and nothing else (no
// normalization, no zero test, no underflow); System/370 normalizes the result. The 44's rule
// is not known; the 1964 rule is the default (reference section 1, "HER").
enum class HfpHalveRule { shift_only_1964, normalize_370 };

// AE/AER/AU/AUR (normalization chooses which); CC 0 zero, 1 minus, 2 plus, 3 exponent overflow
// (the 1964 text's CC for an overflowing add).
HfpShortResult hfp_add_short(std::uint32_t a, std::uint32_t b, HfpNormalization normalization);
// SE/SER: the second operand's sign inverted, then as add.
HfpShortResult hfp_subtract_short(std::uint32_t a, std::uint32_t b, HfpNormalization normalization);
// ME/MER: the whole 64-bit register the 360 leaves (14 digits, the last two 0). The left word
// is the REAL*4 product.
HfpLongResult hfp_multiply_short(std::uint32_t a, std::uint32_t b);
// DE/DER: a / b. A zero divisor fraction returns a unchanged with floating_point_divide.
HfpShortResult hfp_divide_short(std::uint32_t a, std::uint32_t b);
// CE/CER: the CC only (0 equal, 1 a low, 2 a high); no exception is possible.
std::uint8_t hfp_compare_short(std::uint32_t a, std::uint32_t b);
HfpShortResult hfp_halve_short(std::uint32_t a, HfpHalveRule rule);
// LCER, LPER, LNER, LTER: sign inverted, made plus, made minus, kept; CC 0 for a zero
// fraction, else 1 or 2 by the result's sign. No normalization.
HfpShortResult hfp_load_complement_short(std::uint32_t a);
HfpShortResult hfp_load_positive_short(std::uint32_t a);
HfpShortResult hfp_load_negative_short(std::uint32_t a);
HfpShortResult hfp_load_and_test_short(std::uint32_t a);

// AD/ADR/AW/AWR, SD/SDR, MD/MDR, CD/CDR, LCDR, LPDR on 64-bit images.
HfpLongResult hfp_add_long(std::uint64_t a, std::uint64_t b, HfpNormalization normalization);
HfpLongResult hfp_subtract_long(std::uint64_t a, std::uint64_t b, HfpNormalization normalization);
HfpLongResult hfp_multiply_long(std::uint64_t a, std::uint64_t b);
std::uint8_t hfp_compare_long(std::uint64_t a, std::uint64_t b);
HfpLongResult hfp_load_complement_long(std::uint64_t a);
HfpLongResult hfp_load_positive_long(std::uint64_t a);

} // namespace emu
