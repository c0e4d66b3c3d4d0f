// The frame-set item and its directory in core: thesis chapter 3 section C (l. 2614-2616,
// 2870-2876: "a set of completed pictures" residing in the picture libraries, reached through the
// frame-set index; R-Q3 SA, SPSS, SPSB; R-Q4) and docs/layouts.md section 6. The item is H NF, H
// KIND (1 unstructured, 2 structured), F LEN, F OFF(k) for k = 1..NF, then (kind 2) the shared
// tree, then the frames. In core only the directory, the item's first 8 + 4 NF bytes, is kept as an
// array (ArrayKind::frame_set_directory, layouts.md section 13), so that frame k is read on its
// own.
#pragma once

#include "animsys/core/core_charges.h"
#include "animsys/core/row_table.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

enum class FrameSetKind : std::uint16_t { unstructured = 1, structured = 2 };

// A structured frame's 4-byte header: TREE 0 = the shared tree, 1 = its own SPIC array follows;
// NUP, the UPIC arrays that follow.
struct FrameHeader {
    std::uint16_t tree = 0;
    std::uint16_t nup = 0;
    friend bool operator==(const FrameHeader&, const FrameHeader&) = default;
};

class FrameSetDirectory {
public:
    // The directory of an item whose shared tree is `tree_bytes` long (0 for kind 1) and whose
    // frames are `frame_bytes` long, in order (one or more frames).
    static std::vector<std::uint8_t> directory_bytes(FrameSetKind kind, std::uint32_t tree_bytes,
                                                     std::span<const std::uint32_t> frame_bytes);
    static FrameSetDirectory create(ArrayArea& area, std::string_view name, FrameSetKind kind,
                                    std::uint32_t tree_bytes,
                                    std::span<const std::uint32_t> frame_bytes);
    FrameSetDirectory(ArrayArea& area, ArrayHandle handle);
    // The directory bytes (8 + 4 NF, as read from the item's first block) into core; NF, KIND,
    // LEN and the offsets are checked first (emu::InputError naming the set and the field).
    static FrameSetDirectory load(ArrayArea& area, std::string_view name,
                                  std::span<const std::uint8_t> bytes);
    // A whole item checked: its directory, the shared tree (a SPIC array whose UPIC nodes are
    // KIND X'03', CP 0), and every frame (kind 1: one UPIC array; kind 2: the frame header, its
    // own tree when TREE = 1, and NUP UPIC arrays, NUP the tree's X'03' nodes), each array
    // exactly filling its place. emu::InputError naming the set, the frame and the field.
    // Returns what was examined, for the caller running as the animation system to charge
    // (charges::item_check).
    static charges::ItemExamined check_item(std::string_view name,
                                            std::span<const std::uint8_t> item);

    ArrayHandle handle() const { return m_handle; }
    std::uint16_t frame_count() const; // NF
    FrameSetKind kind() const;
    std::uint32_t item_length() const; // LEN
    // Frame k (1 first): its offset from the start of the item, and its length.
    std::uint32_t frame_offset(int k) const;
    std::uint32_t frame_length(int k) const;
    std::uint32_t tree_offset() const { return 8U + 4U * frame_count(); }
    std::uint32_t tree_length() const; // 0 for kind 1
    // The library form of the directory: the item's first 8 + 4 NF bytes.
    std::vector<std::uint8_t> item_bytes() const;

private:
    std::uint32_t word(std::uint32_t offset) const;

    ArrayArea* m_area;
    ArrayHandle m_handle;
};

} // namespace anim
