// A listing on the 1403 through the supervisor, as the animation system's jobs print one: each
// line moved into a 132-byte line buffer in core as EBCDIC and written by a channel program
// (Write, space 1 after: X'09'), a new form started by Skip to Channel 1 (X'8B') at the start and
// whenever the carriage passed channel 12 (unit exception). A line longer than 132 positions
// goes on over more lines, indented 8. IBM 1403 component description (GA24-3073) through
// docs/devices-unit-record.md.
#pragma once

#include "emulator/services/system_services.h"

#include <cstdint>
#include <string>
#include <vector>

namespace anim {

struct PrinterArea {
    std::uint32_t line_buffer = 0; // 132 bytes
    std::uint32_t ccw_area = 0;    // 2 CCWs, doubleword aligned
};

// Prints the lines; returns the emulated time it took. An I/O error throws std::runtime_error
// naming the job.
emu::Ticks print_listing(emu::SystemServices& installation, const PrinterArea& area,
                         const std::vector<std::string>& lines, const std::string& job);

// Text split at its newlines into lines.
std::vector<std::string> lines_of(const std::string& text);

} // namespace anim
