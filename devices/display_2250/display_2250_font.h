// The character generator of the IBM 2250 Display Unit Model 1 (the optional Character Generator
// feature). Source: IBM 2250 Model 3 Component Description GA27-2721 p.12 and p.21 (one EBCDIC
// byte in, a stream of strokes on a small grid out; 62 drawable codes plus Space; basic and
// large sizes with 14/21 RU pitch and 20/30 RU line spacing), and the Model 4 manual GA27-2723
// p.12 (cell width 10/15 RU, nominal heights 0.12/0.18 in); docs/display-2250.md, "Characters
// and the character set". The glyph shapes themselves are reconstructed (no IBM stroke
// table for the hardware generator survives in the sources at hand); docs/display-2250.md lists
// the character set.
#pragma once

#include <cstdint>
#include <span>

namespace dev {

// One stroke of a glyph on the generator grid: x 0..4 to the right, y 0..5 upwards. A stroke
// whose ends are equal is a dot.
struct GlyphStroke {
    std::uint8_t x0 = 0;
    std::uint8_t y0 = 0;
    std::uint8_t x1 = 0;
    std::uint8_t y1 = 0;
};

struct Font2250 {
    static constexpr int grid_width = 4;  // x 0..4
    static constexpr int grid_height = 5; // y 0..5
    // Raster units per grid step: basic 2 (glyph 8 x 10 RU, 0.094 x 0.117 in), large 3 (12 x 15
    // RU, 0.14 x 0.176 in), against the nominal 0.12 and 0.18 in heights.
    static constexpr int basic_scale = 2;
    static constexpr int large_scale = 3;
    static constexpr int basic_pitch = 14; // RU from one character to the next
    static constexpr int large_pitch = 21;
    static constexpr int basic_line = 20; // RU from one line to the next
    static constexpr int large_line = 30;
    static constexpr int basic_cell = 10; // cell width, RU
    static constexpr int large_cell = 15;
    // Automatic new line when a character's centre would pass this X (M3 p.12).
    static constexpr int basic_right_limit = 1009;
    static constexpr int large_right_limit = 1002;

    // EBCDIC control codes the generator acts on inside character data.
    static constexpr std::uint8_t null_code = 0x00;     // no action (filler, even padding)
    static constexpr std::uint8_t new_line_code = 0x15; // NL: to X=0 of the next line
    static constexpr std::uint8_t space_code = 0x40;    // advance without strokes

    // The strokes of a character code; empty for Space and for codes outside the set.
    static std::span<const GlyphStroke> glyph(std::uint8_t ebcdic);
    // True for the 62 codes that draw something.
    static bool drawable(std::uint8_t ebcdic);
    // Number of drawable codes (62).
    static int drawable_count();
};

} // namespace dev
