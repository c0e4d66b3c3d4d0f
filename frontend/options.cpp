// The m44 command line's option reader; see commands.h.
#include "animsys/core/routines.h"
#include "frontend/commands.h"

#include <algorithm>
#include <charconv>
#include <chrono>

namespace front::cli {

Options::Options(Args args, std::vector<std::string_view> valued,
                 std::vector<std::string_view> flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.rfind("--", 0) != 0) {
            m_words.push_back(arg);
            continue;
        }
        if (std::find(flags.begin(), flags.end(), arg) != flags.end()) {
            m_flags.push_back(arg);
            continue;
        }
        if (std::find(valued.begin(), valued.end(), arg) == valued.end()) {
            throw UsageError("unknown option " + arg);
        }
        if (i + 1 >= args.size()) {
            throw UsageError("option " + arg + " needs a value");
        }
        if (value(arg)) {
            throw UsageError("option " + arg + " is given twice");
        }
        m_values.emplace_back(arg, args[++i]);
    }
}

std::optional<std::string> Options::value(std::string_view name) const {
    for (const auto& [key, value] : m_values) {
        if (key == name) {
            return value;
        }
    }
    return std::nullopt;
}

bool Options::flag(std::string_view name) const {
    return std::find(m_flags.begin(), m_flags.end(), name) != m_flags.end();
}

const std::vector<std::string>& Options::words(std::size_t count, std::string_view what) const& {
    if (m_words.size() < count) {
        throw UsageError("needs " + std::string(what));
    }
    if (m_words.size() > count) {
        throw UsageError("unexpected argument " + m_words[count]);
    }
    return m_words;
}

emu::InstallationConfig animation_installation() {
    emu::InstallationConfig config;
    config.overlay_structure = anim::overlay_structure();
    config.resident_bytes = anim::resident_region_bytes;
    config.overlay_bytes = anim::overlay_area_bytes;
    return config;
}

emu::InstallationConfig installation_config(const Options& options) {
    emu::InstallationConfig config = animation_installation();
    if (const auto size = options.value("--storage")) {
        const auto bytes = parse_storage_size(*size);
        if (!bytes) {
            throw UsageError("--storage " + *size + ": give 32K, 64K, 128K or 256K");
        }
        config.storage_bytes = *bytes;
    }
    if (const auto size = options.value("--overlay")) {
        const auto bytes = parse_storage_size(*size);
        if (!bytes) {
            throw UsageError("--overlay " + *size +
                             ": give the overlay area in bytes (24576) or K (24K)");
        }
        config.overlay_bytes = *bytes;
    }
    return config;
}

std::optional<std::uint32_t> parse_number(std::string_view text) {
    std::uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

HostDate host_date() {
    const auto now = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
    const std::chrono::year_month_day date{now};
    const auto first = std::chrono::sys_days{date.year() / std::chrono::January / 1};
    return HostDate{static_cast<int>(date.year()), static_cast<int>((now - first).count()) + 1};
}

std::optional<std::uint32_t> parse_storage_size(std::string_view text) {
    std::uint32_t multiplier = 1;
    if (!text.empty() && (text.back() == 'K' || text.back() == 'k')) {
        multiplier = 1024;
        text.remove_suffix(1);
    }
    std::uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || text.empty() ||
        value > 0xFFFFFFFFu / multiplier) {
        return std::nullopt;
    }
    return value * multiplier;
}

} // namespace front::cli
