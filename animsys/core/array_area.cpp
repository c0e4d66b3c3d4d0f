// The array area's allocator: thesis section 4 (l. 2426-2453, the memory-management paragraph and
// the work area of the copy rule) and docs/layouts.md section 13 (block header, first fit,
// merging, growth by copying, garbage collection). Every block header is read and written in
// emulated core; every byte moved is moved in CoreStorage and charged on the cost model.
#include "animsys/core/array_area.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>

namespace anim {

namespace {

constexpr std::uint32_t round8(std::uint32_t n) {
    return (n + 7U) & ~7U;
}

// A step of the block chain (reconstructed): L LEN, CLI KIND, BC not taken, AR to the next.
constexpr std::array chain_step_profile{emu::OpCount{emu::Op::L, 1}, emu::OpCount{emu::Op::CLI, 1},
                                        emu::OpCount{emu::Op::BC_not_taken, 1},
                                        emu::OpCount{emu::Op::AR, 1}};
// A free block's length compared with the need: C, BC not taken.
constexpr std::array chain_fit_profile{emu::OpCount{emu::Op::C, 1},
                                       emu::OpCount{emu::Op::BC_not_taken, 1}};

// Mixes, each times its count, as one profile.
std::vector<emu::OpCount>
scaled(std::initializer_list<std::pair<std::span<const emu::OpCount>, std::uint64_t>> parts) {
    std::vector<emu::OpCount> profile;
    for (const auto& [mix, times] : parts) {
        for (const emu::OpCount& c : mix) {
            if (times != 0) {
                profile.push_back({c.op, c.count * times});
            }
        }
    }
    return profile;
}

constexpr std::uint8_t blank = 0x40;

void add(std::vector<emu::OpCount>& profile, emu::Op op, std::uint64_t count) {
    if (count != 0) {
        profile.push_back({op, count});
    }
}

} // namespace

CoreFullError::CoreFullError(std::string array_name, std::uint32_t bytes_asked,
                             std::uint32_t largest_free)
    : ArrayError("CORE FULL: array " + array_name + " asks " + std::to_string(bytes_asked) +
                 " bytes; the largest free block after compaction is " +
                 std::to_string(largest_free) + " bytes"),
      m_array_name(std::move(array_name)), m_bytes_asked(bytes_asked) {}

std::array<std::uint8_t, 6> c6_name(std::string_view name, bool system_name_allowed) {
    if (name.size() > 6) {
        throw ArrayError("NAME " + std::string(name) + " IS LONGER THAN 6 CHARACTERS");
    }
    std::array<std::uint8_t, 6> c6{};
    c6.fill(blank);
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        const bool letter = c >= 'A' && c <= 'Z';
        const bool digit = c >= '0' && c <= '9';
        const bool system = system_name_allowed && i == 0 && c == '*';
        if (!(letter || (digit && i > 0) || system)) {
            throw ArrayError("NAME " + std::string(name) +
                             " IS NOT A NAME: A-Z first, then A-Z or 0-9");
        }
        c6[i] = emu::ascii_to_ebcdic(c);
    }
    return c6;
}

std::string c6_text(std::span<const std::uint8_t> c6) {
    std::string text = emu::ebcdic_to_latin1(c6);
    while (!text.empty() && text.back() == ' ') {
        text.pop_back();
    }
    return text;
}

const char* array_kind_name(ArrayKind kind) {
    // clang-format off
    static constexpr std::array<const char*, 16> names{
        "free", "UPIC", "SPIC", "SPIC cont", "angle table", "sequence table", "activity table",
        "camera table", "TCC", "ACC", "RCC", "SCC", "film table", "frame-set dir", "I/O buffer",
        "work area"};
    // clang-format on
    const auto i = static_cast<std::size_t>(kind);
    return i < names.size() ? names[i] : "?";
}

