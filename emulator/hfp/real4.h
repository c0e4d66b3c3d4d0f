// REAL*4 (short HFP) and REAL*8 (long HFP) values, and the Model 44's floating-point unit that
// operates on them and charges every instruction to the CPU account.
// Follows IBM System/360 Principles of Operation, A22-6821, "Floating-Point Arithmetic"
// (hfp_arith.h gives the rules), and the Model 44 cost model (docs/cost-model.md).
//
// A value is only its storage image (4 or 8 bytes, to_bits/from_bits), so it can be stored in
// emulated core as it is. Values have no arithmetic operators: every operation is a call on an
// Fpu, which charges the instruction it stands for, so no arithmetic runs free.
//
//   emu::Fpu fpu(account);                       // account: an emu::CpuCharger
//   emu::Real4 c = fpu.add(fpu.multiply(a, b), d); // MER + AER charged: c = a*b + d
//
// The RR form is the default; pass Operand::storage when the second operand comes from core
// (AE, SE, ME, DE, CE instead of AER, SER, MER, DER, CER), as a compiler would.
//
// Every operation records its condition (FpuStatus: the instruction, the operands, the
// condition and the condition code). The exceptions are those of the program mask with the
// exponent-underflow and significance bits off (true zeros); exponent overflow and
// floating-point divide are not maskable on the 360. A caller can make any condition a thrown
// HfpException that names the instruction and its operands (throw_on).
//
// The Model 44 has no LOAD ROUNDED (LRER/LDXR came with System/370), so there is no rounding
// operation here: the only rounded conversions are the compiler's constants and the library's
// data-card input (Real4::constant, Real4::from_card), which cost the running program nothing.
#pragma once

#include "emulator/cpu/cost_model.h"
#include "emulator/hfp/hfp.h"
#include "emulator/hfp/hfp_arith.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace emu {

// A REAL*4 value: the 32-bit short HFP image.
class Real4 {
public:
    constexpr Real4() = default;
    static constexpr Real4 from_bits(std::uint32_t bits) { return Real4(bits); }
    constexpr std::uint32_t to_bits() const { return m_bits; }

    // A REAL*4 constant as IBM's FORTRAN compiler (and the assembler's E constant) made it:
    // rounded to 6 hex digits. Throws std::domain_error for a value with no short image
    // (overflow, underflow, NaN, infinity), as the compiler would refuse it.
    static Real4 constant(double value);
    // A number read from a data card (F or E format) by the FORTRAN library: rounded as well
    // (ERRATA 1). Same refusals as constant().
    static Real4 from_card(double value);
    // The exact value, for display and for measuring.
    double to_double() const { return from_hfp_short(m_bits); }

    friend constexpr bool operator==(Real4, Real4) = default; // bit equality, not CE

private:
    constexpr explicit Real4(std::uint32_t bits) : m_bits(bits) {}
    std::uint32_t m_bits = 0;
};

// A REAL*8 value (a whole floating-point register): the 64-bit long HFP image. The left word
// is the short value a short instruction on the register would use (left()).
class Real8 {
public:
    constexpr Real8() = default;
    static constexpr Real8 from_bits(std::uint64_t bits) { return Real8(bits); }
    constexpr std::uint64_t to_bits() const { return m_bits; }
    static Real8 constant(double value); // rounded (exact for every double in range)
    // The register holding a short value loaded into it: the right half 0 (as after SDR, LE).
    static constexpr Real8 widen(Real4 value) { return Real8(hfp_short_to_long(value.to_bits())); }
    constexpr Real4 left() const {
        return Real4::from_bits(static_cast<std::uint32_t>(m_bits >> 32));
    }
    double to_double() const { return from_hfp_long(m_bits); }

    friend constexpr bool operator==(Real8, Real8) = default;

private:
    constexpr explicit Real8(std::uint64_t bits) : m_bits(bits) {}
    std::uint64_t m_bits = 0;
};

static_assert(sizeof(Real4) == 4, "a REAL*4 is its 4-byte storage image");
static_assert(sizeof(Real8) == 8, "a REAL*8 is its 8-byte storage image");

// Where the second operand of an instruction comes from: a floating-point register (RR form)
// or core storage (RX form).
enum class Operand { fpr, storage };

// The outcome of CE/CER (and CD/CDR): the condition code 0, 1, 2.
enum class HfpCompare : std::uint8_t { equal = 0, low = 1, high = 2 };

// What the last operation did.
struct FpuStatus {
    Op op = Op::LER;
    HfpCondition condition = HfpCondition::ok;
    std::uint8_t cc = hfp_cc_unchanged; // hfp_cc_unchanged when the instruction sets none
    std::uint64_t first = 0;            // operand images (short ones in the low 32 bits)
    std::uint64_t second = 0;
};

