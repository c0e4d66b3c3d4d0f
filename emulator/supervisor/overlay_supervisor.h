// The overlay supervisor: program segmentation as the Model 44 Programming System offered it
// (IBM C28-6810, "program segmentation"; the loading rules follow the OS/360 overlay supervisor
// reduced to one overlay region; docs/faithfulness.md, "Overlay supervisor").
// The resident part stays in core; each other segment is read from the system device into the
// overlay area when it is entered and is not already there. Each load is a real channel program
// with the device's timing, and loads are counted and timed.
// The animation code itself is host C++; a segment's bytes in core are a stand-in for its object
// code (a header and a deterministic body of the declared size), so that what core holds, and
// how long it takes to get there, are those of the real system.
#pragma once

#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace emu {

struct SegmentImage {
    std::string name; // a phase name: 1 to 8 characters
    std::vector<std::uint8_t> bytes;
};

// The stand-in object code of a segment: bytes 0-7 the name in EBCDIC, 8-11 the length, 12-15
// the entry offset (16), then a body generated from the name, so every load is checkable.
SegmentImage make_segment_image(std::string_view name, std::uint32_t size_bytes);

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

struct SegmentStats {
    std::uint64_t entries = 0;
    std::uint64_t loads = 0;
    Ticks load_ns = 0;
};

class OverlaySupervisor {
public:
    // Places the overlay area right after the resident control program.
    OverlaySupervisor(Supervisor& supervisor, SegmentLibrary& library, std::uint32_t overlay_bytes);

    // Throws ConfigError for a duplicate or bad name, or a segment larger than the area.
    SegmentId declare(const std::string& name, std::uint32_t size_bytes);
    std::optional<SegmentId> find(std::string_view name) const;

    // Makes the segment the one in the overlay area, reading it if needed; returns the
    // emulated time the load took (0 when it was already in core).
    Ticks enter(SegmentId segment);

    std::optional<SegmentId> in_core() const { return m_in_core; }
    // The system device from now on (the operator's IPL from a system pack, say); the segment
    // in the overlay area stays valid, since its bytes are the same whichever device read them.
    void use_library(SegmentLibrary& library) { m_library = &library; }
    SegmentLibrary& library() { return *m_library; }
    // The object code of a declared segment (for installing it on a system pack).
    const SegmentImage& image(SegmentId segment) const {
        return m_segments.at(static_cast<std::size_t>(segment)).image;
    }
    std::vector<SegmentId> segments() const;
    const SegmentStats& stats(SegmentId segment) const;
    std::uint64_t total_loads() const;
    Ticks total_load_ns() const;
    std::uint32_t overlay_origin() const { return m_origin; }
    std::uint32_t overlay_bytes() const { return m_bytes; }
    std::string report() const;

    // The segment table (names, sizes, statistics) and which segment is in core. A load
    // replaces the declarations with the snapshot's, so the images are rebuilt from them.
    void serialize(StateArchive& archive);

private:
    struct Segment {
        SegmentImage image;
        SegmentStats stats;
    };

    Supervisor& m_supervisor;
    SegmentLibrary* m_library;
    std::uint32_t m_origin = 0;
    std::uint32_t m_bytes = 0;
    AreaId m_area{};
    std::vector<Segment> m_segments;
    std::optional<SegmentId> m_in_core;
};

} // namespace emu
