// The AWSTAPE image of a 2400-series tape reel (Hercules tapedev.h / awstape.c layout; see
// docs/tape-2400.md, "AWS image"); see aws_tape.h for the format and the crash-safety contract.
#include "devices/tape_2400/aws_tape.h"

#include "devices/common/image_lock.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"

#include <array>
#include <cerrno>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace dev {

namespace {

struct ChunkHeader {
    std::uint16_t length = 0;
    std::uint16_t previous = 0;
    std::uint8_t flags1 = 0;
    std::uint8_t flags2 = 0;
};

ChunkHeader decode_header(std::span<const std::uint8_t, AwsTape::header_bytes> bytes) {
    return ChunkHeader{.length = static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8)),
                       .previous = static_cast<std::uint16_t>(bytes[2] | (bytes[3] << 8)),
                       .flags1 = bytes[4],
                       .flags2 = bytes[5]};
}

std::array<std::uint8_t, AwsTape::header_bytes> encode_header(const ChunkHeader& header) {
    return {static_cast<std::uint8_t>(header.length & 0xFF),
            static_cast<std::uint8_t>(header.length >> 8),
            static_cast<std::uint8_t>(header.previous & 0xFF),
            static_cast<std::uint8_t>(header.previous >> 8),
            header.flags1,
            header.flags2};
}

std::string hex2(std::uint8_t value) {
    return emu::hex_constant(value, 2);
}

// A chunk header's fields checked against the chunk before it; throws InputError beginning
// with where() (built only then).
template <typename Where>
void check_chunk_header(const ChunkHeader& header, std::uint16_t previous, bool in_block,
                        const Where& where) {
    if (header.previous != previous) {
        throw emu::InputError(where() + ": the previous-length field says " +
                              std::to_string(header.previous) + " but the chunk before holds " +
                              std::to_string(previous) + " bytes");
    }
    if ((header.flags1 & AwsTape::flag_compression) != 0) {
        throw emu::InputError(where() + ": flags " + hex2(header.flags1) +
                              " mark a compressed HET chunk, not AWS (hetupd -d converts it)");
    }
    if (header.flags2 != 0 || (header.flags1 & 0x1C) != 0) {
        throw emu::InputError(where() + ": wrong chunk header (flags " + hex2(header.flags1) + " " +
                              hex2(header.flags2) + ")");
    }
    if ((header.flags1 & AwsTape::flag_tape_mark) != 0) {
        if (header.flags1 != AwsTape::flag_tape_mark || header.length != 0 || in_block) {
            throw emu::InputError(where() + ": wrong tape mark header (length " +
                                  std::to_string(header.length) + ", flags " + hex2(header.flags1) +
                                  (in_block ? ", inside a block)" : ")"));
        }
        return;
    }
    const bool starts = (header.flags1 & AwsTape::flag_start_of_record) != 0;
    if (header.length == 0 || starts == in_block) {
        throw emu::InputError(
            where() + ": wrong chunk header (length " + std::to_string(header.length) + ", flags " +
            hex2(header.flags1) + ", " +
            (header.length == 0
                 ? "an empty chunk"
                 : (in_block ? "a new record starts inside a block" : "no start of record")) +
            ")");
    }
}

[[noreturn]] void throw_errno(const std::filesystem::path& path, const char* what) {
    throw std::system_error(errno, std::generic_category(),
                            "AWS tape image '" + path.string() + "': " + what);
}

// Appends the chunks of one block to out (data first is a file-write concern, not an encoding
// one); returns the length of the last chunk.
std::uint16_t append_chunks(std::vector<std::uint8_t>& out, std::span<const std::uint8_t> data,
                            std::uint16_t previous) {
    std::size_t done = 0;
    while (done < data.size()) {
        const std::size_t n = std::min<std::size_t>(AwsTape::max_chunk_bytes, data.size() - done);
        std::uint8_t flags = 0;
        if (done == 0) {
            flags |= AwsTape::flag_start_of_record;
        }
        if (done + n == data.size()) {
            flags |= AwsTape::flag_end_of_record;
        }
        const auto header = encode_header({.length = static_cast<std::uint16_t>(n),
                                           .previous = previous,
                                           .flags1 = flags,
                                           .flags2 = 0});
        out.insert(out.end(), header.begin(), header.end());
        out.insert(out.end(), data.begin() + static_cast<std::ptrdiff_t>(done),
                   data.begin() + static_cast<std::ptrdiff_t>(done + n));
        previous = static_cast<std::uint16_t>(n);
        done += n;
    }
    return previous;
}

} // namespace

