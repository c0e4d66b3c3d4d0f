// `m44 deck`: check a card deck, or punch it into card images (80-byte EBCDIC records, the
// bytes the 2540 sends the channel). The tapes/ build uses `deck punch`.
#include "devices/reader_2540/card_reader_2540.h"
#include "emulator/core/host_file.h"
#include "frontend/commands.h"

#include <iostream>

namespace front::cli {

namespace {

int check(Args args) {
    const Options options(args, {}, {});
    const std::string& file = options.words(1, "FILE")[0];
    const auto cards = dev::parse_deck(emu::read_host_file(file, "card deck"), file);
    std::cout << file << ": " << cards.size() << " cards, all within 80 columns and EBCDIC\n";
    return exit_ok;
}

int punch(Args args) {
    const Options options(args, {}, {});
    const std::string& file = options.words(2, "FILE and OUT")[0];
    const std::string& out_path = options.words()[1];
    const auto cards = dev::parse_deck(emu::read_host_file(file, "card deck"), file);
    // The card images replace OUT only once they are all written.
    emu::ReplacingFile out(out_path, "card images");
    for (const auto& card : cards) {
        out.stream().write(reinterpret_cast<const char*>(card.data()),
                           static_cast<std::streamsize>(card.size()));
    }
    out.commit();
    std::cout << out_path << ": " << cards.size() << " card images\n";
    return exit_ok;
}

constexpr Command verbs[] = {
    {.name = "deck check",
     .synopsis = "deck check FILE",
     .summary = "check a card deck: is every card within 80 columns and EBCDIC?",
     .run = check},
    {.name = "deck punch",
     .synopsis = "deck punch FILE OUT",
     .summary = "punch a card deck into OUT as 80-byte EBCDIC card images, as the 2540 reads\n"
                "them (OUT is replaced only when every card is good)",
     .run = punch},
};

constexpr Command command_line{
    .name = "deck",
    .summary = "check a card deck (80 columns, EBCDIC characters), or punch it into 80-byte\n"
               "EBCDIC card images",
    .verbs = verbs,
};

} // namespace

const Command& deck_command_line() {
    return command_line;
}

int deck_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
