// Tests for the Model 44 CPU cost model (emulator/cpu/cost_model.h, docs/cost-model.md).
#include "emulator/cpu/cost_model.h"

#include <array>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace emu {
namespace {

constexpr std::array<LongPrecision, 4> all_precisions{LongPrecision::bits32, LongPrecision::bits40,
                                                      LongPrecision::bits48, LongPrecision::bits56};
constexpr std::array<RegisterOption, 2> all_options{RegisterOption::bump_storage,
                                                    RegisterOption::high_speed};

std::vector<Op> all_ops() {
    std::vector<Op> ops;
    for (std::size_t i = 0; i < op_count; ++i)
        ops.push_back(static_cast<Op>(i));
    return ops;
}

const Model44CostModel fast{RegisterOption::high_speed};
const Model44CostModel bump{RegisterOption::bump_storage};

// ---- The table

TEST(CostModelTable, HasOneRowPerOpInOrder) {
    const auto table = instruction_table();
    ASSERT_EQ(table.size(), op_count);
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(op_index(table[i].op), i);
        EXPECT_EQ(&instruction_timing(table[i].op), &table[i]);
        EXPECT_FALSE(table[i].note.empty()) << table[i].mnemonic;
    }
}

TEST(CostModelTable, EveryOpHasNonZeroTimeInEveryConfiguration) {
    for (auto option : all_options)
        for (auto precision : all_precisions) {
            const Model44CostModel model(option, precision);
            for (Op op : all_ops())
                EXPECT_GT(model.time_of(op), 0u) << mnemonic(op);
        }
}

TEST(CostModelTable, BumpStorageIsNeverFasterThanHighSpeedRegisters) {
    for (const auto& row : instruction_table()) {
        EXPECT_GE(row.ns_bump, row.ns_fast_registers) << row.mnemonic;
        for (auto precision : all_precisions)
            EXPECT_GE(Model44CostModel(RegisterOption::bump_storage, precision).time_of(row.op),
                      Model44CostModel(RegisterOption::high_speed, precision).time_of(row.op))
                << row.mnemonic;
    }
}