AwsTape::AwsTape(std::filesystem::path path, Access access, int fd)
    : m_path(std::move(path)), m_access(access), m_fd(fd) {}

AwsTape::AwsTape(AwsTape&& other) noexcept
    : m_path(std::move(other.m_path)), m_access(other.m_access),
      m_fd(std::exchange(other.m_fd, -1)), m_blocks(std::move(other.m_blocks)),
      m_position(other.m_position), m_dirty(std::exchange(other.m_dirty, false)) {}

AwsTape& AwsTape::operator=(AwsTape&& other) noexcept {
    if (this != &other) {
        close();
        m_path = std::move(other.m_path);
        m_access = other.m_access;
        m_fd = std::exchange(other.m_fd, -1);
        m_blocks = std::move(other.m_blocks);
        m_position = other.m_position;
        m_dirty = std::exchange(other.m_dirty, false);
    }
    return *this;
}

AwsTape::~AwsTape() {
    close();
}

void AwsTape::close() {
    if (m_fd >= 0) {
        if (m_dirty) {
            ::fdatasync(m_fd);
        }
        ::close(m_fd);
        m_fd = -1;
    }
}

AwsTape AwsTape::open(const std::filesystem::path& path, Access access) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
        throw emu::InputError("AWS tape image '" + path.string() + "': no such file");
    }
    if (!std::filesystem::is_regular_file(path, error)) {
        throw emu::InputError("AWS tape image '" + path.string() + "': not a regular file");
    }
    const int fd =
        ::open(path.c_str(), (access == Access::read_write ? O_RDWR : O_RDONLY) | O_CLOEXEC);
    if (fd < 0) {
        throw emu::InputError("AWS tape image '" + path.string() +
                              "': cannot open it: " + std::generic_category().message(errno));
    }
    try {
        lock_image(fd, access == Access::read_write ? ImageLock::exclusive : ImageLock::shared,
                   "AWS tape image '" + path.string() + "'");
    } catch (...) {
        ::close(fd);
        throw;
    }
    AwsTape tape(path, access, fd);
    tape.scan();
    return tape;
}

AwsTape AwsTape::create(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        throw emu::ConfigError("AWS tape image '" + path.string() +
                               "': cannot create it: " + std::generic_category().message(errno));
    }
    lock_image(fd, ImageLock::exclusive, "AWS tape image '" + path.string() + "'");
    return AwsTape(path, Access::read_write, fd);
}

std::vector<std::uint8_t> AwsTape::encode(std::span<const AwsRecord> records) {
    std::vector<std::uint8_t> out;
    std::uint16_t previous = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const AwsRecord& record = records[i];
        if (!record.tape_mark && record.data.empty()) {
            // AWS has no empty block (an empty chunk is refused on open), as write_block says.
            throw std::logic_error("AWS encode: record " + std::to_string(i + 1) +
                                   " is an empty block that is not a tape mark");
        }
        if (record.tape_mark) {
            const auto header = encode_header(
                {.length = 0, .previous = previous, .flags1 = flag_tape_mark, .flags2 = 0});
            out.insert(out.end(), header.begin(), header.end());
            previous = 0;
        } else {
            previous = append_chunks(out, record.data, previous);
        }
    }
    return out;
}

std::uint64_t AwsTape::file_bytes() const {
    return m_blocks.empty() ? 0 : m_blocks.back().end;
}

