// The array area of emulated core and its allocator: thesis section 4 (the core budget, "free
// core used by arrays the user indicates he no longer wants ... trim the unused portions of
// arrays and compress them to obtain a contiguous area of free core", l. 2426-2438) and the
// copy rule of R-U4 ("requires a work area for the copy operation", l. 2453). The layout is
// docs/layouts.md section 13: a chain of blocks from the area's origin, each a 24-byte block
// header (LEN, KIND, FLAGS, WIDTH, NAME A, NAME B, FRAME) before the thesis's array, walked by
// LEN. The chain in core is the directory; this class keeps no host copy of any block.
#pragma once

#include "emulator/core/error.h"
#include "emulator/cpu/cost_model.h"
#include "emulator/storage/core_storage.h"
#include "emulator/supervisor/core_map.h"
#include "emulator/supervisor/supervisor.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

// KIND, byte 4 of the block header (layouts.md section 13).
enum class ArrayKind : std::uint8_t {
    free = 0x00,
    upic = 0x01,
    spic = 0x02,
    spic_continuation = 0x03,
    angle_table = 0x04,
    sequence_table = 0x05,
    activity_table = 0x06,
    camera_table = 0x07,
    tcc = 0x08,
    acc = 0x09,
    rcc = 0x0A,
    scc = 0x0B,
    film_table = 0x0C,
    frame_set_directory = 0x0D,
    io_buffer = 0x0E,
    work_area = 0x0F,
};

// FLAGS, byte 5 of the block header.
inline constexpr std::uint8_t flag_modified = 0x80;
inline constexpr std::uint8_t flag_pinned = 0x40;
inline constexpr std::uint8_t flag_library_copy = 0x20;

inline constexpr std::uint32_t block_header_bytes = 24;

// The name an array is known by: A and B (C6 each; B blank but for a UPIC) and the frame number
// within a frame set (0 = not a frame). Kind and name together are the array's identity.
struct ArrayName {
    std::string a{};
    std::string b{};
    std::uint16_t frame = 0;
};

// A stable id of an array. It names the array, never its address, so that compaction and
// growth (which move the block) are invisible to holders.
struct ArrayHandle {
    std::uint32_t id = 0;
    friend bool operator==(ArrayHandle, ArrayHandle) = default;
};

// Misuse of the array area: an unknown handle, a duplicate or bad name, a bad size.
class ArrayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// R-U4 step 4: even after garbage collection the array does not fit. "CORE FULL".
class CoreFullError : public ArrayError {
public:
    CoreFullError(std::string array_name, std::uint32_t bytes_asked, std::uint32_t largest_free);
    const std::string& array_name() const { return m_array_name; }
    std::uint32_t bytes_asked() const { return m_bytes_asked; }

private:
    std::string m_array_name;
    std::uint32_t m_bytes_asked;
};

// One block of the chain, as read from its header in core (for reports and tests).
struct BlockInfo {
    std::uint32_t origin = 0; // the block header
    std::uint32_t length = 0; // LEN, the header included
    ArrayKind kind = ArrayKind::free;
    std::uint8_t flags = 0;
    std::uint16_t width = 0;
    std::string name; // "A.B", "A" when B is blank, "A(frame)" for a frame
    std::uint32_t used = 0;
};

struct AreaUsage {
    std::uint32_t length = 0;       // the array area
    std::uint32_t in_use = 0;       // LEN of every block that is not free
    std::uint32_t free_bytes = 0;   // LEN of every free block
    std::uint32_t largest_free = 0; // the largest free block, its header included
    std::uint32_t arrays = 0;       // blocks that are not free
    double percent_full() const { return length == 0 ? 0.0 : 100.0 * in_use / length; }
};

// The whole of core at one moment, for reports and pictures: the supervisor's map of storage,
// every block of the array area, and both printed.
struct CoreSnapshot {
    std::string when;                 // e.g. "AFTER THE LOAD"
    std::vector<emu::CoreArea> areas; // in address order
    std::uint32_t storage_bytes = 0;
    std::uint32_t array_origin = 0;
    std::uint32_t array_length = 0;
    std::vector<BlockInfo> blocks;
    AreaUsage usage{};
    std::string text; // the supervisor's map, then the array area's
};

// A move of `length` bytes from offset `from` of the old array to offset `to` of the new one
// (offsets from the start of the thesis's array, after the block header).
struct CopySegment {
    std::uint32_t from = 0;
    std::uint32_t to = 0;
    std::uint32_t length = 0;
};