// The Model 44 has no MVC (cost_model.h), so a block is moved by a loop of the base
// instruction set. Reconstructed (the thesis gives no code); with R2 = from, R3 = to,
// R4 = length:
//       LM    R2,R4,PARMS      1   from, to, length
//       SRL   R4,2             1   length in fullwords
//       SR    R6,R6            1   index 0
// LOOP  L     R0,0(R6,R2)      n
//       ST    R0,0(R6,R3)      n
//       LA    R6,4(R6)         n
//       BCT   R4,LOOP          n   (timed as taken; the one fall-through is not told apart)
// When from and to are both at 2 mod 4, one LH/STH pair first brings them to a fullword; a
// trailing halfword is one more LH/STH pair. When from and to differ in alignment (a fullword
// against a halfword boundary, as a 10-byte UPIC row can), the loop is LH/STH/LA/BCT on
// halfwords, because L and ST of a misaligned operand are specification exceptions; an odd
// length or an odd offset falls back to IC/STC the same way. Every block of the chain is a
// multiple of 8 on a doubleword boundary, so compaction always takes the fullword loop.
std::vector<emu::OpCount> ArrayArea::copy_profile(std::uint32_t from, std::uint32_t to,
                                                  std::uint32_t bytes) {
    std::vector<emu::OpCount> profile;
    if (bytes == 0) {
        return profile;
    }
    add(profile, emu::Op::LM, 1);
    add(profile, emu::Op::SRL, 1);
    add(profile, emu::Op::SR, 1);
    const bool odd = (from | to | bytes) % 2 != 0;
    if (odd) {
        add(profile, emu::Op::IC, bytes);
        add(profile, emu::Op::STC, bytes);
        add(profile, emu::Op::LA, bytes);
        add(profile, emu::Op::BCT, bytes);
        return profile;
    }
    if (from % 4 != to % 4) {
        const std::uint64_t halves = bytes / 2;
        add(profile, emu::Op::LH, halves);
        add(profile, emu::Op::STH, halves);
        add(profile, emu::Op::LA, halves);
        add(profile, emu::Op::BCT, halves);
        return profile;
    }
    std::uint32_t rest = bytes;
    std::uint64_t pairs = 0;
    if (from % 4 != 0) {
        ++pairs;
        rest -= 2;
    }
    const std::uint64_t words = rest / 4;
    if (rest % 4 != 0) {
        ++pairs;
    }
    add(profile, emu::Op::L, words);
    add(profile, emu::Op::ST, words);
    add(profile, emu::Op::LA, words);
    add(profile, emu::Op::BCT, words);
    add(profile, emu::Op::LH, pairs);
    add(profile, emu::Op::STH, pairs);
    return profile;
}

// Clearing (reconstructed, as above): LM, SRL and SR R0,R0 to set up, then ST/LA/BCT per
// fullword, and one STH for a trailing halfword. Arrays are cleared from a doubleword boundary.
std::vector<emu::OpCount> ArrayArea::clear_profile(std::uint32_t /*address*/, std::uint32_t bytes) {
    std::vector<emu::OpCount> profile;
    if (bytes == 0) {
        return profile;
    }
    add(profile, emu::Op::LM, 1);
    add(profile, emu::Op::SRL, 1);
    add(profile, emu::Op::SR, 1);
    add(profile, emu::Op::ST, bytes / 4);
    add(profile, emu::Op::LA, bytes / 4);
    add(profile, emu::Op::BCT, bytes / 4);
    add(profile, emu::Op::STH, (bytes % 4) / 2);
    add(profile, emu::Op::STC, bytes % 2);
    return profile;
}

ArrayArea::ArrayArea(emu::Supervisor& supervisor)
    : m_supervisor(supervisor), m_storage(supervisor.storage()) {
    const emu::CoreMap& map = supervisor.core_map();
    bool found = false;
    for (std::size_t i = 0; i < map.by_address().size(); ++i) {
        const auto id = static_cast<emu::AreaId>(i);
        if (map.area(id).name == "array area") {
            m_area_id = id;
            m_origin = map.area(id).origin;
            m_length = map.area(id).length & ~7U;
            found = true;
        }
    }
    if (!found || m_origin % 8 != 0 || m_length < block_header_bytes) {
        throw emu::ConfigError("the core map has no usable \"array area\"");
    }
    write_header(m_origin, m_length, Key{}, 0, 0);
    m_keys.push_back(Key{}); // id 0 is never a live handle
    update_core_map();
}

void ArrayArea::write_header(std::uint32_t block, std::uint32_t length, const Key& key,
                             std::uint8_t flags, std::uint16_t width) {
    std::array<std::uint8_t, 6> none{};
    none.fill(blank);
    const bool is_free = key.kind == ArrayKind::free;
    m_storage.store_u32(block, length);
    m_storage.store_u8(block + 4, static_cast<std::uint8_t>(key.kind));
    m_storage.store_u8(block + 5, flags);
    m_storage.store_u16(block + 6, width);
    m_storage.store_bytes(block + 8, is_free ? none : key.a);
    m_storage.store_bytes(block + 14, is_free ? none : key.b);
    m_storage.store_u16(block + 20, key.frame);
    m_storage.store_u16(block + 22, 0);
}