TEST(CostModelTable, BumpColumnFollowsTheFormula) {
    for (const auto& row : instruction_table())
        EXPECT_EQ(row.ns_bump, row.ns_fast_registers + 1'000 * Ticks{row.gpr_accesses})
            << row.mnemonic;
}

TEST(CostModelTable, FloatingRegisterToRegisterIgnoresTheGprOption) {
    for (Op op : {Op::LER, Op::AER, Op::MER, Op::DER, Op::LDR, Op::ADR, Op::MDR, Op::DDR})
        EXPECT_EQ(fast.time_of(op), bump.time_of(op)) << mnemonic(op);
}

TEST(CostModelTable, ModelUsesTheColumnOfItsOption) {
    for (const auto& row : instruction_table()) {
        EXPECT_EQ(fast.time_of(row.op), row.ns_fast_registers) << row.mnemonic;
        EXPECT_EQ(bump.time_of(row.op), row.ns_bump) << row.mnemonic;
    }
    EXPECT_EQ(fast.register_option(), RegisterOption::high_speed);
    EXPECT_EQ(fast.long_precision(), LongPrecision::bits56);
}

TEST(CostModelTable, InstallationDefaultIsHighSpeedRegisters) {
    EXPECT_EQ(default_register_option, RegisterOption::high_speed);
}

TEST(CostModelTable, InvalidOpValueThrows) {
    const auto bad = static_cast<Op>(op_count);
    EXPECT_THROW((void)fast.time_of(bad), std::out_of_range);
    EXPECT_THROW((void)instruction_timing(bad), std::out_of_range);
    EXPECT_EQ(mnemonic(bad), "?");
    CpuAccount account(fast);
    EXPECT_THROW(account.charge(bad), std::out_of_range);
    EXPECT_EQ(account.total_ns(), 0u);
}

// ---- Fact-sheet anchors

TEST(CostModelAnchors, FixedPointAddSubtractWithHighSpeedRegistersIs1750) {
    EXPECT_EQ(fast.time_of(Op::A), 1'750u);
    EXPECT_EQ(fast.time_of(Op::S), 1'750u);
    EXPECT_EQ(instruction_timing(Op::A).source_fast, TimingSource::confirmed_fact_sheet);
    EXPECT_EQ(instruction_timing(Op::A).source_bump, TimingSource::reconstructed);
}

TEST(CostModelAnchors, ShortFloatingAddSubtractIs3810) {
    EXPECT_EQ(fast.time_of(Op::AE), 3'810u);
    EXPECT_EQ(fast.time_of(Op::SE), 3'810u);
    EXPECT_EQ(instruction_timing(Op::AE).source_fast, TimingSource::confirmed_fact_sheet);
}

TEST(CostModelAnchors, LoadRegisterIs3000BumpAnd1000Fast) {
    EXPECT_EQ(bump.time_of(Op::LR), 3'000u);
    EXPECT_EQ(fast.time_of(Op::LR), 1'000u);
    EXPECT_EQ(instruction_timing(Op::LR).source_fast, TimingSource::secondary);
}

TEST(CostModelAnchors, LongFloatingAddIsSixPointSomethingMicroseconds) {
    EXPECT_EQ(fast.time_of(Op::AD) / 1'000, 6u);
    EXPECT_EQ(fast.time_of(Op::SD) / 1'000, 6u);
}

TEST(CostModelAnchors, OnlyTheAnchorsClaimAConfirmedSource) {
    for (const auto& row : instruction_table()) {
        const bool anchor =
            row.op == Op::A || row.op == Op::S || row.op == Op::AE || row.op == Op::SE;
        EXPECT_EQ(row.source_fast == TimingSource::confirmed_fact_sheet, anchor) << row.mnemonic;
        EXPECT_NE(row.source_bump, TimingSource::confirmed_fact_sheet) << row.mnemonic;
    }
}

TEST(CostModelAnchors, StorageCycleConstants) {
    EXPECT_EQ(m44_timing::storage_cycle_ns, 1'000u);
    EXPECT_EQ(m44_timing::high_speed_register_ns, 250u);
    // RX add = fetch + last read + one step: the calibration of the formula.
    EXPECT_EQ(m44_timing::instruction_fetch_ns + m44_timing::last_read_exposed_ns +
                  m44_timing::arithmetic_step_ns,
              1'750u);
}

// ---- Variable-precision long floating point

TEST(CostModelPrecision, FractionBits) {
    static_assert(fraction_bits(LongPrecision::bits32) == 32);
    static_assert(fraction_bits(LongPrecision::bits56) == 56);
    EXPECT_EQ(fraction_bits(LongPrecision::bits40), 40);
    EXPECT_EQ(fraction_bits(LongPrecision::bits48), 48);
}

TEST(CostModelPrecision, LongDivideIsFasterAt32BitsThanAt56) {
    for (auto option : all_options) {
        const Model44CostModel p32(option, LongPrecision::bits32);
        const Model44CostModel p56(option, LongPrecision::bits56);
        EXPECT_LT(p32.time_of(Op::DD), p56.time_of(Op::DD));
        EXPECT_LT(p32.time_of(Op::DDR), p56.time_of(Op::DDR));
        EXPECT_LT(p32.time_of(Op::MD), p56.time_of(Op::MD));
        EXPECT_LT(p32.time_of(Op::MDR), p56.time_of(Op::MDR));
    }
}

TEST(CostModelPrecision, MultiplyDivideDecreaseMonotonically) {
    for (Op op : {Op::MD, Op::MDR, Op::DD, Op::DDR})
        for (std::size_t i = 0; i + 1 < all_precisions.size(); ++i)
            EXPECT_LT(
                Model44CostModel(RegisterOption::high_speed, all_precisions[i]).time_of(op),
                Model44CostModel(RegisterOption::high_speed, all_precisions[i + 1]).time_of(op))
                << mnemonic(op);
}

TEST(CostModelPrecision, ScalesTheIterativePartByFractionBitsOver56) {
    const Model44CostModel p32(RegisterOption::high_speed, LongPrecision::bits32);
    const Model44CostModel p40(RegisterOption::high_speed, LongPrecision::bits40);
    EXPECT_EQ(fast.time_of(Op::DD), 31'500u);
    EXPECT_EQ(p32.time_of(Op::DD), 31'500u - 28'000u + 16'000u); // 28000 * 32/56
    EXPECT_EQ(p40.time_of(Op::MD), 17'500u - 14'000u + 10'000u); // 14000 * 40/56
    const Model44CostModel b48(RegisterOption::bump_storage, LongPrecision::bits48);
    EXPECT_EQ(b48.time_of(Op::DD), 32'500u - 28'000u + 24'000u); // 28000 * 48/56
}

TEST(CostModelPrecision, OtherInstructionsAreUnaffected) {
    const Model44CostModel p32(RegisterOption::high_speed, LongPrecision::bits32);
    for (const auto& row : instruction_table()) {
        if (row.precision_scaled_ns == 0) {
            EXPECT_EQ(p32.time_of(row.op), fast.time_of(row.op)) << row.mnemonic;
        }
    }
    EXPECT_EQ(p32.time_of(Op::AD), fast.time_of(Op::AD));
    EXPECT_EQ(p32.time_of(Op::LD), fast.time_of(Op::LD));
    EXPECT_EQ(p32.time_of(Op::DE), fast.time_of(Op::DE));
}

// ---- Counts and profiles

TEST(CostModelProfile, TimeOfCountIsMultiple) {
    EXPECT_EQ(fast.time_of(Op::ME, 40), 40 * fast.time_of(Op::ME));
    EXPECT_EQ(fast.time_of(Op::ME, 0), 0u);
}

TEST(CostModelProfile, CostOfAProfileEqualsTheSumOfItsItems) {
    const std::array<OpCount, 5> profile{
        {{Op::ME, 40}, {Op::LH, 120}, {Op::BCT, 12}, {Op::AE, 7}, {Op::ME, 3}}};
    for (auto option : all_options)
        for (auto precision : all_precisions) {
            const Model44CostModel model(option, precision);
            Ticks sum = 0;
            for (const auto& item : profile)
                sum += model.time_of(item.op) * item.count;
            EXPECT_EQ(model.cost_of(profile), sum);
        }
    EXPECT_EQ(fast.cost_of({}), 0u);
}

TEST(CpuAccountTest, ChargeAccumulatesCountsAndTime) {
    CpuAccount account(fast);
    EXPECT_EQ(account.charge(Op::ME, 40), 40 * fast.time_of(Op::ME));
    EXPECT_EQ(account.charge(Op::LH, 120), 120 * fast.time_of(Op::LH));
    EXPECT_EQ(account.charge(Op::ME), fast.time_of(Op::ME));
    EXPECT_EQ(account.count(Op::ME), 41u);
    EXPECT_EQ(account.count(Op::LH), 120u);
    EXPECT_EQ(account.count(Op::DD), 0u);
    EXPECT_EQ(account.instructions(), 161u);
    EXPECT_EQ(account.total_ns(), 41 * fast.time_of(Op::ME) + 120 * fast.time_of(Op::LH));
}

TEST(CpuAccountTest, ProfileChargeEqualsCostOf) {
    const std::array<OpCount, 3> profile{{{Op::LE, 10}, {Op::MER, 10}, {Op::BXLE, 10}}};
    CpuAccount account(bump);
    EXPECT_EQ(account.charge(profile), bump.cost_of(profile));
    EXPECT_EQ(account.total_ns(), bump.cost_of(profile));
    EXPECT_EQ(account.count(Op::MER), 10u);
}

TEST(CpuAccountTest, ResetClearsEverything) {
    CpuAccount account(fast);
    account.charge(Op::SIO, 2);
    account.reset();
    EXPECT_EQ(account.total_ns(), 0u);
    EXPECT_EQ(account.count(Op::SIO), 0u);
    EXPECT_EQ(account.instructions(), 0u);
}

TEST(CpuAccountTest, SetModelKeepsHistoryAndChangesLaterCharges) {
    CpuAccount account(fast);
    account.charge(Op::DD);
    account.set_model(Model44CostModel(RegisterOption::high_speed, LongPrecision::bits32));
    account.charge(Op::DD);
    EXPECT_EQ(account.count(Op::DD), 2u);
    EXPECT_EQ(account.total_ns(), 31'500u + 19'500u);
    EXPECT_EQ(account.model().long_precision(), LongPrecision::bits32);
}

// ---- Mnemonics

TEST(Mnemonics, RoundTripForEveryOp) {
    for (Op op : all_ops()) {
        const auto back = op_from_mnemonic(mnemonic(op));
        ASSERT_TRUE(back.has_value()) << mnemonic(op);
        EXPECT_EQ(*back, op) << mnemonic(op);
    }
}

TEST(Mnemonics, CaseInsensitiveAndBranchRows) {
    EXPECT_EQ(op_from_mnemonic("ae"), Op::AE);
    EXPECT_EQ(op_from_mnemonic("Bxle"), Op::BXLE);
    EXPECT_EQ(op_from_mnemonic("BC"), Op::BC_taken);
    EXPECT_EQ(op_from_mnemonic("BC-NT"), Op::BC_not_taken);
    EXPECT_EQ(op_from_mnemonic("BCR"), Op::BCR_taken);
    EXPECT_EQ(op_from_mnemonic("bcr-nt"), Op::BCR_not_taken);
    EXPECT_EQ(mnemonic(Op::OR), "OR");
    EXPECT_FALSE(op_from_mnemonic("").has_value());
    EXPECT_FALSE(op_from_mnemonic("LRX").has_value());
}

TEST(Mnemonics, BaseModel44LacksSsCharacterAndDecimalInstructions) {
    for (const char* name : {"MVC", "CLC", "NC", "OC", "XC", "MVN", "MVZ",  "TR",   "TRT", "AP",
                             "SP",  "ZAP", "CP", "MP", "DP", "MVO", "PACK", "UNPK", "ED",  "EDMK"})
        EXPECT_FALSE(op_from_mnemonic(name).has_value()) << name;
}

// ---- Overflow: throws std::overflow_error naming the op, never wraps

TEST(CostModelOverflow, TimeOfCountThrowsNamingTheOp) {
    const std::uint64_t huge = std::numeric_limits<std::uint64_t>::max() / 1'000;
    EXPECT_NO_THROW((void)fast.time_of(Op::LR, huge)); // 1000 ns each: just fits
    try {
        (void)fast.time_of(Op::DD, huge);
        FAIL() << "expected std::overflow_error";
    } catch (const std::overflow_error& e) {
        EXPECT_NE(std::string(e.what()).find("DD"), std::string::npos) << e.what();
    }
}

TEST(CostModelOverflow, CostOfThrowsOnTotalOverflow) {
    const std::uint64_t half = std::numeric_limits<std::uint64_t>::max() / 2'000 + 1;
    const std::array<OpCount, 2> profile{{{Op::LR, half}, {Op::BCR_not_taken, half}}};
    try {
        (void)fast.cost_of(profile);
        FAIL() << "expected std::overflow_error";
    } catch (const std::overflow_error& e) {
        EXPECT_NE(std::string(e.what()).find("BCR-NT"), std::string::npos) << e.what();
    }
}

TEST(CostModelOverflow, ChargeThrowsAndLeavesTheAccountUnchanged) {
    CpuAccount account(fast);
    const std::uint64_t most = std::numeric_limits<std::uint64_t>::max() / 1'000;
    account.charge(Op::LR, most);
    const Ticks before = account.total_ns();
    try {
        account.charge(Op::SVC, 1'000'000);
        FAIL() << "expected std::overflow_error";
    } catch (const std::overflow_error& e) {
        EXPECT_NE(std::string(e.what()).find("SVC"), std::string::npos) << e.what();
    }
    EXPECT_EQ(account.total_ns(), before);
    EXPECT_EQ(account.count(Op::SVC), 0u);
    EXPECT_EQ(account.count(Op::LR), most);
    EXPECT_EQ(account.instructions(), most);
}

TEST(CostModelOverflow, ProfileChargeIsAllOrNothing) {
    CpuAccount account(fast);
    account.charge(Op::A, 3);
    const std::uint64_t huge = std::numeric_limits<std::uint64_t>::max() / 1'000;
    const std::array<OpCount, 3> profile{{{Op::AE, 5}, {Op::LR, huge}, {Op::ME, 1}}};
    EXPECT_THROW(account.charge(profile), std::overflow_error);
    EXPECT_EQ(account.total_ns(), 3 * 1'750u);
    EXPECT_EQ(account.count(Op::AE), 0u);
    EXPECT_EQ(account.count(Op::LR), 0u);
    EXPECT_EQ(account.count(Op::A), 3u);
    EXPECT_EQ(account.instructions(), 3u);
}

} // namespace
} // namespace emu
