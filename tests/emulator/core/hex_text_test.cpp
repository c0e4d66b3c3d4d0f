// Hexadecimal text (emulator/core/hex_text.h): widths, the X'..' constant, bytes in a row.
#include "emulator/core/hex_text.h"

#include <array>
#include <cstdint>
#include <gtest/gtest.h>

namespace {

TEST(HexText, ZeroFilledToTheWidthAndWiderWhenTheValueNeedsIt) {
    EXPECT_EQ(emu::hex(0x0C, 3), "00C");
    EXPECT_EQ(emu::hex(0, 2), "00");
    EXPECT_EQ(emu::hex(0, 0), "0");
    EXPECT_EQ(emu::hex(0xABCDE, 5), "ABCDE");
    EXPECT_EQ(emu::hex(0x123456, 4), "123456");
    EXPECT_EQ(emu::hex(0xFFFFFFFFFFFFFFFF, 2), "FFFFFFFFFFFFFFFF");
}

TEST(HexText, Constant) {
    EXPECT_EQ(emu::hex_constant(0x14, 2), "X'14'");
    EXPECT_EQ(emu::hex_constant(0x1F0, 8), "X'000001F0'");
}

TEST(HexText, Bytes) {
    const std::array<std::uint8_t, 3> bytes{0xC1, 0x0A, 0x00};
    EXPECT_EQ(emu::hex(bytes), "C10A00");
    EXPECT_EQ(emu::hex(bytes, " "), "C1 0A 00");
    EXPECT_EQ(emu::hex(std::span<const std::uint8_t>{}), "");
}

} // namespace
