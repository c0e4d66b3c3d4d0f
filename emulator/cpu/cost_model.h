// Emulated CPU time for host code that "lives in" the IBM System/360 Model 44.
//
// Host C++ (the animation software) does not run 360 instructions; it reports what a 360
// program doing the same work would have executed ("40 ME, 120 LH, 12 BCT ...") and this cost
// model turns that into emulated nanoseconds from a per-instruction table.
//
// The table (instruction_times.cpp, documented in docs/cost-model.md) has one row per
// instruction with a time for each general-register option. Only a few numbers are known
// (IBM press fact sheet, 19 Aug 1965: 1 us storage, fixed-point add/subtract 1.75 us with the
// high-speed registers, short floating add/subtract 3.81 us); the rest are reconstructed with a
// storage-cycle-count model and every row says which it is. Times are integer nanoseconds.
//
// Not listed, on purpose: the base Model 44 lacks the SS-format character instructions (MVC,
// CLC, NC, OC, XC, MVN, MVZ, TR, TRT) and all decimal instructions (AP, SP, ZAP, CP, MP, DP,
// MVO, PACK, UNPK, ED, EDMK). On the base machine they raise an operation exception (they were
// only available through the optional extended-instruction-set feature or a software trap
// handler), so host code must never charge them. The four Model 44 specials (CHPM, LPSX,
// RDDW, WRDW) belong to the data-acquisition features and are not used by the animation code.
#pragma once

#include "emulator/core/state_archive.h"
#include "emulator/core/ticks.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace emu {

// Instructions whose cost host code may charge. The order is the table order; do not reorder
// without reordering instruction_times.cpp (a static_assert checks it).
enum class Op : std::uint8_t {
    // Fixed point: load and store
    LR,
    L,
    LH,
    LA,
    ST,
    STH,
    LM,
    STM,
    IC,
    STC,
    // Fixed point: add and subtract (arithmetic and logical)
    AR,
    A,
    AH,
    SR,
    S,
    SH,
    ALR,
    AL,
    SLR,
    SL,
    // Fixed point: multiply and divide
    MR,
    M,
    MH,
    DR,
    D,
    // Fixed point: compare
    CR,
    C,
    CH,
    CLR,
    CL,
    // Logical
    NR,
    N,
    OR,
    O,
    XR,
    X,
    // Load and test / complement / positive / negative
    LTR,
    LCR,
    LPR,
    LNR,
    // Shifts
    SLA,
    SRA,
    SLL,
    SRL,
    SLDA,
    SRDA,
    SLDL,
    SRDL,
    // Storage-immediate
    MVI,
    CLI,
    TM,
    // Branching
    BC_taken,
    BC_not_taken,
    BCR_taken,
    BCR_not_taken,
    BAL,
    BALR,
    BCT,
    BCTR,
    BXH,
    BXLE,
    EX,
    // Floating point, short
    LER,
    LE,
    STE,
    LTER,
    LCER,
    LPER,
    LNER,
    HER,
    AER,
    AE,
    SER,
    SE,
    AUR,
    AU,
    MER,
    ME,
    DER,
    DE,
    CER,
    CE,
    // Floating point, long
    LDR,
    LD,
    STD,
    LTDR,
    LCDR,
    LPDR,
    HDR,
    ADR,
    AD,
    SDR,
    SD,
    AWR,
    AW,
    MDR,
    MD,
    DDR,
    DD,
    CDR,
    CD,
    // I/O and system
    SIO,
    TIO,
    HIO,
    TCH,
    SSM,
    LPSW,
    SVC,
};

inline constexpr std::size_t op_count = static_cast<std::size_t>(Op::SVC) + 1;

constexpr std::size_t op_index(Op op) {
    return static_cast<std::size_t>(op);
}

enum class Format : std::uint8_t { RR, RX, RS, SI };

// Where a number comes from (docs/cost-model.md gives the citation for each row).
enum class TimingSource : std::uint8_t {
    confirmed_fact_sheet, // IBM Data Processing Division press fact sheet, 19 Aug 1965
    secondary,            // secondary/tertiary source, see docs/cost-model.md
    reconstructed,        // derived by the storage-cycle model in docs/cost-model.md
};

// Where the 16 general registers are: in a non-addressable part of core ("bump storage",
// 1 us per access) or in the optional 250 ns SLT high-speed general registers.
enum class RegisterOption : std::uint8_t { bump_storage, high_speed };

// The installation's default. Reconstructed: the fact sheet headlines the high-speed-register
// add time, and a scientific/graphics installation running long floating-point animation
// work would have ordered the feature (see docs/cost-model.md, "Installation default").
inline constexpr RegisterOption default_register_option = RegisterOption::high_speed;

// The console rotary switch for the long floating-point fraction (56 bits is normal).
enum class LongPrecision : std::uint8_t { bits32, bits40, bits48, bits56 };

constexpr int fraction_bits(LongPrecision p) {
    switch (p) {
    case LongPrecision::bits32:
        return 32;
    case LongPrecision::bits40:
        return 40;
    case LongPrecision::bits48:
        return 48;
    case LongPrecision::bits56:
        return 56;
    }
    return 56;
}

