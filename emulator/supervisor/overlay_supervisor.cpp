// The overlay supervisor; see overlay_supervisor.h.
#include "emulator/supervisor/overlay_supervisor.h"

#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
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

// A FORTRAN IV CALL and the called routine's prologue and epilogue (the standard OS/360
// linkage: LA 1,args; L 15,=V(name); BALR 14,15; STM 14,12,12(13); LR 2,13; L 13,=A(save);
// ST 2,4(13); ST 13,8(2) ... L 13,4(13); LM 2,12,28(13); L 14,12(13); MVI 12(13),X'FF'; BR 14).
constexpr std::array<OpCount, 9> call_profile{{{Op::LA, 1},
                                               {Op::L, 4},
                                               {Op::BALR, 1},
                                               {Op::STM, 1},
                                               {Op::LR, 1},
                                               {Op::ST, 2},
                                               {Op::LM, 1},
                                               {Op::MVI, 1},
                                               {Op::BCR_taken, 1}}};

std::string ebcdic_name(std::string_view name) {
    std::string padded(name);
    padded.resize(8, ' ');
    return padded;
}

} // namespace

std::span<const OpCount> call_linkage_profile() {
    return call_profile;
}

std::span<const OpCount> segment_entry_profile() {
    return enter_profile;
}

SegmentImage make_segment_image(std::string_view name, std::uint32_t code_bytes,
                                std::uint32_t data_bytes) {
    if (code_bytes < 16) {
        throw ConfigError("segment " + std::string(name) + ": " + std::to_string(code_bytes) +
                          " bytes is smaller than its 16-byte header");
    }
    SegmentImage image{std::string(name), std::vector<std::uint8_t>(code_bytes + data_bytes, 0)};
    const auto text = latin1_to_ebcdic(ebcdic_name(name));
    std::copy(text.begin(), text.end(), image.bytes.begin());
    for (int i = 0; i < 4; ++i) {
        image.bytes[8 + i] = static_cast<std::uint8_t>(code_bytes >> (24 - 8 * i));
    }
    image.bytes[15] = 16;
    // The body: a linear congruential sequence seeded from the name (any fixed rule would do;
    // this one makes two segments' bodies differ).
    std::uint32_t state = 2166136261u;
    for (const char c : name) {
        state = (state ^ static_cast<std::uint8_t>(c)) * 16777619u;
    }
    for (std::uint32_t i = 16; i < code_bytes; ++i) {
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
    supervisor.set_overlays(this);
}

OverlaySupervisor::~OverlaySupervisor() {
    m_supervisor.set_overlays(nullptr);
}

std::uint32_t OverlaySupervisor::place_segment(const OverlaySegmentSpec& spec,
                                               std::optional<SegmentId> father,
                                               std::uint32_t subtree_bytes) const {
    const std::uint32_t low =
        father ? (at(*father).origin + static_cast<std::uint32_t>(at(*father).image.bytes.size()))
               : m_origin;
    const std::uint32_t end = m_origin + m_bytes;
    auto overlays_nothing = [&](std::uint32_t a) {
        for (std::size_t i = 0; i < m_segments.size(); ++i) {
            const Segment& other = m_segments[i];
            const auto id = static_cast<SegmentId>(i);
            if (other.root || (father && on_path(id, *father))) {
                continue;
            }
            const auto other_end =
                other.origin + static_cast<std::uint32_t>(other.image.bytes.size());
            if (a < other_end && other.origin < a + spec.bytes()) {
                return false;
            }
        }
        return true;
    };
    // Candidates: the father's end, and the end of every segment placed so far, lowest first.
    std::vector<std::uint32_t> candidates{low};
    for (const Segment& other : m_segments) {
        const auto other_end = other.origin + static_cast<std::uint32_t>(other.image.bytes.size());
        if (!other.root && other_end > low) {
            candidates.push_back((other_end + 7) / 8 * 8);
        }
    }
    std::sort(candidates.begin(), candidates.end());
    for (const std::uint32_t a : candidates) {
        if (a + subtree_bytes <= end && overlays_nothing(a)) {
            return a;
        }
    }
    return low;
}

void OverlaySupervisor::install(const OverlayStructure& structure) {
    if (installed()) {
        throw ConfigError("overlay structure " + structure.program +
                          ": a structure is installed already");
    }
    const std::uint32_t root_room = m_supervisor.resident_room();
    const std::vector<std::string> problems = structure.problems(m_bytes, root_room);
    if (!problems.empty()) {
        std::string text = problems.front();
        for (std::size_t i = 1; i < problems.size(); ++i) {
            text += "; " + problems[i];
        }
        throw ConfigError(text);
    }
    // Each segment's subtree: its own bytes and its deepest son's.
    std::vector<std::uint32_t> subtree(structure.segments.size(), 0);
    for (std::size_t i = structure.segments.size(); i-- > 0;) {
        subtree[i] += structure.segments[i].bytes();
        for (std::size_t f = 0; f < i; ++f) {
            if (structure.segments[f].name == structure.segments[i].parent) {
                subtree[f] = std::max(subtree[f], subtree[i]);
            }
        }
    }
    const OverlaySegmentSpec& r = structure.root;
    Segment root{make_segment_image(r.name, r.code_bytes, r.data_bytes),
                 r.code_bytes,
                 {},
                 0,
                 true,
                 false,
                 0,
                 r.holds,
                 {}};
    root.origin = m_supervisor.allocate_resident(r.name, r.bytes());
    m_segments.push_back(std::move(root));
    m_root = static_cast<SegmentId>(m_segments.size() - 1);
    for (std::size_t i = 0; i < structure.segments.size(); ++i) {
        const OverlaySegmentSpec& spec = structure.segments[i];
        const std::optional<SegmentId> father =
            spec.parent.empty() ? std::nullopt : find(spec.parent);
        Segment seg{make_segment_image(spec.name, spec.code_bytes, spec.data_bytes),
                    spec.code_bytes,
                    father,
                    0,
                    false,
                    false,
                    0,
                    spec.holds,
                    {}};
        seg.origin = place_segment(spec, father, subtree[i]);
        m_segments.push_back(std::move(seg));
    }
    for (const RoutineGroupSpec& g : structure.groups) {
        m_groups.push_back(Group{g.name, *find(g.segment), {}});
    }
}

SegmentId OverlaySupervisor::declare(const std::string& name, std::uint32_t code_bytes,
                                     std::uint32_t data_bytes) {
    if (name.empty() || name.size() > 8) {
        throw ConfigError("segment name '" + name + "': a phase name has 1 to 8 characters");
    }
    if (find(name)) {
        throw ConfigError("segment " + name + " is declared twice");
    }
    if (code_bytes + data_bytes > m_bytes) {
        throw ConfigError("segment " + name + " (" + std::to_string(code_bytes + data_bytes) +
                          " bytes) is larger than the " + std::to_string(m_bytes) +
                          "-byte overlay area");
    }
    m_segments.push_back(Segment{make_segment_image(name, code_bytes, data_bytes),
                                 code_bytes,
                                 std::nullopt,
                                 m_origin,
                                 false,
                                 false,
                                 0,
                                 "",
                                 {}});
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

std::optional<GroupId> OverlaySupervisor::find_group(std::string_view name) const {
    for (std::size_t i = 0; i < m_groups.size(); ++i) {
        if (m_groups[i].name == name) {
            return static_cast<GroupId>(i);
        }
    }
    return std::nullopt;
}

const SegmentStats& OverlaySupervisor::stats(SegmentId segment) const {
    return at(segment).stats;
}

bool OverlaySupervisor::on_path(SegmentId upper, SegmentId lower) const {
    if (at(upper).root) {
        return true;
    }
    for (std::optional<SegmentId> s = lower; s; s = at(*s).father) {
        if (*s == upper) {
            return true;
        }
    }
    return false;
}

Ticks OverlaySupervisor::load(SegmentId segment) {
    Segment& s = at(segment);
    const auto size = static_cast<std::uint32_t>(s.image.bytes.size());
    const Ticks before = m_supervisor.now();
    // The segments this one overlays stop being resident before the area is overwritten.
    for (Segment& other : m_segments) {
        const auto other_end = other.origin + static_cast<std::uint32_t>(other.image.bytes.size());
        if (other.resident && s.origin < other_end && other.origin < s.origin + size) {
            other.resident = false;
        }
    }
    const IoResult result = m_library->read_segment(m_supervisor, s.image, s.origin);
    if (!result.ok()) {
        throw std::runtime_error("overlay segment " + s.image.name + ": reading it from " +
                                 m_library->describe() + " failed: " + result.describe());
    }
    const auto in_core = m_supervisor.storage().view(s.origin, size);
    if (!std::equal(in_core.begin(), in_core.end(), s.image.bytes.begin())) {
        throw std::runtime_error("overlay segment " + s.image.name + ": the bytes read from " +
                                 m_library->describe() + " differ from the segment");
    }
    const Ticks took = m_supervisor.now() - before;
    ++s.stats.loads;
    s.stats.load_ns += took;
    s.resident = true;
    s.verified_at = m_supervisor.storage().store_count();
    if (!s.root) {
        m_high_water = std::max(m_high_water, s.origin + size - m_origin);
        m_supervisor.core_map().set_used(m_area, m_high_water);
    }
    return took;
}

void OverlaySupervisor::verify(SegmentId segment) {
    Segment& s = at(segment);
    const CoreStorage& core = m_supervisor.storage();
    if (!core.stored_since(s.origin, s.code_bytes, s.verified_at)) {
        return;
    }
    const auto in_core = core.view(s.origin, s.code_bytes);
    const auto differs = std::mismatch(in_core.begin(), in_core.end(), s.image.bytes.begin());
    if (differs.first != in_core.end()) {
        const auto offset = static_cast<std::uint32_t>(differs.first - in_core.begin());
        throw OverlayError("overlay segment " + s.image.name + ": its code in core differs from " +
                           "its image at X'" + hex(s.origin + offset, 6) + "' (offset " +
                           std::to_string(offset) +
                           "): something was stored over it since it was loaded");
    }
    s.verified_at = core.store_count();
}

Ticks OverlaySupervisor::enter(SegmentId segment) {
    m_supervisor.charge(enter_profile);
    ++at(segment).stats.entries;
    std::vector<SegmentId> path;
    for (std::optional<SegmentId> s = segment; s; s = at(*s).father) {
        path.push_back(*s);
    }
    if (m_root && !at(segment).root) {
        path.push_back(*m_root);
    }
    Ticks took = 0;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        if (!at(*it).resident) {
            took += load(*it);
        }
    }
    for (const SegmentId s : path) {
        verify(s);
    }
    m_last_entered = segment;
    return took;
}

void OverlaySupervisor::call(GroupId group, const char* function) {
    if (static_cast<std::size_t>(group) >= m_groups.size()) {
        throw OverlayError(std::string(function) + ": routine group " +
                           std::to_string(static_cast<unsigned>(group)) +
                           " is not declared (no overlay structure is installed)");
    }
    const SegmentId segment = m_groups[static_cast<std::size_t>(group)].segment;
    if (!m_stack.empty()) {
        const SegmentId caller = m_groups[static_cast<std::size_t>(m_stack.back().group)].segment;
        if (!on_path(caller, segment) && !on_path(segment, caller)) {
            throw OverlayError("exclusive call: " + std::string(function) + " (segment " +
                               at(segment).image.name + ") called from " + m_stack.back().function +
                               " (segment " + at(caller).image.name +
                               "), which is not on its path and could be overlaid by it");
        }
    }
    m_supervisor.charge(call_profile);
    // A call to the caller's own segment or one above it on its path is a direct branch (they
    // are in core while the caller is); any other goes through the overlay supervisor.
    const bool direct =
        !m_stack.empty() &&
        on_path(segment, m_groups[static_cast<std::size_t>(m_stack.back().group)].segment);
    if (direct) {
        ++at(segment).stats.entries;
        verify(segment);
    } else {
        enter(segment);
    }
    m_stack.push_back(Frame{group, function, m_supervisor.cpu().total_ns(), 0});
}

void OverlaySupervisor::ret(bool unwinding) {
    const Frame frame = m_stack.back();
    m_stack.pop_back();
    const Ticks inclusive = m_supervisor.cpu().total_ns() - frame.cpu_at_entry;
    GroupStats& g = m_groups[static_cast<std::size_t>(frame.group)].stats;
    ++g.calls;
    g.cpu_ns += inclusive - frame.callees_ns;
    if (!m_stack.empty()) {
        m_stack.back().callees_ns += inclusive;
    }
    if (m_charge_check && !unwinding && inclusive == 0) {
        note_uncharged(frame.function);
    }
}

void OverlaySupervisor::note_uncharged(const char* function) {
    for (UnchargedReturn& u : m_uncharged) {
        if (u.function == function) {
            ++u.count;
            return;
        }
    }
    m_uncharged.push_back(UnchargedReturn{function, 1});
}

bool OverlaySupervisor::resident(SegmentId segment) const {
    return at(segment).resident;
}

std::optional<SegmentId> OverlaySupervisor::in_core() const {
    return m_last_entered && at(*m_last_entered).resident ? m_last_entered : std::nullopt;
}

std::vector<SegmentId> OverlaySupervisor::segments() const {
    std::vector<SegmentId> ids;
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        ids.push_back(static_cast<SegmentId>(i));
    }
    return ids;
}