std::uint32_t ArrayArea::find_block(const Key& key) const {
    const std::uint32_t end = m_origin + m_length;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        if (m_storage.load_u8(block + 4) != static_cast<std::uint8_t>(key.kind) ||
            m_storage.load_u16(block + 20) != key.frame) {
            continue;
        }
        const auto a = m_storage.view(block + 8, 6);
        const auto b = m_storage.view(block + 14, 6);
        if (std::equal(a.begin(), a.end(), key.a.begin()) &&
            std::equal(b.begin(), b.end(), key.b.begin())) {
            return block;
        }
    }
    return 0;
}

const ArrayArea::Key& ArrayArea::key_of(ArrayHandle handle) const {
    if (handle.id == 0 || handle.id >= m_keys.size() || !m_keys[handle.id].live) {
        throw ArrayError("array handle " + std::to_string(handle.id) + " names no array");
    }
    return m_keys[handle.id];
}

std::uint32_t ArrayArea::resolve(ArrayHandle handle) const {
    const Key& key = key_of(handle);
    const std::uint32_t block = find_block(key);
    if (block == 0) {
        throw ArrayError("array " + key_text(key) + " is not in the array area");
    }
    return block;
}

// The search for a name already in core, charged (the block found, or 0): the whole chain (the
// usual case, none found; a found one is refused). A block of the kind asked for is compared field
// by field, FRAME (LH, CH, BC), then A and B each as a fullword (L, C, BC) and a halfword (LH, CH,
// BC), up to the first that differs (its BC taken, to the next block).
std::uint32_t ArrayArea::charged_name_search(const Key& key) {
    const std::uint32_t end = m_origin + m_length;
    std::uint32_t found = 0;
    std::uint64_t blocks = 0;
    std::uint64_t word_tests = 0; // L, C, BC
    std::uint64_t half_tests = 0; // LH, CH, BC
    std::uint64_t exits = 0;      // a BC taken out of the comparison
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        ++blocks;
        if (m_storage.load_u8(block + 4) != static_cast<std::uint8_t>(key.kind)) {
            continue;
        }
        ++half_tests; // FRAME
        if (m_storage.load_u16(block + 20) != key.frame) {
            ++exits;
            continue;
        }
        const auto field_equal = [&](std::uint32_t at, const auto& want, std::size_t from,
                                     std::size_t n) {
            const auto got = m_storage.view(at + static_cast<std::uint32_t>(from), n);
            return std::equal(got.begin(), got.end(), want.begin() + static_cast<long>(from));
        };
        const std::array<std::pair<std::uint32_t, const std::array<std::uint8_t, 6>*>, 2> names{
            {{block + 8, &key.a}, {block + 14, &key.b}}};
        bool differs = false;
        for (const auto& [at, want] : names) {
            ++word_tests;
            if (!field_equal(at, *want, 0, 4)) {
                differs = true;
                break;
            }
            ++half_tests;
            if (!field_equal(at, *want, 4, 2)) {
                differs = true;
                break;
            }
        }
        exits += differs ? 1 : 0;
        found = found == 0 && !differs ? block : found;
    }
    const std::uint64_t tests = word_tests + half_tests;
    m_supervisor.charge(scaled({{chain_step_profile, blocks}}));
    m_supervisor.charge(std::vector<emu::OpCount>{{emu::Op::L, word_tests},
                                                  {emu::Op::C, word_tests},
                                                  {emu::Op::LH, half_tests},
                                                  {emu::Op::CH, half_tests},
                                                  {emu::Op::BC_taken, exits},
                                                  {emu::Op::BC_not_taken, tests - exits}});
    return found;
}

// First fit, its walk charged: up to the block that fits (0: none, the whole chain walked),
// each free block's length compared.
std::uint32_t ArrayArea::charged_first_fit(std::uint32_t block_bytes) {
    const std::uint32_t end = m_origin + m_length;
    std::uint64_t blocks = 0;
    std::uint64_t free_blocks = 0;
    std::uint32_t found = 0;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        ++blocks;
        if (m_storage.load_u8(block + 4) == 0) {
            ++free_blocks;
            if (m_storage.load_u32(block) >= block_bytes) {
                found = block;
                break;
            }
        }
    }
    m_supervisor.charge(scaled({{chain_step_profile, blocks}, {chain_fit_profile, free_blocks}}));
    return found;
}

