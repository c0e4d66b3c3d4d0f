// The overlay structure's checks; see overlay_structure.h.
#include "emulator/supervisor/overlay_structure.h"

#include <algorithm>
#include <set>

namespace emu {

namespace {

// Segment i's path from the root's son down to it, as indexes (a bad father ends it; a loop of
// fathers is cut where it would repeat).
std::vector<std::size_t> path_of(const OverlayStructure& s, std::size_t i) {
    std::vector<std::size_t> path;
    std::set<std::size_t> seen;
    for (std::size_t at = i; seen.insert(at).second;) {
        path.insert(path.begin(), at);
        const std::string& parent = s.segments[at].parent;
        const auto father =
            std::find_if(s.segments.begin(), s.segments.end(),
                         [&](const OverlaySegmentSpec& f) { return f.name == parent; });
        if (parent.empty() || father == s.segments.end()) {
            break;
        }
        at = static_cast<std::size_t>(father - s.segments.begin());
    }
    return path;
}

// Bytes from the overlay origin to the end of segment i (its fathers' sizes and its own).
std::uint32_t path_end(const OverlayStructure& s, std::size_t i) {
    std::uint32_t end = 0;
    for (const std::size_t at : path_of(s, i)) {
        end += s.segments[at].bytes();
    }
    return end;
}

std::string path_names(const OverlayStructure& s, std::size_t i) {
    std::string text;
    for (const std::size_t at : path_of(s, i)) {
        text += (text.empty() ? "" : " > ") + s.segments[at].name;
    }
    return text;
}

std::size_t longest_index(const OverlayStructure& s) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < s.segments.size(); ++i) {
        if (path_end(s, i) > path_end(s, best)) {
            best = i;
        }
    }
    return best;
}

} // namespace

std::uint32_t OverlayStructure::longest_path_bytes() const {
    return segments.empty() ? 0 : path_end(*this, longest_index(*this));
}

std::string OverlayStructure::longest_path() const {
    return segments.empty() ? std::string() : path_names(*this, longest_index(*this));
}

std::vector<std::string> OverlayStructure::problems(std::uint32_t overlay_bytes,
                                                    std::uint32_t root_room) const {
    std::vector<std::string> out;
    const std::string who = "overlay structure " + program + ": ";
    std::set<std::string> names;
    auto check_name = [&](const OverlaySegmentSpec& seg) {
        if (seg.name.empty() || seg.name.size() > 8) {
            out.push_back(who + "segment '" + seg.name + "': a phase name has 1 to 8 characters");
        } else if (!names.insert(seg.name).second) {
            out.push_back(who + "segment " + seg.name + " is declared twice");
        }
        if (seg.code_bytes < 16) {
            out.push_back(who + "segment " + seg.name + ": " + std::to_string(seg.code_bytes) +
                          " bytes of code is smaller than its 16-byte header");
        }
    };
    check_name(root);
    for (const OverlaySegmentSpec& seg : segments) {
        check_name(seg);
        if (!seg.parent.empty() && (seg.parent == root.name || !names.contains(seg.parent))) {
            out.push_back(who + "segment " + seg.name + ": its father " + seg.parent +
                          (seg.parent == root.name
                               ? " is the root (leave the father empty for the root's sons)"
                               : " is not declared before it"));
        }
    }
    for (const RoutineGroupSpec& group : groups) {
        if (!names.contains(group.segment)) {
            out.push_back(who + "routine group " + group.name + ": segment " + group.segment +
                          " is not declared");
        }
    }
    if (root.bytes() > root_room) {
        out.push_back(who + "the root segment " + root.name + " (" + std::to_string(root.bytes()) +
                      " bytes) does not fit the " + std::to_string(root_room) +
                      " bytes left in the resident region");
    }
    if (longest_path_bytes() > overlay_bytes) {
        out.push_back(who + "the path " + longest_path() + " needs " +
                      std::to_string(longest_path_bytes()) + " bytes; the overlay area has " +
                      std::to_string(overlay_bytes));
    }
    return out;
}

} // namespace emu
