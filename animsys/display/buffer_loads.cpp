// Buffer loads on the pack and played from there; see buffer_loads.h.
#include "animsys/display/buffer_loads.h"

#include "animsys/core/routines.h"
#include "emulator/core/error.h"
#include "emulator/core/time_text.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace anim {

namespace {

constexpr std::uint32_t block_bytes = 3520; // RECFM F 3520, as the libraries (layouts.md 12)
constexpr std::array<std::uint8_t, 6> directory_name{0x5C, 0xC2, 0xD3, 0xC4, 0xC9, 0xD9}; // *BLDIR

std::uint16_t h_at(std::span<const std::uint8_t> b, std::size_t at) {
    return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]);
}
std::uint32_t f_at(std::span<const std::uint8_t> b, std::size_t at) {
    return std::uint32_t{h_at(b, at)} << 16 | h_at(b, at + 2);
}
// The directory block's bytes as the write's channel program takes them from the buffer in
// core (the dataset services move them through the drive's track buffer).
emu::dasd::Bytes bytes_at(const emu::CoreStorage& storage, std::uint32_t address) {
    const auto image = storage.view(address, block_bytes);
    return {image.begin(), image.end()};
}

// The instructions of the directory work, charged by hand (docs/cost-model.md, "Charged by
// hand"): the fields are read and stored in the buffer in core uncharged, and these profiles are
// what the program executes on them, as before the buffer was in core. A header checked: C
// and CH of *BLDIR with their BCs, LH of the count, L of the chain field, CH of the count
// against 219 and its BC.
constexpr std::array<emu::OpCount, 6> header_profile{emu::OpCount{emu::Op::C, 1},
                                                     emu::OpCount{emu::Op::CH, 2},
                                                     emu::OpCount{emu::Op::BC_not_taken, 3},
                                                     emu::OpCount{emu::Op::LH, 1},
                                                     emu::OpCount{emu::Op::L, 1},
                                                     emu::OpCount{emu::Op::LA, 1}};
// An entry read into registers: L and LH of the name, LH of the frame, L of the block and the
// bytes, and the loop's BXLE.
constexpr std::array<emu::OpCount, 3> entry_read_profile{
    emu::OpCount{emu::Op::L, 3}, emu::OpCount{emu::Op::LH, 2}, emu::OpCount{emu::Op::BXLE, 1}};
// An entry filed: the offset (LH of the count, SLL by 4, LA), the fields stored (ST and STH of
// the name, STH of the frame, ST of the block and the bytes), the count up (AH, STH).
constexpr std::array<emu::OpCount, 5> entry_store_profile{
    emu::OpCount{emu::Op::LH, 1}, emu::OpCount{emu::Op::SLL, 1}, emu::OpCount{emu::Op::LA, 1},
    emu::OpCount{emu::Op::ST, 3}, emu::OpCount{emu::Op::STH, 3}};

} // namespace

int Playback::on_time() const {
    return static_cast<int>(std::count_if(frames.begin(), frames.end(),
                                          [](const PlayedFrame& f) { return f.late_ns == 0; }));
}

std::uint64_t Playback::achieved_millihertz() const {
    if (elapsed_ns <= 0) {
        return 0;
    }
    return static_cast<std::uint64_t>(frames.size()) * 1'000'000'000'000ULL /
           static_cast<std::uint64_t>(elapsed_ns);
}

