// `m44 list`: the installation's first demonstration: list a card deck on the 1403 and report
// the emulated times (the LIST program, emulator/jobs/list_job.h).
#include "emulator/core/host_file.h"
#include "emulator/jobs/list_job.h"
#include "frontend/commands.h"
#include "tapes/embedded_decks.h"

#include <iostream>
#include <memory>
#include <sstream>

namespace front::cli {

namespace {

int list_deck(Args args) {
    const Options options(args, {"--deck", "--listing", "--storage", "--console-script"}, {});
    options.words(0, "");
    const emu::InstallationConfig config = installation_config(options);
    // The deck is checked whole before anything runs or any file is touched.
    std::string deck_name = "DEMO";
    std::vector<dev::CardImage> deck;
    if (const auto path = options.value("--deck")) {
        deck_name = *path;
        deck = dev::parse_deck(emu::read_host_file(*path, "card deck"), *path);
    } else {
        deck = dev::parse_deck(emu::embedded_demo_deck(), deck_name);
    }

    // The listing replaces its file only when the job has ended well.
    std::ostringstream paper;
    std::unique_ptr<emu::ReplacingFile> listing;
    if (const auto path = options.value("--listing")) {
        listing = std::make_unique<emu::ReplacingFile>(*path, "listing");
    }
    emu::HostBindings host{.printer_paper =
                               listing ? &listing->stream() : static_cast<std::ostream*>(&paper),
                           .console_paper = &std::cout,
                           .console_keyboard = nullptr};
    emu::Installation installation(config, host);
    // The operator's replies: a script file (checked line by line), or "-" for the terminal.
    if (const auto script = options.value("--console-script")) {
        if (*script == "-") {
            installation.console().set_keyboard(&std::cin);
        } else {
            installation.console().load_script(*script);
        }
    }
    std::cout << installation.describe() << "\n1052 console:\n";
    const emu::ListJobReport report = run_list_job(installation, deck, deck_name);
    installation.printer().flush();
    if (listing) {
        listing->commit();
        std::cout << "\n1403 printer output written to " << *options.value("--listing") << "\n";
    } else {
        std::cout << "\n1403 printer output:\n" << paper.str();
    }
    std::cout << "\n"
              << report.text() << "\noverlay segments:\n"
              << installation.overlays().report() << "\ncore map:\n"
              << installation.supervisor().core_map().text();
    return exit_ok;
}

constexpr Command command_line{
    .name = "list",
    .synopsis = "list [--deck FILE] [--listing FILE] [--storage SIZE] [--console-script FILE|-]",
    .summary = "the first demonstration: list a card deck (the embedded demo deck by default) on\n"
               "the 1403, with the emulated times",
    .run = list_deck,
    .notes = "--listing writes the 1403's paper to FILE (replaced only when the job ends well);\n"
             "--console-script answers the operator's 1052 from FILE, or - for the terminal.\n"
             "SIZE is 32K, 64K, 128K or 256K (default 256K).",
};

} // namespace

const Command& list_command_line() {
    return command_line;
}

int list_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