// Model constants of the storage-cycle model (docs/cost-model.md, "Formula").
namespace m44_timing {
inline constexpr Ticks storage_cycle_ns = 1'000;        // fact sheet 1965
inline constexpr Ticks high_speed_register_ns = 250;    // fact sheet 1965 (SLT registers)
inline constexpr Ticks bump_register_access_ns = 1'000; // one bump-core cycle per GPR access
inline constexpr Ticks instruction_fetch_ns = 1'000;    // one storage cycle, any format
inline constexpr Ticks last_read_exposed_ns = 500;      // calibrated to the 1.75 us add
inline constexpr Ticks arithmetic_step_ns = 250;        // one SLT adder/shifter step
} // namespace m44_timing

// One row of the instruction-time table.
struct InstructionTiming {
    Op op;
    std::string_view mnemonic;
    Format format;
    Ticks ns_bump;                 // general registers in bump storage
    Ticks ns_fast_registers;       // optional high-speed general registers
    TimingSource source_fast;      // source of ns_fast_registers
    TimingSource source_bump;      // source of ns_bump
    std::uint8_t gpr_accesses = 0; // general-register reads+writes (each 1 us in bump storage)
    Ticks precision_scaled_ns = 0; // part of both times scaled by fraction bits / 56
    std::string_view note = {};
};

// The whole table, in Op order.
std::span<const InstructionTiming> instruction_table() noexcept;

// The row for op. Throws std::out_of_range for a value that is not an Op.
const InstructionTiming& instruction_timing(Op op);

// The assembler mnemonic; "BC-NT" and "BCR-NT" name the not-taken branch rows ("BC" and "BCR"
// are the taken rows). "?" for a value that is not an Op.
std::string_view mnemonic(Op op) noexcept;

// The Op for a mnemonic (ASCII case-insensitive), or nullopt, e.g. for "MVC".
std::optional<Op> op_from_mnemonic(std::string_view text) noexcept;

struct OpCount {
    Op op;
    std::uint64_t count;
};

// Instruction times for one configuration of the machine.
class Model44CostModel {
public:
    explicit Model44CostModel(RegisterOption registers,
                              LongPrecision precision = LongPrecision::bits56);

    RegisterOption register_option() const noexcept { return m_registers; }
    LongPrecision long_precision() const noexcept { return m_precision; }

    // Time of one execution. Throws std::out_of_range for a value that is not an Op.
    Ticks time_of(Op op) const;

    // Time of count executions. Throws std::overflow_error, naming the op, if it does not fit
    // in 64-bit nanoseconds (about 584 years).
    Ticks time_of(Op op, std::uint64_t count) const;

    // Total time of a routine profile. Throws std::overflow_error naming the op whose
    // contribution overflows.
    Ticks cost_of(std::span<const OpCount> profile) const;

private:
    RegisterOption m_registers;
    LongPrecision m_precision;
    std::array<Ticks, op_count> m_ns{};
};

// Whatever instructions are charged to: an account alone, or a supervisor that also lets
// emulated time run on by what is charged. The floating-point unit (emulator/hfp) charges
// through this, so the same arithmetic runs in a unit test on a bare account and in a job.
class CpuCharger {
public:
    virtual Ticks charge(Op op, std::uint64_t count = 1) = 0;
    virtual const Model44CostModel& model() const = 0;

protected:
    CpuCharger() = default;
    CpuCharger(const CpuCharger&) = default;
    CpuCharger& operator=(const CpuCharger&) = default;
    ~CpuCharger() = default;
};

// Charges nothing: for the host's look-ahead passes (a list counted before it is built, named in
// docs/faithfulness.md), which run the same arithmetic as the charged pass but are not the
// program's.
class UnchargedAccount final : public CpuCharger {
public:
    explicit UnchargedAccount(const Model44CostModel& model) : m_model(model) {}
    Ticks charge(Op, std::uint64_t = 1) override { return 0; }
    const Model44CostModel& model() const noexcept override { return m_model; }

private:
    const Model44CostModel& m_model;
};

// Accumulates charged instructions: per-op counts and total emulated CPU time.
// charge() is an array index, one multiply and two checked adds. Overflow of a count or of
// the total throws std::overflow_error naming the op, and leaves the account unchanged.
class CpuAccount final : public CpuCharger {
public:
    explicit CpuAccount(const Model44CostModel& model) : m_model(model) {}

    // Charges count executions of op; returns the nanoseconds charged.
    Ticks charge(Op op, std::uint64_t count = 1) override;

    // Charges a whole routine profile (all or nothing); returns the nanoseconds charged.
    Ticks charge(std::span<const OpCount> profile);

    Ticks total_ns() const noexcept { return m_total_ns; }
    std::uint64_t count(Op op) const;
    std::uint64_t instructions() const noexcept { return m_instructions; }

    const Model44CostModel& model() const noexcept override { return m_model; }

    // Later charges use the new model (e.g. after the precision switch is turned); counts and
    // the total so far are kept.
    void set_model(const Model44CostModel& model) { m_model = model; }

    void reset() noexcept;

    // The counts and totals; the model is the installation's and is not saved.
    void serialize(StateArchive& archive);

private:
    Model44CostModel m_model;
    std::array<std::uint64_t, op_count> m_counts{};
    std::uint64_t m_instructions = 0;
    Ticks m_total_ns = 0;
};

} // namespace emu
