// Drawing and hit testing the programmed function keyboard; see function_keyboard.h.
#include "frontend/raster/function_keyboard.h"

#include <algorithm>

namespace front {

namespace {

constexpr Rgb8 desk{38, 40, 44};
constexpr Rgb8 card{206, 200, 182};
constexpr Rgb8 card_ink{30, 30, 34};
constexpr Rgb8 hole{12, 12, 14};
constexpr Rgb8 key_cap{86, 88, 94};
constexpr Rgb8 key_edge{132, 134, 140};
constexpr Rgb8 key_held{58, 60, 64};
constexpr Rgb8 lamp_on{255, 196, 70};
constexpr Rgb8 lamp_off{70, 58, 36};
constexpr Rgb8 bare_ink{200, 200, 204};

} // namespace

FunctionKeyboardLayout function_keyboard_layout(PixelRect panel) {
    FunctionKeyboardLayout layout;
    layout.panel = panel;
    // Pitch: columns plus margins across, rows plus the code strip and margins down.
    const int pitch = std::max(4, std::min(panel.width / (function_key_columns + 1),
                                           panel.height / (function_key_rows + 2)));
    const int key = pitch * 5 / 6;
    const int grid_w = pitch * function_key_columns;
    const int grid_h = pitch * function_key_rows;
    const int strip = pitch / 2;
    const int x0 = panel.x + (panel.width - grid_w) / 2;
    const int y0 = panel.y + (panel.height - grid_h - strip) / 2 + strip;
    layout.overlay = {x0 - pitch / 4, y0 - strip - pitch / 8, grid_w + pitch / 2,
                      grid_h + strip + pitch / 4};
    const int hole_w = std::max(2, pitch / 5);
    for (int b = 0; b < 8; ++b) {
        layout.code_holes[static_cast<std::size_t>(b)] = {x0 + b * pitch + (pitch - hole_w) / 2,
                                                          y0 - strip + (strip - hole_w) / 2, hole_w,
                                                          hole_w};
    }
    for (int k = 0; k < function_key_count; ++k) {
        const int row = k / function_key_columns;
        const int col = k % function_key_columns;
        layout.keys[static_cast<std::size_t>(k)] = {x0 + col * pitch + (pitch - key) / 2,
                                                    y0 + row * pitch + (pitch - key) / 2, key, key};
    }
    return layout;
}

int function_key_at(const FunctionKeyboardLayout& layout, int x, int y) {
    for (int k = 0; k < function_key_count; ++k) {
        if (layout.keys[static_cast<std::size_t>(k)].contains(x, y)) {
            return k;
        }
    }
    return -1;
}

void draw_function_keyboard(Image& image, const FunctionKeyboardLayout& layout,
                            const FunctionKeyboardView& view) {
    fill_rect(image, layout.panel, desk);
    if (view.overlay_inserted) {
        fill_rect(image, layout.overlay, card);
        for (int b = 0; b < 8; ++b) {
            // Bit 0 is the leftmost hole (the high-order bit of the overlay code).
            const bool punched = (view.overlay_code >> (7 - b)) & 1;
            const PixelRect& r = layout.code_holes[static_cast<std::size_t>(b)];
            fill_rect(image, r, punched ? hole : Rgb8{176, 170, 154});
        }
    }
    for (int k = 0; k < function_key_count; ++k) {
        const PixelRect& r = layout.keys[static_cast<std::size_t>(k)];
        const bool held = view.held_key == k;
        fill_rect(image, r, key_edge);
        const int bevel = std::max(1, r.width / 14);
        fill_rect(image, {r.x + bevel, r.y + bevel, r.width - 2 * bevel, r.height - 2 * bevel},
                  held ? key_held : key_cap);
        // The indicator lamp in the key's upper right corner.
        const int lamp = std::max(2, r.width / 6);
        const bool lit = (view.lamps >> k) & 1u;
        fill_rect(image, {r.x + r.width - lamp - 2 * bevel, r.y + 2 * bevel, lamp, lamp},
                  lit ? lamp_on : lamp_off);
        // The label: the overlay's text for this key, else the key's number.
        std::string label =
            view.overlay_inserted ? view.labels[static_cast<std::size_t>(k)] : std::to_string(k);
        const Rgb8 ink = view.overlay_inserted ? card_ink : bare_ink;
        // Cap height: a fifth of the key, smaller if the longest line would not fit across.
        std::size_t longest = 0;
        std::size_t lines = 0;
        for (std::size_t from = 0; from <= label.size(); ++lines) {
            const std::size_t to = std::min(label.find('\n', from), label.size());
            longest = std::max(longest, to - from);
            from = to + 1;
        }
        const float across = 0.85f * static_cast<float>(r.width) * 6.0f /
                             (6.0f * static_cast<float>(std::max<std::size_t>(longest, 1)) - 2.0f);
        const float h = std::max(3.0f, std::min(static_cast<float>(r.height) / 5.0f, across));
        const float line_gap = h * 1.5f;
        const float block = h + line_gap * static_cast<float>(std::min<std::size_t>(lines, 3) - 1);
        float ty = static_cast<float>(r.y) + (static_cast<float>(r.height) - block) / 2.0f +
                   static_cast<float>(r.height) * 0.06f;
        std::size_t start = 0;
        for (int line = 0; line < 3 && start <= label.size(); ++line) {
            std::size_t end = label.find('\n', start);
            if (end == std::string::npos) {
                end = label.size();
            }
            const std::string_view text(label.data() + start, end - start);
            const float w = text_width(text.size(), h);
            const float tx = static_cast<float>(r.x) + (static_cast<float>(r.width) - w) / 2;
            if (view.overlay_inserted && !text.empty()) {
                // Overlay text is printed on the card: give it a card-coloured patch.
                fill_rect(image,
                          {static_cast<int>(tx) - 1, static_cast<int>(ty) - 1,
                           static_cast<int>(w) + 3, static_cast<int>(h) + 3},
                          card);
            }
            draw_text(image, tx, ty, h, text, ink);
            ty += line_gap;
            start = end + 1;
        }
    }
}

} // namespace front
