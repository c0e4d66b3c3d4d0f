// The stroke-list text format; see stroke_text.h.
#include "frontend/raster/stroke_text.h"

#include <sstream>

namespace front {

void write_strokes(std::ostream& out, std::span<const dev::Stroke> strokes) {
    out << "# 2250 strokes: x0 y0 x1 y1 intensity detectable buffer_address at_ns\n";
    for (const dev::Stroke& s : strokes) {
        out << s.x0 << ' ' << s.y0 << ' ' << s.x1 << ' ' << s.y1 << ' '
            << static_cast<unsigned>(s.intensity) << ' ' << (s.detectable ? 1 : 0) << ' '
            << s.buffer_address << ' ' << s.at_ns << '\n';
    }
}

std::string format_strokes(std::span<const dev::Stroke> strokes) {
    std::ostringstream out;
    write_strokes(out, strokes);
    return out.str();
}

StrokeListRead read_strokes(std::istream& in) {
    StrokeListRead result;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (const auto hash = line.find('#'); hash != std::string::npos) {
            line.erase(hash);
        }
        if (line.find_first_not_of(" \t\r") == std::string::npos) {
            continue; // blank or comment
        }
        std::istringstream fields(line);
        unsigned long long v[8] = {};
        int count = 0;
        while (count < 8 && fields >> v[count]) {
            ++count;
        }
        std::string rest;
        if (count != 8 || (fields >> rest)) {
            result.error = "line " + std::to_string(number) + ": expected 8 numbers";
            return result;
        }
        for (int i = 0; i < 4; ++i) {
            if (v[i] >= dev::raster_units) {
                result.error = "line " + std::to_string(number) + ": coordinate off the face";
                return result;
            }
        }
        if (v[4] > 255 || v[5] > 1 || v[6] > 0xFFFF) {
            result.error = "line " + std::to_string(number) + ": field out of range";
            return result;
        }
        dev::Stroke s;
        s.x0 = static_cast<std::uint16_t>(v[0]);
        s.y0 = static_cast<std::uint16_t>(v[1]);
        s.x1 = static_cast<std::uint16_t>(v[2]);
        s.y1 = static_cast<std::uint16_t>(v[3]);
        s.intensity = static_cast<std::uint8_t>(v[4]);
        s.detectable = v[5] != 0;
        s.buffer_address = static_cast<std::uint16_t>(v[6]);
        s.at_ns = v[7];
        result.strokes.push_back(s);
    }
    return result;
}

StrokeListRead parse_strokes(const std::string& text) {
    std::istringstream in(text);
    return read_strokes(in);
}

} // namespace front