std::string Playback::text() const {
    std::string out = "PLAYED FROM THE PACK (" + std::string(buffer_loads_dsname) + ") AT " +
                      std::to_string(frames_per_second) + " A SECOND:\n";
    emu::Ticks slowest = 0;
    for (const PlayedFrame& f : frames) {
        slowest = std::max(slowest, f.read_ns + f.load_ns);
    }
    char line[200];
    std::snprintf(line, sizeof line,
                  "  %zu BUFFER LOADS, %d ON TIME; SLOWEST READ AND LOAD %s MS (A FRAME HAS %s); "
                  "%s FRAMES A SECOND ACHIEVED\n",
                  frames.size(), on_time(), emu::ms_text(slowest).c_str(),
                  emu::ms_text(1'000'000'000 / std::max(frames_per_second, 1)).c_str(),
                  emu::decimal_text(achieved_millihertz(), 3, 3).c_str());
    out += line;
    for (const PlayedFrame& f : frames) {
        std::snprintf(
            line, sizeof line, "  %-16s %5u BYTES  READ %8s MS  LOAD %7s MS  %s\n", f.label.c_str(),
            f.bytes, emu::ms_text(f.read_ns).c_str(), emu::ms_text(f.load_ns).c_str(),
            f.late_ns == 0 ? "ON TIME" : ("LATE " + emu::ms_text(f.late_ns) + " MS").c_str());
        out += line;
    }
    return out;
}

BufferLoads::BufferLoads(ArrayArea& area, emu::DatasetServices& services, int drive,
                         BufferLoadsOpen how)
    : m_area(area), m_core(area.supervisor()), m_services(services) {
    const Entry called(area, Group::display);
    const std::string dsname(buffer_loads_dsname);
    try {
        m_handle = services.open(dsname);
    } catch (const emu::InputError&) {
        if (how == BufferLoadsOpen::existing) {
            throw emu::InputError("the pack holds no " + dsname +
                                  ": no buffer loads were stored on it");
        }
        services.allocate(drive, dsname,
                          emu::dasd::DatasetAttributes{.dsorg = emu::dasd::dsorg_ps,
                                                       .recfm = emu::dasd::recfm_f,
                                                       .lrecl = block_bytes,
                                                       .blksize = block_bytes},
                          emu::dasd::SpaceRequest{.unit = emu::dasd::SpaceUnit::tracks,
                                                  .primary = 10,
                                                  .secondary = 10,
                                                  .directory_blocks = 0});
        m_handle = services.open(dsname);
    }
    try {
        const bool empty = m_services.blocks(m_handle) == 0;
        if (empty && how == BufferLoadsOpen::existing) {
            throw emu::InputError(dsname + " is empty: it has no directory of stored buffer loads");
        }
        m_buffer = area.allocate(ArrayKind::io_buffer, {.a = "*BLDIR", .b = "", .frame = 0},
                                 block_bytes, buffer_load_entry_bytes);
        if (empty) {
            start_directory_block(false); // the array came cleared
            m_services.append_block(m_handle, bytes_at(area.storage(), buffer()));
            m_holds_last = true;
            return;
        }
        // The chain to its last block, the one new entries go into.
        read_directory(nullptr);
    } catch (...) {
        if (m_area.live(m_buffer)) {
            m_area.free(m_buffer);
        }
        m_services.close(m_handle);
        throw;
    }
}

BufferLoads::~BufferLoads() {
    try {
        m_area.free(m_buffer);
    } catch (...) {
        // freeing a live block does not fail; the dataset is closed regardless
    }
    m_services.close(m_handle);
}

void BufferLoads::start_directory_block(bool clear) {
    if (clear) {
        m_core.fill(buffer(), block_bytes, 0);
    }
    // *BLDIR: ST of its first four bytes, STH of the last two; the count and chain are 0.
    m_core.store_u32(buffer(), f_at(directory_name, 0));
    m_core.store_u16(buffer() + 4, h_at(directory_name, 4));
}

void BufferLoads::write_directory_block(std::uint32_t block) {
    m_services.write_block(m_handle, block, bytes_at(m_area.storage(), buffer()));
}

void BufferLoads::read_directory_block(std::uint32_t block, std::uint32_t number) {
    const std::string where = std::string(buffer_loads_dsname) + " block " + std::to_string(block);
    if (block >= m_services.blocks(m_handle)) {
        throw emu::InputError(where + " (directory block " + std::to_string(number + 1) +
                              "): past the dataset's " +
                              std::to_string(m_services.blocks(m_handle)) + " blocks");
    }
    m_holds_last = false;
    (void)m_services.read_into(m_handle, block, block_bytes, buffer());
    const auto bytes = m_area.storage().view(buffer(), block_bytes);
    if (!std::equal(directory_name.begin(), directory_name.end(), bytes.begin())) {
        throw emu::InputError(where + ": not a directory of stored buffer loads (its first six "
                                      "bytes are not *BLDIR)");
    }
    const std::uint16_t n = h_at(bytes, 6);
    if (n > buffer_load_entries_per_block) {
        throw emu::InputError(where + ": entry count " + std::to_string(n) + " is past the " +
                              std::to_string(buffer_load_entries_per_block) + " a block holds");
    }
}

std::vector<StoredLoad> BufferLoads::read_directory(emu::Supervisor* supervisor) {
    std::vector<StoredLoad> out;
    std::uint32_t block = 0;
    const std::uint32_t blocks = m_services.blocks(m_handle);
    for (std::uint32_t number = 0;; ++number) {
        if (number >= blocks) {
            throw emu::InputError(std::string(buffer_loads_dsname) +
                                  ": the directory's chain does not end (a loop)");
        }
        read_directory_block(block, number);
        if (supervisor != nullptr) {
            supervisor->charge(header_profile);
        }
        // The block as the channel put it in the buffer; nothing in between moves the array.
        const auto bytes = m_area.storage().view(buffer(), block_bytes);
        const std::uint16_t n = h_at(bytes, 6);
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::size_t at = buffer_load_entry_bytes * (i + 1);
            const auto entry = bytes.subspan(at, 16);
            const std::string where = std::string(buffer_loads_dsname) + " block " +
                                      std::to_string(block) + " entry " + std::to_string(i + 1);
            StoredLoad load{.sequence = c6_text(entry.first(6)),
                            .frame = h_at(entry, 6),
                            .first_block = f_at(entry, 8),
                            .bytes = f_at(entry, 12),
                            .name = {}};
            std::copy_n(entry.begin(), 6, load.name.begin());
            if (supervisor != nullptr) {
                supervisor->charge(entry_read_profile);
            }
            const std::uint32_t last =
                load.first_block + (load.bytes + block_bytes - 1) / block_bytes;
            if (load.bytes == 0 || load.frame == 0 || load.first_block == 0 || last > blocks) {
                throw emu::InputError(
                    where + " (" + load.label() + "): " + std::to_string(load.bytes) +
                    " bytes from block " + std::to_string(load.first_block) +
                    " is not a list inside the dataset's " + std::to_string(blocks) + " blocks");
            }
            out.push_back(std::move(load));
        }
        const std::uint32_t next = f_at(bytes, 8);
        if (next == 0) {
            m_holds_last = true;
            m_last_directory_block = block;
            m_last_directory_number = number;
            return out;
        }
        block = next;
    }
}

