// A plain-text form of a 2250 stroke list, one stroke a line, for golden files and tests:
//   x0 y0 x1 y1 intensity detectable buffer_address at_ns
// in decimal, raster units (origin lower left); '#' starts a comment. Follows
// devices/display_2250/display_2250_types.h (dev::Stroke) field for field.
#pragma once

#include "devices/display_2250/display_2250_types.h"

#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace front {

struct StrokeListRead {
    std::vector<dev::Stroke> strokes;
    std::string error; // empty when the whole text was read; else "line N: why"
    bool ok() const { return error.empty(); }
};

void write_strokes(std::ostream& out, std::span<const dev::Stroke> strokes);
std::string format_strokes(std::span<const dev::Stroke> strokes);
StrokeListRead read_strokes(std::istream& in);
StrokeListRead parse_strokes(const std::string& text);

} // namespace front
