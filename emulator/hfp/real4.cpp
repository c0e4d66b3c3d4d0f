// The Model 44's floating-point unit on REAL*4 and REAL*8 values: each operation computes the
// A22-6821 result (hfp_arith.h), records its condition and charges its instruction.
#include "emulator/hfp/real4.h"

#include <cstdio>
#include <string>

namespace emu {
namespace {

Real4 checked_short(double value, const char* who) {
    const HfpShort s = to_hfp_short(value, HfpRounding::round);
    if (s.condition != HfpCondition::ok) {
        throw std::domain_error(std::string(who) + ": " + std::to_string(value) +
                                " has no REAL*4 image");
    }
    return Real4::from_bits(s.bits);
}

std::size_t condition_index(HfpCondition condition) {
    return static_cast<std::size_t>(condition);
}

std::string hex(std::uint64_t bits, bool long_operand) {
    char text[20];
    if (long_operand) {
        std::snprintf(text, sizeof text, "%016llX", static_cast<unsigned long long>(bits));
    } else {
        std::snprintf(text, sizeof text, "%08X", static_cast<unsigned>(bits));
    }
    return text;
}

const char* condition_name(HfpCondition condition) {
    switch (condition) {
    case HfpCondition::ok:
        return "no exception";
    case HfpCondition::exponent_overflow:
        return "exponent overflow";
    case HfpCondition::exponent_underflow:
        return "exponent underflow";
    case HfpCondition::not_finite:
        return "not finite";
    case HfpCondition::significance:
        return "significance";
    case HfpCondition::floating_point_divide:
        return "floating-point divide";
    }
    return "?";
}

bool is_long_op(Op op) {
    return op_index(op) >= op_index(Op::LDR) && op_index(op) <= op_index(Op::CD);
}

// The long constants of the FORTRAN conversion sequences (docs/cost-model.md, FLOAT, IFIX).
constexpr std::uint64_t float_bias = 0x4E00'0000'8000'0000ULL;   // 2^31 under characteristic 4E
constexpr std::uint64_t ifix_aligner = 0x4E00'0000'0000'0000ULL; // a zero under 4E

} // namespace

Real4 Real4::constant(double value) {
    return checked_short(value, "REAL*4 constant");
}

Real4 Real4::from_card(double value) {
    return checked_short(value, "REAL*4 data-card input");
}

Real8 Real8::constant(double value) {
    const HfpLong l = to_hfp_long(value, HfpRounding::round);
    if (l.condition != HfpCondition::ok) {
        throw std::domain_error("REAL*8 constant: " + std::to_string(value) +
                                " has no REAL*8 image");
    }
    return Real8::from_bits(l.bits);
}

HfpException::HfpException(const FpuStatus& status)
    : std::runtime_error("m44 FPU: " + std::string(mnemonic(status.op)) + " " +
                         hex(status.first, is_long_op(status.op)) + "," +
                         hex(status.second, is_long_op(status.op)) + ": " +
                         condition_name(status.condition) + " (interruption code " +
                         hex(program_interruption_code(status.condition), false).substr(4) + ")"),
      m_status(status) {}

void Fpu::record(Op op, HfpCondition condition, std::uint8_t cc, std::uint64_t first,
                 std::uint64_t second) {
    m_account.charge(op);
    m_last = {op, condition, cc, first, second};
    if (condition != HfpCondition::ok) {
        ++m_counts[condition_index(condition)];
        if ((m_throw_mask & (1U << condition_index(condition))) != 0) {
            throw HfpException(m_last);
        }
    }
}

std::uint64_t Fpu::count(HfpCondition condition) const {
    return m_counts[condition_index(condition)];
}

void Fpu::throw_on(HfpCondition condition, bool enabled) {
    const unsigned bit = 1U << condition_index(condition);
    m_throw_mask = enabled ? (m_throw_mask | bit) : (m_throw_mask & ~bit);
}

std::uint64_t Fpu::narrow(std::uint64_t bits) const {
    return hfp_long_truncate_precision(bits, fraction_bits(m_account.model().long_precision()));
}

// ---- short

Real4 Fpu::add(Real4 a, Real4 b, Operand src) {
    const HfpShortResult r = hfp_add_short(a.to_bits(), b.to_bits(), HfpNormalization::normalized);
    record(src == Operand::fpr ? Op::AER : Op::AE, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real4::from_bits(r.bits);
}

Real4 Fpu::subtract(Real4 a, Real4 b, Operand src) {
    const HfpShortResult r =
        hfp_subtract_short(a.to_bits(), b.to_bits(), HfpNormalization::normalized);
    record(src == Operand::fpr ? Op::SER : Op::SE, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real4::from_bits(r.bits);
}

Real4 Fpu::add_unnormalized(Real4 a, Real4 b, Operand src) {
    const HfpShortResult r =
        hfp_add_short(a.to_bits(), b.to_bits(), HfpNormalization::unnormalized);
    record(src == Operand::fpr ? Op::AUR : Op::AU, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real4::from_bits(r.bits);
}

Real8 Fpu::multiply_to_long(Real4 a, Real4 b, Operand src) {
    const HfpLongResult r = hfp_multiply_short(a.to_bits(), b.to_bits());
    record(src == Operand::fpr ? Op::MER : Op::ME, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real8::from_bits(r.bits);
}

Real4 Fpu::multiply(Real4 a, Real4 b, Operand src) {
    return multiply_to_long(a, b, src).left();
}

Real4 Fpu::divide(Real4 a, Real4 b, Operand src) {
    const HfpShortResult r = hfp_divide_short(a.to_bits(), b.to_bits());
    record(src == Operand::fpr ? Op::DER : Op::DE, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real4::from_bits(r.bits);
}

HfpCompare Fpu::compare(Real4 a, Real4 b, Operand src) {
    const std::uint8_t cc = hfp_compare_short(a.to_bits(), b.to_bits());
    record(src == Operand::fpr ? Op::CER : Op::CE, HfpCondition::ok, cc, a.to_bits(), b.to_bits());
    return static_cast<HfpCompare>(cc);
}

Real4 Fpu::halve(Real4 a) {
    const HfpShortResult r = hfp_halve_short(a.to_bits(), m_halve_rule);
    record(Op::HER, r.condition, r.cc, a.to_bits(), 0);
    return Real4::from_bits(r.bits);
}

Real4 Fpu::negate(Real4 a) {
    const HfpShortResult r = hfp_load_complement_short(a.to_bits());
    record(Op::LCER, r.condition, r.cc, a.to_bits(), 0);
    return Real4::from_bits(r.bits);
}

Real4 Fpu::absolute(Real4 a) {
    const HfpShortResult r = hfp_load_positive_short(a.to_bits());
    record(Op::LPER, r.condition, r.cc, a.to_bits(), 0);
    return Real4::from_bits(r.bits);
}

Real4 Fpu::negative_absolute(Real4 a) {
    const HfpShortResult r = hfp_load_negative_short(a.to_bits());
    record(Op::LNER, r.condition, r.cc, a.to_bits(), 0);
    return Real4::from_bits(r.bits);
}

Real4 Fpu::test(Real4 a) {
    const HfpShortResult r = hfp_load_and_test_short(a.to_bits());
    record(Op::LTER, r.condition, r.cc, a.to_bits(), 0);
    return a;
}

Real4 Fpu::load(Real4 a, Operand src) {
    record(src == Operand::fpr ? Op::LER : Op::LE, HfpCondition::ok, hfp_cc_unchanged, a.to_bits(),
           0);
    return a;
}

Real4 Fpu::store(Real4 a) {
    record(Op::STE, HfpCondition::ok, hfp_cc_unchanged, a.to_bits(), 0);
    return a;
}

// ---- long

Real8 Fpu::add_long(Real8 a, Real8 b, Operand src) {
    const HfpLongResult r =
        hfp_add_long(narrow(a.to_bits()), narrow(b.to_bits()), HfpNormalization::normalized);
    record(src == Operand::fpr ? Op::ADR : Op::AD, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real8::from_bits(narrow(r.bits));
}

Real8 Fpu::subtract_long(Real8 a, Real8 b, Operand src) {
    const HfpLongResult r =
        hfp_subtract_long(narrow(a.to_bits()), narrow(b.to_bits()), HfpNormalization::normalized);
    record(src == Operand::fpr ? Op::SDR : Op::SD, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real8::from_bits(narrow(r.bits));
}

Real8 Fpu::add_long_unnormalized(Real8 a, Real8 b, Operand src) {
    const HfpLongResult r =
        hfp_add_long(narrow(a.to_bits()), narrow(b.to_bits()), HfpNormalization::unnormalized);
    record(src == Operand::fpr ? Op::AWR : Op::AW, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real8::from_bits(narrow(r.bits));
}

Real8 Fpu::multiply_long(Real8 a, Real8 b, Operand src) {
    const HfpLongResult r = hfp_multiply_long(narrow(a.to_bits()), narrow(b.to_bits()));
    record(src == Operand::fpr ? Op::MDR : Op::MD, r.condition, r.cc, a.to_bits(), b.to_bits());
    return Real8::from_bits(narrow(r.bits));
}

HfpCompare Fpu::compare_long(Real8 a, Real8 b, Operand src) {
    const std::uint8_t cc = hfp_compare_long(narrow(a.to_bits()), narrow(b.to_bits()));
    record(src == Operand::fpr ? Op::CDR : Op::CD, HfpCondition::ok, cc, a.to_bits(), b.to_bits());
    return static_cast<HfpCompare>(cc);
}

Real8 Fpu::negate_long(Real8 a) {
    const HfpLongResult r = hfp_load_complement_long(a.to_bits());
    record(Op::LCDR, r.condition, r.cc, a.to_bits(), 0);
    return Real8::from_bits(r.bits);
}

Real8 Fpu::absolute_long(Real8 a) {
    const HfpLongResult r = hfp_load_positive_long(a.to_bits());
    record(Op::LPDR, r.condition, r.cc, a.to_bits(), 0);
    return Real8::from_bits(r.bits);
}

Real8 Fpu::load_long(Real8 a, Operand src) {
    record(src == Operand::fpr ? Op::LDR : Op::LD, HfpCondition::ok, hfp_cc_unchanged, a.to_bits(),
           0);
    return a;
}

Real8 Fpu::store_long(Real8 a) {
    record(Op::STD, HfpCondition::ok, hfp_cc_unchanged, a.to_bits(), 0);
    return a;
}

// ---- FORTRAN IV conversions (reconstructed sequences, docs/cost-model.md)

Real4 Fpu::float_of(std::int32_t i) {
    // L 0,I ; X 0,=X'80000000' ; ST 0,TEMP+4 ; LD 0,TEMP ; SD 0,=X'4E00000080000000'.
    // TEMP holds X'4E000000' in its left word for good (the 44 has no MVC to put it there
    // each time). Flipping the sign bit adds 2^31, so TEMP is i + 2^31 under 4E and the SD
    // takes the 2^31 off again: exact, normalized, and the REAL*4 is its left word.
    m_account.charge(Op::L);
    m_account.charge(Op::X);
    m_account.charge(Op::ST);
    const auto biased = static_cast<std::uint32_t>(i) ^ 0x8000'0000U;
    const Real8 temp = load_long(Real8::from_bits(0x4E00'0000'0000'0000ULL | biased));
    return subtract_long(temp, Real8::from_bits(float_bias), Operand::storage).left();
}

std::int32_t Fpu::ifix(Real4 a) {
    // SDR 2,2 ; LE 2,A ; LPER 2,2 ; AW 2,=X'4E00000000000000' ; STD 2,TEMP ; L 1,TEMP+4 ;
    // TM A,X'80' ; BC 8,DONE ; LCR 1,1. The unnormalized add aligns |a| to characteristic 4E,
    // where the right word holds the integer part and the fraction digits are shifted out
    // (truncation); the sign is put back in fixed point.
    const double magnitude = a.to_double() < 0 ? -a.to_double() : a.to_double();
    if (magnitude >= 2147483648.0) {
        throw std::domain_error("IFIX: " + hex(a.to_bits(), false) +
                                " is outside the INTEGER*4 range");
    }
    const Real8 cleared = subtract_long(Real8{}, Real8{});
    const Real4 loaded = load(a);
    const Real8 reg = Real8::from_bits(
        (hfp_short_to_long(absolute(loaded).to_bits()) & 0xFFFF'FFFF'0000'0000ULL) |
        (cleared.to_bits() & 0xFFFF'FFFFU));
    const Real8 aligned =
        add_long_unnormalized(reg, Real8::from_bits(ifix_aligner), Operand::storage);
    store_long(aligned);
    m_account.charge(Op::L);
    m_account.charge(Op::TM);
    auto value = static_cast<std::int32_t>(aligned.to_bits() & 0xFFFF'FFFFU);
    if ((a.to_bits() & hfp_short_sign_mask) != 0) {
        m_account.charge(Op::BC_not_taken);
        m_account.charge(Op::LCR);
        value = -value;
    } else {
        m_account.charge(Op::BC_taken);
    }
    return value;
}

} // namespace emu