void AwsTape::scan() {
    struct stat info {};
    if (::fstat(m_fd, &info) != 0) {
        throw_errno(m_path, "cannot read its size");
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    const std::string name = "AWS tape image '" + m_path.string() + "'";
    std::uint64_t offset = 0;
    std::uint16_t previous = 0;
    bool in_block = false;
    AwsBlock current;
    auto where = [&](std::uint64_t at) {
        return name + ": block " + std::to_string(m_blocks.size() + 1) + " at byte offset " +
               std::to_string(at);
    };
    while (offset < size) {
        if (size - offset < header_bytes) {
            throw emu::InputError(where(offset) + ": truncated chunk header (" +
                                  std::to_string(size - offset) + " of 6 bytes on file)");
        }
        std::array<std::uint8_t, header_bytes> bytes{};
        read_at(offset, bytes);
        const ChunkHeader header = decode_header(bytes);
        check_chunk_header(header, previous, in_block, [&] { return where(offset); });
        if ((header.flags1 & flag_tape_mark) != 0) {
            m_blocks.push_back(AwsBlock{.offset = offset,
                                        .end = offset + header_bytes,
                                        .length = 0,
                                        .last_chunk = 0,
                                        .tape_mark = true});
            offset += header_bytes;
            previous = 0;
            continue;
        }
        const bool starts = (header.flags1 & flag_start_of_record) != 0;
        if (size - offset - header_bytes < header.length) {
            throw emu::InputError(where(in_block ? current.offset : offset) +
                                  ": truncated block: the chunk at byte offset " +
                                  std::to_string(offset) + " claims " +
                                  std::to_string(header.length) + " bytes, " +
                                  std::to_string(size - offset - header_bytes) + " are on file");
        }
        if (starts) {
            current = AwsBlock{.offset = offset};
            in_block = true;
        }
        current.length += header.length;
        offset += header_bytes + header.length;
        previous = header.length;
        if ((header.flags1 & flag_end_of_record) != 0) {
            current.end = offset;
            current.last_chunk = header.length;
            m_blocks.push_back(current);
            in_block = false;
        }
    }
    if (in_block) {
        throw emu::InputError(where(current.offset) +
                              ": truncated block: the file ends before its end-of-record chunk");
    }
}

void AwsTape::read_at(std::uint64_t offset, std::span<std::uint8_t> out) const {
    std::size_t done = 0;
    while (done < out.size()) {
        const ssize_t n =
            ::pread(m_fd, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            throw_errno(m_path, "read error");
        }
        if (n == 0) {
            throw emu::InputError("AWS tape image '" + m_path.string() +
                                  "': the file ended at byte offset " +
                                  std::to_string(offset + done) + " (changed while mounted?)");
        }
        done += static_cast<std::size_t>(n);
    }
}

void AwsTape::write_at(std::uint64_t offset, std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::pwrite(m_fd, bytes.data() + done, bytes.size() - done,
                                   static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            throw_errno(m_path, "write error");
        }
        done += static_cast<std::size_t>(n);
    }
    m_dirty = true;
}

void AwsTape::read_block_data(const AwsBlock& block, std::vector<std::uint8_t>& data) const {
    data.resize(block.length);
    std::uint64_t offset = block.offset;
    std::size_t filled = 0;
    while (filled < block.length) {
        std::array<std::uint8_t, header_bytes> bytes{};
        read_at(offset, bytes);
        const ChunkHeader header = decode_header(bytes);
        if (header.length == 0 || filled + header.length > block.length) {
            throw emu::InputError("AWS tape image '" + m_path.string() +
                                  "': the chunk at byte offset " + std::to_string(offset) +
                                  " changed while mounted");
        }
        read_at(offset + header_bytes, std::span(data).subspan(filled, header.length));
        filled += header.length;
        offset += header_bytes + header.length;
    }
}

AwsTape::Found AwsTape::read_forward(std::vector<std::uint8_t>& data) {
    data.clear();
    if (at_end_of_data()) {
        return Found::end_of_data;
    }
    const AwsBlock& block = m_blocks[m_position];
    if (!block.tape_mark) {
        read_block_data(block, data);
    }
    ++m_position;
    return block.tape_mark ? Found::tape_mark : Found::data;
}

AwsTape::Found AwsTape::read_backward(std::vector<std::uint8_t>& data) {
    data.clear();
    if (at_load_point()) {
        return Found::load_point;
    }
    const AwsBlock& block = m_blocks[m_position - 1];
    if (!block.tape_mark) {
        read_block_data(block, data);
    }
    --m_position;
    return block.tape_mark ? Found::tape_mark : Found::data;
}

