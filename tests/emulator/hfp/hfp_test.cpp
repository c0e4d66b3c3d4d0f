// Tests for System/360 hexadecimal floating point conversions.
// Expected bit patterns follow IBM System/360 Principles of Operation, A22-6821,
// "Floating-Point Arithmetic", and the Model 44 variable-precision feature.
#include "emulator/hfp/hfp.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace emu {
namespace {

constexpr auto truncate = HfpRounding::truncate;
constexpr auto round = HfpRounding::round;

std::uint32_t short_bits(double value, HfpRounding rounding = truncate) {
    const HfpShort result = to_hfp_short(value, rounding);
    EXPECT_EQ(result.condition, HfpCondition::ok) << value;
    return result.bits;
}

std::uint64_t long_bits(double value, HfpRounding rounding = truncate) {
    const HfpLong result = to_hfp_long(value, rounding);
    EXPECT_EQ(result.condition, HfpCondition::ok) << value;
    return result.bits;
}

// Deterministic pseudo-random doubles spread over the HFP range (xorshift64).
std::vector<double> sweep_values() {
    std::vector<double> values;
    std::uint64_t state = 0x9E37'79B9'7F4A'7C15ULL;
    for (int i = 0; i < 20000; ++i) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        const double mantissa = static_cast<double>(state >> 11) * 0x1p-53; // [0, 1)
        const int exponent = static_cast<int>(state % 500) - 255;           // 2^-255 .. 2^244
        const double value = std::ldexp(0.5 + mantissa / 2, exponent);
        values.push_back((state & 1) != 0 ? -value : value);
    }
    for (int e = -256; e < 252; ++e) {
        values.push_back(std::ldexp(1.0, e));
    }
    for (double v : {0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 3.14159265358979, 1e10, 1e-10, 1e75, 1e-75}) {
        values.push_back(v);
        values.push_back(-v);
    }
    return values;
}

