// Tests of the function keyboard picture and its hit testing
// (frontend/raster/function_keyboard.h).
#include "frontend/raster/function_keyboard.h"

#include <gtest/gtest.h>

namespace {

using namespace front;

TEST(FunctionKeyboard, ThirtyTwoKeysInFourRowsOfEight) {
    const auto layout = function_keyboard_layout({10, 20, 400, 600});
    for (int k = 0; k < function_key_count; ++k) {
        const PixelRect& r = layout.keys[static_cast<std::size_t>(k)];
        EXPECT_EQ(r.width, r.height);
        EXPECT_EQ(function_key_at(layout, r.x + r.width / 2, r.y + r.height / 2), k);
        if (k % 8 != 0) {
            EXPECT_GT(r.x, layout.keys[static_cast<std::size_t>(k - 1)].x);
        }
        if (k >= 8) {
            EXPECT_GT(r.y, layout.keys[static_cast<std::size_t>(k - 8)].y);
        }
        EXPECT_TRUE(layout.panel.contains(r.x, r.y));
    }
    EXPECT_EQ(function_key_at(layout, 10, 20), -1);
}

TEST(FunctionKeyboard, LampsAndOverlayCodeAreDrawn) {
    Image image(300, 200);
    const auto layout = function_keyboard_layout({0, 0, 300, 200});
    FunctionKeyboardView view;
    view.overlay_inserted = true;
    view.overlay_code = 0x80; // the leftmost hole punched
    view.lamps = 1u << 9;
    view.labels[9] = "RUN\nSEQ";
    draw_function_keyboard(image, layout, view);
    auto lamp_red = [&](int k) {
        const PixelRect& r = layout.keys[static_cast<std::size_t>(k)];
        const int lamp = std::max(2, r.width / 6);
        const int bevel = std::max(1, r.width / 14);
        return image.at(r.x + r.width - lamp - 2 * bevel + lamp / 2, r.y + 2 * bevel + lamp / 2)[0];
    };
    EXPECT_EQ(lamp_red(9), 255);
    EXPECT_LT(lamp_red(8), 100);
    const PixelRect& h0 = layout.code_holes[0];
    const PixelRect& h1 = layout.code_holes[1];
    EXPECT_LT(image.at(h0.x + h0.width / 2, h0.y + h0.height / 2)[0], 20);
    EXPECT_GT(image.at(h1.x + h1.width / 2, h1.y + h1.height / 2)[0], 150);
}

TEST(PanelDraw, TextInksSomePixelsInsideItsBox) {
    Image image(100, 20);
    draw_text(image, 2, 2, 12, "AZ09?", {255, 255, 255});
    int inked = 0;
    for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 100; ++x) {
            inked += image.at(x, y)[0] > 0 ? 1 : 0;
            if (x > 2 + text_width(5, 12) + 3) {
                EXPECT_EQ(image.at(x, y)[0], 0);
            }
        }
    }
    EXPECT_GT(inked, 40);
    EXPECT_EQ(crop(image, {90, 10, 20, 20}).width, 10);
}

} // namespace
