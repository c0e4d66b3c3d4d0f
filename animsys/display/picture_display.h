// Pictures on the 2250: thesis chapter 2 (R-U3 skeletons visible at picture level, R-V4
// skeleton-only display against flicker), appendix A (FMT4 hinges visible, FMT12 up to 16 frames
// "on a small scale", R-V5, fig A.13; docs/display-2250.md) and docs/layouts.md section 2 (the UPIC
// rows, intensities and hinges). A picture is a list of UPIC arrays in core; it is read from core
// row by row and drawn through the 2250 graphics library (emulator/graphics/display_library.h)
// into a graphic data set in an I/O-buffer block of the array area, so the core map shows it.
//
// Decisions (reconstructed):
// - What is drawn of a UPIC: the flesh rows HA+2..NU in order, a beam-off move for I = 0 (and for
//   the first flesh row), a vector for I >= 1 (layouts.md section 2); with the skeleton option a
//   vector from the pivot (row 2) to each attachment point (rows 3..HU+1); with the hinge-marker
//   option a marker cross on each hinge row whose I is 1. Free hinge slots are never drawn.
//   The order is flesh, skeleton, markers, UPIC after UPIC.
// - The title: one line of basic characters centred above the picture area, its cells' tops
//   0.5 in below the face's top edge (y = +5.5 in), at most 64 characters.
// - The buffer: one KIND X'0E' block named *G2250, as long as the installation's 2250 buffer
//   (8,192 bytes), allocated when the PictureDisplay is made and pinned only while a list is built
//   and loaded. A list longer than the 2250's buffer is refused (DisplayBufferFull, naming the
//   picture and the bytes) before any byte of core is written: it is not split, because the 2250
//   regenerates from its own buffer only and cannot chain two loads into one refresh. The
//   thesis's answer to a picture too big is the skeleton-only display (R-V4).
// - Frames (FMT12's frame area; the figure's positions are lost): up to 16 pictures in a 4 x 4
//   grid of equal cells covering the frame area (by default the whole picture area, 3 x 2.25 in
//   cells), F1-F4 across the top row left to right, F5-F8 below, and so on. Each frame's picture
//   area is scaled down about its cell (the factor 1/4, the picture area's centre to the cell's
//   centre) and scissored to the cell. A label F1 ... F16 sits in the cell's top left corner.
//   A frame's title is not drawn; its skeleton and marker options are.
// - Cost: reading a row charges LH, LTR and BC for the intensity and BXLE for the loop, and two
//   LH and two STH for each coordinate of an even-numbered row (its E fields are on a halfword
//   boundary and must be moved to an aligned word before LE, layouts.md section 0); a UPIC's
//   header four LH and two L. The library charges the conversion and the orders.
#pragma once

#include "animsys/core/array_area.h"
#include "emulator/graphics/display_library.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

struct PictureOptions {
    bool skeleton = true; // R-U3: visible at picture level (invisible at scene and film level)
    // false: a stick figure (R-S6 "stick-figure display", R-V4 "skeleton-only display for large
    // pictures to avoid flicker"): the skeletons alone, an end limb's stick from its pivot to its
    // first flesh point (layouts.md section 2).
    bool flesh = true;
    bool hinge_markers = true; // markers on hinge rows with I = 1 (FMT4 HINGES VISIBLE)
    std::string title;         // one line above the picture area; empty: none
    // The viewport the contents are drawn through (and scissored to): by default the picture
    // area onto itself; a scene frame's is its lens's (animsys/scene/camera.h).
    emu::graphics::Viewport viewport{};
};

// A picture: UPIC arrays in core (UPIC, TCC or ACC blocks), drawn in the order given.
struct Picture {
    std::string name; // for messages and reports
    std::vector<ArrayHandle> upics;
    PictureOptions options{};
};

// FMT12's frame area and its labels.
struct FrameGrid {
    emu::graphics::Rect area = emu::graphics::picture_area;
    bool labels = true;
};
inline constexpr int max_frames = 16;
inline constexpr int frame_columns = 4;

