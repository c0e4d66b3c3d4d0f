// The overlay supervisor: program segmentation as the Model 44 Programming System offered it
// (IBM C28-6810, "program segmentation"; the loading rules follow the OS/360 overlay supervisor
// reduced to one overlay region: IBM C28-6538 "Linkage Editor", "Overlay programs";
// docs/overlays.md, docs/faithfulness.md "Overlay supervisor").
// The resident part stays in core; each other segment is read from the system device into the
// overlay area when it is entered and is not already there. Each load is a real channel program
// with the device's timing, and loads are counted and timed.
// The animation code itself is host C++; a segment's bytes in core are a stand-in for its object
// code (a header and a deterministic body of the declared size), so that what core holds, and
// how long it takes to get there, are those of the real system. The code is gated by it: every
// routine's entry (RoutineCall) makes its segment resident first and verifies its code in core,
// so a routine cannot run from a segment that is not there.
#pragma once

#include "emulator/supervisor/overlay_structure.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace emu {

struct SegmentImage {
    std::string name; // a phase name: 1 to 8 characters
    std::vector<std::uint8_t> bytes;
};

// The stand-in object code of a segment: bytes 0-7 the name in EBCDIC, 8-11 the code length,
// 12-15 the entry offset (16), then a body generated from the name, so every load is checkable;
// then data_bytes of zeros, the segment's data areas as the linkage editor leaves them.
SegmentImage make_segment_image(std::string_view name, std::uint32_t code_bytes,
                                std::uint32_t data_bytes = 0);

// What a routine's call costs: the FORTRAN linkage (every call), and the overlay supervisor's
// look-up when the call goes down the tree or comes from outside any routine (docs/cost-model.md).
std::span<const OpCount> call_linkage_profile();
std::span<const OpCount> segment_entry_profile();

// A segment's code is not what was loaded (a store into it since).
class OverlayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Where segments live: the system device and the channel programs that read them.
class SegmentLibrary {
public:
    virtual ~SegmentLibrary() = default;
    virtual std::string describe() const = 0;
    // Reads the image into storage at address through the supervisor's I/O services.
    virtual IoResult read_segment(Supervisor& supervisor, const SegmentImage& image,
                                  std::uint32_t address) = 0;
};

enum class SegmentId : std::uint16_t {};
enum class GroupId : std::uint16_t {};

struct SegmentStats {
    std::uint64_t entries = 0;
    std::uint64_t loads = 0;
    Ticks load_ns = 0;
};

struct GroupStats {
    std::uint64_t calls = 0;
    Ticks cpu_ns = 0; // charged while a routine of the group ran, its callees' time excluded
};

// Where a segment sits and what it is (for reports and the overlay study).
struct SegmentPlace {
    std::string name;
    std::optional<SegmentId> father;
    std::uint32_t origin = 0;
    std::uint32_t code_bytes = 0;
    std::uint32_t data_bytes = 0;
    bool root = false;
    bool resident = false;
    std::string holds;
};

// A routine of an installed structure returned having charged nothing (checking mode).
struct UnchargedReturn {
    std::string function;
    std::uint64_t count = 0;
};

class OverlaySupervisor {
public:
    // Places the overlay area right after the resident control program.
    OverlaySupervisor(Supervisor& supervisor, SegmentLibrary& library, std::uint32_t overlay_bytes);
    ~OverlaySupervisor();
    OverlaySupervisor(const OverlaySupervisor&) = delete;
    OverlaySupervisor& operator=(const OverlaySupervisor&) = delete;

    // Link-edits a program's structure: the root in the resident region, each segment at the
    // lowest address after its father where it overlays none of the segments placed before it
    // (apart from its own fathers) and its subtree still fits the area; where there is no such
    // address, at its father's end, overlaying its brothers as the linkage editor places them.
    // Throws ConfigError listing OverlayStructure::problems (the installation checks them
    // first). One structure per installation.
    void install(const OverlayStructure& structure);
    bool installed() const { return m_root.has_value(); }

    // A segment outside the structure (a utility job's), loaded at the overlay area's origin.
    // Throws ConfigError for a duplicate or bad name, or a segment larger than the area.
    SegmentId declare(const std::string& name, std::uint32_t code_bytes,
                      std::uint32_t data_bytes = 0);
    std::optional<SegmentId> find(std::string_view name) const;
    std::optional<GroupId> find_group(std::string_view name) const;

    // Makes the segment and its path from the root resident, reading each one that is not
    // (the segments it overlays stop being resident), then verifies its code in core; returns
    // the emulated time the loads took (0 when all was in core). A segment whose code in core
    // differs from its image (something stored over it) throws OverlayError.
    Ticks enter(SegmentId segment);