SegmentPlace OverlaySupervisor::place(SegmentId segment) const {
    const Segment& s = at(segment);
    return SegmentPlace{.name = s.image.name,
                        .father = s.father,
                        .origin = s.origin,
                        .code_bytes = s.code_bytes,
                        .data_bytes =
                            static_cast<std::uint32_t>(s.image.bytes.size()) - s.code_bytes,
                        .root = s.root,
                        .resident = s.resident,
                        .holds = s.holds};
}

std::vector<GroupId> OverlaySupervisor::groups() const {
    std::vector<GroupId> ids;
    for (std::size_t i = 0; i < m_groups.size(); ++i) {
        ids.push_back(static_cast<GroupId>(i));
    }
    return ids;
}

const std::string& OverlaySupervisor::group_name(GroupId group) const {
    return m_groups.at(static_cast<std::size_t>(group)).name;
}

SegmentId OverlaySupervisor::group_segment(GroupId group) const {
    return m_groups.at(static_cast<std::size_t>(group)).segment;
}

const GroupStats& OverlaySupervisor::group_stats(GroupId group) const {
    return m_groups.at(static_cast<std::size_t>(group)).stats;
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
    std::string out = "  segment   origin   bytes  entries  loads  load time (ms)\n";
    char line[160];
    for (const auto& s : m_segments) {
        std::snprintf(line, sizeof line, "  %-8s %6s %7zu  %7llu  %5llu  %14s\n",
                      s.image.name.c_str(), ("X'" + hex(s.origin, 4) + "'").c_str(),
                      s.image.bytes.size(), static_cast<unsigned long long>(s.stats.entries),
                      static_cast<unsigned long long>(s.stats.loads),
                      ms_text(s.stats.load_ns).c_str());
        out += line;
    }
    return out;
}