// The work area of last resort (layouts.md section 13, step 3): where an array's block (its
// header and its array) is written while its grown copy is made, when core holds no work area
// large enough. The library layer supplies ANIM.WORK on the pack (animsys/library/work_dataset.h).
class WorkSpill {
public:
    virtual ~WorkSpill() = default;
    virtual void save(std::span<const std::uint8_t> block) = 0;
    virtual std::vector<std::uint8_t> restore() = 0;
};

class ArrayArea {
public:
    // The area is the core map's "array area"; it is formatted as one free block.
    explicit ArrayArea(emu::Supervisor& supervisor);
    ArrayArea(const ArrayArea&) = delete;
    ArrayArea& operator=(const ArrayArea&) = delete;

    // A new array of `bytes` bytes, zeroed, on a doubleword boundary. First fit; when nothing
    // fits the area is compacted and the search repeated; then CoreFullError. A name already
    // in core for that kind is refused (ArrayError).
    ArrayHandle allocate(ArrayKind kind, const ArrayName& name, std::uint32_t bytes,
                         std::uint16_t width);
    // Frees the block (adjacent free blocks are merged). The handle is dead afterwards.
    void free(ArrayHandle handle);
    // R-U4: copies the array into a new block of new_bytes and frees the old one. The plan says
    // which bytes go where (default: the whole old array to the same offsets); the rest of the
    // new array is zero. The handle names the new block. When old and new cannot both fit, the
    // old array goes through a reserved work area (reserve_work_area), or failing that through
    // the work spill (ANIM.WORK); without either, ArrayError, nothing lost. CoreFullError when the
    // new array cannot fit even alone; nothing is lost then.
    void grow(ArrayHandle handle, std::uint32_t new_bytes, std::span<const CopySegment> plan = {});
    // Garbage collection: unpinned blocks slide down toward the origin in address order; free
    // space in front of a pinned block stays where it is. grow and compact rewrite every SPIC
    // continuation pointer (CP, offset 4 of a KIND X'02' or X'03' array) that pointed at the
    // array of a block they moved: the only core addresses kept inside arrays (section 13).
    void compact();
    // A routine's work array (KIND X'0F'): like allocate, but its bytes are left as the block
    // held them, since the routine stores every word before it reads it, so no clearing is
    // done or charged.
    ArrayHandle allocate_work(const ArrayName& name, std::uint32_t bytes);
    // A work-area block (KIND X'0F', named *WORK) that grow may use for its copy.
    ArrayHandle reserve_work_area(std::uint32_t bytes);
    // Where grow puts the old array when no work area in core is large enough (null: nowhere,
    // and such a grow is refused with ArrayError, losing nothing). The spill outlives its use.
    void set_work_spill(WorkSpill* spill) { m_spill = spill; }
    // How many grows went through the spill (for reports and tests).
    std::uint32_t spills() const { return m_spills; }
    // The block header's WIDTH (a row width that changed, as an angle table's when a key frame
    // is added).
    void set_width(ArrayHandle handle, std::uint16_t width) {
        m_storage.store_u16(resolve(handle) + 6, width);
    }

    bool live(ArrayHandle handle) const;
    // The live array whose first byte is at array_address, if any: what a SPIC continuation
    // pointer names.
    std::optional<ArrayHandle> handle_at(std::uint32_t array_address) const;
    // The array's first byte (after the block header). Valid only until the next allocate,
    // free, grow or compact, as layouts.md section 13 says of every core address.
    std::uint32_t address(ArrayHandle handle) const { return resolve(handle) + block_header_bytes; }
    std::uint32_t block_origin(ArrayHandle handle) const { return resolve(handle); }
    std::uint32_t capacity(ArrayHandle handle) const { // LEN - 24
        return m_storage.load_u32(resolve(handle)) - block_header_bytes;
    }
    ArrayKind kind(ArrayHandle handle) const { return key_of(handle).kind; }
    std::string name(ArrayHandle handle) const { return key_text(key_of(handle)); }
    std::uint8_t flags(ArrayHandle handle) const { return m_storage.load_u8(resolve(handle) + 5); }
    void set_flags(ArrayHandle handle, std::uint8_t flags) {
        m_storage.store_u8(resolve(handle) + 5, flags);
    }

    // Every block in address order, read from core.
    std::vector<BlockInfo> blocks() const;
    AreaUsage usage() const;
    // A printed map: one line a block (name, kind, origin, size, used), then how full it is.
    std::string core_map_text() const;
    CoreSnapshot snapshot(std::string when) const;

