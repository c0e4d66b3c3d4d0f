// The frames of a sequence (thesis chapter 3 section C, l. 2560-3340; R-Q1-R-Q5): a sequence is
// stored as instructions ("potential pictures"), and frame k is computed only when it is asked
// for (R-Q1, R-V1), into emulated core as a completed picture (animsys/picture/pose.h): one UPIC
// array for each picture part, named A = the caller's picture name, FRAME = k. Every code of
// docs/layouts.md section 5 is interpreted here.
#pragma once

#include "animsys/core/array_area.h"
#include "animsys/core/sequence_table.h"
#include "animsys/library/libraries.h"
#include "animsys/picture/pose.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

// How the in-betweens of an SPST or SPSB are made (R-A5): between the completed pictures of the
// key frames, point by point (the thesis's way), or from interpolated angle columns.
enum class InbetweenMethod : std::uint8_t { points, angles };

struct SequenceFrame {
    CompletedPicture picture;        // in core; the caller frees it (free_picture)
    std::vector<IgnoredRow> ignored; // angle-table rows the SPIC lacks (R-A6)
    emu::Ticks cpu_ns = 0;           // emulated CPU time charged to compute it
    int points = 0;                  // rows transformed
    std::string how;                 // e.g. "KEY FRAME 2", "IN-BETWEEN 1 OF 3, KEYS 2-3"
};

// R-Q1: "some sequences are cyclic (the user's responsibility)": frame n and frame 1 join
// without a jump. Not enforced; measured: the largest point distance from the last frame to the
// first (the join) against that from the first frame to its successor (an ordinary step).
struct CyclicCheck {
    double join = 0.0;       // inches, last frame -> frame 1
    double first_step = 0.0; // inches, frame 1 -> frame 2 (0 for a one-frame sequence)
    std::string b;           // where the join is largest: the part (blank: unstructured)
    int row = 0;             // and the UPIC row
    // The join is no larger than `factor` ordinary steps.
    bool cyclic(double factor = 1.0) const { return join <= factor * first_step; }
};

class SequenceFrames {
public:
    // Reads the sequence's entry (one index search and one SEQ.LIB block, R-Q2) and checks the
    // chain of sequences it names (a loop, a secondary whose chain does not end in a primary, a
    // missing item: emu::InputError naming the sequence and the row). What the frames need
    // (SPICs, UPICs, angle tables, frame sets) is read into core when first needed and freed
    // with this object.
    SequenceFrames(ArrayArea& area, Libraries& libraries, std::string_view sequence,
                   InbetweenMethod method = InbetweenMethod::points);
    ~SequenceFrames();
    SequenceFrames(const SequenceFrames&) = delete;
    SequenceFrames& operator=(const SequenceFrames&) = delete;

    const std::string& name() const;
    SequenceCode code() const;
    int frame_count() const;
    // R-Q1: the user declared the sequence cyclic (its SEQ.INDEX row, docs/layouts.md section
    // 11), so that an activity runs it round and round (R-T1); read with the entry, not
    // measured (cyclic_check measures).
    bool cyclic() const;
    // Frame k, 1..frame_count(), computed now (R-Q1). Its arrays carry FRAME = k, or
    // `array_frame` when that is given (a scene frame's number, so that two scene frames showing
    // the same k of one activity do not share a name).
    SequenceFrame frame(int k, std::string_view picture_name, std::uint16_t array_frame = 0);

    // Every root primary of the chain is structured (SPSS, SPST, SPSB, SM of a SPIC).
    bool structured() const;
    // R-Q1: the join of the last frame to the first (both computed, named picture_name, and
    // freed again).
    CyclicCheck cyclic_check(std::string_view picture_name);

private:
    struct State;
    std::unique_ptr<State> m_state;
};

} // namespace anim
