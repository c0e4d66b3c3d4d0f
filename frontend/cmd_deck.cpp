// `m44 deck`: check a card deck, or punch it into card images (80-byte EBCDIC records, the
// bytes the 2540 sends the channel). The tapes/ build uses `deck punch`.
#include "devices/reader_2540/card_reader_2540.h"
#include "emulator/core/host_file.h"
#include "frontend/commands.h"

#include <iostream>

namespace front::cli {

int deck_command(Args args) {
    if (args.empty() || (args[0] != "check" && args[0] != "punch") ||
        (args[0] == "check" && args.size() != 2) || (args[0] == "punch" && args.size() != 3)) {
        std::cerr << "m44 deck: usage: m44 deck check FILE | m44 deck punch FILE OUT\n";
        return exit_usage;
    }
    const auto cards = dev::parse_deck(emu::read_host_file(args[1], "card deck"), args[1]);
    if (args[0] == "check") {
        std::cout << args[1] << ": " << cards.size()
                  << " cards, all within 80 columns and EBCDIC\n";
        return exit_ok;
    }
    // The card images replace OUT only once they are all written.
    emu::ReplacingFile out(args[2], "card images");
    for (const auto& card : cards) {
        out.stream().write(reinterpret_cast<const char*>(card.data()),
                           static_cast<std::streamsize>(card.size()));
    }
    out.commit();
    std::cout << args[2] << ": " << cards.size() << " card images\n";
    return exit_ok;
}

} // namespace front::cli
