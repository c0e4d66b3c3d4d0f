// The frame-set item: thesis l. 2614-2616, 2870-2876 (R-Q3, R-Q4) and docs/layouts.md section 6,
// with the SPIC array of section 3 for the shared tree and the UPIC array of section 2 for the
// frames. The directory lives in core (layouts.md section 13, KIND X'0D'); the frames are read
// into arrays of their own by their offsets, so the directory is checked before it is stored and
// a whole item can be checked before any of it is used.
#include "animsys/core/frame_set.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/upic_array.h"
#include "emulator/core/error.h"

namespace anim {

namespace {

constexpr std::uint32_t spic_row = 16;
constexpr std::uint8_t spic_upic_in_item = 0x03;

[[noreturn]] void bad(const std::string& what, const std::string& where,
                      const std::string& problem) {
    throw emu::InputError(what + ": " + where + ": " + problem);
}

// The directory's fields against each other and against the item's length (when known).
void check_directory(std::span<const std::uint8_t> bytes, const std::string& what,
                     bool whole_item) {
    if (bytes.size() < 12) {
        bad(what, "header", std::to_string(bytes.size()) + " bytes is shorter than a directory");
    }
    const std::uint32_t nf = get_u16(bytes, 0);
    const std::uint16_t kind = get_u16(bytes, 2);
    const std::uint32_t len = get_u32(bytes, 4);
    if (nf < 1) {
        bad(what, "header, NF", "a frame set has one frame or more");
    }
    if (kind != 1 && kind != 2) {
        bad(what, "header, KIND",
            std::to_string(kind) + " is neither 1 (unstructured) nor 2 (structured)");
    }
    const std::uint32_t directory = 8 + 4 * nf;
    if (whole_item && bytes.size() != len) {
        bad(what, "header, LEN",
            std::to_string(len) + " where the item is " + std::to_string(bytes.size()) + " bytes");
    }
    if (!whole_item && bytes.size() != directory) {
        bad(what, "header, NF",
            std::to_string(nf) + " frames need a " + std::to_string(directory) +
                "-byte directory; there are " + std::to_string(bytes.size()) + " bytes");
    }
    if (len < directory + nf) {
        bad(what, "header, LEN",
            std::to_string(len) + " bytes cannot hold " + std::to_string(nf) + " frames");
    }
    std::uint32_t previous = 0;
    for (std::uint32_t k = 1; k <= nf; ++k) {
        const std::uint32_t off = get_u32(bytes, 4 + 4 * k);
        const std::string field = "OFF(" + std::to_string(k) + ")";
        if (k == 1 && kind == 1 && off != directory) {
            bad(what, field,
                std::to_string(off) + " where frame 1 follows the directory at " +
                    std::to_string(directory));
        }
        if (k == 1 && kind == 2 && off <= directory) {
            bad(what, field, std::to_string(off) + " leaves no room for the shared tree");
        }
        if (k > 1 && off <= previous) {
            bad(what, field,
                std::to_string(off) + " is not after OFF(" + std::to_string(k - 1) + ") " +
                    std::to_string(previous));
        }
        if (off >= len) {
            bad(what, field,
                std::to_string(off) + " is not inside the item's " + std::to_string(len) +
                    " bytes");
        }
        previous = off;
    }
}

// A SPIC array in library form at the start of `bytes` (layouts.md section 3); returns its
// length and counts its X'03' nodes.
std::uint32_t check_tree(std::span<const std::uint8_t> bytes, const std::string& what,
                         const std::string& where, int& upic_nodes,
                         charges::ItemExamined& examined) {
    ++examined.trees;
    if (bytes.size() < spic_row) {
        bad(what, where, "no room for a SPIC header row");
    }
    const std::uint32_t na = get_u16(bytes, 0);
    const std::uint32_t nu = get_u16(bytes, 2);
    if (nu < 2 || nu > na) {
        bad(what, where + ", NU", std::to_string(nu) + " is not 2 to NA " + std::to_string(na));
    }
    if (get_u32(bytes, 4) != 0) {
        bad(what, where + ", CP", "a continuation pointer is 0 in a library item");
    }
    if (nu * spic_row > bytes.size()) {
        bad(what, where + ", NU", std::to_string(nu) + " rows run past the frame");
    }
    upic_nodes = 0;
    for (std::uint32_t r = 2; r <= nu; ++r) {
        ++examined.tree_rows;
        const std::uint8_t kind = bytes[(r - 1) * spic_row + 14];
        if (kind == spic_upic_in_item) {
            ++upic_nodes;
        } else if (kind != 0x01 && kind != 0x02 && kind != 0xFF) {
            bad(what, where + " row " + std::to_string(r) + ", KIND",
                std::to_string(kind) + ": a frame set's tree has nodes X'03', labels X'01', " +
                    "prefix rows X'02' and free rows X'FF'");
        }
    }
    return nu * spic_row;
}

// One UPIC array in library form at the start of `bytes`; returns its length.
std::uint32_t check_upic(std::span<const std::uint8_t> bytes, const std::string& what,
                         const std::string& where, charges::ItemExamined& examined) {
    if (bytes.size() < 20) {
        bad(what, where, "no room for a UPIC array");
    }
    const std::uint32_t length = std::uint32_t{get_u16(bytes, 2)} * upic_row_bytes;
    if (length > bytes.size()) {
        bad(what, where + ", NU", std::to_string(get_u16(bytes, 2)) + " rows run past the frame");
    }
    UpicArray::check_item(bytes.first(length), ArrayKind::upic, what + ": " + where);
    ++examined.arrays;
    examined.upic_rows += length / upic_row_bytes - 1;
    return length;
}

} // namespace

std::vector<std::uint8_t>
FrameSetDirectory::directory_bytes(FrameSetKind kind, std::uint32_t tree_bytes,
                                   std::span<const std::uint32_t> frame_bytes) {
    const std::size_t nf = frame_bytes.size();
    if (nf < 1 || nf > 32'767) {
        throw ArrayError("a frame set has 1 to 32767 frames, not " + std::to_string(nf));
    }
    if ((kind == FrameSetKind::unstructured) != (tree_bytes == 0)) {
        throw ArrayError("a structured frame set has a shared tree; an unstructured one has none");
    }
    std::vector<std::uint8_t> bytes(8 + 4 * nf, 0);
    put_u16(bytes, 0, static_cast<std::uint16_t>(nf));
    put_u16(bytes, 2, static_cast<std::uint16_t>(kind));
    std::uint64_t off = bytes.size() + tree_bytes;
    for (std::size_t k = 0; k < nf; ++k) {
        if (frame_bytes[k] == 0) {
            throw ArrayError("frame " + std::to_string(k + 1) + " of a frame set is empty");
        }
        put_u32(bytes, 8 + 4 * k, static_cast<std::uint32_t>(off));
        off += frame_bytes[k];
    }
    if (off > 0xFFFF'FFFFU) {
        throw ArrayError("a frame set item is longer than a fullword LEN");
    }
    put_u32(bytes, 4, static_cast<std::uint32_t>(off));
    return bytes;
}

FrameSetDirectory FrameSetDirectory::create(ArrayArea& area, std::string_view name,
                                            FrameSetKind kind, std::uint32_t tree_bytes,
                                            std::span<const std::uint32_t> frame_bytes) {
    const Entry called(area, Group::array_io);
    const std::vector<std::uint8_t> bytes = directory_bytes(kind, tree_bytes, frame_bytes);
    const ArrayHandle handle =
        area.allocate(ArrayKind::frame_set_directory, {.a = std::string(name), .b = "", .frame = 0},
                      static_cast<std::uint32_t>(bytes.size()), 4);
    area.storage().store_bytes(area.address(handle), bytes);
    return {area, handle};
}

FrameSetDirectory::FrameSetDirectory(ArrayArea& area, ArrayHandle handle)
    : m_area(&area), m_handle(handle) {
    if (area.kind(handle) != ArrayKind::frame_set_directory) {
        throw ArrayError("array " + area.name(handle) + " is not a frame-set directory");
    }
}

FrameSetDirectory FrameSetDirectory::load(ArrayArea& area, std::string_view name,
                                          std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const std::string what = "frame set " + std::string(name);
    (void)c6_field(name, false, what, "name");
    check_directory(bytes, what, false);
    const std::uint32_t directory = 8U + 4U * get_u16(bytes, 0);
    const ArrayHandle handle =
        area.allocate(ArrayKind::frame_set_directory, {.a = std::string(name), .b = "", .frame = 0},
                      directory, 4);
    // The directory's bytes come through the library's I/O buffer: the move into the array.
    charges::copy_in(area, directory);
    area.storage().store_bytes(area.address(handle), bytes.first(directory));
    area.set_flags(handle, flag_library_copy);
    return {area, handle};
}

charges::ItemExamined FrameSetDirectory::check_item(std::string_view name,
                                                    std::span<const std::uint8_t> item) {
    const std::string what = "frame set " + std::string(name);
    charges::ItemExamined examined;
    check_directory(item, what, true);
    const std::uint32_t nf = get_u16(item, 0);
    const auto kind = static_cast<FrameSetKind>(get_u16(item, 2));
    const std::uint32_t directory = 8 + 4 * nf;
    int shared_nodes = 0;
    if (kind == FrameSetKind::structured) {
        const std::uint32_t tree_end = get_u32(item, 8);
        const std::uint32_t tree = check_tree(item.subspan(directory, tree_end - directory), what,
                                              "shared tree", shared_nodes, examined);
        if (directory + tree != tree_end) {
            bad(what, "shared tree",
                "the SPIC array's " + std::to_string(tree) + " bytes do not fill the " +
                    std::to_string(tree_end - directory) + " bytes before frame 1");
        }
    }
    for (std::uint32_t k = 1; k <= nf; ++k) {
        const std::uint32_t off = get_u32(item, 4 + 4 * k);
        const std::uint32_t end = k < nf ? get_u32(item, 8 + 4 * k) : get_u32(item, 4);
        const auto frame = item.subspan(off, end - off);
        const std::string where = "frame " + std::to_string(k);
        ++examined.frames;
        std::uint32_t used = 0;
        if (kind == FrameSetKind::unstructured) {
            used = check_upic(frame, what, where, examined);
        } else {
            if (frame.size() < 4) {
                bad(what, where, "no room for the frame header");
            }
            const FrameHeader header{get_u16(frame, 0), get_u16(frame, 2)};
            if (header.tree > 1) {
                bad(what, where + ", TREE", std::to_string(header.tree) + " is neither 0 nor 1");
            }
            used = 4;
            ++examined.headers;
            int nodes = shared_nodes;
            if (header.tree == 1) {
                used += check_tree(frame.subspan(used), what, where + " tree", nodes, examined);
            }
            if (header.nup != nodes) {
                bad(what, where + ", NUP",
                    std::to_string(header.nup) + " where the tree has " + std::to_string(nodes) +
                        " UPIC nodes");
            }
            for (int u = 1; u <= header.nup; ++u) {
                used += check_upic(frame.subspan(used), what, where + " UPIC " + std::to_string(u),
                                   examined);
            }
        }
        if (used != frame.size()) {
            bad(what, where,
                "its arrays take " + std::to_string(used) + " of its " +
                    std::to_string(frame.size()) + " bytes");
        }
    }
    return examined;
}

std::uint32_t FrameSetDirectory::word(std::uint32_t offset) const {
    return m_area->storage().load_u32(m_area->address(m_handle) + offset);
}

std::uint16_t FrameSetDirectory::frame_count() const {
    return m_area->storage().load_u16(m_area->address(m_handle));
}

FrameSetKind FrameSetDirectory::kind() const {
    return static_cast<FrameSetKind>(m_area->storage().load_u16(m_area->address(m_handle) + 2));
}

std::uint32_t FrameSetDirectory::item_length() const {
    return word(4);
}

std::uint32_t FrameSetDirectory::frame_offset(int k) const {
    if (k < 1 || k > frame_count()) {
        throw ArrayError("frame set " + m_area->name(m_handle) + " has no frame " +
                         std::to_string(k) + " (frames 1-" + std::to_string(frame_count()) + ")");
    }
    return word(4U + 4U * static_cast<std::uint32_t>(k));
}

std::uint32_t FrameSetDirectory::frame_length(int k) const {
    const std::uint32_t end = k < frame_count() ? frame_offset(k + 1) : item_length();
    return end - frame_offset(k);
}

std::uint32_t FrameSetDirectory::tree_length() const {
    return frame_offset(1) - tree_offset();
}

std::vector<std::uint8_t> FrameSetDirectory::item_bytes() const {
    const auto view = m_area->storage().view(m_area->address(m_handle), tree_offset());
    return {view.begin(), view.end()};
}

} // namespace anim