std::uint32_t ArrayArea::first_fit(std::uint32_t block_bytes) const {
    const std::uint32_t end = m_origin + m_length;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        if (m_storage.load_u8(block + 4) == 0 && m_storage.load_u32(block) >= block_bytes) {
            return block;
        }
    }
    return 0;
}

// Splits a free block; a remainder too small for a block header stays with the new block.
std::uint32_t ArrayArea::take(std::uint32_t block, std::uint32_t block_bytes) {
    const std::uint32_t length = m_storage.load_u32(block);
    if (length - block_bytes >= block_header_bytes) {
        write_header(block + block_bytes, length - block_bytes, Key{}, 0, 0);
        return block_bytes;
    }
    return length;
}

ArrayHandle ArrayArea::allocate(ArrayKind kind, const ArrayName& name, std::uint32_t bytes,
                                std::uint16_t width) {
    const Entry called(*this, Group::arrays);
    return place(kind, name, bytes, width, true);
}

ArrayHandle ArrayArea::allocate_work(const ArrayName& name, std::uint32_t bytes) {
    const Entry called(*this, Group::arrays);
    return place(ArrayKind::work_area, name, bytes, 4, false);
}

ArrayHandle ArrayArea::place(ArrayKind kind, const ArrayName& name, std::uint32_t bytes,
                             std::uint16_t width, bool clear) {
    if (kind == ArrayKind::free) {
        throw ArrayError("an array cannot be allocated as KIND free");
    }
    const bool system = kind == ArrayKind::work_area || kind == ArrayKind::io_buffer;
    Key key{.kind = kind,
            .a = c6_name(name.a, system),
            .b = c6_name(name.b, system),
            .frame = name.frame,
            .live = true};
    if (charged_name_search(key) != 0) {
        throw ArrayError("array " + key_text(key) + " is already in core");
    }
    if (bytes == 0 || bytes > m_length) {
        throw CoreFullError(key_text(key), bytes, usage().largest_free);
    }
    const std::uint32_t need = block_header_bytes + round8(bytes);
    std::uint32_t block = charged_first_fit(need);
    if (block == 0) {
        compact();
        block = charged_first_fit(need);
    }
    if (block == 0) {
        throw CoreFullError(key_text(key), bytes, usage().largest_free);
    }
    const std::uint32_t length = take(block, need);
    write_header(block, length, key, 0, width);
    if (clear) {
        clear_bytes(block + block_header_bytes, length - block_header_bytes);
    }
    m_keys.push_back(key);
    update_core_map();
    return ArrayHandle{static_cast<std::uint32_t>(m_keys.size() - 1)};
}

ArrayHandle ArrayArea::reserve_work_area(std::uint32_t bytes) {
    const Entry called(*this, Group::arrays);
    std::uint32_t n = 0;
    for (const Key& key : m_keys) {
        n += key.live && key.kind == ArrayKind::work_area ? 1 : 0;
    }
    return allocate(ArrayKind::work_area,
                    {.a = "*WORK", .b = "", .frame = static_cast<std::uint16_t>(n)}, bytes, 0);
}

void ArrayArea::free(ArrayHandle handle) {
    const Entry called(*this, Group::arrays);
    charges::header(*this); // the block header rewritten free
    const std::uint32_t block = resolve(handle);
    write_header(block, m_storage.load_u32(block), Key{}, 0, 0);
    m_keys[handle.id].live = false;
    coalesce();
    update_core_map();
}

void ArrayArea::coalesce() {
    const std::uint32_t end = m_origin + m_length;
    std::uint32_t block = m_origin;
    while (block < end) {
        std::uint32_t length = m_storage.load_u32(block);
        if (m_storage.load_u8(block + 4) == 0) {
            while (block + length < end && m_storage.load_u8(block + length + 4) == 0) {
                length += m_storage.load_u32(block + length);
            }
            m_storage.store_u32(block, length);
        }
        block += length;
    }
}

void ArrayArea::compact() {
    const Entry called(*this, Group::arrays);
    const std::vector<ContinuationLink> links = continuation_links();
    const std::uint32_t end = m_origin + m_length;
    std::uint32_t dest = m_origin;
    std::uint32_t block = m_origin;
    while (block < end) {
        const std::uint32_t length = m_storage.load_u32(block);
        const std::uint8_t kind = m_storage.load_u8(block + 4);
        if (kind != 0 && (m_storage.load_u8(block + 5) & flag_pinned) != 0) {
            if (dest < block) {
                write_header(dest, block - dest, Key{}, 0, 0);
            }
            dest = block + length;
        } else if (kind != 0) {
            if (dest != block) {
                move_bytes(block, dest, length);
            }
            dest += length;
        }
        block += length;
    }
    if (dest < end) {
        write_header(dest, end - dest, Key{}, 0, 0);
    }
    coalesce();
    restore_continuation_links(links);
    update_core_map();
}

