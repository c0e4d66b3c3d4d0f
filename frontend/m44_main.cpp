// m44: the command line of the Model 44 installation. `m44 --help` lists the subcommands; the
// README's usage block is that list (tests/cli_help.cmake compares them).
#include "frontend/cmd_display.h"
#include "frontend/cmd_lib.h"
#include "frontend/cmd_pack.h"
#include "frontend/cmd_plot.h"
#include "frontend/cmd_study.h"
#include "frontend/cmd_tape.h"
#include "frontend/commands.h"

#include <iostream>
#include <span>
#include <string>
#include <vector>

namespace {

using front::cli::Command;

// The subcommands, in the order `m44 --help` lists them.
constexpr const Command& (*subcommands[])() = {
    front::cli::run_command_line,  front::cli::play_command_line,    front::cli::scene_command_line,
    front::cli::list_command_line, front::cli::config_command_line,  front::cli::study_command_line,
    front::cli::lib_command_line,  front::cli::pack_command_line,    front::cli::tape_command_line,
    front::cli::plot_command_line, front::cli::display_command_line, front::cli::deck_command_line,
};

void print_help() {
    std::cout << "m44: an IBM System/360 Model 44 installation of about 1972\n\n";
    for (const auto subcommand : subcommands) {
        std::cout << front::cli::listing_text(subcommand());
    }
    std::cout
        << "m44 --help | m44 SUBCOMMAND [VERB] --help | m44 --version\n"
           "      this list; one subcommand's usage and what it does (-h is the same); the "
           "version\n\n"
           "SIZE is 32K, 64K, 128K or 256K (default 256K).\n\n"
           "exit codes:\n"
           "  0  done\n"
           "  1  understood but not done: an input file, deck, pack or tape refused or missing, a\n"
           "     configuration the installation cannot have (--storage 100K), a job or check that\n"
           "     failed\n"
           "  2  a usage error: an unknown subcommand or option, a missing or extra argument, an\n"
           "     option given twice or without its value, a value the option does not take; the\n"
           "     message and the usage go to stderr\n";
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_help();
        return front::cli::exit_ok;
    }
    if (args[0] == "--version") {
        std::cout << "m44 0.1.0\n";
        return front::cli::exit_ok;
    }
    for (const auto subcommand : subcommands) {
        const Command& command = subcommand();
        if (args[0] == command.name) {
            return front::cli::dispatch(command, front::cli::Args(args).subspan(1));
        }
    }
    std::cerr << "m44: unknown subcommand '" << args[0] << "'\n"
              << "usage: m44 SUBCOMMAND [ARGUMENTS]; m44 --help lists the subcommands\n";
    return front::cli::exit_usage;
}
