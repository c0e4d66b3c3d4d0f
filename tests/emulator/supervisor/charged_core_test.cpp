// Charged core access (emulator/supervisor/charged_core.h; docs/cost-model.md, "Charged core
// access"): each load, store, compare and move charges exactly the 360/44 instructions it stands
// for, on the installation's model (high-speed registers: L, LH, IC 1750 ns; ST, STH, STC 2000;
// C, CH, CLI, TM 1750; BC 1250 taken, 1000 not; BXLE 2000; LA 1250), and the clock runs on by it.
#include "emulator/storage/program_check.h"
#include "emulator/supervisor/charged_core.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>
#include <vector>

namespace emu {
namespace {

constexpr std::uint32_t at = 0x10000;

struct Charged {
    test::TestInstallation t;
    Supervisor& s = t.machine->supervisor();
    ChargedCore core{s};
    // The ns one call charged, and the clock moved by the same.
    template <typename F> Ticks ns_of(F&& call) {
        const Ticks cpu = s.cpu().total_ns();
        const Ticks now = s.now();
        call();
        EXPECT_EQ(s.now() - now, s.cpu().total_ns() - cpu);
        return s.cpu().total_ns() - cpu;
    }
};

TEST(ChargedCore, LoadsAndStoresChargeTheirInstruction) {
    Charged c;
    c.t.machine->storage().store_u32(at, 0x12345678);
    std::uint32_t word = 0;
    EXPECT_EQ(c.ns_of([&] { word = c.core.load_u32(at); }), 1'750); // L
    EXPECT_EQ(word, 0x12345678u);
    std::uint16_t half = 0;
    EXPECT_EQ(c.ns_of([&] { half = c.core.load_u16(at + 2); }), 1'750); // LH
    EXPECT_EQ(half, 0x5678u);
    std::uint8_t byte = 0;
    EXPECT_EQ(c.ns_of([&] { byte = c.core.load_u8(at + 1); }), 1'750); // IC
    EXPECT_EQ(byte, 0x34u);
    EXPECT_EQ(c.ns_of([&] { c.core.store_u32(at + 4, 7); }), 2'000); // ST
    EXPECT_EQ(c.ns_of([&] { c.core.store_u16(at + 8, 8); }), 2'000); // STH
    EXPECT_EQ(c.ns_of([&] { c.core.store_u8(at + 11, 9); }), 2'000); // STC
    EXPECT_EQ(c.t.machine->storage().load_u32(at + 4), 7u);
    EXPECT_EQ(c.t.machine->storage().load_u16(at + 8), 8u);
    EXPECT_EQ(c.t.machine->storage().load_u8(at + 11), 9u);
    EXPECT_EQ(c.s.cpu().count(Op::L), 1u);
    EXPECT_EQ(c.s.cpu().count(Op::STC), 1u);
}

TEST(ChargedCore, ComparesChargeTheCompareAndItsBranch) {
    Charged c;
    c.t.machine->storage().store_u32(at, 0xC1C2C3C4);
    bool equal = false;
    EXPECT_EQ(c.ns_of([&] { equal = c.core.equal_u32(at, 0xC1C2C3C4); }), 1'750 + 1'000);
    EXPECT_TRUE(equal);
    EXPECT_EQ(c.ns_of([&] { equal = c.core.equal_u32(at, 0); }), 1'750 + 1'250);
    EXPECT_FALSE(equal);
    EXPECT_EQ(c.ns_of([&] { equal = c.core.equal_u16(at, 0xC1C2); }), 1'750 + 1'000); // CH
    EXPECT_TRUE(equal);
    EXPECT_EQ(c.ns_of([&] { equal = c.core.equal_u8(at + 3, 0xC5); }), 1'750 + 1'250); // CLI
    EXPECT_FALSE(equal);
    EXPECT_EQ(c.ns_of([&] { equal = c.core.any_bits(at, 0x01); }), 1'750 + 1'250); // TM
    EXPECT_TRUE(equal);
    EXPECT_EQ(c.ns_of([&] { equal = c.core.any_bits(at, 0x3E); }), 1'750 + 1'000);
    EXPECT_FALSE(equal);
    EXPECT_EQ(c.ns_of([&] { c.core.loop_pass(3); }), 3 * 2'000); // BXLE
}

TEST(ChargedCore, AWordMoveIsLStBxleAWordWithoutMvc) {
    Charged c;
    std::vector<std::uint8_t> bytes(3'520);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        bytes[i] = static_cast<std::uint8_t>(i * 7);
    }
    c.t.machine->storage().store_bytes(at, bytes);
    // 4 LA, then 880 x (L 1750 + ST 2000 + BXLE 2000).
    EXPECT_EQ(c.ns_of([&] { c.core.move(at + 0x2000, at, 3'520); }), 5'000 + 880 * 5'750);
    EXPECT_EQ(c.core.move_ns(3'520, true), 5'065'000);
    const auto moved = c.t.machine->storage().view(at + 0x2000, 3'520);
    EXPECT_TRUE(std::equal(moved.begin(), moved.end(), bytes.begin()));
    EXPECT_EQ(c.s.cpu().count(Op::L), 880u);
    EXPECT_EQ(c.s.cpu().count(Op::BXLE), 880u);
    // 10 bytes from a word boundary: two words in the loop, two bytes IC and STC in line.
    EXPECT_EQ(c.ns_of([&] { c.core.move(at + 0x3000, at, 10); }),
              5'000 + 2 * 5'750 + 2 * (1'750 + 2'000));
    // Off a word boundary: IC, STC, BXLE a byte.
    EXPECT_EQ(c.ns_of([&] { c.core.move(at + 0x3001, at, 10); }), 5'000 + 10 * 5'750);
    EXPECT_EQ(c.t.machine->storage().load_u8(at + 0x3001 + 9), bytes[9]);
    EXPECT_EQ(c.ns_of([&] { c.core.move(at, at, 0); }), 0);
}

TEST(ChargedCore, FieldsOfTheProgramMoveByTheSameLoop) {
    Charged c;
    const std::vector<std::uint8_t> field{1, 2, 3, 4, 5, 6, 7, 8};
    EXPECT_EQ(c.ns_of([&] { c.core.store_bytes(at, field); }), 5'000 + 2 * 5'750);
    std::vector<std::uint8_t> back(8);
    EXPECT_EQ(c.ns_of([&] { c.core.load_bytes(at, back); }), 5'000 + 2 * 5'750);
    EXPECT_EQ(back, field);
    // A clear: 2 LA, 1 STC up to the boundary, 2 x (ST + BXLE), 3 STC after.
    EXPECT_EQ(c.ns_of([&] { c.core.fill(at + 3, 12, 0); }), 2'500 + 2 * 4'000 + 4 * 2'000);
    EXPECT_EQ(c.t.machine->storage().load_u8(at + 2), 3u);
    EXPECT_EQ(c.t.machine->storage().load_u8(at + 3), 0u);
}

TEST(ChargedCore, ARefusedAccessChargesNothing) {
    Charged c;
    const Ticks before = c.s.cpu().total_ns();
    EXPECT_THROW(c.core.load_u32(at + 2), ProgramCheck); // a fullword off its boundary
    EXPECT_THROW(c.core.move(at, c.t.machine->storage().size() - 4, 8), ProgramCheck);
    EXPECT_EQ(c.s.cpu().total_ns(), before);
}

} // namespace
} // namespace emu