// Between pinned blocks, compaction gathers all free space at the end of each stretch.
std::uint32_t ArrayArea::largest_free_after_compaction(std::uint32_t also_free) const {
    const std::uint32_t end = m_origin + m_length;
    std::uint32_t largest = 0;
    std::uint32_t stretch_free = 0;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        const std::uint32_t length = m_storage.load_u32(block);
        const std::uint8_t kind = m_storage.load_u8(block + 4);
        if (kind == 0 || block == also_free) {
            stretch_free += length;
        } else if ((m_storage.load_u8(block + 5) & flag_pinned) != 0) {
            largest = std::max(largest, stretch_free);
            stretch_free = 0;
        }
    }
    return std::max(largest, stretch_free);
}

void ArrayArea::grow(ArrayHandle handle, std::uint32_t new_bytes,
                     std::span<const CopySegment> plan) {
    const Entry called(*this, Group::arrays);
    const Key key = key_of(handle);
    std::uint32_t old_block = resolve(handle);
    const std::uint32_t old_capacity = m_storage.load_u32(old_block) - block_header_bytes;
    const std::vector<CopySegment> whole{{0, 0, old_capacity}};
    if (plan.empty()) {
        plan = whole;
    }
    for (const CopySegment& s : plan) {
        if (s.from + s.length > old_capacity || s.to + s.length > new_bytes) {
            throw ArrayError("the copy plan for " + key_text(key) + " leaves the array");
        }
    }
    if (new_bytes == 0 || new_bytes > m_length) {
        throw CoreFullError(key_text(key), new_bytes, usage().largest_free);
    }
    const std::uint32_t need = block_header_bytes + round8(new_bytes);
    // Taken before anything moves: the CPs naming this array, and its own CP if it is a SPIC's.
    const std::vector<ContinuationLink> links = continuation_links();
    // The new block is allocated as a work area with a temporary name, so that the array's own
    // name finds the old block until the copy is complete.
    const Key temp{.kind = ArrayKind::work_area,
                   .a = c6_name("*GROW", true),
                   .b = key.a,
                   .frame = static_cast<std::uint16_t>(handle.id),
                   .live = true};
    std::uint32_t source = 0; // the array's bytes: old block, or the work area's copy
    std::uint32_t new_block = first_fit(need);
    if (new_block == 0) {
        compact();
        new_block = first_fit(need);
    }
    if (new_block != 0) {
        write_header(new_block, take(new_block, need), temp, 0, 0);
        old_block = resolve(handle);
        source = old_block;
    } else {
        // Step 3: old and new cannot both fit. Steps 4 first: does the new one fit alone?
        if (largest_free_after_compaction(old_block) < need) {
            throw CoreFullError(key_text(key), new_bytes, largest_free_after_compaction(0));
        }
        const std::uint32_t work = work_area_for(old_capacity);
        if (work == 0) {
            if (m_spill == nullptr) {
                throw ArrayError("array area full: " + key_text(key) + " (" +
                                 std::to_string(new_bytes) +
                                 " bytes) needs a work area for its copy; the area holds none "
                                 "large enough and no ANIM.WORK is attached");
            }
            spill_and_regrow(old_block, old_capacity, need, temp, key, plan, links);
            return;
        }
        const ArrayHandle work_handle{work};
        std::uint32_t work_block = resolve(work_handle);
        move_bytes(old_block, work_block + block_header_bytes, block_header_bytes + old_capacity);
        write_header(old_block, m_storage.load_u32(old_block), Key{}, 0, 0);
        coalesce();
        compact();
        new_block = first_fit(need);
        write_header(new_block, take(new_block, need), temp, 0, 0);
        work_block = resolve(work_handle);
        source = work_block + block_header_bytes;
        old_block = 0;
    }
    fill_grown(new_block, source, old_block, key, plan);
    restore_continuation_links(links);
    update_core_map();
}

std::uint32_t ArrayArea::work_area_for(std::uint32_t capacity) const {
    for (std::uint32_t id = 1; id < m_keys.size(); ++id) {
        const Key& k = m_keys[id];
        if (k.live && k.kind == ArrayKind::work_area && k.a == c6_name("*WORK", true)) {
            const std::uint32_t block = find_block(k);
            if (m_storage.load_u32(block) >= block_header_bytes + capacity + block_header_bytes) {
                return id;
            }
        }
    }
    return 0;
}

