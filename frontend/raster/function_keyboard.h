// The 2250's programmed function keyboard as a picture: 32 keys with lamps, the overlay's
// labels and its 8-bit code punched along the top edge (docs/display-2250.md, "Keyboards"). The
// view is plain data the caller fills from the device; the layout is shared by drawing and by
// hit testing, so a click lands on the key it shows. Key k sits in row k / 8, column k % 8
// (four rows of eight: the arrangement this project uses; see docs/display-rendering.md).
#pragma once

#include "frontend/raster/panel_draw.h"

#include <array>
#include <cstdint>
#include <string>

namespace front {

inline constexpr int function_key_count = 32;
inline constexpr int function_key_rows = 4;
inline constexpr int function_key_columns = 8;

struct FunctionKeyboardView {
    std::array<std::string, function_key_count> labels{}; // from the overlay; '\n' splits lines
    std::uint32_t lamps = 0;                              // bit k lit = key k's indicator on
    bool overlay_inserted = false;                        // no overlay: bare keys, no labels
    std::uint8_t overlay_code = 0; // the holes punched along the overlay's top edge
    int held_key = -1;             // a key drawn pressed down, -1 for none
    bool operator==(const FunctionKeyboardView&) const = default;
};

struct FunctionKeyboardLayout {
    PixelRect panel;
    PixelRect overlay; // the card over the keys (drawn when inserted)
    std::array<PixelRect, 8> code_holes{};
    std::array<PixelRect, function_key_count> keys{};
};

// Keys laid out inside panel (any aspect; keys stay square and centred).
FunctionKeyboardLayout function_keyboard_layout(PixelRect panel);
// The key under (x, y), or -1.
int function_key_at(const FunctionKeyboardLayout& layout, int x, int y);
void draw_function_keyboard(Image& image, const FunctionKeyboardLayout& layout,
                            const FunctionKeyboardView& view);

} // namespace front
