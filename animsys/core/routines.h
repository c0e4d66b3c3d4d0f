// The animation system as a 1972 program: its routines in groups, each group in an overlay
// segment, and the overlay structure the linkage editor would have built (thesis chapter 5:
// a resident control program of 20K-30K bytes with "a few commonly used" routines, about 100
// further procedures of 5K lines of FORTRAN "brought into core upon request in a system of
// overlays", the whole program under 100K; R-M1, R-O3). docs/overlays.md gives the tree, each
// segment's size and the reasoning behind it.
//
// Every entry point of the animation system starts with an Entry naming its group: the call is
// charged, the group's segment made resident (loaded from ANIM.OVERLAYS, or from the binary
// deck before a system pack holds them) and its code verified in core, and the CPU time the
// routine charges is counted to its group.
#pragma once

#include "emulator/supervisor/overlay_structure.h"
#include "emulator/supervisor/overlay_supervisor.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <source_location>
#include <span>
#include <string_view>

namespace anim {

class ArrayArea;

// The routine groups, in the order the structure declares them (the GroupId is the index).
enum class Group : std::uint16_t {
    control,   // ANIMROOT: the jobs' control program
    arrays,    // ANIMROOT: the array area (allocate, free, grow, compact)
    array_io,  // ANIMROOT: arrays created, read from and turned into library form
    library,   // ANIMROOT: the libraries' indexes and items, ANIM.XREF, tapes
    listing,   // ANIMROOT: lines on the 1403
    deck,      // LOAD: the batch cards read and parsed
    loader,    // LOAD: items checked, built in core and filed
    mapping,   // MAP: a motion mapped onto another figure
    sequence,  // SEQ: the sequence interpreter
    pose,      // SEQ: a figure posed from an angle table
    inbetween, // SEQ: in-betweening
    upic_ops,  // SEQ: UPIC operations
    spic_ops,  // SEQ: SPIC operations
    trace,     // SEQ: a picture checked and traced for output (the 2250's and the 835's)
    display,   // PLAY: the 2250 package, pictures shown, stored buffer loads
    film,      // FILM: the CalComp package, frames filmed
    measure,   // MEASURE: measured angle tables, conversion to primary sequences
    report,    // REPORT: the job's report
    scene,     // SCENE: the activity interpreter (activities, envelopes, control curves)
};

inline constexpr std::size_t group_count = static_cast<std::size_t>(Group::scene) + 1;

std::string_view group_name(Group group);

// One segment's estimate: FORTRAN lines and routines, and its own data areas.
struct SegmentEstimate {
    std::string_view name;
    std::string_view father; // empty: the root's son; the root itself has none
    int fortran_lines = 0;
    int routines = 0;
    std::uint32_t data_bytes = 0;
    std::string_view holds;
};

// Reconstructed object-code density of FORTRAN IV (G) on the 360 (docs/overlays.md): bytes per
// source line, and per routine for its prologue, epilogue, save area, address constants and
// literal pool.
inline constexpr std::uint32_t bytes_per_line = 12;
inline constexpr std::uint32_t bytes_per_routine = 160;

// The root first, then the segments (fathers before sons).
std::span<const SegmentEstimate> segment_estimates();
std::uint32_t code_bytes(const SegmentEstimate& estimate);

// The structure, for InstallationConfig::overlay_structure.
emu::OverlayStructure overlay_structure();

// The core the program is link-edited for (docs/overlays.md, "The core budget"): the resident
// region (the supervisor's work areas and buffers, then the root) and the overlay area (the
// longest path, SEQ > PLAY, rounded up to the 2,048-byte storage-key block).
inline constexpr std::uint32_t resident_region_bytes = 40'960;
inline constexpr std::uint32_t overlay_area_bytes = 24'576;

// The data areas inside a segment: its code ends where they begin.
std::uint32_t data_origin(emu::OverlaySupervisor& overlays, std::string_view segment);

// One entry point's call (see the header comment). Construct it first thing in the routine.
class Entry {
public:
    Entry(emu::Supervisor& supervisor, Group group,
          std::source_location where = std::source_location::current());
    Entry(const ArrayArea& area, Group group,
          std::source_location where = std::source_location::current());
    Entry(const Entry&) = delete;
    Entry& operator=(const Entry&) = delete;

private:
    emu::RoutineCall m_call;
};

} // namespace anim
