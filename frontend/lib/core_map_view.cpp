// The core map picture from the supervisor's map and the array area's chain of blocks; see
// core_map_view.h.
#include "frontend/lib/core_map_view.h"

namespace front {

namespace {

int area_colour(emu::CoreAreaKind kind) {
    switch (kind) {
    case emu::CoreAreaKind::permanent:
    case emu::CoreAreaKind::resident:
        return 1;
    case emu::CoreAreaKind::overlay:
        return 2;
    case emu::CoreAreaKind::arrays:
        return 3;
    }
    return 1;
}

// Free blocks are palette 0; every kind of array its own hue (the palette has 11 beyond free).
int block_colour(anim::ArrayKind kind) {
    const auto k = static_cast<int>(kind);
    return k == 0 ? 0 : 1 + (k + 2) % 11;
}

// What a band of the enlarged column stands for: one array, or a run of arrays of one kind that
// belong together (the UPICs of one frame, of one SPIC): "GRID.PELVIS(11)" groups as "GRID(11)".
std::string group_of(const anim::BlockInfo& b) {
    if (b.kind == anim::ArrayKind::free) {
        return {};
    }
    const std::size_t dot = b.name.find('.');
    if (dot == std::string::npos) {
        return b.name;
    }
    const std::size_t paren = b.name.find('(', dot);
    return b.name.substr(0, dot) + (paren == std::string::npos ? "" : b.name.substr(paren));
}

// Above this many blocks, runs of one group are drawn as one band, so that each can be read.
constexpr std::size_t grouping_above = 48;

} // namespace

CoreMapPicture core_map_picture(const anim::CoreSnapshot& snapshot, const std::string& title) {
    CoreMapPicture picture;
    picture.title = title;
    picture.storage_bytes = snapshot.storage_bytes;
    for (const emu::CoreArea& a : snapshot.areas) {
        picture.areas.push_back({.origin = a.origin,
                                 .length = a.length,
                                 .used = a.used,
                                 .label = a.name,
                                 .colour = area_colour(a.kind)});
    }
    picture.zoom_origin = snapshot.array_origin;
    picture.zoom_length = snapshot.array_length;
    const bool grouped = snapshot.blocks.size() > grouping_above;
    std::size_t run = 0; // arrays in the last band
    for (const anim::BlockInfo& b : snapshot.blocks) {
        const bool free = b.kind == anim::ArrayKind::free;
        const std::string group = group_of(b);
        if (grouped && !free && !picture.zoom.empty() && run > 0 &&
            picture.zoom.back().colour == block_colour(b.kind) &&
            group_of(snapshot.blocks[&b - snapshot.blocks.data() - 1]) == group) {
            CoreMapBand& band = picture.zoom.back();
            band.length += b.length;
            band.used += b.used;
            ++run;
            band.label = std::string(anim::array_kind_name(b.kind)) + " " + group + ", " +
                         std::to_string(run) + " ARRAYS";
            continue;
        }
        run = free ? 0 : 1;
        picture.zoom.push_back(
            {.origin = b.origin,
             .length = b.length,
             .used = b.used,
             .label = free ? std::string("FREE")
                           : std::string(anim::array_kind_name(b.kind)) + " " + b.name,
             .colour = block_colour(b.kind)});
    }
    return picture;
}

} // namespace front
