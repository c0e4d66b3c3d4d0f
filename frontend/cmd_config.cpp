// `m44 config`: the installation's configuration chart, its core map, and validate().
#include "frontend/commands.h"

#include <iostream>
#include <sstream>

namespace front::cli {

int config_command(Args args) {
    const Options options(args, {"--storage"}, {});
    if (!options.usable("config")) {
        return exit_usage;
    }
    const auto config = installation_config(options, "config");
    if (!config) {
        return exit_usage;
    }
    std::ostringstream paper;
    std::ostringstream typewriter;
    emu::Installation installation(*config, emu::HostBindings{.printer_paper = &paper,
                                                              .console_paper = &typewriter,
                                                              .console_keyboard = nullptr});
    std::cout << installation.describe();
    const auto problems = installation.validate();
    if (problems.empty()) {
        std::cout << "validate: the wiring is good\n";
        return exit_ok;
    }
    for (const auto& problem : problems) {
        std::cout << "validate: " << problem << "\n";
    }
    return exit_failure;
}

} // namespace front::cli
