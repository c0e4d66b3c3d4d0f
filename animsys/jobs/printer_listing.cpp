// A listing on the 1403; see printer_listing.h.
#include "animsys/jobs/printer_listing.h"

#include "animsys/core/routines.h"

#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"

#include <stdexcept>

namespace anim {

namespace {

constexpr std::uint8_t write_space_1 = 0x09;
constexpr std::uint8_t skip_to_channel_1_now = 0x8B;
constexpr std::size_t line_bytes = 132;

} // namespace

emu::Ticks print_listing(emu::SystemServices& m, const PrinterArea& area,
                         const std::vector<std::string>& lines, const std::string& job) {
    const Entry called(m.supervisor(), Group::listing);
    emu::Supervisor& s = m.supervisor();
    emu::CoreStorage& core = m.storage();
    const emu::Ticks start = s.now();
    bool new_page = true; // a job starts its listing on a new form
    auto print = [&](const std::string& text) {
        std::string padded = text.substr(0, line_bytes);
        padded.resize(line_bytes, ' ');
        core.store_bytes(area.line_buffer, emu::latin1_to_ebcdic(padded));
        emu::ChannelProgramWriter program(core, area.ccw_area, 16);
        if (new_page) {
            program.add(skip_to_channel_1_now, area.line_buffer, emu::Ccw::chain_command, 1);
        }
        program.add(write_space_1, area.line_buffer, emu::Ccw::suppress_length,
                    static_cast<std::uint16_t>(line_bytes));
        const emu::IoResult printed = s.execute(m.addresses().printer, area.ccw_area);
        if (!printed.ok() && !printed.unit_exception()) {
            throw std::runtime_error(job + ": line on the 1403: " + printed.describe());
        }
        new_page = printed.unit_exception(); // channel 12 passed: the form is full
    };
    for (const std::string& line : lines) {
        std::string rest = line;
        bool first = true;
        while (first || !rest.empty()) {
            const std::size_t room = first ? line_bytes : line_bytes - 8;
            print((first ? "" : "        ") + rest.substr(0, room));
            rest = rest.size() > room ? rest.substr(room) : std::string{};
            first = false;
        }
    }
    return s.now() - start;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        lines.push_back(text.substr(at, end - at));
        at = end + 1;
    }
    return lines;
}

} // namespace anim
