// A program's overlay structure, as the OS/360 linkage editor's OVERLAY statements describe one
// region of it (IBM C28-6538, "Linkage Editor", "Overlay programs": a root segment that stays in
// core and a tree of segments, each loaded when it is entered, a segment's path from the root
// kept in core while it runs). The Model 44 Programming System's "program segmentation"
// (C28-6810) is not described in more detail than that, so this is the OS/360 rule reduced to
// one region (docs/overlays.md).
//
// The structure is plain data, so that the installation can refuse one that cannot fit before
// anything runs, and so that the animation system (which owns its structure) and the emulator
// (which loads it) share nothing but this description.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emu {

struct OverlaySegmentSpec {
    std::string name;   // a phase name: 1 to 8 characters
    std::string parent; // empty: the root's son, loaded at the overlay area's origin
    // The object code (verified on every entry) and the segment's own data areas after it
    // (FORTRAN locals and buffers, written while the segment runs, so not verified).
    std::uint32_t code_bytes = 0;
    std::uint32_t data_bytes = 0;
    std::string holds; // one line: what the segment holds
    std::uint32_t bytes() const { return code_bytes + data_bytes; }
};

// A group of routines, the unit the report charges CPU time to; each lives in one segment.
struct RoutineGroupSpec {
    std::string name;
    std::string segment; // the root's name or a segment's
};

struct OverlayStructure {
    std::string program;     // "ANIM"
    OverlaySegmentSpec root; // the resident part; its parent is ignored
    std::vector<OverlaySegmentSpec> segments;
    std::vector<RoutineGroupSpec> groups;

    bool empty() const { return root.name.empty() && segments.empty(); }
    // The bytes the overlay area needs: the longest path from the root's sons down (each
    // segment starts where its father ends).
    std::uint32_t longest_path_bytes() const;
    // That path's names, "SEQ > PLAY".
    std::string longest_path() const;
    // Every problem (names, parents, a father declared after its son, group segments), each a
    // sentence naming the segment or group; then whether the root fits root_room and the
    // longest path the overlay area.
    std::vector<std::string> problems(std::uint32_t overlay_bytes, std::uint32_t root_room) const;
};

} // namespace emu