std::vector<StoredLoad> BufferLoads::directory(emu::Supervisor& supervisor) {
    const Entry called(supervisor, Group::display);
    return read_directory(&supervisor);
}

std::size_t BufferLoads::size() {
    return read_directory(nullptr).size();
}

std::vector<StoredLoad> BufferLoads::loads_of(emu::Supervisor& supervisor,
                                              const std::string& sequence) {
    const Entry called(supervisor, Group::display);
    const auto c6 = c6_name(sequence);
    std::map<std::uint16_t, StoredLoad> frames;
    for (StoredLoad& load : read_directory(&supervisor)) {
        // The name compared as the program does it: C of its first four bytes, then CH of the
        // last two when they agree, each with its BC.
        const auto& mine = load.name;
        const bool first = std::equal(c6.begin(), c6.begin() + 4, mine.begin());
        const bool both = first && std::equal(c6.begin() + 4, c6.end(), mine.begin() + 4);
        const std::array<emu::OpCount, 4> compare{
            emu::OpCount{emu::Op::C, 1}, emu::OpCount{emu::Op::CH, first ? 1U : 0U},
            emu::OpCount{emu::Op::BC_taken, both ? 0U : 1U},
            emu::OpCount{emu::Op::BC_not_taken, first ? (both ? 2U : 1U) : 0U}};
        supervisor.charge(compare);
        if (both) {
            frames[load.frame] = std::move(load);
        }
    }
    std::vector<StoredLoad> out;
    for (auto& [frame, load] : frames) {
        out.push_back(std::move(load));
    }
    return out;
}