void ArrayArea::fill_grown(std::uint32_t new_block, std::uint32_t source, std::uint32_t old_block,
                           const Key& key, std::span<const CopySegment> plan) {
    const std::uint32_t new_length = m_storage.load_u32(new_block);
    const std::uint32_t to = new_block + block_header_bytes;
    const std::uint32_t from = source + block_header_bytes;
    clear_bytes(to, new_length - block_header_bytes);
    for (const CopySegment& s : plan) {
        move_bytes(from + s.from, to + s.to, s.length);
    }
    // The new block takes the array's header (kind, flags, width, names, frame).
    const std::uint8_t flags = m_storage.load_u8(source + 5);
    const std::uint16_t width = m_storage.load_u16(source + 6);
    if (old_block != 0) {
        write_header(old_block, m_storage.load_u32(old_block), Key{}, 0, 0);
    }
    write_header(new_block, new_length, key, flags, width);
    coalesce();
}

// Step 3 on the pack: the block goes to ANIM.WORK and is read back (a write check: the pack has
// it before core lets it go, so a failing write loses nothing), the old block is freed, the area
// compacted and the new array filled from the read-back I/O buffer.
void ArrayArea::spill_and_regrow(std::uint32_t old_block, std::uint32_t old_capacity,
                                 std::uint32_t need, const Key& temp, const Key& key,
                                 std::span<const CopySegment> plan,
                                 const std::vector<ContinuationLink>& links) {
    const auto image = m_storage.view(old_block, block_header_bytes + old_capacity);
    const std::vector<std::uint8_t> block(image.begin(), image.end());
    m_spill->save(block);
    const std::vector<std::uint8_t> back = m_spill->restore();
    if (back != block) {
        throw ArrayError("ANIM.WORK gave back other bytes than were written for " + key_text(key) +
                         "; the array stays where it was");
    }
    write_header(old_block, m_storage.load_u32(old_block), Key{}, 0, 0);
    coalesce();
    compact();
    const std::uint32_t new_block = first_fit(need);
    write_header(new_block, take(new_block, need), temp, 0, 0);
    const std::uint32_t new_length = m_storage.load_u32(new_block);
    const std::uint32_t to = new_block + block_header_bytes;
    clear_bytes(to, new_length - block_header_bytes);
    for (const CopySegment& s : plan) {
        // From the I/O buffer (a fullword-aligned area of the resident program) into place.
        m_supervisor.charge(copy_profile(0, to + s.to, s.length));
        for (std::uint32_t i = 0; i < s.length; ++i) {
            m_storage.store_u8(to + s.to + i, back[block_header_bytes + s.from + i]);
        }
    }
    write_header(new_block, new_length, key, back[5],
                 static_cast<std::uint16_t>(back[6] << 8 | back[7]));
    coalesce();
    restore_continuation_links(links);
    update_core_map();
    ++m_spills;
}

void ArrayArea::move_bytes(std::uint32_t from, std::uint32_t to, std::uint32_t bytes) {
    if (bytes == 0) {
        return;
    }
    m_supervisor.charge(copy_profile(from, to, bytes));
    // The same moves the charged loop makes, ascending (every overlapping move goes down).
    std::uint32_t i = 0;
    if ((from | to | bytes) % 2 != 0) {
        for (; i < bytes; ++i) {
            m_storage.store_u8(to + i, m_storage.load_u8(from + i));
        }
        return;
    }
    if (from % 4 != to % 4) {
        for (; i < bytes; i += 2) {
            m_storage.store_u16(to + i, m_storage.load_u16(from + i));
        }
        return;
    }
    if (from % 4 != 0) {
        m_storage.store_u16(to, m_storage.load_u16(from));
        i = 2;
    }
    for (; i + 4 <= bytes; i += 4) {
        m_storage.store_u32(to + i, m_storage.load_u32(from + i));
    }
    if (i < bytes) {
        m_storage.store_u16(to + i, m_storage.load_u16(from + i));
    }
}

void ArrayArea::clear_bytes(std::uint32_t address, std::uint32_t bytes) {
    if (bytes == 0) {
        return;
    }
    m_supervisor.charge(clear_profile(address, bytes));
    m_storage.fill(address, bytes, 0);
}

