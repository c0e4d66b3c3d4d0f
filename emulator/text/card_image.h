// One 80-column punched card as the 2540 reads it in EBCDIC mode: 80 bytes, one a column
// (IBM 2540 Component Description A21-9033; docs/devices-unit-record.md). The reader, the
// batch input of the animation system and the tools that make decks share this one type.
#pragma once

#include <array>
#include <cstdint>

namespace emu {

inline constexpr std::size_t card_columns = 80;
using CardImage = std::array<std::uint8_t, card_columns>;

} // namespace emu