    std::uint32_t origin() const { return m_origin; }
    std::uint32_t length() const { return m_length; }
    emu::CoreStorage& storage() { return m_storage; }
    const emu::CoreStorage& storage() const { return m_storage; }
    // The supervisor is not part of the area: a const area still reaches it.
    emu::Supervisor& supervisor() const { return m_supervisor; }

    // What the 360 executes to move `bytes` bytes from `from` to `to` (no MVC on the Model 44:
    // a fullword L/ST loop, halfwords where the two are not fullword-aligned alike), and to
    // clear `bytes` bytes at `address`. Documented in array_area.cpp.
    static std::vector<emu::OpCount> copy_profile(std::uint32_t from, std::uint32_t to,
                                                  std::uint32_t bytes);
    static std::vector<emu::OpCount> clear_profile(std::uint32_t address, std::uint32_t bytes);

private:
    struct Key {
        ArrayKind kind = ArrayKind::free;
        std::array<std::uint8_t, 6> a{};
        std::array<std::uint8_t, 6> b{};
        std::uint16_t frame = 0;
        bool live = false;
    };

    // A SPIC array's CP and the array it names, as handle ids (stable across moves).
    struct ContinuationLink {
        std::uint32_t holder = 0;
        std::uint32_t target = 0;
    };

    std::uint32_t find_block(const Key& key) const;              // 0 when not in core
    std::uint32_t handle_id_of_block(std::uint32_t block) const; // 0 when none
    std::vector<ContinuationLink> continuation_links();
    void restore_continuation_links(const std::vector<ContinuationLink>& links);
    std::uint32_t resolve(ArrayHandle handle) const;
    const Key& key_of(ArrayHandle handle) const;
    std::uint32_t first_fit(std::uint32_t block_bytes) const;
    std::uint32_t take(std::uint32_t block, std::uint32_t block_bytes);
    void write_header(std::uint32_t block, std::uint32_t length, const Key& key, std::uint8_t flags,
                      std::uint16_t width);
    void coalesce();
    std::uint32_t largest_free_after_compaction(std::uint32_t also_free) const;
    void move_bytes(std::uint32_t from, std::uint32_t to, std::uint32_t bytes);
    void spill_and_regrow(std::uint32_t old_block, std::uint32_t old_capacity, std::uint32_t need,
                          const Key& temp, const Key& key, std::span<const CopySegment> plan,
                          const std::vector<ContinuationLink>& links);
    // grow's steps: a *WORK work area that holds a copy of `capacity` bytes (its id, or 0);
    // the new block filled from `source` by the plan, the old one (if any) freed.
    std::uint32_t work_area_for(std::uint32_t capacity) const;
    void fill_grown(std::uint32_t new_block, std::uint32_t source, std::uint32_t old_block,
                    const Key& key, std::span<const CopySegment> plan);
    ArrayHandle place(ArrayKind kind, const ArrayName& name, std::uint32_t bytes,
                      std::uint16_t width, bool clear);
    std::uint32_t charged_name_search(const Key& key);
    std::uint32_t charged_first_fit(std::uint32_t block_bytes);
    void clear_bytes(std::uint32_t address, std::uint32_t bytes);
    void update_core_map();
    BlockInfo info_at(std::uint32_t block) const;
    std::uint32_t used_bytes(std::uint32_t block, ArrayKind kind, std::uint32_t length,
                             std::uint16_t width) const;
    std::string key_text(const Key& key) const;

    emu::Supervisor& m_supervisor;
    emu::CoreStorage& m_storage;
    emu::AreaId m_area_id{};
    std::uint32_t m_origin = 0;
    std::uint32_t m_length = 0;
    // Handle id -> the array's identity (kind and names, which are also in its block header in
    // core). Only identities are kept here, never addresses or contents.
    std::vector<Key> m_keys;
    WorkSpill* m_spill = nullptr;
    std::uint32_t m_spills = 0;
};

// C6: one to six EBCDIC characters padded with X'40' (layouts.md sections 0 and 1). A name
// longer than six characters is refused: "NAME xxxxxxxx IS LONGER THAN 6 CHARACTERS".
std::array<std::uint8_t, 6> c6_name(std::string_view name, bool system_name_allowed = false);
std::string c6_text(std::span<const std::uint8_t> c6);

const char* array_kind_name(ArrayKind kind);

} // namespace anim
