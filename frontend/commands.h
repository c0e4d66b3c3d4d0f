// The m44 command line: one program, with subcommands. Each subcommand (and each verb of one,
// such as `pack ls`) is a Command: its usage, what it does, and a function taking its own
// arguments and returning the process exit code. dispatch() is the one path every command line
// takes: --help, usage errors and failures are answered there, with the exit codes below.
// m44_main.cpp lists the subcommands in one table.
#pragma once

#include "emulator/machine/installation.h"

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace front::cli {

using Args = std::span<const std::string>;

// Exit codes, as `m44 --help` and README.md list them.
inline constexpr int exit_ok = 0;      // done
inline constexpr int exit_failure = 1; // understood, not done: the input, the configuration, a job
inline constexpr int exit_usage = 2;   // not a command line m44 takes

// A command line m44 does not take: an unknown subcommand or option, a missing or extra
// argument, an option given twice or without its value, a value the option does not take.
// dispatch() prints the message and the subcommand's usage on stderr and exits 2. What the
// machine cannot be (emu::ConfigError) and what the input holds (emu::InputError) are no usage
// errors: those exit 1.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One subcommand of m44, or one verb of a subcommand.
struct Command {
    std::string_view name{};     // the words after m44: "run", "pack ls"
    std::string_view synopsis{}; // its usage lines after "m44 "; a line that starts with a blank
                                 // continues the one before
    std::string_view summary{};  // what it does, lines of up to 90 characters
    int (*run)(Args args) = nullptr;  // the work, given the arguments after the name
    std::span<const Command> verbs{}; // or its verbs (then it has no synopsis of its own)
    std::string_view notes{};         // more for its own --help only (what a LIBRARY may be)
};

// The one path of a command line. `--help` or `-h` prints the usage and what the command does
// on stdout (exit 0); a UsageError prints the message and the subcommand's usage on stderr
// (exit 2); any other exception prints its message (exit 1); otherwise the command's own code.
int dispatch(const Command& command, Args args);
// "usage: m44 ..." lines of a command (of all its verbs, when it has them).
std::string usage_text(const Command& command);
// A command as `m44 --help` lists it: "m44 ..." lines, the summary indented below them.
std::string listing_text(const Command& command);

int run_command(Args args);
int list_command(Args args);
int config_command(Args args);
int deck_command(Args args);
const Command& run_command_line();
const Command& list_command_line();
const Command& config_command_line();
const Command& deck_command_line();
const Command& play_command_line();
const Command& scene_command_line();

// A small option reader: "--name value" pairs and bare words, in order. An unknown option, an
// option without its value and an option given twice are UsageErrors naming the option.
class Options {
public:
    Options(Args args, std::vector<std::string_view> valued, std::vector<std::string_view> flags);
    std::optional<std::string> value(std::string_view name) const;
    bool flag(std::string_view name) const;
    const std::vector<std::string>& words() const { return m_words; }
    // The words when there are `count` of them; otherwise a UsageError: "needs WHAT" when
    // words are missing, naming the first extra word when there are too many.
    const std::vector<std::string>& words(std::size_t count, std::string_view what) const&;
    const std::vector<std::string>& words(std::size_t, std::string_view) const&& = delete;

private:
    std::vector<std::pair<std::string, std::string>> m_values;
    std::vector<std::string> m_flags;
    std::vector<std::string> m_words;
};

// The installation the options describe (--storage); a UsageError when SIZE is not a size. A
// size the Model 44 cannot have is the installation's ConfigError when it is built.
// The installation the animation system runs on: its overlay structure link-edited in.
emu::InstallationConfig animation_installation();
// That, with --storage SIZE and --overlay SIZE applied where the command takes them.
emu::InstallationConfig installation_config(const Options& options);

// A whole number with nothing after it; nothing for anything else.
std::optional<std::uint32_t> parse_number(std::string_view text);

// The host's date as year and day of the year (1-366): only the operator's utilities read it,
// to date what they write, as Hercules' utilities do; the machine never does.
struct HostDate {
    int year = 0;
    int day = 0;
};
HostDate host_date();

// "256K", "262144" -> bytes; nothing for anything else.
std::optional<std::uint32_t> parse_storage_size(std::string_view text);

} // namespace front::cli