void BufferLoads::record(emu::Supervisor& supervisor, std::uint32_t address, std::uint32_t bytes,
                         const std::string& sequence, std::uint16_t frame) {
    const Entry called(supervisor, Group::display);
    const auto c6 = c6_name(sequence);
    if (bytes == 0 || frame == 0) {
        throw emu::InputError(std::string(buffer_loads_dsname) + ": " + sequence + " FRAME " +
                              std::to_string(frame) + ": a list of " + std::to_string(bytes) +
                              " bytes is not a buffer load to keep");
    }
    const auto list = supervisor.storage().view(address, bytes);
    std::vector<emu::dasd::Bytes> blocks;
    for (std::uint32_t at = 0; at < bytes; at += block_bytes) {
        emu::dasd::Bytes block(block_bytes, 0);
        const std::uint32_t n = std::min(block_bytes, bytes - at);
        std::copy_n(list.begin() + at, n, block.begin());
        blocks.push_back(std::move(block));
    }
    const std::uint32_t first = m_services.append_blocks(m_handle, blocks);
    if (!m_holds_last) {
        // A chain walk failed part way: the last block read back first.
        read_directory_block(m_last_directory_block, m_last_directory_number);
    }
    // Then the entry: in the last directory block while it has room, else in a new directory
    // block. The new block is made in the same buffer and appended first (the full block is on
    // the pack as written after its last entry); the full block is then read back, chained to
    // it and rewritten, and the new block read back in as the one entries now go into.
    const std::uint16_t n = m_area.storage().load_u16(buffer() + 6);
    const bool full = n == buffer_load_entries_per_block;
    if (full) {
        start_directory_block(true);
    }
    const std::uint16_t slot = full ? 0 : n;
    const std::uint32_t at = buffer() + buffer_load_entry_bytes * (slot + 1U);
    emu::CoreStorage& core = m_area.storage();
    core.store_bytes(at, c6);
    core.store_u16(at + 6, frame);
    core.store_u32(at + 8, first);
    core.store_u32(at + 12, bytes);
    core.store_u16(buffer() + 6, static_cast<std::uint16_t>(slot + 1));
    supervisor.charge(entry_store_profile);
    if (!full) {
        write_directory_block(m_last_directory_block);
        return;
    }
    const std::uint32_t block =
        m_services.append_block(m_handle, bytes_at(m_area.storage(), buffer()));
    m_holds_last = false;
    (void)m_services.read_into(m_handle, m_last_directory_block, block_bytes, buffer());
    m_core.store_u32(buffer() + 8, block); // ST of the chain field
    write_directory_block(m_last_directory_block);
    (void)m_services.read_into(m_handle, block, block_bytes, buffer());
    m_holds_last = true;
    m_last_directory_block = block;
    ++m_last_directory_number;
}

Playback BufferLoads::play(emu::graphics::DisplayLibrary& library, emu::Supervisor& supervisor,
                           std::uint32_t address, int frames_per_second) {
    const Entry called(supervisor, Group::display);
    const std::vector<StoredLoad> loads = directory(supervisor);
    return play(library, supervisor, address, loads, frames_per_second);
}

Playback BufferLoads::play(emu::graphics::DisplayLibrary& library, emu::Supervisor& supervisor,
                           std::uint32_t address, const std::vector<StoredLoad>& loads,
                           int frames_per_second, const FrameShown& shown) {
    const Entry called(supervisor, Group::display);
    Playback p;
    p.frames_per_second = std::clamp(frames_per_second, 1, 24);
    const emu::Ticks period = 1'000'000'000 / p.frames_per_second;
    const emu::Ticks start = supervisor.now();
    for (std::size_t k = 0; k < loads.size(); ++k) {
        const StoredLoad& s = loads[k];
        const emu::Ticks due = start + static_cast<emu::Ticks>(k) * period;
        supervisor.wait_until(due); // the program waits for its frame's time
        if (shown && k > 0) {
            shown(k - 1);
        }
        PlayedFrame f{.label = s.label(), .bytes = s.bytes};
        emu::Ticks t = supervisor.now();
        (void)m_services.read_into(m_handle, s.first_block, s.bytes, address);
        f.read_ns = supervisor.now() - t;
        t = supervisor.now();
        f.load_ns = library.execute_list(address, s.bytes);
        const emu::Ticks shown_at = supervisor.now();
        // A frame is on time when it is on the 2250 before the next frame's time.
        f.late_ns = shown_at > due + period ? shown_at - (due + period) : 0;
        p.frames.push_back(std::move(f));
    }
    const emu::Ticks end = start + static_cast<emu::Ticks>(loads.size()) * period;
    if (shown && !loads.empty()) {
        // The last frame stays up for its period before it is shown as seen.
        supervisor.wait_until(end);
        shown(loads.size() - 1);
    }
    // The playback lasts until the last frame's time is over, or longer when it fell behind.
    p.elapsed_ns = std::max(supervisor.now(), end) - start;
    return p;
}

} // namespace anim