// An exception the caller asked to have thrown (Fpu::throw_on). The message names the
// instruction, its operands in hex, the condition and its interruption code.
class HfpException : public std::runtime_error {
public:
    explicit HfpException(const FpuStatus& status);
    const FpuStatus& status() const noexcept { return m_status; }
    std::uint16_t interruption_code() const noexcept {
        return program_interruption_code(m_status.condition);
    }

private:
    FpuStatus m_status;
};

class Fpu {
public:
    explicit Fpu(CpuCharger& account, HfpHalveRule halve_rule = HfpHalveRule::shift_only_1964)
        : m_account(account), m_halve_rule(halve_rule) {}

    CpuCharger& account() noexcept { return m_account; }
    HfpHalveRule halve_rule() const noexcept { return m_halve_rule; }

    // ---- short instructions (the result is what the register's left word holds)
    Real4 add(Real4 a, Real4 b, Operand src = Operand::fpr);              // AER / AE
    Real4 subtract(Real4 a, Real4 b, Operand src = Operand::fpr);         // SER / SE
    Real4 add_unnormalized(Real4 a, Real4 b, Operand src = Operand::fpr); // AUR / AU
    Real4 multiply(Real4 a, Real4 b, Operand src = Operand::fpr);         // MER / ME, left 6 digits
    Real8 multiply_to_long(Real4 a, Real4 b, Operand src = Operand::fpr); // the whole register
    Real4 divide(Real4 a, Real4 b, Operand src = Operand::fpr); // DER / DE; b = 0: a, suppressed
    HfpCompare compare(Real4 a, Real4 b, Operand src = Operand::fpr); // CER / CE
    Real4 halve(Real4 a);                                             // HER
    Real4 negate(Real4 a);                                            // LCER
    Real4 absolute(Real4 a);                                          // LPER
    Real4 negative_absolute(Real4 a);                                 // LNER
    Real4 test(Real4 a);                                              // LTER (sets the CC)
    Real4 load(Real4 a, Operand src = Operand::storage);              // LE / LER
    Real4 store(Real4 a);                                             // STE

    // ---- long instructions, as the library uses them
    Real8 add_long(Real8 a, Real8 b, Operand src = Operand::fpr);              // ADR / AD
    Real8 subtract_long(Real8 a, Real8 b, Operand src = Operand::fpr);         // SDR / SD
    Real8 add_long_unnormalized(Real8 a, Real8 b, Operand src = Operand::fpr); // AWR / AW
    Real8 multiply_long(Real8 a, Real8 b, Operand src = Operand::fpr);         // MDR / MD
    HfpCompare compare_long(Real8 a, Real8 b, Operand src = Operand::fpr);     // CDR / CD
    Real8 negate_long(Real8 a);                                                // LCDR
    Real8 absolute_long(Real8 a);                                              // LPDR
    Real8 load_long(Real8 a, Operand src = Operand::storage);                  // LD / LDR
    Real8 store_long(Real8 a);                                                 // STD

    // ---- FORTRAN IV conversions, each charged as the compiled sequence (docs/cost-model.md)
    // FLOAT(i): exact for |i| < 2^24, larger magnitudes truncated to 6 digits.
    Real4 float_of(std::int32_t i);
    // IFIX(a) and INT(a): truncation toward zero. Throws std::domain_error for |a| >= 2^31,
    // where the compiled sequence has no defined result.
    std::int32_t ifix(Real4 a);

    // ---- the condition of the last operation
    const FpuStatus& last() const noexcept { return m_last; }
    // How many operations have raised each condition since construction or reset_counts().
    std::uint64_t count(HfpCondition condition) const;
    void reset_counts() noexcept { m_counts.fill(0); }
    // From now on, an operation raising condition throws HfpException (after recording it and
    // charging the instruction; the result the 360 leaves is in status()).
    void throw_on(HfpCondition condition, bool enabled = true);

    // While one exists, nothing throws (the library's own steps run with the program mask the
    // library sets; conditions are still recorded and counted).
    class QuietScope {
    public:
        explicit QuietScope(Fpu& fpu) : m_fpu(fpu), m_saved(fpu.m_throw_mask) {
            fpu.m_throw_mask = 0;
        }
        ~QuietScope() { m_fpu.m_throw_mask = m_saved; }
        QuietScope(const QuietScope&) = delete;
        QuietScope& operator=(const QuietScope&) = delete;

    private:
        Fpu& m_fpu;
        unsigned m_saved;
    };

private:
    void record(Op op, HfpCondition condition, std::uint8_t cc, std::uint64_t first,
                std::uint64_t second);
    std::uint64_t narrow(std::uint64_t bits) const; // the Model 44 precision switch

    CpuCharger& m_account;
    HfpHalveRule m_halve_rule;
    FpuStatus m_last;
    std::array<std::uint64_t, 6> m_counts{};
    unsigned m_throw_mask = 0;
};

} // namespace emu