TEST(Hfp, ShortOneIs41100000) {
    EXPECT_EQ(short_bits(1.0), 0x4110'0000U);
}

TEST(Hfp, ShortMinusOneIsC1100000) {
    EXPECT_EQ(short_bits(-1.0), 0xC110'0000U);
}

TEST(Hfp, ShortMinus118Point625IsC276A000) {
    EXPECT_EQ(short_bits(-118.625), 0xC276'A000U);
}

TEST(Hfp, ShortHalfIs40800000) {
    EXPECT_EQ(short_bits(0.5), 0x4080'0000U);
}

TEST(Hfp, ShortHundredIs42640000) {
    EXPECT_EQ(short_bits(100.0), 0x4264'0000U);
}

TEST(Hfp, ShortSixteenthIs40100000) {
    EXPECT_EQ(short_bits(1.0 / 16), 0x4010'0000U);
}

TEST(Hfp, ShortPointOneRoundsTo4019999A) {
    EXPECT_EQ(short_bits(0.1, round), 0x4019'999AU);
}

TEST(Hfp, ShortPointOneTruncatesTo40199999) {
    EXPECT_EQ(short_bits(0.1, truncate), 0x4019'9999U);
}

TEST(Hfp, ShortRoundingActsOnMagnitude) {
    EXPECT_EQ(short_bits(-0.1, round), 0xC019'999AU);
    EXPECT_EQ(short_bits(-0.1, truncate), 0xC019'9999U);
}

TEST(Hfp, ShortRoundingCarryRenormalises) {
    // 0.FFFFFF8 hex rounds up to 1.0, which needs one more hex digit of exponent.
    const double value = 1.0 - std::ldexp(1.0, -25);
    EXPECT_EQ(short_bits(value, round), 0x4110'0000U);
    EXPECT_EQ(short_bits(value, truncate), 0x40FF'FFFFU);
}

TEST(Hfp, ZeroIsTrueZero) {
    EXPECT_EQ(short_bits(0.0), 0x0000'0000U);
    EXPECT_EQ(short_bits(-0.0), 0x0000'0000U);
    EXPECT_EQ(long_bits(0.0), 0x0000'0000'0000'0000ULL);
    EXPECT_EQ(long_bits(-0.0), 0x0000'0000'0000'0000ULL);
    EXPECT_EQ(from_hfp_short(0), 0.0);
    EXPECT_EQ(from_hfp_long(0), 0.0);
}

TEST(Hfp, ZeroFractionWithSignIsNegativeZero) {
    const double value = from_hfp_short(0x8000'0000U);
    EXPECT_EQ(value, 0.0);
    EXPECT_TRUE(std::signbit(value));
}

TEST(Hfp, ShortLargestIs7FFFFFFFAndRoundTrips) {
    const double largest = from_hfp_short(0x7FFF'FFFFU);
    EXPECT_EQ(largest, (1.0 - std::ldexp(1.0, -24)) * std::ldexp(1.0, 252));
    EXPECT_NEAR(largest / 7.2370051e75, 1.0, 1e-7);
    EXPECT_EQ(short_bits(largest, truncate), 0x7FFF'FFFFU);
    EXPECT_EQ(short_bits(largest, round), 0x7FFF'FFFFU);
    EXPECT_EQ(short_bits(-largest), 0xFFFF'FFFFU);
}

TEST(Hfp, ShortSmallestNormalisedIs00100000) {
    const double smallest = std::ldexp(1.0, -260); // 16^-65
    EXPECT_EQ(from_hfp_short(0x0010'0000U), smallest);
    EXPECT_EQ(short_bits(smallest), 0x0010'0000U);
}

TEST(Hfp, ShortOverflowKeepsFractionAndWrapsCharacteristic) {
    const HfpShort result = to_hfp_short(std::ldexp(1.0, 252), truncate); // 16^63
    EXPECT_EQ(result.condition, HfpCondition::exponent_overflow);
    EXPECT_EQ(result.bits, 0x0010'0000U); // characteristic 128 smaller than the correct 128
    const HfpShort negative = to_hfp_short(-3.0 * std::ldexp(1.0, 252), truncate);
    EXPECT_EQ(negative.condition, HfpCondition::exponent_overflow);
    EXPECT_EQ(negative.bits, 0x8030'0000U);
}

TEST(Hfp, ShortOverflowFromRoundingCarry) {
    const double value = (1.0 - std::ldexp(1.0, -30)) * std::ldexp(1.0, 252);
    EXPECT_EQ(to_hfp_short(value, truncate).condition, HfpCondition::ok);
    EXPECT_EQ(to_hfp_short(value, round).condition, HfpCondition::exponent_overflow);
}

TEST(Hfp, ShortUnderflowGivesTrueZero) {
    const HfpShort result = to_hfp_short(-std::ldexp(1.0, -261), truncate);
    EXPECT_EQ(result.condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(result.bits, 0U);
    const HfpShort tiny = to_hfp_short(std::numeric_limits<double>::denorm_min(), round);
    EXPECT_EQ(tiny.condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(tiny.bits, 0U);
}

TEST(Hfp, ShortUnderflowAvoidedByRoundingCarry) {
    const double value = (1.0 - std::ldexp(1.0, -30)) * std::ldexp(1.0, -260);
    EXPECT_EQ(to_hfp_short(value, truncate).condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(short_bits(value, round), 0x0010'0000U);
}

TEST(Hfp, NotFiniteGivesZero) {
    for (double value :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
        const HfpShort s = to_hfp_short(value, round);
        EXPECT_EQ(s.condition, HfpCondition::not_finite);
        EXPECT_EQ(s.bits, 0U);
        const HfpLong l = to_hfp_long(value, truncate);
        EXPECT_EQ(l.condition, HfpCondition::not_finite);
        EXPECT_EQ(l.bits, 0U);
    }
}

TEST(Hfp, ProgramInterruptionCodes) {
    EXPECT_EQ(program_interruption_code(HfpCondition::ok), 0x0000);
    EXPECT_EQ(program_interruption_code(HfpCondition::exponent_overflow), 0x000C);
    EXPECT_EQ(program_interruption_code(HfpCondition::exponent_underflow), 0x000D);
    EXPECT_EQ(program_interruption_code(HfpCondition::not_finite), 0x0000);
}

TEST(Hfp, UnnormalisedShort42010000IsOne) {
    EXPECT_EQ(from_hfp_short(0x4201'0000U), 1.0);
    EXPECT_EQ(from_hfp_long(0x4200'0001'0000'0000ULL), std::ldexp(1.0, -16));
}

TEST(Hfp, LongOneIs4110000000000000) {
    EXPECT_EQ(long_bits(1.0), 0x4110'0000'0000'0000ULL);
}

TEST(Hfp, LongPointOneRoundedIs401999999999999A) {
    EXPECT_EQ(long_bits(0.1, round), 0x4019'9999'9999'999AULL);
    // A double's 53 bits fit in 56, so truncation loses nothing here.
    EXPECT_EQ(long_bits(0.1, truncate), 0x4019'9999'9999'999AULL);
}

TEST(Hfp, LongMinus118Point625) {
    EXPECT_EQ(long_bits(-118.625), 0xC276'A000'0000'0000ULL);
}

TEST(Hfp, LongOverflowAndUnderflow) {
    const HfpLong over = to_hfp_long(-std::ldexp(1.0, 252), round);
    EXPECT_EQ(over.condition, HfpCondition::exponent_overflow);
    EXPECT_EQ(over.bits, 0x8010'0000'0000'0000ULL);
    const HfpLong under = to_hfp_long(std::ldexp(1.0, -261), round);
    EXPECT_EQ(under.condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(under.bits, 0U);
    EXPECT_EQ(long_bits(std::ldexp(1.0, -260)), 0x0010'0000'0000'0000ULL);
}

TEST(Hfp, LongWiderThanDoubleRoundsToNearest) {
    // 14 hex F digits: 56 significant bits, nearest double is 1.0.
    EXPECT_EQ(from_hfp_long(0x40FF'FFFF'FFFF'FFFFULL), 1.0);
    // 53 significant bits convert exactly.
    EXPECT_EQ(from_hfp_long(0x401F'FFFF'FFFF'FFFFULL), 0.125 - std::ldexp(1.0, -56));
}

TEST(Hfp, ShortValuesRoundTripExactly) {
    for (std::uint32_t characteristic = 0; characteristic < 128; ++characteristic) {
        for (std::uint32_t fraction :
             {0x10'0000U, 0x12'3456U, 0x80'0001U, 0xFF'FFFFU, 0x1F'FFFFU}) {
            for (std::uint32_t sign : {0U, 0x8000'0000U}) {
                const std::uint32_t bits = sign | (characteristic << 24) | fraction;
                const double value = from_hfp_short(bits);
                EXPECT_EQ(short_bits(value, truncate), bits);
                EXPECT_EQ(short_bits(value, round), bits);
                EXPECT_EQ(long_bits(value), hfp_short_to_long(bits));
            }
        }
    }
}

TEST(Hfp, DoublesRoundTripThroughLongExactly) {
    for (double value : sweep_values()) {
        const HfpLong encoded = to_hfp_long(value, truncate);
        ASSERT_EQ(encoded.condition, HfpCondition::ok) << value;
        EXPECT_EQ(from_hfp_long(encoded.bits), value);
        EXPECT_EQ(to_hfp_long(value, round).bits, encoded.bits);
        EXPECT_EQ(hfp_normalize_long(encoded.bits), encoded.bits);
    }
}

TEST(Hfp, DoublesToShortStayWithinOneDigit) {
    for (double value : sweep_values()) {
        const double magnitude = std::fabs(value);
        const std::uint32_t truncated = short_bits(value, truncate);
        const std::uint32_t rounded = short_bits(value, round);
        EXPECT_EQ(hfp_normalize_short(truncated), truncated);
        EXPECT_EQ((truncated & hfp_short_sign_mask) != 0, value < 0);
        const int characteristic = static_cast<int>((truncated >> 24) & 0x7F);
        const double unit = std::ldexp(1.0, 4 * (characteristic - 64) - 24);
        const double t = std::fabs(from_hfp_short(truncated));
        EXPECT_LE(t, magnitude) << value;
        EXPECT_LT(magnitude, t + unit) << value;
        const double r = std::fabs(from_hfp_short(rounded));
        EXPECT_LE(std::fabs(r - magnitude), unit / 2) << value;
    }
}

TEST(Hfp, ShortToLongAppendsZeroFraction) {
    EXPECT_EQ(hfp_short_to_long(0xC276'A000U), 0xC276'A000'0000'0000ULL);
    EXPECT_EQ(from_hfp_long(hfp_short_to_long(0x4019'999AU)), from_hfp_short(0x4019'999AU));
}

TEST(Hfp, LongToShortTruncatesByDefault) {
    EXPECT_EQ(hfp_long_to_short(0x4019'9999'9999'999AULL), 0x4019'9999U);
    EXPECT_EQ(hfp_long_to_short(0x4110'0000'8000'0000ULL, truncate), 0x4110'0000U);
}

TEST(Hfp, LongToShortRoundsAtBit32) {
    EXPECT_EQ(hfp_long_to_short(0x4019'9999'9999'999AULL, round), 0x4019'999AU);
    EXPECT_EQ(hfp_long_to_short(0x4110'0000'7FFF'FFFFULL, round), 0x4110'0000U);
    EXPECT_EQ(hfp_long_to_short(0xC1FF'FFFF'8000'0000ULL, round), 0xC210'0000U);
    // Not normalised first, as with LOAD ROUNDED.
    EXPECT_EQ(hfp_long_to_short(0x4200'0001'8000'0000ULL, round), 0x4200'0002U);
    const HfpShort over = hfp_long_to_short_checked(0x7FFF'FFFF'8000'0000ULL, round);
    EXPECT_EQ(over.condition, HfpCondition::exponent_overflow);
    EXPECT_EQ(over.bits, 0x0010'0000U);
}

TEST(Hfp, NormaliseShiftsOutLeadingZeroDigits) {
    EXPECT_EQ(hfp_normalize_short(0x4201'0000U), 0x4110'0000U);
    EXPECT_EQ(hfp_normalize_short(0xC300'0A00U), 0xC0A0'0000U);
    EXPECT_EQ(hfp_normalize_short(0x4110'0000U), 0x4110'0000U);
    EXPECT_EQ(hfp_normalize_long(0x4800'0000'0000'0001ULL), 0x3B10'0000'0000'0000ULL);
}

TEST(Hfp, NormaliseZeroFractionGivesTrueZero) {
    EXPECT_EQ(hfp_normalize_short(0xC500'0000U), 0U);
    EXPECT_EQ(hfp_normalize_long(0x8000'0000'0000'0000ULL), 0U);
    EXPECT_EQ(hfp_normalize_short_checked(0x4500'0000U).condition, HfpCondition::ok);
}

TEST(Hfp, NormaliseUnderflowGivesTrueZero) {
    const HfpShort s = hfp_normalize_short_checked(0x8001'0000U);
    EXPECT_EQ(s.condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(s.bits, 0U);
    const HfpLong l = hfp_normalize_long_checked(0x0100'0000'0000'0001ULL);
    EXPECT_EQ(l.condition, HfpCondition::exponent_underflow);
    EXPECT_EQ(l.bits, 0U);
    EXPECT_EQ(hfp_normalize_short_checked(0x0210'0000U).bits, 0x0210'0000U);
}

TEST(Hfp, PrecisionTruncationKeepsSelectedFractionBits) {
    const std::uint64_t value = 0xC019'9999'9999'999AULL;
    EXPECT_EQ(hfp_long_truncate_precision(value, 32), 0xC019'9999'9900'0000ULL);
    EXPECT_EQ(hfp_long_truncate_precision(value, 40), 0xC019'9999'9999'0000ULL);
    EXPECT_EQ(hfp_long_truncate_precision(value, 48), 0xC019'9999'9999'9900ULL);
    EXPECT_EQ(hfp_long_truncate_precision(value, 56), value);
}

TEST(Hfp, PrecisionTruncationRejectsOtherWidths) {
    for (int width : {0, 24, 33, 64, -8}) {
        EXPECT_THROW(static_cast<void>(hfp_long_truncate_precision(0, width)),
                     std::invalid_argument)
            << width;
    }
    try {
        static_cast<void>(hfp_long_truncate_precision(0, 36));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("36"), std::string::npos);
    }
}

} // namespace
} // namespace emu
