// The FORTRAN IV library's short SIN, COS, ATAN, ATAN2 and SQRT as 360/44 instruction
// sequences (C28-6596; methods and constants from shared/reference/hfp-fortran.md section 3).
// Each function is written as the assembler routine it stands for: the comments give the
// instruction, the code does what it does through the Fpu (which charges it) or charges the
// general-register instruction here. Where the reference leaves a step open, the choice is
// marked "decided" and docs/faithfulness.md gives the reasoning.
#include "emulator/hfp/fortran_library.h"

#include <cstdio>
#include <string>

namespace emu {
namespace {

constexpr Real4 short_constant(std::uint32_t bits) {
    return Real4::from_bits(bits);
}

constexpr Real8 long_constant(std::uint64_t bits) {
    return Real8::from_bits(bits);
}

// ---- constants, as the library assembled them (reference section 3)
constexpr Real4 one = short_constant(0x4110'0000);
constexpr Real8 one_long = long_constant(0x4110'0000'0000'0000ULL);
constexpr Real4 sixteen_to_minus_3 = short_constant(0x3E10'0000);

// SIN/COS: |x| above pi*2^18 is refused; 4/pi in long; the integer splitter (a zero under
// characteristic 46: the left word's fraction is the integer part, the right word the rest).
constexpr Real4 largest_argument = short_constant(0x45C9'0FDA);
constexpr Real8 four_over_pi = long_constant(0x4114'5F30'6DC9'C883ULL);
constexpr Real8 integer_splitter = long_constant(0x4600'0000'0000'0000ULL);
// sin(r*pi/4) = r*(S0 + S1 t + S2 t^2 + S3 t^3), cos(r*pi/4) = C0 + C1 t + C2 t^2 + C3 t^3,
// t = r^2, 0 <= r <= 1 (the SB = HAL cosine set; the reference's default).
constexpr Real4 s0 = short_constant(0x40C9'0FDB);
constexpr Real4 s1 = short_constant(0xC014'ABBC);
constexpr Real4 s2 = short_constant(0x3EA3'2F62);
constexpr Real4 s3 = short_constant(0xBD25'B368);
constexpr Real4 c0 = short_constant(0x4110'0000);
constexpr Real4 c1 = short_constant(0xC04E'F4EE);
constexpr Real4 c2 = short_constant(0x3F40'ED0F);
constexpr Real4 c3 = short_constant(0xBE14'F17D);

// ATAN: tan 15 degrees, sqrt(3) - 1, sqrt(3); atan X = X (D + C X^2 + B / (X^2 + A)); the
// table of terms added at the end, indexed by the reductions made.
constexpr Real4 tan_15 = short_constant(0x4044'9851);
constexpr Real4 root3_minus_1 = short_constant(0x40BB'67AF);
constexpr Real4 root3 = short_constant(0x411B'B67B);
constexpr Real4 atan_a = short_constant(0x4116'8A5E);
constexpr Real4 atan_b = short_constant(0x408F'239C);
constexpr Real4 atan_c = short_constant(0xBFD3'5F49);
constexpr Real4 atan_d = short_constant(0x409A'6524);
constexpr Real4 atan_terms[4] = {short_constant(0x0000'0000),  // none
                                 short_constant(0x4086'0A92),  // +pi/6
                                 short_constant(0xC119'21FB),  // -pi/2
                                 short_constant(0xC110'C152)}; // -pi/2 + pi/6 = -pi/3

// ATAN2.
constexpr Real4 pi = short_constant(0x4132'43F7);
constexpr Real4 half_pi = short_constant(0x4119'21FB);
constexpr Real4 sixteen_to_minus_6 = short_constant(0x3B10'0000);
constexpr Real4 sixteen_to_6 = short_constant(0x4710'0000);

// SQRT's first guess y0 = A - B / (C + m) for a fraction m in [1/16, 1), in fixed point with
// 24 fraction bits (decided). The even-exponent set is the reference's; the odd set gives
// sqrt(16 m) / 16 = sqrt(m) / 4, so A and B are divided by 4 and C is unchanged (decided).
struct GuessConstants {
    std::int64_t a;
    std::int64_t b;
    std::int64_t c;
};

constexpr std::int64_t fixed24(double v) {
    return static_cast<std::int64_t>(v * 16777216.0 + 0.5);
}

constexpr GuessConstants sqrt_even = {fixed24(1.6815948), fixed24(1.2889728), fixed24(0.8408065)};
constexpr GuessConstants sqrt_odd = {fixed24(1.6815948 / 4), fixed24(1.2889728 / 4),
                                     fixed24(0.8408065)};

std::string image(Real4 v) {
    char text[12];
    std::snprintf(text, sizeof text, "%08X", static_cast<unsigned>(v.to_bits()));
    return text;
}

[[noreturn]] void refuse(const char* function, const std::string& arguments, const char* why) {
    throw FortranLibraryError(std::string("FORTRAN library ") + function + "(" + arguments +
                              "): " + why);
}

bool minus(Real4 v) {
    return (v.to_bits() & hfp_short_sign_mask) != 0;
}

} // namespace

bool FortranLibrary::branch(bool taken) {
    charge(taken ? Op::BC_taken : Op::BC_not_taken);
    return taken;
}

// The call as FORTRAN IV G compiled it (LA 1,ARGS ; L 15,=V(name) ; BALR 14,15) and the
// routine's standard OS linkage: STM 14,12,12(13), then L r,n(1) for each argument address
// (decided: the library's linkage is not in the reference; this is the OS convention).
void FortranLibrary::enter(int arguments) {
    charge(Op::LA);
    charge(Op::L);
    charge(Op::BALR);
    charge(Op::STM);
    charge(Op::L, static_cast<std::uint64_t>(arguments));
}

// LM 14,12,12(13) ; MVI 12(13),X'FF' ; BR 14.
void FortranLibrary::leave() {
    charge(Op::LM);
    charge(Op::MVI);
    charge(Op::BCR_taken);
}

Real4 FortranLibrary::sin(Real4 x) {
    return sine_cosine(x, false);
}

Real4 FortranLibrary::cos(Real4 x) {
    return sine_cosine(x, true);
}

Real4 FortranLibrary::sine_cosine(Real4 x, bool cosine) {
    const Fpu::QuietScope quiet(m_fpu);
    enter(1);
    // SDR 0,0 ; LE 0,0(2): the argument with the right half of the register cleared, since the
    // MD below uses all of it.
    m_fpu.subtract_long(Real8{}, Real8{});
    Real4 arg = m_fpu.load(x);
    // LA 3,crank: 0 for SIN, 2 for COS (cos x = sin(x + pi/2)).
    charge(Op::LA);
    std::uint32_t octant_register = cosine ? 2 : 0;
    // LTER 0,0 ; BC 10,MERGE ; [LA 3,4 (SIN only: sin(-x) = sin(x + pi))] ; LPER 0,0
    m_fpu.test(arg);
    if (!branch(m_fpu.last().cc != 1)) {
        if (!cosine) {
            charge(Op::LA);
            octant_register = 4;
        }
        arg = m_fpu.absolute(arg);
    }
    // MERGE: CE 0,MAX ; BC 12,SMALL
    if (!branch(m_fpu.compare(arg, largest_argument, Operand::storage) != HfpCompare::high)) {
        refuse(cosine ? "COS" : "SIN", image(x), "argument above pi*2**18 (X'45C90FDA')");
    }
    // SMALL: MD 0,FOVPI: p = |x| * 4/pi in long.
    const Real8 p = m_fpu.multiply_long(Real8::widen(arg), four_over_pi, Operand::storage);
    // CE 0,ONE ; BC 4,OCTANT: below 1, p is the fraction and the octant is the crank.
    Real8 r = p;
    if (!branch(m_fpu.compare(p.left(), one, Operand::storage) == HfpCompare::low)) {
        // AW 0,=X'4600000000000000' ; STD 0,TEMP ; A 3,TEMP: the integer part of p lands in
        // the left word's fraction and is added to the crank (only the low 3 bits count).
        const Real8 split = m_fpu.add_long_unnormalized(p, integer_splitter, Operand::storage);
        m_fpu.store_long(split);
        charge(Op::A);
        octant_register += split.left().to_bits();
        // SDR 2,2 ; LER 2,0 ; SDR 0,2: the integer part alone, taken away: r, normalized.
        m_fpu.subtract_long(Real8{}, Real8{});
        const Real8 integer_part = Real8::widen(m_fpu.load(split.left(), Operand::fpr));
        r = m_fpu.subtract_long(split, integer_part);
    }
    const std::uint32_t octant = octant_register & 7;
    // OCTANT: LR 4,3 ; N 4,=F'1' ; BC 8,EVEN ; LCDR 0,0 ; AD 0,ONE: r' = 1 - r when odd.
    charge(Op::LR);
    charge(Op::N);
    if (!branch((octant & 1) == 0)) {
        r = m_fpu.add_long(m_fpu.negate_long(r), one_long, Operand::storage);
    }
    // EVEN: LDR 4,0 (r' for the sine) ; CE 0,=X'3E100000' ; BC 10,SQUARE ; SDR 0,0: below
    // 16^-3, r'^2 is taken as 0 so that MER cannot underflow.
    const Real4 r_short = m_fpu.load_long(r, Operand::fpr).left();
    Real4 square_operand = r_short;
    if (!branch(m_fpu.compare(r_short, sixteen_to_minus_3, Operand::storage) != HfpCompare::low)) {
        square_operand = m_fpu.subtract_long(r, r).left();
    }
    // SQUARE: MER 0,0 ; LER 2,0
    const Real4 t = m_fpu.multiply(square_operand, square_operand);
    m_fpu.load(t, Operand::fpr);
    // LA 4,1(3) ; N 4,=F'2' ; BC 7,COSPOLY: octants 1, 2, 5, 6 take the cosine polynomial.
    charge(Op::LA);
    charge(Op::N);
    Real4 y;
    if (!branch(((octant + 1) & 2) != 0)) {
        // ME 0,S3 ; AE 0,S2 ; MER 0,2 ; AE 0,S1 ; MER 0,2 ; AE 0,S0 ; MER 0,4 ; B SIGN
        y = m_fpu.multiply(t, s3, Operand::storage);
        y = m_fpu.add(y, s2, Operand::storage);
        y = m_fpu.multiply(y, t);
        y = m_fpu.add(y, s1, Operand::storage);
        y = m_fpu.multiply(y, t);
        y = m_fpu.add(y, s0, Operand::storage);
        y = m_fpu.multiply(y, r_short);
        charge(Op::BC_taken);
    } else {
        // COSPOLY: ME 0,C3 ; AE 0,C2 ; MER 0,2 ; AE 0,C1 ; MER 0,2 ; AE 0,C0
        y = m_fpu.multiply(t, c3, Operand::storage);
        y = m_fpu.add(y, c2, Operand::storage);
        y = m_fpu.multiply(y, t);
        y = m_fpu.add(y, c1, Operand::storage);
        y = m_fpu.multiply(y, t);
        y = m_fpu.add(y, c0, Operand::storage);
    }
    // SIGN: LR 4,3 ; N 4,=F'4' ; BC 8,EXIT ; LCER 0,0: octants 4-7 are the lower half-plane.
    charge(Op::LR);
    charge(Op::N);
    if (!branch((octant & 4) == 0)) {
        y = m_fpu.negate(y);
    }
    leave();
    return y;
}

// From ATAN's step 2 on, for X >= 0 in F0; returns atan X >= 0 (reference section 3, ATAN).
Real4 FortranLibrary::atan_core(Real4 x) {
    // LA 3,0: the offset of the term to add at the end.
    charge(Op::LA);
    int term = 0;
    // CE 0,ONE ; BC 12,NOTBIG ; LE 2,ONE ; DER 2,0 ; LER 0,2 ; LA 3,8: atan X = pi/2 - atan 1/X.
    if (!branch(m_fpu.compare(x, one, Operand::storage) != HfpCompare::high)) {
        const Real4 reciprocal = m_fpu.divide(m_fpu.load(one), x);
        x = m_fpu.load(reciprocal, Operand::fpr);
        charge(Op::LA);
        term = 2;
    }
    // NOTBIG: CE 0,=X'3E100000' ; BC 4,TERM: below 16^-3, atan X = X.
    if (!branch(m_fpu.compare(x, sixteen_to_minus_3, Operand::storage) == HfpCompare::low)) {
        // CE 0,TAN15 ; BC 12,POLY ; then X <- (X(sqrt3 - 1) - 1 + X) / (X + sqrt3), +pi/6:
        // LER 2,0 ; ME 2,RT3M1 ; SE 2,ONE ; AER 2,0 ; AE 0,RT3 ; DER 2,0 ; LER 0,2 ; LA 3,4(3)
        if (!branch(m_fpu.compare(x, tan_15, Operand::storage) != HfpCompare::high)) {
            Real4 numerator = m_fpu.load(x, Operand::fpr);
            numerator = m_fpu.multiply(numerator, root3_minus_1, Operand::storage);
            numerator = m_fpu.subtract(numerator, one, Operand::storage);
            numerator = m_fpu.add(numerator, x);
            const Real4 denominator = m_fpu.add(x, root3, Operand::storage);
            x = m_fpu.load(m_fpu.divide(numerator, denominator), Operand::fpr);
            charge(Op::LA);
            term += 1;
        }
        // POLY: LER 2,0 ; MER 2,2 ; LER 4,2 ; AE 4,A ; LE 6,B ; DER 6,4 ; ME 2,C ; AER 2,6 ;
        // AE 2,D ; MER 0,2. The order of the sum, (C t + B/(t + A)) + D, is decided.
        const Real4 t = m_fpu.multiply(m_fpu.load(x, Operand::fpr), x);
        const Real4 shifted = m_fpu.add(m_fpu.load(t, Operand::fpr), atan_a, Operand::storage);
        const Real4 quotient = m_fpu.divide(m_fpu.load(atan_b), shifted);
        Real4 factor = m_fpu.multiply(t, atan_c, Operand::storage);
        factor = m_fpu.add(factor, quotient);
        factor = m_fpu.add(factor, atan_d, Operand::storage);
        x = m_fpu.multiply(x, factor);
    }
    // TERM: AE 0,TABLE(3) ; LPER 0,0
    const Real4 sum = m_fpu.add(x, atan_terms[term], Operand::storage);
    return m_fpu.absolute(sum);
}

Real4 FortranLibrary::atan(Real4 x) {
    const Fpu::QuietScope quiet(m_fpu);
    enter(1);
    // LE 0,0(2) ; LPER 0,0 ; core ; TM 0(2),X'80' ; BC 8,EXIT ; LCER 0,0
    const Real4 magnitude = m_fpu.absolute(m_fpu.load(x));
    Real4 a = atan_core(magnitude);
    charge(Op::TM);
    if (!branch(!minus(x))) {
        a = m_fpu.negate(a);
    }
    leave();
    return a;
}

Real4 FortranLibrary::atan2(Real4 y, Real4 x) {
    const Fpu::QuietScope quiet(m_fpu);
    enter(2);
    // LE 0,0(2) ; LE 2,0(3)
    const Real4 fy = m_fpu.load(y);
    const Real4 fx = m_fpu.load(x);
    Real4 a;
    // LTER 2,2 ; BC 7,NONZERO ; LTER 0,0 ; BC 8,ERROR ; HALFPI: LE 0,PIBY2 ; B SIGN
    m_fpu.test(fx);
    const auto result_half_pi = [&] {
        a = m_fpu.load(half_pi);
        charge(Op::BC_taken);
    };
    if (!branch(m_fpu.last().cc != 0)) {
        m_fpu.test(fy);
        if (branch(m_fpu.last().cc == 0)) {
            refuse("ATAN2", image(y) + "," + image(x), "both arguments zero");
        }
        result_half_pi();
    } else {
        // NONZERO: IC 4,0(2) ; N 4,=F'127' ; IC 5,0(3) ; N 5,=F'127' ; SR 4,5 ; C 4,=F'7' ;
        // BC 10,HALFPI: y at least 16^6 times x (HAL/S's test, kept: without it the DER
        // below could overflow).
        charge(Op::IC, 2);
        charge(Op::N, 2);
        charge(Op::SR);
        charge(Op::C);
        const int exponent_difference = static_cast<int>((fy.to_bits() >> 24) & 0x7F) -
                                        static_cast<int>((fx.to_bits() >> 24) & 0x7F);
        if (branch(exponent_difference >= 7)) {
            result_half_pi();
        } else {
            // LPER 4,0 ; DER 4,2: X = |y| / x.
            Real4 q = m_fpu.divide(m_fpu.absolute(fy), fx);
            bool done = false;
            // LTER 2,2 ; BC 10,POSX ; LPER 4,4 ; CE 4,=X'3B100000' ; BC 12,PIRES
            m_fpu.test(fx);
            const bool x_negative = m_fpu.last().cc == 1;
            if (!branch(!x_negative)) {
                q = m_fpu.absolute(q);
                if (branch(m_fpu.compare(q, sixteen_to_minus_6, Operand::storage) !=
                           HfpCompare::high)) {
                    // PIRES: LE 0,PI ; B SIGN
                    a = m_fpu.load(pi);
                    charge(Op::BC_taken);
                    done = true;
                }
            }
            if (!done) {
                // POSX: CE 4,=X'47100000' ; BC 2,HALFPI
                if (branch(m_fpu.compare(q, sixteen_to_6, Operand::storage) == HfpCompare::high)) {
                    result_half_pi();
                } else {
                    // LER 0,4 ; core ; LTER 2,2 ; BC 10,SIGN ; LCER 0,0 ; AE 0,PI
                    a = atan_core(m_fpu.load(q, Operand::fpr));
                    m_fpu.test(fx);
                    if (!branch(!x_negative)) {
                        a = m_fpu.add(m_fpu.negate(a), pi, Operand::storage);
                    }
                }
            }
        }
    }
    // SIGN: TM 0(2),X'80' ; BC 8,EXIT ; LCER 0,0: the sign of y.
    charge(Op::TM);
    if (!branch(!minus(fy))) {
        a = m_fpu.negate(a);
    }
    leave();
    return a;
}

Real4 FortranLibrary::sqrt(Real4 x) {
    const Fpu::QuietScope quiet(m_fpu);
    enter(1);
    // LE 0,0(2) ; LTER 0,0 ; BC 2,POS ; BC 8,EXIT (a zero is its own root) ; error
    const Real4 arg = m_fpu.load(x);
    m_fpu.test(arg);
    if (!branch(m_fpu.last().cc == 2)) {
        if (branch(m_fpu.last().cc == 0)) {
            leave();
            return arg;
        }
        refuse("SQRT", image(x), "negative argument");
    }
    // POS: L 4,0(2) ; LR 5,4 ; N 5,=X'00FFFFFF' ; SRL 4,24: m and the characteristic.
    charge(Op::L);
    charge(Op::LR);
    charge(Op::N);
    charge(Op::SRL);
    const std::int64_t m = arg.to_bits() & hfp_short_fraction_mask;
    const int characteristic = static_cast<int>(arg.to_bits() >> 24);
    // LA 7,EVENSET ; LR 6,4 ; N 6,=F'1' ; BC 8,GUESS ; LA 7,ODDSET
    charge(Op::LA);
    charge(Op::LR);
    charge(Op::N);
    const bool odd = (characteristic & 1) != 0;
    if (!branch(!odd)) {
        charge(Op::LA);
    }
    const GuessConstants& k = odd ? sqrt_odd : sqrt_even;
    // GUESS: A 5,0(7) ; ST 5,DEN ; L 2,4(7) ; L 3,8(7) ; D 2,DEN ; L 2,12(7) ; SR 2,3:
    // y0 = A - B / (C + m), the dividend B * 2^24 a doubleword constant.
    charge(Op::A);
    charge(Op::ST);
    charge(Op::L, 2);
    charge(Op::D);
    charge(Op::L);
    charge(Op::SR);
    const std::int64_t guess_fraction = k.a - (k.b << 24) / (k.c + m);
    // S 4,=F'63' ; SRA 4,1 ; A 4,=F'64' ; SLL 4,24 ; OR 2,4 ; ST 2,Y0: characteristic
    // 64 + ceil((c - 64) / 2).
    charge(Op::S);
    charge(Op::SRA);
    charge(Op::A);
    charge(Op::SLL);
    charge(Op::OR);
    charge(Op::ST);
    const int shifted = characteristic - 63;
    const int root_characteristic = 64 + (shifted >= 0 ? shifted / 2 : -((1 - shifted) / 2));
    const Real4 y0 = Real4::from_bits((static_cast<std::uint32_t>(root_characteristic) << 24) |
                                      static_cast<std::uint32_t>(guess_fraction));
    // LER 4,0 ; DE 4,Y0 ; AU 4,Y0 ; HER 4,4: y1 = (x / y0 + y0) / 2.
    Real4 y1 = m_fpu.divide(m_fpu.load(arg, Operand::fpr), y0, Operand::storage);
    y1 = m_fpu.add_unnormalized(y1, y0, Operand::storage);
    y1 = m_fpu.halve(y1);
    // LER 6,0 ; DER 6,4: q = x / y1.
    const Real4 q = m_fpu.divide(m_fpu.load(arg, Operand::fpr), y1);
    // L 5,Y0 ; N 5,=X'FF000000' ; O 5,=F'1' ; ST 5,TEMP ; AU 4,TEMP: one unit in the last
    // digit (the reference's "rounding fudge"), decided: at the root's characteristic, the one
    // Y0 carries, not y1's. After the 1964 HER, y1 is often one characteristic higher and
    // unnormalized, and a unit there would put the result up to 8 units high; this way the
    // unit goes into the guard digit and is dropped.
    charge(Op::L);
    charge(Op::N);
    charge(Op::O);
    charge(Op::ST);
    const Real4 delta = Real4::from_bits((y0.to_bits() & 0xFF00'0000U) | 1U);
    Real4 y2 = m_fpu.add_unnormalized(y1, delta, Operand::storage);
    // SER 4,6 ; HER 4,4 ; AER 4,6 ; LER 0,4: y2 = ((y1 + delta) - q) / 2 + q.
    y2 = m_fpu.subtract(y2, q);
    y2 = m_fpu.halve(y2);
    y2 = m_fpu.add(y2, q);
    y2 = m_fpu.load(y2, Operand::fpr);
    leave();
    return y2;
}

} // namespace emu