// A list that does not fit the 2250's buffer.
class DisplayBufferFull : public ArrayError {
public:
    DisplayBufferFull(const std::string& picture, std::uint32_t bytes, std::uint32_t capacity);
    std::uint32_t bytes() const { return m_bytes; }
    std::uint32_t capacity() const { return m_capacity; }

private:
    std::uint32_t m_bytes;
    std::uint32_t m_capacity;
};

// What a person measuring the display wants for one picture shown.
struct PictureReport {
    std::string name;
    std::uint32_t buffer_bytes = 0; // the list loaded into the 2250's buffer
    std::uint32_t buffer_capacity = 0;
    std::uint32_t orders = 0;
    std::uint32_t vectors = 0;
    std::uint32_t moves = 0;
    std::uint32_t characters = 0;
    std::uint32_t markers = 0;
    std::uint32_t clipped = 0;
    emu::Ticks cpu_ns = 0;  // generation: reading core and building the list, charged
    emu::Ticks load_ns = 0; // the Write channel program (07, 01, 27)
    // From the device's first regeneration of the list:
    emu::Ticks regeneration_ns = 0;
    emu::Ticks refresh_period_ns = 0;
    std::uint32_t refresh_millihertz = 0;
    bool flicker = false;
    std::uint32_t strokes = 0;
    dev::RegenerationEnd ended_by = dev::RegenerationEnd::timer;
    std::string text() const;
};

// Where a picture's contents go, in user inches as REAL*4 values (the images read from the
// arrays, or computed on the unit): the 2250 library, or the film (film_output.h).
class PictureSink {
public:
    virtual ~PictureSink() = default;
    virtual void viewport(const emu::graphics::Viewport& viewport) = 0;
    virtual void move(emu::Real4 x, emu::Real4 y) = 0;
    virtual void draw(emu::Real4 x, emu::Real4 y) = 0;
    virtual void marker(emu::Real4 x, emu::Real4 y) = 0;
    // Text whose first cell's top left is at (x, y), in the current viewport.
    virtual void text(emu::Real4 x, emu::Real4 y, std::string_view text) = 0;
};

// Checks every array of the picture (live, UPIC form, intensities) and the title; ArrayError
// naming the picture, the array and the row. Reads core only.
void check_picture(ArrayArea& area, const Picture& picture);
// Reads the picture from core and sends it to the sink; charge says whether the reading is
// charged on the cost model (not in a count pass).
void trace_picture(ArrayArea& area, const Picture& picture, PictureSink& sink, bool charge);
// The FMT12 frames, cell by cell.
void trace_frames(ArrayArea& area, std::span<const Picture> frames, const FrameGrid& grid,
                  PictureSink& sink, bool charge);
// Cell k (0 = F1) of the grid, and the viewport that scales a frame into it, computed in REAL*4
// on fpu (the grid's corners must be REAL*4 values: ArrayError otherwise).
emu::graphics::Rect frame_cell(emu::Fpu& fpu, int index, const FrameGrid& grid = {});
emu::graphics::Viewport frame_viewport(emu::Fpu& fpu, int index, const FrameGrid& grid = {});

class PictureDisplay {
public:
    PictureDisplay(ArrayArea& area, emu::graphics::DisplayLibrary& library);
    ~PictureDisplay();
    PictureDisplay(const PictureDisplay&) = delete;
    PictureDisplay& operator=(const PictureDisplay&) = delete;

    // Builds the picture's list, loads it and measures its first regeneration.
    PictureReport show(const Picture& picture);
    // FMT12: up to 16 frames side by side (R-V5, R-I5).
    PictureReport show_frames(std::string_view name, std::span<const Picture> frames,
                              const FrameGrid& grid = {});

    ArrayHandle buffer() const { return m_buffer; }
    std::uint32_t buffer_capacity() const { return m_capacity; }

private:
    template <typename Trace> PictureReport present(const std::string& name, Trace&& trace);

    ArrayArea& m_area;
    emu::graphics::DisplayLibrary& m_library;
    ArrayHandle m_buffer{};
    std::uint32_t m_capacity = 0;
};

} // namespace anim