bool ArrayArea::live(ArrayHandle handle) const {
    return handle.id != 0 && handle.id < m_keys.size() && m_keys[handle.id].live &&
           find_block(m_keys[handle.id]) != 0;
}

std::uint32_t ArrayArea::handle_id_of_block(std::uint32_t block) const {
    const auto kind = static_cast<ArrayKind>(m_storage.load_u8(block + 4));
    if (kind == ArrayKind::free) {
        return 0;
    }
    const auto a = m_storage.view(block + 8, 6);
    const auto b = m_storage.view(block + 14, 6);
    const std::uint16_t frame = m_storage.load_u16(block + 20);
    for (std::uint32_t id = 1; id < m_keys.size(); ++id) {
        const Key& k = m_keys[id];
        if (k.live && k.kind == kind && k.frame == frame &&
            std::equal(a.begin(), a.end(), k.a.begin()) &&
            std::equal(b.begin(), b.end(), k.b.begin())) {
            return id;
        }
    }
    return 0;
}

std::optional<ArrayHandle> ArrayArea::handle_at(std::uint32_t array_address) const {
    const std::uint32_t end = m_origin + m_length;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        if (block + block_header_bytes == array_address) {
            const std::uint32_t id = handle_id_of_block(block);
            return id == 0 ? std::nullopt : std::optional<ArrayHandle>(ArrayHandle{id});
        }
        if (block > array_address) {
            break;
        }
    }
    return std::nullopt;
}

// Layouts.md section 13: "every CP that pointed into a moved block is rewritten". The links are
// taken as handle ids before a move and written back as addresses after it, so a CP follows
// its continuation however many times the blocks move in between (grow may compact, or pass
// the array through the work area). A CP that names no live array is left as it is: validating
// it is the SPIC's business. Reconstructed code: one L of each SPIC array's CP while the chain
// is walked, and one ST for each CP rewritten.
std::vector<ArrayArea::ContinuationLink> ArrayArea::continuation_links() {
    std::vector<ContinuationLink> links;
    const std::uint32_t end = m_origin + m_length;
    std::uint64_t loads = 0;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        const auto kind = static_cast<ArrayKind>(m_storage.load_u8(block + 4));
        if (kind != ArrayKind::spic && kind != ArrayKind::spic_continuation) {
            continue;
        }
        ++loads;
        const std::uint32_t cp = m_storage.load_u32(block + block_header_bytes + 4);
        const std::uint32_t holder = handle_id_of_block(block);
        const std::optional<ArrayHandle> target = cp == 0 ? std::nullopt : handle_at(cp);
        if (holder != 0 && target.has_value()) {
            links.push_back({holder, target->id});
        }
    }
    if (loads != 0) {
        m_supervisor.charge(emu::Op::L, loads);
    }
    return links;
}

void ArrayArea::restore_continuation_links(const std::vector<ContinuationLink>& links) {
    std::uint64_t stores = 0;
    for (const ContinuationLink& link : links) {
        if (!m_keys[link.holder].live || !m_keys[link.target].live) {
            continue;
        }
        const std::uint32_t holder = find_block(m_keys[link.holder]);
        const std::uint32_t target = find_block(m_keys[link.target]);
        if (holder == 0 || target == 0) {
            continue;
        }
        // A CP that a copy plan left out (0) stays 0: the plan, not this, decides the bytes.
        const std::uint32_t cp = holder + block_header_bytes + 4;
        const std::uint32_t value = m_storage.load_u32(cp);
        if (value != 0 && value != target + block_header_bytes) {
            m_storage.store_u32(cp, target + block_header_bytes);
            ++stores;
        }
    }
    if (stores != 0) {
        m_supervisor.charge(emu::Op::ST, stores);
    }
}

std::string ArrayArea::key_text(const Key& key) const {
    std::string text = c6_text(key.a);
    const std::string b = c6_text(key.b);
    if (!b.empty()) {
        text += "." + b;
    }
    if (key.frame != 0) {
        text += "(" + std::to_string(key.frame) + ")";
    }
    return text;
}

