// `m44 config`: the installation's configuration chart, its core map, and validate().
#include "frontend/commands.h"

#include <iostream>
#include <sstream>

namespace emu::cli {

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
    Installation installation(*config, HostBindings{.printer_paper = &paper,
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

} // namespace emu::cli
