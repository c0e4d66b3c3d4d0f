// `m44 config`: the installation's configuration chart, its core map, and validate().
#include "frontend/commands.h"

#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

int config_chart(Args args) {
    const Options options(args, {"--storage", "--overlay"}, {});
    options.words(0, "");
    const emu::InstallationConfig config = installation_config(options);
    std::ostringstream paper;
    std::ostringstream typewriter;
    emu::Installation installation(config, emu::HostBindings{.printer_paper = &paper,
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

constexpr Command command_line{
    .name = "config",
    .synopsis = "config [--storage SIZE] [--overlay SIZE]",
    .summary = "print the installation's configuration chart and core map, and validate it",
    .run = config_chart,
    .notes = "SIZE is 32K, 64K, 128K or 256K (default 256K). It exits 1 when validate() finds\n"
             "a problem in the wiring.",
};

} // namespace

const Command& config_command_line() {
    return command_line;
}

int config_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
