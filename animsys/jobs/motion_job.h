// The demonstration job of the thesis's first two levels (chapter 2's MAN, RUN and WOMANRUN;
// R-Q6, R-I6, R-U3, R-V3, R-V5): on a pack with the animation libraries,
//   1. the segments of the animation system are installed on the pack (ANIM.OVERLAYS) and the
//      overlay supervisor reads them from there;
//   2. the LOAD job reads a card deck through the 2540 into core and the libraries (R-I6);
//   3. MAP maps the sequence RUN (MAN + an angle table) onto WOMAN as WOMRUN (R-Q6);
//   4. PLAY shows MAN and WOMAN on the 2250 at picture level (skeletons visible, R-U3), then
//      every frame of RUN and WOMRUN, computed when it is shown (R-Q1), skeletons hidden, and
//      sixteen frames of RUN side by side as FMT12 lays them out (R-V5);
//      Each frame's buffer load is kept on the pack (R-V2), and the loads are played from there at
//      24 a second (R-V3);
//   5. FILM computes the frames again and plots them on the CalComp 835, one film frame each;
//   6. the per-frame report and the core map are printed on the 1403.
// Every frame reports its emulated generation time (the cost model), its buffer bytes, its load
// and regeneration times and whether it flickers, and whether 24 frames a second was within the
// reach of a 360/44. Plain data out; the front end turns the strokes into images.
#pragma once

#include "animsys/batch/deck_loader.h"
#include "animsys/core/array_area.h"
#include "animsys/display/buffer_loads.h"
#include "animsys/display/film_output.h"
#include "animsys/display/picture_display.h"
#include "animsys/library/libraries.h"
#include "animsys/sequence/motion_mapping.h"
#include "emulator/datasets/dataset_services.h"

#include <optional>
#include <string>
#include <vector>

namespace anim {

// One picture the 2250 showed, as the instrument on the 2250 read its regeneration (no 360
// program sees this; the front end draws the face from it).
struct ShownPicture {
    std::string label;             // e.g. "RUN FRAME 3", "MAN"
    const dev::Regeneration* face; // valid during the call only
};

// What the front end does with each picture shown (write an image, show it in a window).
class ShownPictureSink {
public:
    virtual ~ShownPictureSink() = default;
    virtual void shown(const ShownPicture& picture) = 0;
};

struct MotionJobOptions {
    std::string source_sequence = "RUN";
    std::string target_spic = "WOMAN";
    std::string mapped_sequence = "WOMRUN";            // the thesis's WOMANRUN, in six characters
    std::vector<std::string> pictures{"MAN", "WOMAN"}; // shown at picture level
    int every_nth = 1;                                 // R-V3: show every nth frame
    bool skeletons = false;     // at sequence level, hidden by default (R-U3)
    bool stick_figures = false; // frames as the skeletons alone (R-V4, R-S6)
    bool film = true;           // the FILM pass on the 835
};

struct FrameFigures {
    std::string sequence;
    int frame = 0;
    std::string how;              // "KEY FRAME 2", "IN-BETWEEN 1 OF 3, KEYS 2-3"
    int points = 0;               // rows transformed
    emu::Ticks generation_ns = 0; // computing the frame (cost model)
    PictureReport display;        // the 2250: list building, bytes, load, regeneration
    // Making and loading one frame, the figure 24 frames a second must beat (41.667 ms).
    emu::Ticks frame_ns() const { return generation_ns + display.cpu_ns + display.load_ns; }
    bool within_24() const { return frame_ns() <= 41'666'667; }
};

struct MotionJobReport {
    batch::LoadJobReport load;
    std::optional<MotionMapping> mapping;
    std::vector<PictureReport> pictures; // picture level
    std::vector<FrameFigures> frames;    // sequence level, every frame shown
    std::optional<PictureReport> grid;   // FMT12
    std::optional<Playback> playback; // the frames' buffer loads played from the pack (R-V2, R-V3)
    std::vector<FilmReport> film;
    std::vector<std::string> segments;    // the overlay statistics, one line a segment
    std::vector<std::string> groups;      // CPU time by routine group, one line a group
    std::vector<std::string> core_areas;  // each area of core: length, use at the end, high water
    std::vector<std::string> time_shares; // the job's time: CPU, waits, each channel busy
    emu::Ticks segment_load_ns = 0;       // the overlay loads during the job
    emu::Ticks play_ns = 0;               // the PLAY pass, emulated
    emu::Ticks film_ns = 0;               // the FILM pass
    emu::Ticks printing_ns = 0;
    emu::Ticks elapsed_ns = 0;
    emu::Ticks cpu_ns = 0;
    CoreSnapshot busiest; // core while the FMT12 grid's sixteen frames are in it
    CoreSnapshot at_end;
    // The per-frame report as printed: one line a frame, then the figures.
    std::string frame_table() const;
    std::string text() const;
};

// Runs the job. The pack on drive 0 must hold the libraries, open in `libraries`; the deck is
// the cards to load (the shipped MAN and WOMAN deck by default in the front end). A refused
// deck ends the job after the load (report.load.error says why).
MotionJobReport run_motion_job(emu::SystemServices& installation, emu::DatasetServices& services,
                               Libraries& libraries, ArrayArea& area,
                               const std::vector<emu::CardImage>& deck,
                               const std::string& deck_name, const MotionJobOptions& options,
                               ShownPictureSink* sink);

} // namespace anim
