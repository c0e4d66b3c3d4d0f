// The core map as a picture: main storage drawn as a column from address 0 (top) to the end of
// storage, each area of the supervisor's core map (the permanent locations, the resident
// program, the overlay area, the array area) a band, and beside it the array area enlarged, one
// band an array block, with how much of each is used. The thesis plans its 200K machine by these
// areas (R-M1, R-O3; the budget of fig 4.3); the picture is how a reader sees where
// the bytes go. Plain data in, an image out: the caller reads core, this file only draws.
#pragma once

#include "frontend/raster/phosphor_raster.h"

#include <cstdint>
#include <string>
#include <vector>

namespace front {

// One band: an area of storage or a block of the array area.
struct CoreMapBand {
    std::uint32_t origin = 0;
    std::uint32_t length = 0;
    std::uint32_t used = 0; // bytes in use within it (drawn as the solid part)
    std::string label;      // e.g. "UPIC MAN.HEAD", "RESIDENT"
    int colour = 0;         // an index into the picture's palette (0 = free / unused)
};

struct CoreMapPicture {
    std::string title; // e.g. "CORE MAP  262144 BYTES"
    std::uint32_t storage_bytes = 0;
    std::vector<CoreMapBand> areas; // the whole of storage, in address order
    std::uint32_t zoom_origin = 0;  // the enlarged part (the array area)
    std::uint32_t zoom_length = 0;
    std::vector<CoreMapBand> zoom; // its blocks, in address order
};

// Draws the map at width x height pixels (the default 1000 x 1200 keeps labels legible). Bands
// too thin for a label are drawn but labelled only in a count at the foot.
Image draw_core_map(const CoreMapPicture& picture, int width = 1000, int height = 1200);

} // namespace front
