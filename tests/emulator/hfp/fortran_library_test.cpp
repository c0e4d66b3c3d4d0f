// Tests for the reconstructed FORTRAN IV library short functions (C28-6596; methods from
// shared/reference/hfp-fortran.md section 3): known results, errors, the accuracy against host
// double measured over fixed sweeps, and the charge of one call on the Model 44 cost model.
//
// Accuracy is given in units of the last place (ulp) of the exact result's normalized short
// form, 16^(e-6) for a result in [16^(e-1), 16^e), signed (result - exact). The bounds are the
// measured extremes of each sweep, asserted to 1e-6 ulp so that a change of the algorithm
// shows, but not the last bits of the host's libm.
#include "emulator/cpu/cost_model.h"
#include "emulator/hfp/fortran_library.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace emu {
namespace {

struct Rig {
    Model44CostModel model{RegisterOption::high_speed};
    CpuAccount account{model};
    Fpu fpu{account};
    FortranLibrary lib{fpu};
};

Real4 r4(std::uint32_t bits) {
    return Real4::from_bits(bits);
}

double ulp_of(double exact) {
    int binary_exponent = 0;
    static_cast<void>(std::frexp(std::fabs(exact), &binary_exponent));
    const int hex_exponent = static_cast<int>(std::floor((binary_exponent + 3) / 4.0));
    return std::ldexp(1.0, 4 * hex_exponent - 24);
}

struct Range {
    double low = 0;
    double high = 0;
    void add(double e) {
        low = std::min(low, e);
        high = std::max(high, e);
    }
};

void expect_range(const Range& r, double low, double high) {
    EXPECT_NEAR(r.low, low, 1e-6);
    EXPECT_NEAR(r.high, high, 1e-6);
}

TEST(FortranLibraryTest, KnownResults) {
    Rig rig;
    // COS(0): p = 0 < 1, r = 0, t = 0, so every Horner step leaves C0 = 1.0 exactly.
    EXPECT_EQ(rig.lib.cos(Real4{}).to_bits(), 0x4110'0000U);
    // SIN(0): r' = 0 and the final MER by r' gives a true zero.
    EXPECT_EQ(rig.lib.sin(Real4{}).to_bits(), 0U);
    // sin 0.5 = .7ABBA1D1... (hex), cos 0.5 = .E0A94032...: both truncated correctly.
    EXPECT_EQ(rig.lib.sin(Real4::constant(0.5)).to_bits(), 0x407A'BBA1U);
    EXPECT_EQ(rig.lib.cos(Real4::constant(0.5)).to_bits(), 0x40E0'A940U);
    EXPECT_EQ(rig.lib.sin(Real4::constant(-0.5)).to_bits(), 0xC07A'BBA1U);
    // SQRT of exact squares is exact: 4 -> 2, 16 -> 4, 0.25 -> 0.5.
    EXPECT_EQ(rig.lib.sqrt(Real4::constant(4.0)).to_bits(), 0x4120'0000U);
    EXPECT_EQ(rig.lib.sqrt(Real4::constant(16.0)).to_bits(), 0x4140'0000U);
    EXPECT_EQ(rig.lib.sqrt(Real4::constant(0.25)).to_bits(), 0x4080'0000U);
    // sqrt 2 = 1.6A09E667... -> 16A09E (truncated); sqrt 3 = 1.BB67AE85... -> 1BB67B, one
    // unit above the truncation (0.09 ulp above the exact value).
    EXPECT_EQ(rig.lib.sqrt(Real4::constant(2.0)).to_bits(), 0x4116'A09EU);
    EXPECT_EQ(rig.lib.sqrt(Real4::constant(3.0)).to_bits(), 0x411B'B67BU);
    // ATAN(1) = pi/4 = .C90FDAA2... -> C90FDA; ATAN2(1,0) is the constant pi/2, X'411921FB';
    // ATAN2(1,-1) = 3 pi/4 = 2.5B2F8FE6... -> 25B2F9, 0.006 ulp above.
    EXPECT_EQ(rig.lib.atan(Real4::constant(1.0)).to_bits(), 0x40C9'0FDAU);
    EXPECT_EQ(rig.lib.atan(Real4::constant(-1.0)).to_bits(), 0xC0C9'0FDAU);
    EXPECT_EQ(rig.lib.atan2(Real4::constant(1.0), Real4{}).to_bits(), 0x4119'21FBU);
    EXPECT_EQ(rig.lib.atan2(Real4::constant(1.0), Real4::constant(-1.0)).to_bits(), 0x4125'B2F9U);
    EXPECT_EQ(rig.lib.atan2(Real4::constant(-1.0), Real4::constant(-1.0)).to_bits(), 0xC125'B2F9U);
}

TEST(FortranLibraryTest, ErrorsNameFunctionAndArgument) {
    Rig rig;
    // 16^5 is above pi * 2^18 = X'45C90FDA'.
    EXPECT_THROW(rig.lib.sin(r4(0x4610'0000)), FortranLibraryError);
    EXPECT_THROW(rig.lib.cos(r4(0xC610'0000)), FortranLibraryError);
    EXPECT_NO_THROW(rig.lib.sin(r4(0x45C9'0FDA)));
    EXPECT_THROW(rig.lib.sqrt(Real4::constant(-1.0)), FortranLibraryError);
    try {
        rig.lib.atan2(Real4{}, Real4{});
        FAIL() << "no exception";
    } catch (const FortranLibraryError& e) {
        EXPECT_STREQ(e.what(), "FORTRAN library ATAN2(00000000,00000000): both arguments zero");
    }
}

TEST(FortranLibraryTest, SinCosAccuracyOnTheFirstQuadrant) {
    Rig rig;
    Range sin_error;
    Range cos_error;
    for (int k = -10000; k <= 10000; ++k) {
        const Real4 x = Real4::constant(k * 0.0001 * std::numbers::pi / 2);
        const double xv = x.to_double();
        if (xv != 0) {
            sin_error.add((rig.lib.sin(x).to_double() - std::sin(xv)) / ulp_of(std::sin(xv)));
        }
        cos_error.add((rig.lib.cos(x).to_double() - std::cos(xv)) / ulp_of(std::cos(xv)));
    }
    // Measured. The sine's worst cases are small arguments such as 0.0035, where r' = p keeps
    // only 21 significant bits (a leading hex digit of 1) and the result has 24; the cosine's
    // large relative errors are near pi/2, where the result is small (see the next test).
    expect_range(sin_error, -13.458266, 13.458266);
    expect_range(cos_error, -13.748598, 1095.905173);
}

TEST(FortranLibraryTest, SinCosAbsoluteErrorUpTo100) {
    Rig rig;
    Range sin_error;
    Range cos_error;
    for (int k = -100000; k <= 100000; ++k) {
        const Real4 x = Real4::constant(k * 0.001);
        const double xv = x.to_double();
        sin_error.add((rig.lib.sin(x).to_double() - std::sin(xv)) * 0x1p24);
        cos_error.add((rig.lib.cos(x).to_double() - std::cos(xv)) * 0x1p24);
    }
    // In units of 2^-24 (one ulp of a result in [1/16, 1)), measured.
    expect_range(sin_error, -2.138830, 2.138830);
    expect_range(cos_error, -2.089098, 2.158018);
}

TEST(FortranLibraryTest, AtanAccuracy) {
    Rig rig;
    Range error;
    for (int k = 0; k <= 24000; ++k) {
        for (const double sign : {-1.0, 1.0}) {
            const Real4 x = Real4::constant(sign * std::pow(10.0, -6 + k * 0.0005));
            const double exact = std::atan(x.to_double());
            error.add((rig.lib.atan(x).to_double() - exact) / ulp_of(exact));
        }
    }
    // 1e-6 to 1e6, measured; the worst just above 1 (1/X, then the pi/6 step and the -pi/3
    // term, a short constant under 41 added to a result under 40).
    expect_range(error, -4.710444, 4.710444);
}

TEST(FortranLibraryTest, Atan2AccuracyAroundTheCircle) {
    Rig rig;
    Range error;
    for (int k = 0; k < 36000; ++k) {
        const double theta = -std::numbers::pi + (k + 0.5) * (2 * std::numbers::pi / 36000);
        const Real4 y = Real4::constant(3.0 * std::sin(theta));
        const Real4 x = Real4::constant(3.0 * std::cos(theta));
        const double exact = std::atan2(y.to_double(), x.to_double());
        error.add((rig.lib.atan2(y, x).to_double() - exact) / ulp_of(exact));
    }
    expect_range(error, -11.358162, 11.358162);
}

TEST(FortranLibraryTest, SqrtAccuracy) {
    Rig rig;
    Range error;
    std::uint64_t state = 88172645463325252ULL;
    for (int i = 0; i < 100000; ++i) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        // Normalized arguments with characteristics 30-4F (16^-16 to 16^15).
        const auto bits = static_cast<std::uint32_t>(((0x30 + state % 32) << 24) |
                                                     (0x10'0000 + (state >> 20) % 0xF0'0000));
        const Real4 x = r4(bits);
        const double exact = std::sqrt(x.to_double());
        error.add((rig.lib.sqrt(x).to_double() - exact) / ulp_of(exact));
    }
    // Within one ulp: the truncating Newton step lands on one of the two neighbours.
    expect_range(error, -0.999794, 0.592160);
}

TEST(FortranLibraryTest, SinChargeOfOneCall) {
    Rig rig;
    rig.lib.sin(Real4::constant(0.5));
    // SIN(0.5), high-speed registers (docs/cost-model.md): p = 0.64 < 1, octant 0, sine
    // polynomial, no negation.
    //   call and linkage  LA 1250 + L 1750 + BALR 1500 + STM 16000 + L 1750   = 22,250
    //   SDR 5370 + LE 1750 + LA 1250 + LTER 1250 + BC 1250                    = 10,870
    //   CE 2810 + BC 1250; MD 17500; CE 2810 + BC 1250                        = 25,620
    //   LR 1000 + N 1750 + BC 1250; LDR 1250 + CE 2810 + BC 1250             =  9,310
    //   MER 4750 + LER 1000; LA 1250 + N 1750 + BC-NT 1000                    =  9,750
    //   ME 5250 + 3 x AE 3810 + 3 x MER 4750 + BC 1250                       = 32,180
    //   LR 1000 + N 1750 + BC 1250; LM 15750 + MVI 2000 + BCR 1250           = 23,000
    EXPECT_EQ(rig.account.total_ns(), 132'980U);
    EXPECT_EQ(rig.account.count(Op::MD), 1U);
    EXPECT_EQ(rig.account.count(Op::MER), 4U);
}

TEST(FortranLibraryTest, SqrtChargeOfOneCall) {
    Rig rig;
    rig.lib.sqrt(Real4::constant(4.0));
    // SQRT(4.0): characteristic 41 is odd (the odd constant set).
    //   call and linkage 22,250; LE 1750 + LTER 1250 + BC 1250 = 4,250
    //   L 1750 + LR 1000 + N 1750 + SRL 1750 = 6,250
    //   LA 1250 + LR 1000 + N 1750 + BC-NT 1000 + LA 1250 = 6,250
    //   A 1750 + ST 2000 + 2 x L 1750 + D 10250 + L 1750 + SR 1250 = 20,500
    //   S 1750 + SRA 1750 + A 1750 + SLL 1750 + OR 1250 + ST 2000 = 10,250
    //   LER 1000 + DE 8250 + AU 2810 + HER 1750; LER 1000 + DER 7750 = 22,560
    //   L 1750 + N 1750 + O 1750 + ST 2000 + AU 2810 = 10,060
    //   SER 3310 + HER 1750 + AER 3310 + LER 1000 = 9,370; LM + MVI + BCR = 19,000
    EXPECT_EQ(rig.account.total_ns(), 130'740U);
}

TEST(FortranLibraryTest, TrapsDoNotFireInsideTheLibrary) {
    Rig rig;
    rig.fpu.throw_on(HfpCondition::significance);
    // SIN's first instruction, SDR 0,0, raises significance (a zero difference); the
    // library runs with its own program mask, so the caller's trap does not fire there.
    EXPECT_NO_THROW(rig.lib.sin(Real4::constant(2.0)));
    EXPECT_THROW(rig.fpu.add(Real4{}, Real4{}), HfpException); // the caller's own add does
}

} // namespace
} // namespace emu
