// Tests for the short (and the library's long) floating-point instructions and the charged
// Fpu. Expected images follow IBM System/360 Principles of Operation, A22-6821,
// "Floating-Point Arithmetic"; each edge case is derived by hand in its comment, digit by
// digit (fractions are written as hex digits after the point, characteristics in hex).
#include "emulator/cpu/cost_model.h"
#include "emulator/hfp/real4.h"

#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace emu {
namespace {

Real4 r4(std::uint32_t bits) {
    return Real4::from_bits(bits);
}

struct Rig {
    Model44CostModel model{RegisterOption::high_speed};
    CpuAccount account{model};
    Fpu fpu{account};
};

TEST(Real4Test, ValueIsItsFourByteImage) {
    static_assert(sizeof(Real4) == 4);
    EXPECT_EQ(r4(0x4110'0000).to_bits(), 0x4110'0000U);
    EXPECT_EQ(r4(0x4110'0000).to_double(), 1.0);
}

TEST(Real4Test, PointOneConstantRoundsAndTruncationGives40199999) {
    // 0.1 = .1999999999... (hex): rounding the 7th digit 9 up gives 19999A; truncation 199999.
    EXPECT_EQ(Real4::constant(0.1).to_bits(), 0x4019'999AU);
    EXPECT_EQ(Real4::from_card(0.1).to_bits(), 0x4019'999AU);
    EXPECT_EQ(to_hfp_short(0.1, HfpRounding::truncate).bits, 0x4019'9999U);
    EXPECT_THROW(Real4::constant(1e80), std::domain_error);
}

TEST(Real4Test, AddAlignsWithOneGuardDigit) {
    Rig rig;
    // 1.0 - X'40FFFFFF': .FFFFFF shifted one digit is .0FFFFFF, the last F kept as the guard
    // digit; .1000000 - .0FFFFFF = .0000001, normalized six digits left: .100000 under
    // 41 - 6 = 3B. Exact (16^-6). Without a guard digit it would be X'3C100000'.
    EXPECT_EQ(rig.fpu.subtract(r4(0x4110'0000), r4(0x40FF'FFFF)).to_bits(), 0x3B10'0000U);
    // 1.0 - X'3FFFFFFF': shifted two digits, .00FFFFF|F; only one digit beyond the six is
    // kept, so the subtrahend is .00FFFFF; .1000000 - .00FFFFF = .0F00001, normalized one
    // digit: .F00001 under 40. (The exact .F000001 would truncate to X'40F00000'.)
    EXPECT_EQ(rig.fpu.subtract(r4(0x4110'0000), r4(0x3FFF'FFFF)).to_bits(), 0x40F0'0001U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::ok);
    EXPECT_EQ(rig.fpu.last().cc, 2);
}

TEST(Real4Test, AddCarryShiftsRightAndTruncates) {
    Rig rig;
    // .800001 + .800001 = 1.000002: one digit right, characteristic 42, the last digit 2 lost:
    // .100000 under 42 (16.0, the exact 16.0000019 truncated).
    EXPECT_EQ(rig.fpu.add(r4(0x4180'0001), r4(0x4180'0001)).to_bits(), 0x4210'0000U);
}

TEST(Real4Test, AddPostNormalizesAndAcceptsUnnormalizedOperands) {
    Rig rig;
    // 1.0 - .080000 (41) = .080000 (41), one digit left: .800000 under 40 (0.5).
    EXPECT_EQ(rig.fpu.subtract(r4(0x4110'0000), r4(0x4108'0000)).to_bits(), 0x4080'0000U);
    // AUR keeps the unnormalized sum: .080000 + .000000 stays .080000 under 41.
    EXPECT_EQ(rig.fpu.add_unnormalized(r4(0x4108'0000), r4(0x4100'0000)).to_bits(), 0x4108'0000U);
}

TEST(Real4Test, ZeroResultIsPlusTrueZeroWithSignificance) {
    Rig rig;
    // -1 + 1: intermediate fraction 0, significance with the mask off: a true zero, plus.
    EXPECT_EQ(rig.fpu.add(r4(0xC110'0000), r4(0x4110'0000)).to_bits(), 0U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::significance);
    EXPECT_EQ(program_interruption_code(rig.fpu.last().condition), 0x000E);
    EXPECT_EQ(rig.fpu.last().cc, 0);
    // A zero fraction under 48 wipes out 1.0 (shifted 7 digits, past the guard digit).
    EXPECT_EQ(rig.fpu.add(r4(0x4110'0000), r4(0x4800'0000)).to_bits(), 0U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::significance);
    EXPECT_EQ(rig.fpu.count(HfpCondition::significance), 2U);
}

TEST(Real4Test, AddOverflowWrapsCharacteristicWithCc3) {
    Rig rig;
    // .FFFFFF + .FFFFFF under 7F = 1.FFFFFE: right one digit, .1FFFFF under 80, which is
    // 128 too large: characteristic 00, sign and fraction kept.
    EXPECT_EQ(rig.fpu.add(r4(0x7FFF'FFFF), r4(0x7FFF'FFFF)).to_bits(), 0x001F'FFFFU);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::exponent_overflow);
    EXPECT_EQ(program_interruption_code(rig.fpu.last().condition), 0x000C);
    EXPECT_EQ(rig.fpu.last().cc, 3);
}

TEST(Real4Test, SubtractUnderflowGivesTrueZero) {
    Rig rig;
    // .110000 - .100000 under 00 = .010000: one digit left needs characteristic -1:
    // underflow, mask off, a true zero.
    EXPECT_EQ(rig.fpu.subtract(r4(0x0011'0000), r4(0x0010'0000)).to_bits(), 0U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(program_interruption_code(rig.fpu.last().condition), 0x000D);
}

TEST(Real4Test, MultiplyTruncatesToSixDigits) {
    Rig rig;
    // .19999A (40) x .A00000 (41): 19999A x A = 1000004, so the 12-digit product is
    // .100000400000 with no leading zero digit, characteristic 40 + 41 - 40 = 41. The
    // register holds 14 digits, 10000040000000; the REAL*4 is the left six, .100000 = 1.0.
    EXPECT_EQ(rig.fpu.multiply(r4(0x4019'999A), r4(0x41A0'0000)).to_bits(), 0x4110'0000U);
    EXPECT_EQ(rig.fpu.multiply_to_long(r4(0x4019'999A), r4(0x41A0'0000)).to_bits(),
              0x4110'0000'4000'0000ULL);
    // .199999 x .A00000 = .0FFFFFA: leading zero digit shifted out, characteristic 40.
    EXPECT_EQ(rig.fpu.multiply(r4(0x4019'9999), r4(0x41A0'0000)).to_bits(), 0x40FF'FFFAU);
}

TEST(Real4Test, MultiplyPrenormalizesOperands) {
    Rig rig;
    // .010000 under 41 (1/16) prenormalizes to .100000 under 40; x .200000 under 41 (2):
    // 40 + 41 - 40 = 41, product .0200000, one digit left: .200000 under 40 (0.125).
    EXPECT_EQ(rig.fpu.multiply(r4(0x4101'0000), r4(0x4120'0000)).to_bits(), 0x4020'0000U);
    // A zero fraction gives a true zero, even with a minus sign on the other operand.
    EXPECT_EQ(rig.fpu.multiply(r4(0xC110'0000), r4(0x4500'0000)).to_bits(), 0U);
}

TEST(Real4Test, MultiplyOverflowAndUnderflow) {
    Rig rig;
    // .1 under 7F x .1 under 42: 7F + 42 - 40 = 81, product .01 -> .1 under 80: overflow,
    // characteristic 80 - 128 = 00.
    EXPECT_EQ(rig.fpu.multiply(r4(0x7F10'0000), r4(0x4210'0000)).to_bits(), 0x0010'0000U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::exponent_overflow);
    // .1 under 00 squared: 00 + 00 - 40 = -40, then -41: underflow, a true zero.
    EXPECT_EQ(rig.fpu.multiply(r4(0x0010'0000), r4(0x0010'0000)).to_bits(), 0U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::exponent_underflow);
}

TEST(Real4Test, DivideTruncatesAndShiftsWhenDividendNotSmaller) {
    Rig rig;
    // 1/3: .100000 < .300000, quotient 2^24 / 3 = 555555.55 -> .555555 under 40.
    EXPECT_EQ(rig.fpu.divide(r4(0x4110'0000), r4(0x4130'0000)).to_bits(), 0x4055'5555U);
    // 3/1: .300000 >= .100000, the dividend goes one digit right: .300000 under 41.
    EXPECT_EQ(rig.fpu.divide(r4(0x4130'0000), r4(0x4110'0000)).to_bits(), 0x4130'0000U);
    // -1 / 2 = -.800000 under 40.
    EXPECT_EQ(rig.fpu.divide(r4(0xC110'0000), r4(0x4120'0000)).to_bits(), 0xC080'0000U);
}

TEST(Real4Test, DivideByZeroIsSuppressedAndCanThrowNamingTheOperands) {
    Rig rig;
    // A zero divisor fraction: floating-point divide, the first operand left unchanged.
    EXPECT_EQ(rig.fpu.divide(r4(0x4110'0000), r4(0x4300'0000)).to_bits(), 0x4110'0000U);
    EXPECT_EQ(rig.fpu.last().condition, HfpCondition::floating_point_divide);
    EXPECT_EQ(program_interruption_code(rig.fpu.last().condition), 0x000F);
    rig.fpu.throw_on(HfpCondition::floating_point_divide);
    try {
        rig.fpu.divide(r4(0x4110'0000), r4(0x0000'0000));
        FAIL() << "no exception";
    } catch (const HfpException& e) {
        EXPECT_EQ(std::string(e.what()),
                  "m44 FPU: DER 41100000,00000000: floating-point divide (interruption code "
                  "000F)");
        EXPECT_EQ(e.interruption_code(), 0x000F);
    }
    // The instruction was charged both times.
    EXPECT_EQ(rig.account.count(Op::DER), 2U);
}

TEST(Real4Test, CompareHandlesSignsAndEqualZeros) {
    Rig rig;
    EXPECT_EQ(rig.fpu.compare(r4(0xC110'0000), r4(0x4110'0000)), HfpCompare::low);
    EXPECT_EQ(rig.fpu.compare(r4(0x4120'0000), r4(0x4110'0000)), HfpCompare::high);
    EXPECT_EQ(rig.fpu.compare(r4(0xC120'0000), r4(0xC110'0000)), HfpCompare::low);
    // Zeros are equal whatever their sign and characteristic.
    EXPECT_EQ(rig.fpu.compare(r4(0x8000'0000), r4(0x0000'0000)), HfpCompare::equal);
    EXPECT_EQ(rig.fpu.compare(r4(0xC500'0000), r4(0x4000'0000)), HfpCompare::equal);
    // Compare aligns like subtract: 1.0 shifted 7 digits under 48 is gone, so it equals a
    // zero fraction under 48.
    EXPECT_EQ(rig.fpu.compare(r4(0x4110'0000), r4(0x4800'0000)), HfpCompare::equal);
    // Same characteristic: the last digit decides, .100001 > .100000.
    EXPECT_EQ(rig.fpu.compare(r4(0x4110'0001), r4(0x4110'0000)), HfpCompare::high);
}

TEST(Real4Test, HalveShiftsOneBitAndTruncates) {
    Rig rig; // the 1964 rule, the default
    // .100001 >> 1 bit = .080000|1: the bit is lost, no normalization: .080000 under 41.
    EXPECT_EQ(rig.fpu.halve(r4(0x4110'0001)).to_bits(), 0x4108'0000U);
    EXPECT_EQ(rig.fpu.halve(r4(0xC130'0000)).to_bits(), 0xC118'0000U);
    Fpu s370(rig.account, HfpHalveRule::normalize_370);
    // System/370: a leading digit of 1 goes three bits left instead: .800008 under 40.
    EXPECT_EQ(s370.halve(r4(0x4110'0001)).to_bits(), 0x4080'0008U);
    EXPECT_EQ(s370.halve(r4(0x4130'0000)).to_bits(), 0x4118'0000U);
    EXPECT_EQ(s370.halve(r4(0x0010'0000)).to_bits(), 0U); // .08 under 00: underflow
    EXPECT_EQ(s370.last().condition, HfpCondition::exponent_underflow);
}

TEST(Real4Test, SignLoadsSetCcAndDoNotNormalize) {
    Rig rig;
    EXPECT_EQ(rig.fpu.negate(r4(0x0000'0000)).to_bits(), 0x8000'0000U); // a minus zero
    EXPECT_EQ(rig.fpu.last().cc, 0);
    EXPECT_EQ(rig.fpu.negative_absolute(r4(0x4108'0000)).to_bits(), 0xC108'0000U);
    EXPECT_EQ(rig.fpu.last().cc, 1);
    EXPECT_EQ(rig.fpu.absolute(r4(0xC110'0000)).to_bits(), 0x4110'0000U);
    EXPECT_EQ(rig.fpu.last().cc, 2);
}

TEST(Real4Test, LongSubtractKeepsAGuardDigit) {
    Rig rig;
    // 1.0 - .FFFFFFFFFFFFFF (40): .10000000000000|0 - .0FFFFFFFFFFFFF|F = 16^-14 exactly,
    // .1 under 41 - 14 = 33.
    EXPECT_EQ(rig.fpu
                  .subtract_long(Real8::from_bits(0x4110'0000'0000'0000ULL),
                                 Real8::from_bits(0x40FF'FFFF'FFFF'FFFFULL))
                  .to_bits(),
              0x3310'0000'0000'0000ULL);
}

TEST(Real4Test, ChargesEachInstruction) {
    Rig rig;
    const Real4 a = Real4::constant(1.5);
    const Real4 b = Real4::constant(2.0);
    const Real4 d = Real4::constant(0.25);
    // c = a*b + d: MER 4,750 + AER 3,310 ns (docs/cost-model.md, high-speed registers).
    const Real4 c = rig.fpu.add(rig.fpu.multiply(a, b), d);
    EXPECT_EQ(c.to_bits(), 0x4134'0000U); // 3.25
    EXPECT_EQ(rig.account.total_ns(), 8'060U);
    EXPECT_EQ(rig.account.count(Op::MER), 1U);
    EXPECT_EQ(rig.account.count(Op::AER), 1U);
    // The storage forms: ME 5,250 + AE 3,810.
    rig.account.reset();
    rig.fpu.add(rig.fpu.multiply(a, b, Operand::storage), d, Operand::storage);
    EXPECT_EQ(rig.account.total_ns(), 9'060U);
}

TEST(Real4Test, FloatIsExactBelow2To24AndTruncatesAbove) {
    Rig rig;
    EXPECT_EQ(rig.fpu.float_of(1).to_bits(), 0x4110'0000U);
    EXPECT_EQ(rig.fpu.float_of(-7).to_bits(), 0xC170'0000U);
    EXPECT_EQ(rig.fpu.float_of(0).to_bits(), 0U);
    // 2^24 + 1 = X'1000001' needs 7 digits: the short keeps .100000 under 47.
    EXPECT_EQ(rig.fpu.float_of(16'777'217).to_bits(), 0x4710'0000U);
    EXPECT_EQ(rig.fpu.float_of(-2'147'483'647 - 1).to_bits(), 0xC880'0000U);
    // L 1,750 + X 1,750 + ST 2,000 + LD 2,750 + SD 6,870 = 15,120 ns a FLOAT, five times.
    EXPECT_EQ(rig.account.total_ns(), 5 * 15'120U);
}

TEST(Real4Test, IfixTruncatesTowardZero) {
    Rig rig;
    EXPECT_EQ(rig.fpu.ifix(Real4::constant(2.9)), 2);
    // SDR 5,370 + LE 1,750 + LPER 1,250 + AW 4,870 + STD 3,000 + L 1,750 + TM 1,750 +
    // BC taken 1,250 = 20,990 ns for a positive argument.
    EXPECT_EQ(rig.account.total_ns(), 20'990U);
    rig.account.reset();
    EXPECT_EQ(rig.fpu.ifix(Real4::constant(-2.9)), -2);
    // A negative one: BC not taken 1,000 and LCR 1,250 in place of the taken branch.
    EXPECT_EQ(rig.account.total_ns(), 20'990U - 1'250U + 1'000U + 1'250U);
    EXPECT_EQ(rig.fpu.ifix(Real4::constant(0.3)), 0);
    EXPECT_EQ(rig.fpu.ifix(Real4::constant(-16'777'215.0)), -16'777'215);
    EXPECT_THROW(rig.fpu.ifix(Real4::constant(2'147'483'648.0)), std::domain_error);
}

} // namespace
} // namespace emu