AwsTape::Found AwsTape::space_forward(std::uint32_t& length) {
    length = 0;
    if (at_end_of_data()) {
        return Found::end_of_data;
    }
    const AwsBlock& block = m_blocks[m_position++];
    length = block.length;
    return block.tape_mark ? Found::tape_mark : Found::data;
}

AwsTape::Found AwsTape::space_backward(std::uint32_t& length) {
    length = 0;
    if (at_load_point()) {
        return Found::load_point;
    }
    const AwsBlock& block = m_blocks[--m_position];
    length = block.length;
    return block.tape_mark ? Found::tape_mark : Found::data;
}

void AwsTape::seek(std::size_t position) {
    if (position > m_blocks.size()) {
        throw std::out_of_range("AWS tape image '" + m_path.string() + "': position " +
                                std::to_string(position) + " is beyond its " +
                                std::to_string(m_blocks.size()) + " blocks");
    }
    m_position = position;
}

std::uint16_t AwsTape::previous_chunk_length() const {
    return m_position == 0 ? 0 : m_blocks[m_position - 1].last_chunk;
}

void AwsTape::truncate_at_position() {
    if (!writable()) {
        throw std::logic_error("AWS tape image '" + m_path.string() + "' is read-only");
    }
    const std::uint64_t at = m_position == 0 ? 0 : m_blocks[m_position - 1].end;
    if (at_end_of_data() && at == file_bytes()) {
        struct stat info {};
        if (::fstat(m_fd, &info) == 0 && static_cast<std::uint64_t>(info.st_size) == at) {
            return;
        }
    }
    if (::ftruncate(m_fd, static_cast<off_t>(at)) != 0) {
        throw_errno(m_path, "cannot truncate it");
    }
    m_blocks.resize(m_position);
    m_dirty = true;
}

void AwsTape::write_block(std::span<const std::uint8_t> data) {
    if (data.empty()) {
        throw std::logic_error("AWS tape image '" + m_path.string() + "': an empty block");
    }
    truncate_at_position();
    const std::uint64_t start = file_bytes();
    std::vector<std::uint8_t> bytes;
    bytes.reserve(data.size() + header_bytes * (1 + data.size() / max_chunk_bytes));
    const std::uint16_t last = append_chunks(bytes, data, previous_chunk_length());
    // Data before header: every chunk's bytes reach the file before the header that claims them.
    const std::span<const std::uint8_t> all(bytes);
    std::size_t chunk = 0;
    while (chunk < all.size()) {
        const auto length =
            static_cast<std::size_t>(all[chunk] | (static_cast<std::size_t>(all[chunk + 1]) << 8));
        write_at(start + chunk + header_bytes, all.subspan(chunk + header_bytes, length));
        write_at(start + chunk, all.subspan(chunk, header_bytes));
        chunk += header_bytes + length;
    }
    m_blocks.push_back(AwsBlock{.offset = start,
                                .end = start + bytes.size(),
                                .length = static_cast<std::uint32_t>(data.size()),
                                .last_chunk = last,
                                .tape_mark = false});
    ++m_position;
}

void AwsTape::write_tape_mark() {
    truncate_at_position();
    const std::uint64_t start = file_bytes();
    const auto header = encode_header(
        {.length = 0, .previous = previous_chunk_length(), .flags1 = flag_tape_mark, .flags2 = 0});
    write_at(start, header);
    m_blocks.push_back(AwsBlock{.offset = start,
                                .end = start + header_bytes,
                                .length = 0,
                                .last_chunk = 0,
                                .tape_mark = true});
    ++m_position;
    sync();
}

void AwsTape::erase_from_position() {
    truncate_at_position();
}

void AwsTape::sync() {
    if (m_fd >= 0 && m_dirty) {
        if (::fdatasync(m_fd) != 0) {
            throw_errno(m_path, "cannot make it durable (fdatasync)");
        }
        m_dirty = false;
    }
}

} // namespace dev
