// EBCDIC code page 037 <-> Latin-1 and UTF-8 conversion.
// Tables: Unicode Consortium MAPPINGS/VENDORS/MICSFT/EBCDIC/CP037.TXT. UTF-8 validation follows
// the Unicode Standard, chapter 3, table 3-7 (well-formed UTF-8 byte sequences).
#include "emulator/text/ebcdic.h"

#include "emulator/core/hex_text.h"

#include <span>

namespace emu {
namespace {

constexpr bool tables_are_inverse() {
    for (std::size_t i = 0; i < 256; ++i) {
        if (latin1_to_cp037_table[cp037_to_latin1_table[i]] != i ||
            cp037_to_latin1_table[latin1_to_cp037_table[i]] != i) {
            return false;
        }
    }
    return true;
}
static_assert(tables_are_inverse(), "CP037 tables must be a bijection");

struct Decoded {
    char32_t code_point = 0;
    std::size_t length = 0; // bytes consumed when valid, ill-formed prefix length otherwise
    bool valid = false;
};

constexpr bool in_range(std::uint8_t byte, std::uint8_t low, std::uint8_t high) {
    return byte >= low && byte <= high;
}

// Decodes one UTF-8 character at the start of text (which is not empty).
Decoded decode_utf8(std::string_view text) {
    const auto lead = static_cast<std::uint8_t>(text[0]);
    if (lead < 0x80) {
        return {lead, 1, true};
    }
    std::size_t length = 0;
    char32_t code_point = 0;
    // Bounds of the second byte exclude overlong forms, surrogates and values past U+10FFFF.
    std::uint8_t second_low = 0x80;
    std::uint8_t second_high = 0xBF;
    if (in_range(lead, 0xC2, 0xDF)) {
        length = 2;
        code_point = lead & 0x1FU;
    } else if (in_range(lead, 0xE0, 0xEF)) {
        length = 3;
        code_point = lead & 0x0FU;
        second_low = lead == 0xE0 ? 0xA0 : 0x80;
        second_high = lead == 0xED ? 0x9F : 0xBF;
    } else if (in_range(lead, 0xF0, 0xF4)) {
        length = 4;
        code_point = lead & 0x07U;
        second_low = lead == 0xF0 ? 0x90 : 0x80;
        second_high = lead == 0xF4 ? 0x8F : 0xBF;
    } else {
        return {0, 1, false}; // stray continuation byte, C0/C1 or F5..FF
    }
    for (std::size_t i = 1; i < length; ++i) {
        if (i >= text.size()) {
            return {0, i, false}; // truncated at end of input
        }
        const auto byte = static_cast<std::uint8_t>(text[i]);
        const bool ok =
            i == 1 ? in_range(byte, second_low, second_high) : in_range(byte, 0x80, 0xBF);
        if (!ok) {
            return {0, i, false};
        }
        code_point = (code_point << 6) | (byte & 0x3FU);
    }
    return {code_point, length, true};
}

void append_utf8(std::string& out, char32_t code_point) {
    // Only Latin-1 code points reach here, so one or two bytes suffice.
    if (code_point < 0x80) {
        out.push_back(static_cast<char>(code_point));
    } else {
        out.push_back(static_cast<char>(0xC0U | (code_point >> 6)));
        out.push_back(static_cast<char>(0x80U | (code_point & 0x3FU)));
    }
}

std::string hex_bytes(std::string_view bytes) {
    return hex(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), " ");
}

} // namespace

std::vector<std::uint8_t> latin1_to_ebcdic(std::string_view latin1) {
    std::vector<std::uint8_t> out;
    out.reserve(latin1.size());
    for (char c : latin1) {
        out.push_back(ascii_to_ebcdic(c));
    }
    return out;
}

std::string ebcdic_to_latin1(std::span<const std::uint8_t> ebcdic) {
    std::string out;
    out.reserve(ebcdic.size());
    for (std::uint8_t byte : ebcdic) {
        out.push_back(ebcdic_to_ascii(byte));
    }
    return out;
}

EbcdicConversion to_ebcdic_strict(std::string_view utf8) {
    EbcdicConversion result;
    result.bytes.reserve(utf8.size());
    std::size_t offset = 0;
    std::size_t index = 0;
    while (offset < utf8.size()) {
        const Decoded decoded = decode_utf8(utf8.substr(offset));
        if (!decoded.valid || decoded.code_point > 0xFF) {
            result.error =
                decoded.valid ? EbcdicError::unmappable_character : EbcdicError::malformed_utf8;
            result.bad_offset = offset;
            result.bad_index = index;
            result.bad_char = std::string(utf8.substr(offset, decoded.length));
            result.bad_code_point = decoded.valid ? decoded.code_point : 0;
            return result;
        }
        result.bytes.push_back(ebcdic_from_latin1(static_cast<std::uint8_t>(decoded.code_point)));
        offset += decoded.length;
        ++index;
    }
    return result;
}

std::string describe_ebcdic_error(const EbcdicConversion& conversion) {
    switch (conversion.error) {
    case EbcdicError::none:
        break;
    case EbcdicError::unmappable_character: {
        return "character '" + conversion.bad_char + "' (U+" + hex(conversion.bad_code_point, 4) +
               ") has no EBCDIC code";
    }
    case EbcdicError::malformed_utf8:
        // Hex rather than the raw bytes keeps the message itself valid UTF-8.
        return "malformed UTF-8 (" +
               std::string(conversion.bad_char.size() == 1 ? "byte" : "bytes") + " X'" +
               hex_bytes(conversion.bad_char) + "')";
    }
    return {};
}

std::string from_ebcdic_to_utf8(std::span<const std::uint8_t> ebcdic) {
    std::string out;
    out.reserve(ebcdic.size());
    for (std::uint8_t byte : ebcdic) {
        append_utf8(out, latin1_from_ebcdic(byte));
    }
    return out;
}

} // namespace emu