    // A routine of the group is called (RoutineCall does this): the linkage is charged, the
    // group's segment entered (a call from a segment that is not on its path, which would
    // overlay the caller, throws OverlayError), and the group's CPU time counted from here.
    void call(GroupId group, const char* function);
    // It returns (unwinding: left by an exception, not counted by the checking mode).
    void ret(bool unwinding);

    // Checking mode: every routine that returns having charged nothing beyond its linkage is
    // counted by name.
    void set_charge_check(bool on) { m_charge_check = on; }
    const std::vector<UnchargedReturn>& uncharged_returns() const { return m_uncharged; }

    bool resident(SegmentId segment) const;
    // The segment entered last, while it is still resident.
    std::optional<SegmentId> in_core() const;
    // The system device from now on (the operator's IPL from a system pack, say); the segments
    // in core stay valid, since their bytes are the same whichever device read them.
    void use_library(SegmentLibrary& library) { m_library = &library; }
    SegmentLibrary& library() { return *m_library; }
    // The object code and data areas of a declared segment (for installing it on a system pack).
    const SegmentImage& image(SegmentId segment) const {
        return m_segments.at(static_cast<std::size_t>(segment)).image;
    }
    std::vector<SegmentId> segments() const;
    SegmentPlace place(SegmentId segment) const;
    const SegmentStats& stats(SegmentId segment) const;
    std::vector<GroupId> groups() const;
    const std::string& group_name(GroupId group) const;
    SegmentId group_segment(GroupId group) const;
    const GroupStats& group_stats(GroupId group) const;
    std::uint64_t total_loads() const;
    Ticks total_load_ns() const;
    std::uint32_t overlay_origin() const { return m_origin; }
    std::uint32_t overlay_bytes() const { return m_bytes; }
    // The bytes the overlay area holds at most: the deepest path's (the core map's "used").
    std::uint32_t overlay_high_water() const { return m_high_water; }
    std::string report() const;

    // The segment table (names, sizes, places, statistics) and which segments are resident; a
    // load replaces the declarations with the snapshot's, so the images are rebuilt from them.
    // A snapshot is taken between routines (the call stack is empty).
    void serialize(StateArchive& archive);

private:
    struct Segment {
        SegmentImage image;
        std::uint32_t code_bytes = 0;
        std::optional<SegmentId> father;
        std::uint32_t origin = 0;
        bool root = false;
        bool resident = false;
        std::uint64_t verified_at = 0; // the storage's store count when last verified
        std::string holds;
        SegmentStats stats;
    };
    struct Group {
        std::string name;
        SegmentId segment{};
        GroupStats stats;
    };
    struct Frame {
        GroupId group{};
        const char* function = "";
        Ticks cpu_at_entry = 0;
        Ticks callees_ns = 0;
    };

    Segment& at(SegmentId segment) { return m_segments.at(static_cast<std::size_t>(segment)); }
    const Segment& at(SegmentId segment) const {
        return m_segments.at(static_cast<std::size_t>(segment));
    }
    bool on_path(SegmentId upper, SegmentId lower) const; // upper is lower or one of its fathers
    std::uint32_t place_segment(const OverlaySegmentSpec& spec, std::optional<SegmentId> father,
                                std::uint32_t subtree_bytes) const;
    Ticks load(SegmentId segment);
    void verify(SegmentId segment);
    void note_uncharged(const char* function);

    Supervisor& m_supervisor;
    SegmentLibrary* m_library;
    std::uint32_t m_origin = 0;
    std::uint32_t m_bytes = 0;
    std::uint32_t m_high_water = 0;
    AreaId m_area{};
    std::vector<Segment> m_segments;
    std::vector<Group> m_groups;
    std::optional<SegmentId> m_root;
    std::optional<SegmentId> m_last_entered;
    std::vector<Frame> m_stack;
    bool m_charge_check = false;
    std::vector<UnchargedReturn> m_uncharged;
};

// One routine's call, for as long as it runs: OverlaySupervisor::call on construction, ret on
// destruction. Every entry point of the animation system starts with one (through the
// animation system's own wrapper, which names the group).
class RoutineCall {
public:
    RoutineCall(OverlaySupervisor& overlays, GroupId group, const char* function);
    ~RoutineCall();
    RoutineCall(const RoutineCall&) = delete;
    RoutineCall& operator=(const RoutineCall&) = delete;

private:
    OverlaySupervisor& m_overlays;
    int m_exceptions;
};

} // namespace emu
