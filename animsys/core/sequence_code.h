// The codes of the sequence table: thesis chapter 3 section C (l. 2870-3338, the sequence
// types) and docs/layouts.md section 5 ("Codes"). Its own header so that the deck's plain data
// (animsys/batch/deck.h) names the same codes as the table and the interpreter.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace anim {

// CODE, byte 6 of the primary row (layouts.md section 5, "Codes").
enum class SequenceCode : std::uint8_t {
    SA = 0x01,
    SL = 0x02,
    SM = 0x03,
    SPSS = 0x04,
    SPST = 0x05,
    SPSB = 0x06,
    SSS = 0x07,
    CSN = 0x08,
    CSC = 0x09,
    CSV = 0x0A,
    SSDP = 0x0B,
    SSAP = 0x0C,
    SSRP = 0x0D,
    SSRS = 0x0E,
    SSAS = 0x0F,
};

// "SA" ... "SSAS"; the thesis's own mnemonics (l. 2870-3338).
std::string_view sequence_mnemonic(SequenceCode code);
// The code of a mnemonic; nullopt for anything else (case as written: upper case).
std::optional<SequenceCode> sequence_code_of(std::string_view mnemonic);

} // namespace anim
