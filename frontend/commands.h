// The m44 command line: one program, with subcommands. Each subcommand is a function taking its
// own arguments and returning the process exit code; m44_main.cpp lists them in one table.
#pragma once

#include "emulator/machine/installation.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace front::cli {

using Args = std::span<const std::string>;

int run_command(Args args);
int list_command(Args args);
int config_command(Args args);
int deck_command(Args args);

// A small option reader: "--name value" pairs and bare words, in order. Unknown options are
// errors naming the option.
class Options {
public:
    Options(Args args, std::vector<std::string_view> valued, std::vector<std::string_view> flags);
    std::optional<std::string> value(std::string_view name) const;
    bool flag(std::string_view name) const;
    const std::vector<std::string>& words() const { return m_words; }
    const std::string& error() const { return m_error; }
    // False (after telling the user why) when an option was wrong or a stray word was given.
    bool usable(std::string_view command) const;

private:
    std::vector<std::pair<std::string, std::string>> m_values;
    std::vector<std::string> m_flags;
    std::vector<std::string> m_words;
    std::string m_error;
};

// The installation the options describe (--storage); nothing, after telling the user, when an
// option is wrong.
std::optional<emu::InstallationConfig> installation_config(const Options& options,
                                                           std::string_view command);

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

// Exit codes.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_usage = 2;

} // namespace front::cli
