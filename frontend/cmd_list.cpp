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

int list_command(Args args) {
    const Options options(args, {"--deck", "--listing", "--storage", "--console-script"}, {});
    if (!options.usable("list")) {
        return exit_usage;
    }
    const auto config = installation_config(options, "list");
    if (!config) {
        return exit_usage;
    }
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
    emu::Installation installation(*config, host);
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

} // namespace front::cli
