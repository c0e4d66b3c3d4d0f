// The tests' builder of an unstructured frame set's library item (docs/layouts.md section 6,
// animsys/core/frame_set.h): the directory of the frames' lengths, then each frame's UPIC item.
#pragma once

#include "animsys/core/frame_set.h"

#include <cstdint>
#include <vector>

namespace anim::test {

inline std::vector<std::uint8_t>
unstructured_frame_set(const std::vector<std::vector<std::uint8_t>>& frames) {
    std::vector<std::uint32_t> lengths;
    for (const auto& f : frames) {
        lengths.push_back(static_cast<std::uint32_t>(f.size()));
    }
    std::vector<std::uint8_t> item =
        FrameSetDirectory::directory_bytes(FrameSetKind::unstructured, 0, lengths);
    for (const auto& f : frames) {
        item.insert(item.end(), f.begin(), f.end());
    }
    return item;
}

} // namespace anim::test
