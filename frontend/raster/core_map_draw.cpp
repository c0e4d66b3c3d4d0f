// The core map picture; see core_map_draw.h. Storage runs down the page from address 0, as IBM's
// storage maps of the period draw it (low addresses at the top).
#include "frontend/raster/core_map_draw.h"

#include "emulator/core/hex_text.h"
#include "frontend/raster/panel_draw.h"

#include <algorithm>
#include <array>
#include <string>

namespace front {

namespace {

constexpr Rgb8 paper{248, 247, 240};
constexpr Rgb8 ink{20, 20, 20};
constexpr Rgb8 rule{120, 120, 120};

// Index 0 is free core; the rest are distinct hues for the kinds of area and array.
constexpr std::array<Rgb8, 12> palette{{
    {215, 215, 215}, // free
    {90, 90, 160},   // permanent, resident
    {70, 140, 200},
    {40, 160, 120},
    {200, 140, 40},
    {190, 80, 80},
    {150, 90, 170},
    {100, 150, 60},
    {210, 110, 150},
    {60, 170, 180},
    {170, 150, 90},
    {120, 120, 120},
}};

Rgb8 light(Rgb8 c) {
    auto mix = [](std::uint8_t v) { return static_cast<std::uint8_t>(v + (255 - v) * 3 / 5); };
    return {mix(c.r), mix(c.g), mix(c.b)};
}

// A column of bands: each band's pixel rows [top, bottom) within the column.
struct Column {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

struct Span {
    int top = 0;
    int bottom = 0;
};

// Storage drawn to scale: a band's rows follow its addresses.
std::vector<Span> to_scale(const Column& column, const std::vector<CoreMapBand>& bands,
                           std::uint32_t origin, std::uint32_t length) {
    std::vector<Span> spans;
    const std::uint64_t total = std::max<std::uint32_t>(length, 1);
    auto y_of = [&](std::uint64_t address) {
        const std::uint64_t rel = address > origin ? address - origin : 0;
        return column.y + static_cast<int>(std::min<std::uint64_t>(rel, total) *
                                           static_cast<std::uint64_t>(column.height) / total);
    };
    for (const CoreMapBand& band : bands) {
        const int top = y_of(band.origin);
        spans.push_back({top, std::max(top + 1, y_of(std::uint64_t{band.origin} + band.length))});
    }
    return spans;
}

// The enlarged array area: every block gets at least a label's height (when the column has room
// for that many), the rest of the column shared out by size, so that small arrays can be read
// beside a large free block.
std::vector<Span> by_block(const Column& column, const std::vector<CoreMapBand>& bands,
                           int min_px) {
    std::vector<Span> spans;
    if (bands.empty()) {
        return spans;
    }
    const int n = static_cast<int>(bands.size());
    const int floor_px = std::min(min_px, column.height / n);
    const int spare = column.height - floor_px * n;
    std::uint64_t total = 0;
    for (const CoreMapBand& band : bands) {
        total += band.length;
    }
    total = std::max<std::uint64_t>(total, 1);
    std::uint64_t before = 0;
    int top = column.y;
    for (int i = 0; i < n; ++i) {
        before += bands[static_cast<std::size_t>(i)].length;
        const int bottom = column.y + floor_px * (i + 1) +
                           static_cast<int>(before * static_cast<std::uint64_t>(spare) / total);
        spans.push_back({top, std::max(top + 1, bottom)});
        top = bottom;
    }
    return spans;
}

std::string hex5(std::uint32_t v) {
    return emu::hex(v, 5);
}

// Text cut to at most `width_px` at that height.
std::string fitted(std::string text, float width_px, float text_px) {
    while (!text.empty() && text_width(text.size(), text_px) > width_px) {
        text.pop_back();
    }
    return text;
}

// Draws the bands of one column and labels those tall enough; returns how many were too thin.
int draw_column(Image& image, const Column& column, const std::vector<CoreMapBand>& bands,
                const std::vector<Span>& spans, int label_x, int label_width, float text_px) {
    int unlabelled = 0;
    int last_label_bottom = -1;
    for (std::size_t i = 0; i < bands.size(); ++i) {
        const CoreMapBand& band = bands[i];
        const int top = spans[i].top;
        const int bottom = spans[i].bottom;
        const Rgb8 colour = palette[static_cast<std::size_t>(band.colour) % palette.size()];
        fill_rect(image, {column.x, top, column.width, bottom - top}, light(colour));
        if (band.length > 0 && band.used > 0) {
            const int used_px = std::max(
                1, static_cast<int>(std::uint64_t{std::min(band.used, band.length)} *
                                    static_cast<std::uint64_t>(bottom - top) / band.length));
            fill_rect(image, {column.x, top, column.width, used_px}, colour);
        }
        draw_line(image, static_cast<float>(column.x), static_cast<float>(top) + 0.5f,
                  static_cast<float>(column.x + column.width), static_cast<float>(top) + 0.5f, 1.0f,
                  rule);
        const int room = bottom - top;
        const int label_top =
            std::max(top + (room - static_cast<int>(text_px)) / 2, last_label_bottom + 2);
        if (room >= static_cast<int>(text_px) + 2 && label_top + text_px <= bottom + 2) {
            std::string text =
                hex5(band.origin) + " " + band.label + "  " + std::to_string(band.length) + " B";
            if (band.colour != 0 && band.length > 0) {
                text += "  " + std::to_string(std::uint64_t{band.used} * 100 / band.length) + "%";
            }
            draw_text(image, static_cast<float>(label_x), static_cast<float>(label_top), text_px,
                      fitted(text, static_cast<float>(label_width), text_px), ink);
            last_label_bottom = label_top + static_cast<int>(text_px);
        } else {
            ++unlabelled;
        }
    }
    // The frame of the column.
    const auto fx0 = static_cast<float>(column.x);
    const auto fy0 = static_cast<float>(column.y);
    const auto fx1 = static_cast<float>(column.x + column.width);
    const auto fy1 = static_cast<float>(column.y + column.height);
    draw_line(image, fx0, fy0, fx1, fy0, 1.5f, ink);
    draw_line(image, fx0, fy1, fx1, fy1, 1.5f, ink);
    draw_line(image, fx0, fy0, fx0, fy1, 1.5f, ink);
    draw_line(image, fx1, fy0, fx1, fy1, 1.5f, ink);
    return unlabelled;
}

} // namespace

Image draw_core_map(const CoreMapPicture& picture, int width, int height) {
    Image image(width, height, 3);
    fill_rect(image, {0, 0, width, height}, paper);
    const float text_px = std::max(8.0f, static_cast<float>(height) / 110.0f);
    const float margin = 30.0f;
    const float line_px = static_cast<float>(width) - 2 * margin;
    draw_text(image, margin, 20.0f, text_px * 1.4f, fitted(picture.title, line_px, text_px * 1.4f),
              ink);

    const int top = 70;
    const int column_height = height - top - 60;
    const int column_width = width / 14;
    const Column storage{.x = 30, .y = top, .width = column_width, .height = column_height};
    const int zoom_x = width * 11 / 20;
    const Column zoom{.x = zoom_x, .y = top, .width = column_width, .height = column_height};
    draw_text(image, static_cast<float>(storage.x), static_cast<float>(top - 22), text_px,
              "MAIN STORAGE, TO SCALE", ink);
    draw_text(image, static_cast<float>(zoom.x), static_cast<float>(top - 22), text_px,
              "ARRAY AREA, BLOCK BY BLOCK", ink);

    const int storage_label_x = storage.x + storage.width + 8;
    int unlabelled = draw_column(image, storage, picture.areas,
                                 to_scale(storage, picture.areas, 0, picture.storage_bytes),
                                 storage_label_x, zoom.x - storage_label_x - 40, text_px);
    if (picture.zoom_length > 0) {
        // Leader lines from the array area in the storage column to the enlarged column.
        const std::vector<CoreMapBand> whole{{.origin = picture.zoom_origin,
                                              .length = picture.zoom_length,
                                              .used = 0,
                                              .label = {},
                                              .colour = 0}};
        const Span area = to_scale(storage, whole, 0, picture.storage_bytes).front();
        const auto sx = static_cast<float>(storage.x + storage.width);
        const auto zx = static_cast<float>(zoom.x);
        draw_line(image, sx, static_cast<float>(area.top), zx, static_cast<float>(zoom.y), 1.0f,
                  rule);
        draw_line(image, sx, static_cast<float>(area.bottom), zx,
                  static_cast<float>(zoom.y + zoom.height), 1.0f, rule);
        const int zoom_label_x = zoom.x + zoom.width + 8;
        unlabelled += draw_column(image, zoom, picture.zoom,
                                  by_block(zoom, picture.zoom, static_cast<int>(text_px) + 4),
                                  zoom_label_x, width - zoom_label_x - 10, text_px);
    }
    std::string foot = "SOLID: BYTES IN USE.  PALE: ALLOWED, NOT USED.";
    if (unlabelled > 0) {
        foot += "  " + std::to_string(unlabelled) + " BANDS TOO THIN TO LABEL: SEE THE PRINTED MAP";
    }
    draw_text(image, margin, static_cast<float>(height - 40), text_px,
              fitted(foot, line_px, text_px), ink);
    return image;
}

} // namespace front
