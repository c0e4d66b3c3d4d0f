// The stroke font of the plotting library's SYMBOL and NUMBER: the FORTRAN character set (A-Z,
// 0-9, blank and = + - * / ( ) , . ' $ : ?) and the fifteen centred special symbols 0-14 in the
// order CalComp's basic software numbers them (square, octagon, triangle, plus, X, diamond,
// arrow, ...; as the USGS, DECUS and CSM reimplementations give it), drawn as short vector
// strokes like the SC-4020's character "type" modes and CalComp's own line-drawn characters. The
// glyph shapes are reconstructed; docs/plotter-835.md ("SYMBOL font") lists them.
//
// A glyph is text: polylines separated by blanks, each a run of two-digit points "xy". Letters
// sit on a grid 0-4 wide and 0-6 high (the cap height is six units, the advance six units);
// special symbols on a 0-4 square centred at (2, 2).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace emu::plotting {

struct GlyphPoint {
    int x = 0;
    int y = 0;
};
using GlyphPolyline = std::vector<GlyphPoint>;

inline constexpr int glyph_cap_units = 6;     // the character height HEIGHT spans these
inline constexpr int glyph_advance_units = 6; // one character's advance (= HEIGHT)
inline constexpr int special_units = 4;       // a special symbol spans HEIGHT in these
inline constexpr int special_centre = 2;
inline constexpr int special_symbol_count = 15;

// The strokes of a character (lower case is drawn as upper case, as on a FORTRAN keypunch);
// nothing for a character the font lacks, an empty list for a blank.
std::optional<std::vector<GlyphPolyline>> character_glyph(char c);
// The strokes of special symbol code (0-14); nothing for another code.
std::optional<std::vector<GlyphPolyline>> special_glyph(int code);

// Parses the glyph text format; used by the tables and by tests.
std::vector<GlyphPolyline> parse_glyph(std::string_view text);

} // namespace emu::plotting
