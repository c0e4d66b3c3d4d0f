// The camera: thesis chapter 3 section E, l. 3748-4034 (R-K1-R-K4: the camera instruction table
// "almost identical in structure to the Activity Table"; column 2, "if we wish to track this
// activity exactly ... a last minute update"; "the table's entries are used to create "empty" (no
// sequence referenced) activities which correspond to the rectangular area seen by the camera
// lens. If this window is made to rotate 45 clockwise and move ... while also expanding to twice
// its normal size ... the scene in the output film will simply do the exact opposite"; gaps,
// "linear interpolation activities will be generated to fill in from Ef(CIi) to E0(CIi+1)") and
// chapter 2, fig 2.1 (R-D1-R-D3: the table, the freely floating camera, the lens). Sign-on's "lens
// dimensions" (R-I1). docs/scenes.md, "The camera", gives every rule and what is reconstructed.
//
// The window of frame f is the lens's rest window (centred on the table's origin) placed by
// (DX, DY, DTHETA, S) about its centre, exactly as an activity's E is (placement.h, with C = 0):
// from E0 to Ef linearly, or by the continuation row's TCC, RCC, SCC; a tracked activity's Ei at
// that frame; in a gap, the two neighbours' windows interpolated linearly. What the lens sees is
// the table through the inverse map, p = R(-DTHETA) (x - (DX, DY)) / S, in lens inches: the
// lens's rest window is the rectangle of the 2250's face it is shown on, scale 1.
#pragma once

#include "animsys/core/activity_table.h"
#include "animsys/display/picture_display.h"
#include "animsys/library/libraries.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/scene/scene_frames.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace anim::scene {

// R-D3, R-I1: the lens apertures (docs/plotter-835.md, "Lens masks"): 16 mm 0.404 x 0.295 in,
// 35 mm Academy 0.864 x 0.630 in, TV 4:3.
enum class Lens : std::uint8_t { mm16, mm35, tv };
std::string_view lens_name(Lens lens); // "16mm", "35mm", "TV"
std::optional<Lens> lens_from_name(std::string_view name);

// The lens's rest window: the largest rectangle of the aperture's aspect inside the table's
// central 12 x 9 in area (R-D3), centred on the origin: 12 in wide, 12 h / w high (TV: 9).
struct LensWindow {
    Real4 half_width, half_height;
};
// HW = 6, HH = 6 * H / W on the unit (LE, ME, DE, STE). Routine of the SCENE segment.
LensWindow lens_window(ArrayArea& area, Lens lens);
// The 2250 viewport of what the lens sees: the rest window onto the same face rectangle (scale
// 1), which is also the scissor (the aperture stops the light).
emu::graphics::Viewport lens_viewport(const LensWindow& lens);

// A window on the table: its centre (DX, DY), its turn DTHETA (degrees counterclockwise) and its
// size S times the rest window.
struct CameraWindow {
    Real4 dx, dy, dtheta, scale;
};

enum class ViewKind : std::uint8_t {
    rest,        // no camera instruction at all: the rest window (the central area, R-D3)
    instruction, // driven viewing: the instruction holding the frame (R-K4)
    tracked,     // the instruction tracks an activity (column 2, X'40')
    gap,         // a frame no instruction holds (R-K3)
    free,        // free viewing: a window given by hand (R-K4)
};

struct CameraView {
    int frame = 0;
    ViewKind kind = ViewKind::rest;
    std::string instruction; // the instruction used (in a gap: the one before, if any)
    int row = 0;             // its main row; in a gap the first vacant row (0 when none)
    // Empty in a gap not filled: the frame has no camera and cannot be output.
    std::optional<CameraWindow> window;
    std::string warning;             // a gap's warning, naming its frames; empty otherwise
    std::optional<ArrayHandle> mask; // R-K2: the closed UPIC over the lens (lens inches)
    Affine map;                      // table inches to lens inches (the inverse of the window)
};

// The inverse of a window, p = R(-DTHETA) (x - D) / S: A = D' = COS / S, B = SIN / S, C = -B,
// U, V = D (the library's SIN and COS, DE, LCER). Routine of the SCENE segment.
Affine view_map(ArrayArea& area, const CameraWindow& window);
// R-K4, free viewing: the camera moved by hand to `window`, no table, no mask.
CameraView free_view(ArrayArea& area, const CameraWindow& window);

// R-K3: a gap between two instructions, where the table holds its two vacant rows.
struct CameraGap {
    int f0 = 0;
    int ff = 0;
    int row = 0; // the first vacant row
    std::string before, after;
};

class CameraFrames {
public:
    // Reads the scene's camera table from core and checks every instruction before any frame
    // is viewed: a tracked activity in the scene (column 2), its curves (columns 7-9, in core
    // or read from TCC.LIB and RSCC.LIB, as an activity's), no tie-down point or ACC (a window
    // has no road to keep to), its mask (column 6: a UPIC in core or read from UPIC.LIB, closed;
    // mask.h). Each refusal an emu::InputError naming the scene, the instruction, the row and
    // the column. What was read into core is freed with this object. One at a time: its work
    // array is *CAMR.
    CameraFrames(ArrayArea& area, Libraries& libraries, const CameraTable& table,
                 SceneFrames& scene, Lens lens = Lens::mm16);
    ~CameraFrames();
    CameraFrames(const CameraFrames&) = delete;
    CameraFrames& operator=(const CameraFrames&) = delete;

    // R-K3: the gaps, and the warning before final output ("" when there is none).
    const std::vector<CameraGap>& gaps() const;
    std::string gap_warning() const;
    // The camera at scene frame f. In a gap (or before the first instruction, after the last)
    // the view carries the warning; with fill_gaps (the user overrides it) the window is Ef of
    // the instruction before to E0 of the one after, linearly, or the nearest one held.
    CameraView view(int f, bool fill_gaps);
    // The window of an instruction (by name; the first of that name) at frame f of its range.
    CameraWindow window(std::string_view instruction, int f);

private:
    struct State;
    std::unique_ptr<State> m_state;
};

// What the lens sees of a scene frame (R-D1, R-K1, R-K2, R-U3): every placed picture's UPICs
// mapped in place by the view's map into lens inches, clipped to its mask when it has one
// (mask.h), and gathered into one picture, back to front: the highest cel level first, cel 1
// (the foreground) last, ties in table order. Skeletons and hinge markers are not drawn at scene
// level; the viewport is the lens's. The placed pictures stay the caller's to free
// (free_placed). Routine of the SCENE segment.
Picture view_pictures(ArrayArea& area, std::vector<PlacedPicture>& placed, const CameraView& view,
                      const LensWindow& lens, const std::string& name);

} // namespace anim::scene