void OverlaySupervisor::serialize(StateArchive& archive) {
    archive.tag("OVLY", 2);
    if (!m_stack.empty()) {
        throw StateError("overlay supervisor: a snapshot is taken between routines, but " +
                         std::string(m_stack.back().function) + " is running");
    }
    auto count = static_cast<std::uint32_t>(m_segments.size());
    archive.io(count);
    archive.require(count, 29);
    if (archive.loading()) {
        m_segments.assign(count, Segment{});
    }
    for (auto& segment : m_segments) {
        auto size = static_cast<std::uint32_t>(segment.image.bytes.size());
        bool has_father = segment.father.has_value();
        auto father = static_cast<std::uint16_t>(segment.father.value_or(SegmentId{}));
        archive.io(segment.image.name);
        archive.io(size);
        archive.io(segment.code_bytes);
        archive.io(has_father);
        archive.io(father);
        archive.io(segment.origin);
        archive.io(segment.root);
        archive.io(segment.resident);
        archive.io(segment.holds);
        if (archive.loading()) {
            if (segment.code_bytes > size || (has_father && father >= count)) {
                throw StateError("overlay supervisor: segment " + segment.image.name +
                                 " has a bad size or father in the snapshot");
            }
            segment.image = make_segment_image(segment.image.name, segment.code_bytes,
                                               size - segment.code_bytes);
            segment.father = has_father ? std::optional<SegmentId>(static_cast<SegmentId>(father))
                                        : std::nullopt;
            segment.verified_at = 0; // verified afresh on the next entry
        }
        archive.io(segment.stats.entries);
        archive.io(segment.stats.loads);
        archive.io(segment.stats.load_ns);
    }
    auto groups = static_cast<std::uint32_t>(m_groups.size());
    archive.io(groups);
    archive.require(groups, 17);
    if (archive.loading()) {
        m_groups.assign(groups, Group{});
    }
    for (auto& g : m_groups) {
        auto segment = static_cast<std::uint16_t>(g.segment);
        archive.io(g.name);
        archive.io(segment);
        archive.io(g.stats.calls);
        archive.io(g.stats.cpu_ns);
        if (archive.loading()) {
            if (segment >= count) {
                throw StateError("overlay supervisor: routine group " + g.name + " names segment " +
                                 std::to_string(segment) + ", but the snapshot declares " +
                                 std::to_string(count));
            }
            g.segment = static_cast<SegmentId>(segment);
        }
    }
    archive.io(m_high_water);
    bool has_root = m_root.has_value();
    archive.io(has_root);
    if (archive.loading()) {
        m_root.reset();
        for (std::size_t i = 0; i < m_segments.size(); ++i) {
            if (m_segments[i].root) {
                m_root = static_cast<SegmentId>(i);
            }
        }
        m_last_entered.reset();
    }
}

RoutineCall::RoutineCall(OverlaySupervisor& overlays, GroupId group, const char* function)
    : m_overlays(overlays), m_exceptions(std::uncaught_exceptions()) {
    m_overlays.call(group, function);
}

RoutineCall::~RoutineCall() {
    m_overlays.ret(std::uncaught_exceptions() > m_exceptions);
}

} // namespace emu
