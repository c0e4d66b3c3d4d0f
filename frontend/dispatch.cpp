// The one path of every m44 command line (commands.h): --help and -h, usage errors (exit 2) and
// failures (exit 1), and the usage texts `m44 --help` and `m44 SUB --help` print.
#include "frontend/commands.h"

#include <algorithm>
#include <exception>
#include <iostream>

namespace front::cli {

namespace {

bool asks_for_help(const std::string& arg) {
    return arg == "--help" || arg == "-h";
}

// The lines of a command's synopsis; of all its verbs' when it has them.
void synopsis_lines(const Command& command, std::vector<std::string_view>& lines) {
    if (!command.verbs.empty()) {
        for (const Command& verb : command.verbs) {
            synopsis_lines(verb, lines);
        }
        return;
    }
    std::string_view rest = command.synopsis;
    while (!rest.empty()) {
        const std::size_t end = std::min(rest.find('\n'), rest.size());
        lines.push_back(rest.substr(0, end));
        rest.remove_prefix(std::min(end + 1, rest.size()));
    }
}

// The text, each line after `indent`.
std::string indented(std::string_view text, std::string_view indent) {
    std::string out;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        out.append(indent).append(text.substr(0, end)).append("\n");
        text.remove_prefix(std::min(end + 1, text.size()));
    }
    return out;
}

// "pack ls" -> "ls": the word a verb is typed as.
std::string_view verb_word(const Command& verb) {
    return verb.name.substr(verb.name.rfind(' ') + 1);
}

// "init, ls, put, get or check".
std::string verb_words(const Command& command) {
    std::string out;
    for (std::size_t i = 0; i < command.verbs.size(); ++i) {
        out += (i == 0 ? "" : i + 1 == command.verbs.size() ? " or " : ", ");
        out += verb_word(command.verbs[i]);
    }
    return out;
}

void print_help(const Command& command) {
    std::cout << usage_text(command) << "\n" << command.summary << "\n";
    if (!command.notes.empty()) {
        std::cout << "\n" << command.notes << "\n";
    }
}

// The message and the usage of the whole subcommand (`top`, all its verbs), on stderr.
int usage_error(const Command& top, std::string_view name, std::string_view problem) {
    std::cerr << "m44 " << name << ": " << problem << "\n" << usage_text(top);
    return exit_usage;
}

int dispatch_within(const Command& top, const Command& command, Args args) {
    if (!command.verbs.empty()) {
        if (args.empty()) {
            return usage_error(top, command.name, "give " + verb_words(command));
        }
        if (asks_for_help(args[0])) {
            print_help(command);
            return exit_ok;
        }
        for (const Command& verb : command.verbs) {
            if (args[0] == verb_word(verb)) {
                return dispatch_within(top, verb, args.subspan(1));
            }
        }
        return usage_error(top, command.name,
                           "unknown subcommand '" + args[0] + "': give " + verb_words(command));
    }
    if (std::any_of(args.begin(), args.end(), asks_for_help)) {
        print_help(command);
        return exit_ok;
    }
    try {
        return command.run(args);
    } catch (const UsageError& error) {
        return usage_error(top, command.name, error.what());
    } catch (const std::exception& error) {
        std::cerr << "m44 " << command.name << ": " << error.what() << "\n";
        return exit_failure;
    }
}

} // namespace

int dispatch(const Command& command, Args args) {
    return dispatch_within(command, command, args);
}

std::string usage_text(const Command& command) {
    std::vector<std::string_view> lines;
    synopsis_lines(command, lines);
    std::string out;
    for (const std::string_view line : lines) {
        const bool continued = line.starts_with(' ');
        out += out.empty() ? "usage: " : "       ";
        out.append(continued ? "    " : "m44 ").append(line).append("\n");
    }
    return out;
}

std::string listing_text(const Command& command) {
    std::vector<std::string_view> lines;
    synopsis_lines(command, lines);
    std::string out;
    for (const std::string_view line : lines) {
        out.append(line.starts_with(' ') ? "    " : "m44 ").append(line).append("\n");
    }
    return out + indented(command.summary, "      ");
}

} // namespace front::cli
