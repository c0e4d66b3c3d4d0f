// The activity interpreter: thesis chapter 3 section D, l. 3340-3714 (a scene's activity table
// used to "place sequences on the animation table - starting at the desired size, place,
// angle; - ending at the desired size, place, angle; - following the desired path with rates of
// change in position, angle and size given by the user"), chapter 2, l. 1560-1606 (activities,
// "many copies of a particular frame of the same sequence (e.g. an army of men)", envelopes);
// R-T1-R-T3, R-C1-R-C3. docs/scenes.md is the design and every reconstruction.
//
// A scene frame f: every activity of the table with f0 <= f <= ff, in the table's order (f0
// order), shows frame k of its sequence (R-T1), computed into core (SequenceFrames) under the
// activity's name, and each of its UPICs mapped in place into Ei (R-T2, R-T3) by the upic_ops
// loop: a completed picture per activity, at its cel level. The camera, the frame store and
// drawing are later steps; the pictures are what they will trace.
#pragma once

#include "animsys/core/activity_table.h"
#include "animsys/library/libraries.h"
#include "animsys/scene/envelope.h"
#include "animsys/scene/placement.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace anim::scene {

// R-T3: the three ways an activity's Ei are given (l. 3454-3471).
enum class EnvelopeWay : std::uint8_t {
    initial_and_final = 1, // (1) E0, Ef, f0, ff and a method: linear, or the CONT row's curves
    initial_only = 2,      // (2) E0, f0, ff: Ef = E0; the sequence's own changes are its frames'
    cycles = 3,            // (3) E0, f0, NC: ff = f0 + NC n - 1, Ef = E0
};

struct ActivityRequest {
    Activity activity; // ff is ignored for way (3), ef for ways (2) and (3)
    EnvelopeWay way = EnvelopeWay::initial_and_final;
    int cycles = 1; // NC, way (3)
};

// R-T3 ways (2) and (3) resolved into the row the table holds (docs/layouts.md section 7: "the
// row always holds the resolved values"). Way (3) reads the sequence's entry for its frame
// count. ArrayError naming the activity and the column; emu::InputError for a sequence that is
// not in the library. Routine of the SCENE segment.
Activity resolve_activity(ArrayArea& area, Libraries& libraries, const ActivityRequest& request);

// One activity's picture in a scene frame.
struct PlacedPicture {
    std::string activity;
    int row = 0;            // its main row in the activity table
    std::int16_t cel = 1;   // 1 = foreground (R-D1; no hidden lines are removed)
    int activity_frame = 0; // i = f - f0
    int sequence_frame = 0; // k, 1..n (R-T1)
    Placement placement;
    // In core: A = the activity's name, B = each part's, FRAME = the scene frame. The caller
    // frees it (free_placed).
    CompletedPicture picture;
};

void free_placed(ArrayArea& area, std::vector<PlacedPicture>& placed);

// A control curve a row names: in core (the array area's chain searched by kind and name, charged)
// or read from its library through CC.INDEX, its kind checked; a curve read is added to `owned`
// (the caller frees it). emu::InputError `where` + the reason. For activities and the camera.
ArrayHandle scene_curve(ArrayArea& area, Libraries& libraries, const std::string& name,
                        ArrayKind kind, const std::string& where, std::vector<ArrayHandle>& owned);
// Frees what scene_curve added to `owned`, newest first (a destructor's work: never throws).
void free_owned(ArrayArea& area, const std::vector<ArrayHandle>& owned) noexcept;

class SceneFrames {
public:
    // Reads the table's rows from core and checks every activity before anything is computed:
    // its sequence (read from the library, R-Q2), its frame range, its control curves (in core,
    // or read from TCC.LIB or RSCC.LIB through CC.INDEX; a curve of one point refused, SCALE
    // above 0), its tie-down point (with a TCC, without an RCC, inside E0); then the envelope E
    // of every sequence used (R-T2, computed on the machine; one of no size refused). Each
    // refusal an emu::InputError naming the scene, the activity, the row and the column. What
    // was read into core is freed with this object, or at once when the constructor throws; the
    // table is not changed. One interpreter at a time: its work array is *SCEN.
    SceneFrames(ArrayArea& area, Libraries& libraries, const ActivityTable& table);
    ~SceneFrames();
    SceneFrames(const SceneFrames&) = delete;
    SceneFrames& operator=(const SceneFrames&) = delete;

    const std::string& scene() const;
    int last_frame() const; // the largest ff; 0 for an empty table
    // R-T1-R-T3: the activities active at scene frame f, placed, in table order.
    std::vector<PlacedPicture> frame(int f);

    // What the frame uses, for the tests and the later camera: E of the activity's sequence
    // (from core), the activity's pivot, and the placement of its frame at scene frame f.
    Rectangle envelope(std::string_view activity) const;
    Placement placement(std::string_view activity, int f);
    // R-T1: whether the activity runs its sequence round (declared cyclic) or freezes.
    bool cyclic(std::string_view activity) const;
    // The activity's main row (0: the scene has none of that name: the names compared,
    // charged) and its frames f0, ff; for the camera (R-K1, column 2).
    int activity_row(std::string_view activity) const;
    std::pair<int, int> frames(std::string_view activity) const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

} // namespace anim::scene