// What the array itself says it uses, from its own header (layouts.md): the 24-byte block header
// and then, by kind, NU rows of WIDTH bytes (UPIC, TCC, ACC: 10; SPIC: 16; NU counts row 1), an
// 8-byte header and NU rows (the sequence, activity, camera and film tables; the angle table,
// whose row is 8 + 4 NKA; RCC and SCC, 4-byte values). Buffers, work areas and frame-set
// directories are used whole.
std::uint32_t ArrayArea::used_bytes(std::uint32_t block, ArrayKind kind, std::uint32_t length,
                                    std::uint16_t width) const {
    const std::uint32_t array = block + block_header_bytes;
    const std::uint32_t nu = m_storage.load_u16(array + 2);
    std::uint32_t used = length;
    switch (kind) {
    case ArrayKind::free:
        return 0;
    case ArrayKind::upic:
    case ArrayKind::tcc:
    case ArrayKind::acc:
    case ArrayKind::spic:
    case ArrayKind::spic_continuation:
        used = block_header_bytes + nu * width;
        break;
    case ArrayKind::angle_table:
        used = block_header_bytes + 8 + nu * (8 + 4 * std::uint32_t{m_storage.load_u16(array + 4)});
        break;
    case ArrayKind::sequence_table:
    case ArrayKind::activity_table:
    case ArrayKind::camera_table:
    case ArrayKind::film_table:
        used = block_header_bytes + 8 + nu * m_storage.load_u16(array + 4);
        break;
    case ArrayKind::rcc:
    case ArrayKind::scc:
        used = block_header_bytes + 8 + nu * 4;
        break;
    default:
        break;
    }
    return std::min(used, length);
}

BlockInfo ArrayArea::info_at(std::uint32_t block) const {
    Key key;
    key.kind = static_cast<ArrayKind>(m_storage.load_u8(block + 4));
    const auto a = m_storage.view(block + 8, 6);
    const auto b = m_storage.view(block + 14, 6);
    std::copy(a.begin(), a.end(), key.a.begin());
    std::copy(b.begin(), b.end(), key.b.begin());
    key.frame = m_storage.load_u16(block + 20);
    BlockInfo info{.origin = block,
                   .length = m_storage.load_u32(block),
                   .kind = key.kind,
                   .flags = m_storage.load_u8(block + 5),
                   .width = m_storage.load_u16(block + 6),
                   .name = key.kind == ArrayKind::free ? "" : key_text(key),
                   .used = 0};
    info.used = used_bytes(block, key.kind, info.length, info.width);
    return info;
}

std::vector<BlockInfo> ArrayArea::blocks() const {
    std::vector<BlockInfo> list;
    const std::uint32_t end = m_origin + m_length;
    for (std::uint32_t block = m_origin; block < end; block += m_storage.load_u32(block)) {
        list.push_back(info_at(block));
    }
    return list;
}

AreaUsage ArrayArea::usage() const {
    AreaUsage usage{.length = m_length};
    for (const BlockInfo& b : blocks()) {
        if (b.kind == ArrayKind::free) {
            usage.free_bytes += b.length;
            usage.largest_free = std::max(usage.largest_free, b.length);
        } else {
            usage.in_use += b.length;
            ++usage.arrays;
        }
    }
    return usage;
}

std::string ArrayArea::core_map_text() const {
    std::ostringstream out;
    char line[120];
    std::snprintf(line, sizeof line, "ARRAY AREA X'%05X'-X'%05X' %u BYTES\n", m_origin,
                  m_origin + m_length - 1, m_length);
    out << line;
    out << "NAME            KIND            ORIGIN    SIZE   USED FLAGS\n";
    for (const BlockInfo& b : blocks()) {
        std::snprintf(line, sizeof line, "%-15s %-15s X'%05X' %6u %6u X'%02X'\n",
                      b.kind == ArrayKind::free ? "(free)" : b.name.c_str(),
                      array_kind_name(b.kind), b.origin, b.length, b.used, b.flags);
        out << line;
    }
    const AreaUsage u = usage();
    std::snprintf(line, sizeof line,
                  "%u ARRAYS, %u BYTES IN USE, %u FREE (LARGEST %u), %.1f%% FULL\n", u.arrays,
                  u.in_use, u.free_bytes, u.largest_free, u.percent_full());
    out << line;
    return out.str();
}

CoreSnapshot ArrayArea::snapshot(std::string when) const {
    const emu::CoreMap& map = m_supervisor.core_map();
    return CoreSnapshot{.when = std::move(when),
                        .areas = map.by_address(),
                        .storage_bytes = map.storage_bytes(),
                        .array_origin = m_origin,
                        .array_length = m_length,
                        .blocks = blocks(),
                        .usage = usage(),
                        .text = map.text() + "\n" + core_map_text()};
}

void ArrayArea::update_core_map() {
    m_supervisor.core_map().set_used(m_area_id, usage().in_use);
}

} // namespace anim
