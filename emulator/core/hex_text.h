// Hexadecimal text as IBM's manuals print it: upper-case digits, zero-filled to a width
// ("0C3"), a constant in assembler notation (X'0C', GC28-6514 "Self-defining terms"), and
// bytes one after the other ("C1C2C3"). Header only, so that every layer can use it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace emu {

// `value` in at least `digits` hex digits, zero-filled (more when the value needs them, as
// printf's %0*X).
inline std::string hex(std::uint64_t value, unsigned digits) {
    constexpr std::string_view digit = "0123456789ABCDEF";
    std::string text;
    do {
        text.insert(text.begin(), digit[value & 0xF]);
        value >>= 4;
    } while (value != 0);
    if (text.size() < digits) {
        text.insert(0, digits - text.size(), '0');
    }
    return text;
}

// X'0C': the value as a hexadecimal constant.
inline std::string hex_constant(std::uint64_t value, unsigned digits) {
    return "X'" + hex(value, digits) + "'";
}

// Each byte as two digits, `between` between them ("C1C2C3", or "C1 C2 C3" with " ").
inline std::string hex(std::span<const std::uint8_t> bytes, std::string_view between = {}) {
    std::string text;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        if (i > 0) {
            text += between;
        }
        text += hex(bytes[i], 2);
    }
    return text;
}

} // namespace emu
