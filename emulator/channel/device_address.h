// A System/360 device address: a channel number in the high byte and a unit address in the low
// byte (Principles of Operation A22-6821, "I/O Device Addressing"), written as three hex digits,
// X'00C' for the reader on channel 0, unit X'0C'.
#pragma once

#include "emulator/core/hex_text.h"

#include <compare>
#include <cstdint>
#include <string>

namespace emu {

struct DeviceAddress {
    std::uint16_t value = 0;

    constexpr std::uint8_t channel() const { return static_cast<std::uint8_t>(value >> 8); }
    constexpr std::uint8_t unit() const { return static_cast<std::uint8_t>(value); }
    constexpr auto operator<=>(const DeviceAddress&) const = default;

    std::string text() const { return hex(value, 3); }
};

} // namespace emu
