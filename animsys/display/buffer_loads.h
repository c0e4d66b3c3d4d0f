// Completed frames kept on the pack as pre-computed 2250 buffer loads, and played from there
// (thesis chapter 2 and section 4: R-V2, "disk space for completed frames as pre-computed 2250
// buffer loads; never compute the same frame twice"; R-V3, "play stored buffer loads at up to 24
// frames a second, or slower"). Each order list, as the graphics library built it in the buffer
// in core, is written to ANIM.BUFLOADS (RECFM F 3520, from a block of its own) by channel
// program; playing reads each back straight into the buffer in core (one channel program a
// track) and loads it into the 2250, frame after frame, on a 24-a-second clock of emulated time.
// What is measured is whether the 2314 and the channel keep up: each frame's read and load
// times and whether it was on the 2250 by its time. Which blocks hold which sequence's frames is
// a directory on the pack, block 0 of ANIM.BUFLOADS (chained to further directory blocks when it
// fills; docs/layouts.md section 17), so a later job plays a sequence's loads without computing
// them again (`m44 play`).
#pragma once

#include "animsys/core/array_area.h"
#include "emulator/datasets/dataset_services.h"
#include "emulator/graphics/display_library.h"
#include "emulator/supervisor/charged_core.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace anim {

inline constexpr std::string_view buffer_loads_dsname = "ANIM.BUFLOADS";

struct PlayedFrame {
    std::string label;
    std::uint32_t bytes = 0;
    emu::Ticks read_ns = 0; // the list read from the pack into core
    emu::Ticks load_ns = 0; // and loaded into the 2250
    emu::Ticks late_ns = 0; // past its time (0: on time)
};

struct Playback {
    int frames_per_second = 24;
    std::vector<PlayedFrame> frames;
    emu::Ticks elapsed_ns = 0;
    int on_time() const;
    // Frames a second achieved, in thousandths (no floating-point time).
    std::uint64_t achieved_millihertz() const;
    std::string text() const;
};

// The directory block (layouts.md section 17): 16-byte header (C6 *BLDIR, H entries, F next
// directory block, F 0), then 219 entries of 16 bytes (C6 sequence NAME, H FRAME, F first
// BLOCK, F BYTES).
inline constexpr std::uint32_t buffer_load_entry_bytes = 16;
inline constexpr std::uint32_t buffer_load_entries_per_block = 219; // 3520 / 16 - the header

// One entry of the directory: a sequence's frame and the blocks holding its list.
struct StoredLoad {
    std::string sequence;
    std::uint16_t frame = 0;
    std::uint32_t first_block = 0;
    std::uint32_t bytes = 0;
    std::array<std::uint8_t, 6> name{}; // NAME as the entry has it
    std::string label() const { return sequence + " FRAME " + std::to_string(frame); }
};

// Whether the constructor may make ANIM.BUFLOADS and its directory, or only opens them.
enum class BufferLoadsOpen : std::uint8_t { create, existing };

class BufferLoads {
public:
    // ANIM.BUFLOADS on the pack of drive n. create: allocated (10 tracks, 10 more at a time)
    // with an empty directory when the pack has none. existing: emu::InputError when the pack
    // has no ANIM.BUFLOADS; either way, emu::InputError when block 0 is not a directory. The
    // directory buffer (*BLDIR, below) is an array of `area` while the object lives, so one
    // BufferLoads at a time is open on an area (a second is an ArrayError naming *BLDIR).
    BufferLoads(ArrayArea& area, emu::DatasetServices& services, int drive,
                BufferLoadsOpen how = BufferLoadsOpen::create);
    ~BufferLoads();
    BufferLoads(const BufferLoads&) = delete;
    BufferLoads& operator=(const BufferLoads&) = delete;

    // The list of `bytes` bytes at `address` in core (the buffer a picture was just shown from)
    // appended to the dataset as frame `frame` of `sequence`: the list's blocks first, then its
    // directory entry (a kill between leaves blocks no entry names, never an entry naming blocks
    // not written). The directory work is charged on the supervisor's cost model.
    void record(emu::Supervisor& supervisor, std::uint32_t address, std::uint32_t bytes,
                const std::string& sequence, std::uint16_t frame);
    // The directory as it is on the pack, every entry in the order recorded (the scan charged).
    std::vector<StoredLoad> directory(emu::Supervisor& supervisor);
    // A sequence's frames in frame order (a frame recorded again: its latest list).
    std::vector<StoredLoad> loads_of(emu::Supervisor& supervisor, const std::string& sequence);

    // Called after a frame's list is loaded, once the next frame's time has come (the frame has
    // been on the 2250 for its period), with the frame's place in the playback (0 first).
    using FrameShown = std::function<void(std::size_t)>;
    // The given lists, in order, read into core at `address` (a buffer of at least the
    // longest) and loaded into the 2250, one every 1/frames_per_second of emulated time.
    Playback play(emu::graphics::DisplayLibrary& library, emu::Supervisor& supervisor,
                  std::uint32_t address, const std::vector<StoredLoad>& loads,
                  int frames_per_second = 24, const FrameShown& shown = {});
    // Every list in the directory, in the order recorded.
    Playback play(emu::graphics::DisplayLibrary& library, emu::Supervisor& supervisor,
                  std::uint32_t address, int frames_per_second = 24);

    // Entries in the directory, as the pack has it (uncharged: for reports and tests).
    std::size_t size();
    std::uint32_t directory_blocks() const { return m_last_directory_number + 1; }
    // The directory buffer in the array area: the block the chain was last read into, and
    // after a walk of the whole chain or a record, the last directory block as on the pack.
    ArrayHandle directory_buffer() const { return m_buffer; }
    std::uint32_t last_directory_block() const { return m_last_directory_block; }

private:
    std::vector<StoredLoad> read_directory(emu::Supervisor* supervisor);
    void read_directory_block(std::uint32_t block, std::uint32_t number);
    void start_directory_block(bool clear);
    void write_directory_block(std::uint32_t block);
    // The buffer's first byte, taken afresh at each use: an allocation may move the array.
    std::uint32_t buffer() const { return m_area.address(m_buffer); }

    ArrayArea& m_area;
    emu::ChargedCore m_core;
    emu::DatasetServices& m_services;
    emu::DatasetHandle m_handle{};
    // The program's buffer of the directory (KIND X'0E', *BLDIR, 3520 bytes), read into and
    // written from by channel program. In the array area rather than the resident region: it
    // is needed only while stored loads are recorded or played (the PLAY pass, `m44 play`),
    // as the 2250's buffer *G2250 beside it, so the core budget gives it back afterwards
    // instead of holding 3,520 bytes of the resident region for the whole job (the libraries'
    // index buffer, by contrast, serves every pass).
    ArrayHandle m_buffer{};
    // Whether the buffer holds the last directory block (a chain walk that failed part way
    // leaves another block in it).
    bool m_holds_last = false;
    std::uint32_t m_last_directory_block = 0;
    std::uint32_t m_last_directory_number = 0; // 0 = block 0, the first
};

} // namespace anim
