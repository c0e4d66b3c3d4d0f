// A reel of IBM 2400-series magnetic tape held as a Hercules AWSTAPE image (the P/390 format that
// Hercules' awstape.c, tapemap, hetmap and hetget read; docs/tape-2400.md, "AWS image").
// Every chunk has a 6-byte header: the chunk's length and the previous chunk's length (both
// 16-bit little-endian), flags1 (X'80' start of record, X'40' tape mark, X'20' end of record) and
// flags2 (zero). A block is one chunk (flags X'A0') or a X'80' chunk, middle X'00' chunks and a
// X'20' chunk; a tape mark is a zero-length X'40' chunk. There is no file header; the end of the
// file is the end of the recorded part of the tape.
//
// Crash-safety contract (docs/tape-2400.md, "Crash safety"):
// - A write at a position first truncates the file there (a tape drive erases what follows the
//   block it writes), then writes the chunk's data bytes, then its header. So the file never
//   holds a header that claims bytes not written before it: a process killed between the two
//   writes leaves a header of zeros, which open() reports as a wrong header; nothing claims data
//   that is not there.
// - A block is "completed" when write_block() returns: it is in the host file (it survives the
//   emulator's crash). It is durable (fdatasync) after every tape mark, at sync(), and when the
//   image is closed; a power failure can lose at most the blocks since the last tape mark, and
//   a torn last block is reported by open(), never repaired.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace dev {

// Where one block (or tape mark) sits in the image.
struct AwsBlock {
    std::uint64_t offset = 0;     // byte offset of its first chunk header
    std::uint64_t end = 0;        // byte offset just past its last chunk
    std::uint32_t length = 0;     // data bytes (0 for a tape mark)
    std::uint16_t last_chunk = 0; // length of its last chunk (the next header's previous length)
    bool tape_mark = false;
};

// A block's bytes or a tape mark, for encode().
struct AwsRecord {
    std::vector<std::uint8_t> data;
    bool tape_mark = false;
};

class AwsTape {
public:
    static constexpr std::size_t header_bytes = 6;
    static constexpr std::uint32_t max_chunk_bytes = 65'535;
    static constexpr std::uint8_t flag_start_of_record = 0x80;
    static constexpr std::uint8_t flag_tape_mark = 0x40;
    static constexpr std::uint8_t flag_end_of_record = 0x20;
    static constexpr std::uint8_t flag_compression = 0x03; // HET zlib/bzip2: not AWS

    enum class Access : std::uint8_t { read_only, read_write };

    // What a movement found.
    enum class Found : std::uint8_t {
        data,        // a block
        tape_mark,   // a tape mark
        end_of_data, // nothing recorded beyond the position (forward)
        load_point,  // the position is the load point (backward)
    };

    // Opens and validates the whole image; throws emu::InputError naming the file, the block
    // number (from 1, tape marks counted) and the byte offset of a bad chunk header, a previous-
    // length field that disagrees, a truncated block, or a HET (compressed) chunk.
    static AwsTape open(const std::filesystem::path& path, Access access);
    // Creates a new, empty image (a blank reel); refuses (emu::ConfigError) an existing file.
    static AwsTape create(const std::filesystem::path& path);
    // The AWS bytes of a sequence of records, one chunk a block, as Hercules writes them. An
    // empty block that is not a tape mark cannot be written: std::logic_error, as write_block.
    static std::vector<std::uint8_t> encode(std::span<const AwsRecord> records);

    AwsTape(AwsTape&& other) noexcept;
    AwsTape& operator=(AwsTape&& other) noexcept;
    AwsTape(const AwsTape&) = delete;
    AwsTape& operator=(const AwsTape&) = delete;
    ~AwsTape();

    const std::filesystem::path& path() const { return m_path; }
    bool writable() const { return m_access == Access::read_write; }
    // Blocks and tape marks recorded, in order.
    std::size_t block_count() const { return m_blocks.size(); }
    const AwsBlock& block(std::size_t index) const { return m_blocks.at(index); }
    // The position: the number of blocks between the load point and the head (0 = load point,
    // block_count() = after the last recorded block).
    std::size_t position() const { return m_position; }
    bool at_load_point() const { return m_position == 0; }
    bool at_end_of_data() const { return m_position == m_blocks.size(); }
    std::uint64_t file_bytes() const;

    // Reads the block after the position into data and moves past it.
    Found read_forward(std::vector<std::uint8_t>& data);
    // Reads the block before the position (bytes in recorded order) and moves back over it.
    Found read_backward(std::vector<std::uint8_t>& data);
    // Moves over one block without reading it; length gets its length.
    Found space_forward(std::uint32_t& length);
    Found space_backward(std::uint32_t& length);
    void rewind() { m_position = 0; }
    // Moves to a position (0 to block_count()); throws std::out_of_range beyond it.
    void seek(std::size_t position);

    // Writes a block at the position, truncating everything that followed, and moves past it.
    // Throws std::logic_error on a read-only image or an empty block, std::system_error on a
    // host I/O failure (the index then still describes what is on file).
    void write_block(std::span<const std::uint8_t> data);
    void write_tape_mark();
    // Truncates the image at the position (what follows is erased).
    void erase_from_position();
    // Makes everything written durable (fdatasync).
    void sync();

private:
    AwsTape(std::filesystem::path path, Access access, int fd);
    void scan();
    void read_at(std::uint64_t offset, std::span<std::uint8_t> out) const;
    void write_at(std::uint64_t offset, std::span<const std::uint8_t> bytes);
    void read_block_data(const AwsBlock& block, std::vector<std::uint8_t>& data) const;
    void truncate_at_position();
    std::uint16_t previous_chunk_length() const;
    void close();

    std::filesystem::path m_path;
    Access m_access = Access::read_only;
    int m_fd = -1;
    std::vector<AwsBlock> m_blocks;
    std::size_t m_position = 0;
    bool m_dirty = false;
};

} // namespace dev
