// The animation system's overlay structure and entry gate; see routines.h. The estimates are
// reconstructed (docs/overlays.md): the thesis gives 5K lines of FORTRAN in about 100 routines
// besides a 20K-30K resident control program, the whole under 100K.
#include "animsys/core/routines.h"

#include "animsys/core/array_area.h"

#include <array>
#include <stdexcept>
#include <string>

namespace anim {

namespace {

constexpr std::array<std::string_view, group_count> group_names{
    "CONTROL", "ARRAYS",   "ARRAYIO", "LIBRARY", "LISTING", "DECK",    "LOADER",
    "MAPPING", "SEQUENCE", "POSE",    "INBETWN", "UPICOPS", "SPICOPS", "TRACE",
    "DISPLAY", "FILM",     "MEASURE", "REPORT",  "SCENE"};

// Which segment each group lives in, in Group order.
constexpr std::array<std::string_view, group_count> group_segments{
    "ANIMROOT", "ANIMROOT", "ANIMROOT", "ANIMROOT", "ANIMROOT", "LOAD", "LOAD",
    "MAP",      "SEQ",      "SEQ",      "SEQ",      "SEQ",      "SEQ",  "SEQ",
    "PLAY",     "FILM",     "MEASURE",  "REPORT",   "SCENE"};

// The lines and routines of each part (docs/overlays.md, "The estimates"). The data areas are
// the segments' own buffers: LOAD's card image (80), listing line (136) and two CCWs (16);
// REPORT's listing line (136) and CCWs (24).
constexpr std::array<SegmentEstimate, 9> estimates{{
    {"ANIMROOT", "", 1'320, 36, 0,
     "the control program; the array area; arrays in and out of library form; the "
     "libraries; the 1403 listing"},
    {"LOAD", "", 820, 24, 232, "the batch input: cards, statements, checks, items built and filed"},
    {"MAP", "", 260, 7, 0, "motion mapping by sub-picture names"},
    {"SEQ", "", 980, 27, 0,
     "the sequence interpreter, posing, in-betweening, UPIC and SPIC operations, tracing"},
    {"PLAY", "SEQ", 420, 12, 0, "the 2250 package, pictures shown, stored buffer loads"},
    {"FILM", "SEQ", 300, 9, 0, "the CalComp package, frames filmed on the 835"},
    {"MEASURE", "SEQ", 280, 7, 0, "measured angle tables, conversion to primary sequences"},
    {"REPORT", "", 150, 4, 160, "the job's report"},
    // Last, so that the segments before it are placed as they were (docs/overlays.md).
    {"SCENE", "SEQ", 398, 12, 0,
     "the activity interpreter: activities, envelopes, control curves, tie-down points"},
}};

} // namespace

std::string_view group_name(Group group) {
    return group_names.at(static_cast<std::size_t>(group));
}

std::span<const SegmentEstimate> segment_estimates() {
    return estimates;
}

std::uint32_t code_bytes(const SegmentEstimate& e) {
    const std::uint32_t bytes = bytes_per_line * static_cast<std::uint32_t>(e.fortran_lines) +
                                bytes_per_routine * static_cast<std::uint32_t>(e.routines);
    return (bytes + 7) / 8 * 8;
}

emu::OverlayStructure overlay_structure() {
    emu::OverlayStructure s;
    s.program = "ANIM";
    auto spec = [](const SegmentEstimate& e) {
        return emu::OverlaySegmentSpec{.name = std::string(e.name),
                                       .parent = std::string(e.father),
                                       .code_bytes = code_bytes(e),
                                       .data_bytes = e.data_bytes,
                                       .holds = std::string(e.holds)};
    };
    s.root = spec(estimates.front());
    for (std::size_t i = 1; i < estimates.size(); ++i) {
        s.segments.push_back(spec(estimates[i]));
    }
    for (std::size_t g = 0; g < group_count; ++g) {
        s.groups.push_back(
            emu::RoutineGroupSpec{std::string(group_names[g]), std::string(group_segments[g])});
    }
    return s;
}

std::uint32_t data_origin(emu::OverlaySupervisor& overlays, std::string_view segment) {
    const auto id = overlays.find(segment);
    if (!id) {
        throw std::logic_error("segment " + std::string(segment) +
                               " is not declared: the animation system's overlay structure is "
                               "not installed");
    }
    const emu::SegmentPlace place = overlays.place(*id);
    return place.origin + place.code_bytes;
}

Entry::Entry(emu::Supervisor& supervisor, Group group, std::source_location where)
    : m_call(supervisor.overlays(), static_cast<emu::GroupId>(group), where.function_name()) {}

Entry::Entry(const ArrayArea& area, Group group, std::source_location where)
    : Entry(area.supervisor(), group, where) {}

} // namespace anim
