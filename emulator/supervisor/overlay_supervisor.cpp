// The overlay supervisor; see overlay_supervisor.h.
#include "emulator/supervisor/overlay_supervisor.h"

#include "emulator/core/error.h"
#include "emulator/core/time_text.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace emu {

namespace {

// Supervisor path for entering a segment: look up the segment table, compare, branch
// (reconstructed, like the other supervisor profiles).
constexpr std::array<OpCount, 4> enter_profile{
    {{Op::L, 3}, {Op::CR, 2}, {Op::BC_taken, 2}, {Op::BALR, 1}}};

std::string ebcdic_name(std::string_view name) {
    std::string padded(name);
    padded.resize(8, ' ');
    return padded;
}

} // namespace

SegmentImage make_segment_image(std::string_view name, std::uint32_t size_bytes) {
    if (size_bytes < 16) {
        throw ConfigError("segment " + std::string(name) + ": " + std::to_string(size_bytes) +
                          " bytes is smaller than its 16-byte header");
    }
    SegmentImage image{std::string(name), std::vector<std::uint8_t>(size_bytes, 0)};
    const auto text = latin1_to_ebcdic(ebcdic_name(name));
    std::copy(text.begin(), text.end(), image.bytes.begin());
    for (int i = 0; i < 4; ++i) {
        image.bytes[8 + i] = static_cast<std::uint8_t>(size_bytes >> (24 - 8 * i));
    }
    image.bytes[15] = 16;
    // The body: a linear congruential sequence seeded from the name (any fixed rule would do;
    // this one makes two segments' bodies differ).
    std::uint32_t state = 2166136261u;
    for (const char c : name) {
        state = (state ^ static_cast<std::uint8_t>(c)) * 16777619u;
    }
    for (std::uint32_t i = 16; i < size_bytes; ++i) {
        state = state * 1103515245u + 12345u;
        image.bytes[i] = static_cast<std::uint8_t>(state >> 16);
    }
    return image;
}

OverlaySupervisor::OverlaySupervisor(Supervisor& supervisor, SegmentLibrary& library,
                                     std::uint32_t overlay_bytes)
    : m_supervisor(supervisor), m_library(&library) {
    m_origin = supervisor.config().resident_bytes;
    m_bytes = (overlay_bytes + 7) / 8 * 8;
    m_area = supervisor.core_map().add(CoreArea{.name = "overlay area",
                                                .kind = CoreAreaKind::overlay,
                                                .origin = m_origin,
                                                .length = m_bytes,
                                                .used = 0});
}

SegmentId OverlaySupervisor::declare(const std::string& name, std::uint32_t size_bytes) {
    if (name.empty() || name.size() > 8) {
        throw ConfigError("segment name '" + name + "': a phase name has 1 to 8 characters");
    }
    if (find(name)) {
        throw ConfigError("segment " + name + " is declared twice");
    }
    if (size_bytes > m_bytes) {
        throw ConfigError("segment " + name + " (" + std::to_string(size_bytes) +
                          " bytes) is larger than the " + std::to_string(m_bytes) +
                          "-byte overlay area");
    }
    m_segments.push_back(Segment{make_segment_image(name, size_bytes), {}});
    return static_cast<SegmentId>(m_segments.size() - 1);
}

std::optional<SegmentId> OverlaySupervisor::find(std::string_view name) const {
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        if (m_segments[i].image.name == name) {
            return static_cast<SegmentId>(i);
        }
    }
    return std::nullopt;
}

const SegmentStats& OverlaySupervisor::stats(SegmentId segment) const {
    return m_segments.at(static_cast<std::size_t>(segment)).stats;
}

Ticks OverlaySupervisor::enter(SegmentId segment) {
    Segment& s = m_segments.at(static_cast<std::size_t>(segment));
    m_supervisor.charge(enter_profile);
    ++s.stats.entries;
    if (m_in_core == segment) {
        return 0;
    }
    const Ticks before = m_supervisor.now();
    m_in_core.reset(); // the area is being overwritten
    const IoResult result = m_library->read_segment(m_supervisor, s.image, m_origin);
    if (!result.ok()) {
        throw std::runtime_error("overlay segment " + s.image.name + ": reading it from " +
                                 m_library->describe() + " failed: " + result.describe());
    }
    const auto in_core =
        m_supervisor.storage().view(m_origin, static_cast<std::uint32_t>(s.image.bytes.size()));
    if (!std::equal(in_core.begin(), in_core.end(), s.image.bytes.begin())) {
        throw std::runtime_error("overlay segment " + s.image.name + ": the bytes read from " +
                                 m_library->describe() + " differ from the segment");
    }
    const Ticks took = m_supervisor.now() - before;
    ++s.stats.loads;
    s.stats.load_ns += took;
    m_in_core = segment;
    m_supervisor.core_map().set_used(m_area, static_cast<std::uint32_t>(s.image.bytes.size()));
    return took;
}

std::vector<SegmentId> OverlaySupervisor::segments() const {
    std::vector<SegmentId> ids;
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        ids.push_back(static_cast<SegmentId>(i));
    }
    return ids;
}

std::uint64_t OverlaySupervisor::total_loads() const {
    std::uint64_t n = 0;
    for (const auto& s : m_segments) {
        n += s.stats.loads;
    }
    return n;
}

Ticks OverlaySupervisor::total_load_ns() const {
    Ticks n = 0;
    for (const auto& s : m_segments) {
        n += s.stats.load_ns;
    }
    return n;
}

std::string OverlaySupervisor::report() const {
    std::string out = "  segment   bytes  entries  loads  load time (ms)\n";
    char line[128];
    for (const auto& s : m_segments) {
        std::snprintf(line, sizeof line, "  %-8s %6zu  %7llu  %5llu  %14s\n", s.image.name.c_str(),
                      s.image.bytes.size(), static_cast<unsigned long long>(s.stats.entries),
                      static_cast<unsigned long long>(s.stats.loads),
                      ms_text(s.stats.load_ns).c_str());
        out += line;
    }
    return out;
}

void OverlaySupervisor::serialize(StateArchive& archive) {
    archive.tag("OVLY", 1);
    auto count = static_cast<std::uint32_t>(m_segments.size());
    archive.io(count);
    archive.require(count, 29);
    if (archive.loading()) {
        m_segments.assign(count, Segment{});
    }
    for (auto& segment : m_segments) {
        auto size = static_cast<std::uint32_t>(segment.image.bytes.size());
        archive.io(segment.image.name);
        archive.io(size);
        if (archive.loading()) {
            segment.image = make_segment_image(segment.image.name, size);
        }
        archive.io(segment.stats.entries);
        archive.io(segment.stats.loads);
        archive.io(segment.stats.load_ns);
    }
    bool loaded = m_in_core.has_value();
    auto in_core = static_cast<std::uint16_t>(m_in_core.value_or(SegmentId{}));
    archive.io(loaded);
    archive.io(in_core);
    if (archive.loading()) {
        if (loaded && in_core >= m_segments.size()) {
            throw StateError("overlay supervisor: segment " + std::to_string(in_core) +
                             " in core, but the snapshot declares " +
                             std::to_string(m_segments.size()));
        }
        m_in_core =
            loaded ? std::optional<SegmentId>(static_cast<SegmentId>(in_core)) : std::nullopt;
    }
}

} // namespace emu
