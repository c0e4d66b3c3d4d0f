// The film in the CalComp 835's camera: the exposed frames, each a list of strokes on the
// device's raster with the frame's metadata, and the lens masks that decide which part of the
// square raster a frame holds. Devices emit strokes, never pixels (docs/display-rendering.md);
// frontend/film turns them into images. The lens apertures follow the SMPTE camera apertures of
// the period (16 mm 0.404 x 0.295 in; 35 mm Academy 0.864 x 0.630 in) and a 4:3 television mask
// with rounded corners; all reconstructed as the 835's, see docs/plotter-835.md ("Lens masks").
#pragma once

#include "devices/plotter_835/plot_records.h"
#include "emulator/core/state_archive.h"
#include "emulator/core/ticks.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dev {

// The "lens dimensions" the thesis's sign-on asks for, plus the whole raster (no camera mask,
// what a hardcopy camera saw).
enum class Lens : std::uint8_t { mm16, mm35, tv, full_raster };

std::string_view lens_name(Lens lens); // "16mm", "35mm", "TV", "full"
std::optional<Lens> lens_from_name(std::string_view name);

// A point in plot units (4,096 across the raster).
struct PlotPoint {
    double x = 0;
    double y = 0;
};

// The aperture on the raster: a convex polygon in plot units (counter-clockwise) and its
// bounding box, which is the frame's picture area.
struct LensMask {
    Lens lens = Lens::full_raster;
    std::vector<PlotPoint> outline;
    std::int32_t left = 0; // bounding box, plot units
    std::int32_t bottom = 0;
    std::int32_t width = plot_units;
    std::int32_t height = plot_units;

    static LensMask for_lens(Lens lens);
    // Aspect ratio width / height of the frame.
    double aspect() const { return static_cast<double>(width) / height; }
    bool contains(PlotPoint p) const;
};

// Clips the segment a-b to the convex mask (Cyrus-Beck); nothing when no part of it is inside.
std::optional<std::pair<PlotPoint, PlotPoint>> clip_to_mask(const LensMask& mask, PlotPoint a,
                                                            PlotPoint b);

// One exposed segment, in the device's raster units (0 .. raster - 1, origin lower left).
struct FilmStroke {
    std::uint16_t x0 = 0;
    std::uint16_t y0 = 0;
    std::uint16_t x1 = 0;
    std::uint16_t y1 = 0;
    std::uint8_t level = intensity_levels - 1; // 0 faintest .. 3 full
    bool operator==(const FilmStroke&) const = default;
};

// One frame of film as the camera exposed it.
struct FilmFrame {
    std::uint32_t number = 0; // from 1, counting every frame pulled through the gate
    Lens lens = Lens::full_raster;
    std::uint16_t raster = 1'024; // addressable points per axis
    std::vector<FilmStroke> strokes;
    std::uint32_t records = 0;         // plot records executed for this frame
    std::uint32_t vectors = 0;         // draw records
    std::uint32_t vectors_clipped = 0; // draws cut (partly or wholly) by the raster or the mask
    emu::Ticks exposure_ns = 0;        // beam time spent on the frame (plotting, not pull-down)
    emu::Ticks advanced_at_ns = 0;     // the device's plotting clock when the frame left the gate
    bool partial = false;              // the run stopped (bad record, no end) while it was open

    bool operator==(const FilmFrame&) const = default;
    void serialize(emu::StateArchive& archive);
};

// The frame's strokes as text, one a line ("x0 y0 x1 y1 level"), for golden files.
std::string format_frame(const FilmFrame& frame);

} // namespace dev
