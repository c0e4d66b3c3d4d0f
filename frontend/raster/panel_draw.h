// Flat 2D drawing for the panels beside the face (key caps, lamps, overlay labels): filled
// rectangles, antialiased lines blended over the image, and a small vector font of strokes in
// the manner of the 2250's own character generator (reconstructed shapes, not IBM's).
// Follows docs/display-rendering.md ("The function keyboard").
#pragma once

#include "frontend/raster/phosphor_raster.h"

#include <string_view>

namespace front {

struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    bool contains(int px, int py) const {
        return px >= x && py >= y && px < x + width && py < y + height;
    }
    bool operator==(const PixelRect&) const = default;
};

void fill_rect(Image& image, PixelRect rect, Rgb8 colour);
// A line of the given width (px) from (x0, y0) to (x1, y1) in pixel coordinates (y down).
void draw_line(Image& image, float x0, float y0, float x1, float y1, float width, Rgb8 colour);
// Text in the stroke font; (x, y) is the top left of the first cell, height the cap height px.
void draw_text(Image& image, float x, float y, float height, std::string_view text, Rgb8 colour);
// The width draw_text gives a line of n characters at that cap height.
float text_width(std::size_t n, float height);
// The part of image inside rect (clipped to the image).
Image crop(const Image& image, PixelRect rect);

} // namespace front
