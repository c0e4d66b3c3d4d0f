// The core map of a running installation as a picture: the supervisor's map of storage (the
// permanent locations, the resident program, the overlay area, the array area) and, enlarged,
// every block of the array area read from its header in core (docs/layouts.md section 13).
#pragma once

#include "animsys/core/array_area.h"
#include "frontend/raster/core_map_draw.h"

#include <string>

namespace front {

CoreMapPicture core_map_picture(const anim::CoreSnapshot& snapshot, const std::string& title);

} // namespace front
