// Flat panel drawing and the stroke font; see panel_draw.h.
#include "frontend/raster/panel_draw.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace front {

namespace {

// Glyphs on a 4 wide x 6 high grid, y up. A glyph is polylines separated by spaces, each point
// two digits "xy"; a polyline of one point is a dot.
struct Glyph {
    char c;
    const char* strokes;
};

constexpr Glyph glyphs[] = {
    {'A', "0004264440 0343"},
    {'B', "00063645443303 3342413000"},
    {'C', "4536160501103041"},
    {'D', "00062644422000"},
    {'E', "46060040 0333"},
    {'F', "460600 0333"},
    {'G', "45361605011030414323"},
    {'H', "0006 4640 0343"},
    {'I', "1636 2620 1030"},
    {'J', "4641301001"},
    {'K', "0006 4602 1340"},
    {'L', "060040"},
    {'M', "0006234640"},
    {'N', "00064046"},
    {'O', "010516364541301001"},
    {'P', "00063645443303"},
    {'Q', "010516364541301001 2240"},
    {'R', "00063645443303 2340"},
    {'S', "453616050413334241301001"},
    {'T', "0646 2620"},
    {'U', "060110304146"},
    {'V', "062046"},
    {'W', "0610233046"},
    {'X', "0046 0640"},
    {'Y', "0623 4623 2320"},
    {'Z', "06460040"},
    {'0', "010516364541301001 0145"},
    {'1', "152620 1030"},
    {'2', "05163645440040"},
    {'3', "0516364544334241301001 1333"},
    {'4', "30360242"},
    {'5', "460604344341301001"},
    {'6', "4536160501103041423303"},
    {'7', "064610"},
    {'8', "13040516364544331302011030414233"},
    {'9', "0110304145361605041343"},
    {'-', "0343"},
    {'+', "0343 2125"},
    {'.', "20"},
    {',', "2110"},
    {'/', "0046"},
    {':', "21 24"},
    {'=', "0242 0444"},
    {'*', "0145 0541 0343"},
    {'<', "460340"},
    {'>', "064300"},
    {'(', "36141230"},
    {')', "16343210"},
    {'\'', "2625"},
    {'?', "05163645442322 20"},
    {'%', "0046 1506 3140"},
};

const char* glyph_for(char c) {
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const Glyph& g : glyphs) {
        if (g.c == up) {
            return g.strokes;
        }
    }
    return up == ' ' ? "" : "05163645442322 20";
}

constexpr float cell_units = 6.0f; // 4 of glyph, 2 of space

void blend(std::uint8_t* p, Rgb8 c, float coverage) {
    p[0] = static_cast<std::uint8_t>(std::lround(p[0] + (c.r - p[0]) * coverage));
    p[1] = static_cast<std::uint8_t>(std::lround(p[1] + (c.g - p[1]) * coverage));
    p[2] = static_cast<std::uint8_t>(std::lround(p[2] + (c.b - p[2]) * coverage));
}

} // namespace

void fill_rect(Image& image, PixelRect rect, Rgb8 colour) {
    const int x0 = std::max(0, rect.x);
    const int y0 = std::max(0, rect.y);
    const int x1 = std::min(image.width, rect.x + rect.width);
    const int y1 = std::min(image.height, rect.y + rect.height);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = colour.r;
            p[1] = colour.g;
            p[2] = colour.b;
            if (image.channels == 4) {
                p[3] = 255;
            }
        }
    }
}

void draw_line(Image& image, float x0, float y0, float x1, float y1, float width, Rgb8 colour) {
    const float half = width / 2.0f;
    const float dx = x1 - x0;
    const float dy = y1 - y0;
    const float len2 = dx * dx + dy * dy;
    const int bx0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - half - 1)));
    const int bx1 = std::min(image.width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + half)));
    const int by0 = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - half - 1)));
    const int by1 =
        std::min(image.height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + half)));
    for (int y = by0; y <= by1; ++y) {
        for (int x = bx0; x <= bx1; ++x) {
            const float px = x + 0.5f;
            const float py = y + 0.5f;
            float u = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0f;
            u = std::clamp(u, 0.0f, 1.0f);
            const float ex = px - (x0 + u * dx);
            const float ey = py - (y0 + u * dy);
            const float coverage =
                std::clamp(half + 0.5f - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
            if (coverage > 0.0f) {
                blend(image.at(x, y), colour, coverage);
            }
        }
    }
}

Image crop(const Image& image, PixelRect rect) {
    const int x0 = std::clamp(rect.x, 0, image.width);
    const int y0 = std::clamp(rect.y, 0, image.height);
    const int x1 = std::clamp(rect.x + rect.width, x0, image.width);
    const int y1 = std::clamp(rect.y + rect.height, y0, image.height);
    Image out(x1 - x0, y1 - y0, image.channels);
    for (int y = y0; y < y1 && x1 > x0; ++y) {
        const std::uint8_t* from = image.at(x0, y);
        std::copy(from, from + (x1 - x0) * image.channels, out.at(0, y - y0));
    }
    return out;
}

float text_width(std::size_t n, float height) {
    return n == 0 ? 0.0f : (static_cast<float>(n) * cell_units - 2.0f) * height / 6.0f;
}

void draw_text(Image& image, float x, float y, float height, std::string_view text, Rgb8 colour) {
    const float unit = height / 6.0f;
    const float pen = std::max(1.0f, height / 9.0f);
    float cx = x;
    for (char c : text) {
        const std::string spec = glyph_for(c);
        std::size_t i = 0;
        while (i < spec.size()) {
            std::size_t end = spec.find(' ', i);
            if (end == std::string::npos) {
                end = spec.size();
            }
            float px = 0;
            float py = 0;
            for (std::size_t k = i; k + 1 < end; k += 2) {
                const float gx = cx + (spec[k] - '0') * unit;
                const float gy = y + (6 - (spec[k + 1] - '0')) * unit;
                if (k == i) {
                    px = gx;
                    py = gy;
                    if (end - i == 2) {
                        draw_line(image, gx, gy, gx, gy, pen * 1.2f, colour);
                    }
                    continue;
                }
                draw_line(image, px, py, gx, gy, pen, colour);
                px = gx;
                py = gy;
            }
            i = end + 1;
        }
        cx += cell_units * unit;
    }
}

} // namespace front
