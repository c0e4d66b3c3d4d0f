// The shipped demonstration deck tapes/decks/manwoman.deck (MAN, WOMAN, RUNA, RUN) as the tests
// read it: punched into 80-byte EBCDIC card images as the 2540 reads them (docs/batch-input.md),
// translated back into cards and parsed. One copy for every test that loads it.
#pragma once

#include "animsys/batch/deck.h"
#include "devices/reader_2540/card_reader_2540.h"
#include "emulator/core/host_file.h"

#include <cstddef>
#include <filesystem>
#include <vector>

namespace anim::test {

// The source tree: tests/CMakeLists.txt gives it to every test binary as M44_SOURCE_DIR (a
// path from the compiler's view of this file would depend on how the build names it).
inline std::filesystem::path source_root() {
    return std::filesystem::path(M44_SOURCE_DIR);
}

inline std::filesystem::path shipped_deck_path() {
    return source_root() / "tapes" / "decks" / "manwoman.deck";
}

// The card images the 2540 would read from the hopper.
inline std::vector<dev::CardImage> shipped_deck_images() {
    return dev::parse_deck(emu::read_host_file(shipped_deck_path(), "deck"), "manwoman.deck");
}

inline batch::Deck shipped_deck() {
    const std::vector<dev::CardImage> images = shipped_deck_images();
    std::vector<batch::Card> cards;
    for (std::size_t k = 0; k < images.size(); ++k) {
        cards.push_back(batch::card_from_image(static_cast<int>(k + 1), images[k]));
    }
    return batch::parse_deck(cards);
}

} // namespace anim::test
