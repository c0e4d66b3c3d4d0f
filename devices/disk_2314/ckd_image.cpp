// A 2314 pack in Hercules' uncompressed CKD format; see ckd_image.h. Header layout: Hercules
// cckd.h CKDDASD_DEVHDR; track slot layout: Hercules ckddasd.c and dasdutil.c, verified against
// dasdinit 3.13 output (docs/disk-2314.md, "Pack image" and "What Hercules' tools check").
#include "devices/disk_2314/ckd_image.h"

#include "devices/common/image_lock.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dev {

namespace {

constexpr std::array<std::uint8_t, 8> magic{'C', 'K', 'D', '_', 'P', '3', '7', '0'};
constexpr std::array<std::uint8_t, 8> compressed_magic{'C', 'K', 'D', '_', 'C', '3', '7', '0'};
constexpr std::uint8_t end_marker_byte = 0xFF;

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
           (std::uint32_t{p[3]} << 24);
}
void put_le32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        p[i] = static_cast<std::uint8_t>(v >> (8 * i));
    }
}

std::string errno_text() {
    return std::strerror(errno);
}

std::string place(const std::string& where, std::uint16_t cylinder, std::uint16_t head) {
    return where + ": cylinder " + std::to_string(cylinder) + " head " + std::to_string(head);
}

std::string record_name(std::size_t index, const CkdCount& count) {
    return "record " + std::to_string(index) + " (R" + std::to_string(count.record) + ")";
}

// What a pread_all that did not read everything found.
struct ReadProblem {
    bool end_of_file = false; // the file ended (errno means nothing then)
    std::size_t done = 0;     // bytes read before it
    std::string text;         // the problem, plainly
};

// Reads exactly out.size() bytes at offset; the problem if it could not.
std::optional<ReadProblem> pread_all(int fd, std::span<std::uint8_t> out, std::uint64_t offset) {
    std::size_t done = 0;
    while (done < out.size()) {
        const ssize_t n =
            ::pread(fd, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            return ReadProblem{
                .end_of_file = false, .done = done, .text = "read failed: " + errno_text()};
        }
        if (n == 0) {
            return ReadProblem{.end_of_file = true,
                               .done = done,
                               .text = "short read: the file ends at byte offset " +
                                       std::to_string(offset + done) + ", " + std::to_string(done) +
                                       " of the " + std::to_string(out.size()) +
                                       " bytes wanted (was it truncated while open?)"};
        }
        done += static_cast<std::size_t>(n);
    }
    return std::nullopt;
}

bool pwrite_all(int fd, std::span<const std::uint8_t> bytes, std::uint64_t offset) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::pwrite(fd, bytes.data() + done, bytes.size() - done,
                                   static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    return true;
}

CkdTrack standard_track(std::uint16_t cylinder, std::uint16_t head) {
    CkdTrack track{.flag = 0, .cylinder = cylinder, .head = head, .records = {}};
    track.records.push_back(CkdRecord{
        .count =
            CkdCount{
                .cylinder = cylinder, .head = head, .record = 0, .key_length = 0, .data_length = 8},
        .key = {},
        .data = std::vector<std::uint8_t>(8, 0)});
    return track;
}

} // namespace

std::uint64_t Capacity2314::bytes_used(std::span<const CkdCount> counts) {
    std::uint64_t used = 0;
    std::size_t first = 0;
    if (!counts.empty() && counts[0].record == 0) {
        const std::uint32_t r0 = non_last_bytes(counts[0].key_length, counts[0].data_length);
        const std::uint32_t standard = non_last_bytes(0, 8);
        used += r0 > standard ? r0 - standard : 0;
        first = 1;
    }
    for (std::size_t i = first; i < counts.size(); ++i) {
        const bool last = i + 1 == counts.size();
        used += last ? last_bytes(counts[i].key_length, counts[i].data_length)
                     : non_last_bytes(counts[i].key_length, counts[i].data_length);
    }
    return used;
}

std::uint32_t Capacity2314::records_per_track(std::uint32_t key_length, std::uint32_t data_length) {
    const std::uint32_t last = last_bytes(key_length, data_length);
    if (last > track_bytes) {
        return 0;
    }
    return 1 + (track_bytes - last) / non_last_bytes(key_length, data_length);
}

std::uint32_t Capacity2314::max_block_bytes(std::uint32_t records, std::uint32_t key_length) {
    if (records == 0) {
        return 0;
    }
    // The cost grows with the data length, so the largest that fits is found by bisection.
    std::uint32_t low = 0;
    std::uint32_t high = track_bytes + 1; // never fits
    auto fits_n = [&](std::uint32_t dl) {
        const std::uint64_t total = std::uint64_t{records - 1} * non_last_bytes(key_length, dl) +
                                    last_bytes(key_length, dl);
        return total <= track_bytes;
    };
    if (!fits_n(0)) {
        return 0;
    }
    while (high - low > 1) {
        const std::uint32_t mid = low + (high - low) / 2;
        (fits_n(mid) ? low : high) = mid;
    }
    return low;
}

CkdImage::CkdImage(std::filesystem::path path, int fd, std::uint16_t cylinders, Access access)
    : m_path(std::move(path)), m_fd(fd), m_cylinders(cylinders), m_access(access) {}

CkdImage::CkdImage(CkdImage&& other) noexcept
    : m_path(std::move(other.m_path)), m_fd(other.m_fd), m_cylinders(other.m_cylinders),
      m_access(other.m_access), m_policy(other.m_policy) {
    other.m_fd = -1;
}

CkdImage& CkdImage::operator=(CkdImage&& other) noexcept {
    if (this != &other) {
        close();
        m_path = std::move(other.m_path);
        m_fd = other.m_fd;
        m_cylinders = other.m_cylinders;
        m_access = other.m_access;
        m_policy = other.m_policy;
        other.m_fd = -1;
    }
    return *this;
}

CkdImage::~CkdImage() {
    close();
}

void CkdImage::close() {
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
}

CkdImage CkdImage::create(const std::filesystem::path& path, std::uint16_t cylinders) {
    const std::string what = "2314 pack '" + path.string() + "'";
    if (cylinders != primary_cylinders && cylinders != cylinders_with_alternates) {
        throw emu::ConfigError(what +
                               ": a 2314 pack has 200 cylinders (203 with the alternates), "
                               "not " +
                               std::to_string(cylinders));
    }
    std::error_code error;
    if (std::filesystem::exists(path, error)) {
        throw emu::ConfigError(what + ": the file already exists; not overwriting it");
    }
    std::filesystem::path partial = path;
    partial += ".partial";
    const int fd = ::open(partial.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) {
        throw emu::ConfigError(what + ": " + partial.string() +
                               " exists: it is left by a create that did not finish (killed?); "
                               "remove it and create the pack again");
    }
    if (fd < 0) {
        throw emu::ConfigError(what + ": cannot create " + partial.string() + ": " + errno_text());
    }
    lock_image(fd, ImageLock::exclusive, what); // a new file: no one else can hold it yet
    auto fail = [&](const std::string& step) {
        const std::string reason = errno_text();
        ::close(fd);
        std::filesystem::remove(partial, error);
        throw emu::ConfigError(what + ": " + step + " failed: " + reason);
    };
    std::array<std::uint8_t, header_bytes> header{};
    std::copy(magic.begin(), magic.end(), header.begin());
    put_le32(&header[8], heads);
    put_le32(&header[12], track_slot_bytes);
    header[16] = device_type;
    if (!pwrite_all(fd, header, 0)) {
        fail("writing the device header");
    }
    std::vector<std::uint8_t> cylinder_bytes(std::size_t{heads} * track_slot_bytes);
    for (std::uint16_t cc = 0; cc < cylinders; ++cc) {
        for (std::uint16_t hh = 0; hh < heads; ++hh) {
            const auto slot = encode_track(standard_track(cc, hh));
            std::copy(slot.begin(), slot.end(),
                      cylinder_bytes.begin() + std::ptrdiff_t{hh} * track_slot_bytes);
        }
        if (!pwrite_all(fd, cylinder_bytes,
                        header_bytes + std::uint64_t{cc} * heads * track_slot_bytes)) {
            fail("writing cylinder " + std::to_string(cc));
        }
    }
    if (::fsync(fd) != 0) {
        fail("flushing");
    }
    std::filesystem::rename(partial, path, error);
    if (error) {
        ::close(fd);
        std::filesystem::remove(partial, error);
        throw emu::ConfigError(what + ": cannot rename " + partial.string() + " to it");
    }
    return CkdImage(path, fd, cylinders, Access::read_write);
}

CkdImage CkdImage::open(const std::filesystem::path& path, Access access) {
    const std::string what = "2314 pack '" + path.string() + "'";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        throw emu::InputError(what + ": no such file");
    }
    if (!S_ISREG(st.st_mode)) {
        throw emu::InputError(what + ": not a regular file");
    }
    const int flags = (access == Access::read_only ? O_RDONLY : O_RDWR) | O_CLOEXEC;
    const int fd = ::open(path.c_str(), flags);
    if (fd < 0) {
        throw emu::InputError(what + ": cannot open: " + errno_text());
    }
    try {
        lock_image(fd, access == Access::read_only ? ImageLock::shared : ImageLock::exclusive,
                   what);
    } catch (...) {
        ::close(fd);
        throw;
    }
    auto fail = [&](const std::string& message) {
        ::close(fd);
        throw emu::InputError(what + ": " + message);
    };
    std::array<std::uint8_t, header_bytes> header{};
    if (const auto problem = pread_all(fd, header, 0)) {
        fail(problem->end_of_file
                 ? "truncated device header: the file has " + std::to_string(st.st_size) +
                       " bytes, the header alone needs 512"
                 : "device header: " + problem->text);
    }
    if (std::equal(compressed_magic.begin(), compressed_magic.end(), header.begin())) {
        fail("device header bytes 0-7: 'CKD_C370' is a compressed (CCKD) image; convert it with "
             "cckd2ckd first");
    }
    if (!std::equal(magic.begin(), magic.end(), header.begin())) {
        fail("device header bytes 0-7: not 'CKD_P370' (not a Hercules CKD image)");
    }
    if (le32(&header[8]) != heads) {
        fail("device header field heads (bytes 8-11): " + std::to_string(le32(&header[8])) +
             ", a 2314 has 20");
    }
    if (le32(&header[12]) != track_slot_bytes) {
        fail("device header field track size (bytes 12-15): " + std::to_string(le32(&header[12])) +
             ", a 2314 track slot is 7680");
    }
    if (header[16] != device_type) {
        fail("device header field device type (byte 16): " + emu::hex_constant(header[16], 2) +
             ", a 2314 is X'14'");
    }
    if (header[17] != 0 || header[18] != 0 || header[19] != 0) {
        fail("device header fields file sequence/high cylinder (bytes 17-19) are not zero: "
             "multi-file images are not supported");
    }
    const auto size = static_cast<std::uint64_t>(st.st_size);
    const std::uint64_t per_cylinder = std::uint64_t{heads} * track_slot_bytes;
    std::uint16_t cylinders = 0;
    if (size == file_bytes(primary_cylinders)) {
        cylinders = primary_cylinders;
    } else if (size == file_bytes(cylinders_with_alternates)) {
        cylinders = cylinders_with_alternates;
    } else if (size < file_bytes(primary_cylinders)) {
        fail("truncated: " + std::to_string(size) + " bytes (" +
             std::to_string((size - header_bytes) / per_cylinder) +
             " whole cylinders), a 2314 pack of 200 cylinders needs " +
             std::to_string(file_bytes(primary_cylinders)));
    } else {
        fail("size " + std::to_string(size) + " bytes is neither 200 cylinders (" +
             std::to_string(file_bytes(primary_cylinders)) + ") nor 203 (" +
             std::to_string(file_bytes(cylinders_with_alternates)) + ")");
    }
    return CkdImage(path, fd, cylinders, access);
}

void CkdImage::check_address(std::uint16_t cylinder, std::uint16_t head) const {
    if (cylinder >= m_cylinders || head >= heads) {
        throw std::out_of_range("2314 pack '" + m_path.string() + "': no cylinder " +
                                std::to_string(cylinder) + " head " + std::to_string(head));
    }
}

std::vector<std::uint8_t> CkdImage::encode_track(const CkdTrack& track) {
    std::vector<std::uint8_t> slot(track_slot_bytes, 0);
    const auto ha = ckd::encode_home_address(
        CkdHomeAddress{.flag = track.flag, .cylinder = track.cylinder, .head = track.head});
    std::copy(ha.begin(), ha.end(), slot.begin());
    std::size_t p = ha.size();
    for (const CkdRecord& r : track.records) {
        if (p + count_bytes + r.key.size() + r.data.size() + end_marker_bytes > slot.size()) {
            throw std::length_error("2314 track: the records do not fit the track slot");
        }
        const auto count = ckd::encode_count(r.count);
        std::copy(count.begin(), count.end(), slot.begin() + static_cast<std::ptrdiff_t>(p));
        p += count_bytes;
        std::copy(r.key.begin(), r.key.end(), slot.begin() + static_cast<std::ptrdiff_t>(p));
        p += r.key.size();
        std::copy(r.data.begin(), r.data.end(), slot.begin() + static_cast<std::ptrdiff_t>(p));
        p += r.data.size();
    }
    std::fill_n(slot.begin() + static_cast<std::ptrdiff_t>(p), end_marker_bytes, end_marker_byte);
    return slot;
}

std::optional<std::string> CkdImage::structure_problem(const CkdTrack& track) {
    std::size_t used = home_address_bytes + end_marker_bytes;
    std::vector<CkdCount> counts;
    for (std::size_t i = 0; i < track.records.size(); ++i) {
        const CkdRecord& r = track.records[i];
        if (r.key.size() != r.count.key_length || r.data.size() != r.count.data_length) {
            return record_name(i, r.count) + ": key/data sizes disagree with its count (KL " +
                   std::to_string(r.count.key_length) + ", DL " +
                   std::to_string(r.count.data_length) + ")";
        }
        if (r.count.cylinder == 0xFFFF && r.count.head == 0xFFFF) {
            return record_name(i, r.count) + ": count CCHH X'FFFFFFFF' reads as the end marker";
        }
        used += count_bytes + r.key.size() + r.data.size();
        counts.push_back(r.count);
    }
    if (used > track_slot_bytes) {
        return "the records take " + std::to_string(used) +
               " bytes with HA and end marker, the track slot holds 7680";
    }
    if (!track.records.empty() && track.records[0].count.record != 0) {
        return "the first record is R" + std::to_string(track.records[0].count.record) + ", not R0";
    }
    const std::uint64_t capacity = Capacity2314::bytes_used(counts);
    if (capacity > Capacity2314::track_bytes) {
        return "the records need " + std::to_string(capacity) +
               " bytes by the 2314 capacity rule, a track holds 7294";
    }
    return std::nullopt;
}

CkdTrack CkdImage::decode_track(std::span<const std::uint8_t> slot, std::uint16_t cylinder,
                                std::uint16_t head, const std::string& where) {
    const std::string at = place(where, cylinder, head);
    const CkdHomeAddress ha = ckd::decode_home_address(slot);
    CkdTrack track;
    track.flag = ha.flag;
    track.cylinder = ha.cylinder;
    track.head = ha.head;
    if (track.flag != 0) {
        throw emu::InputError(at + ": home address flag byte is " + std::to_string(track.flag) +
                              ", not 0 (a compressed or damaged track)");
    }
    if (track.cylinder != cylinder || track.head != head) {
        throw emu::InputError(at + ": home address says cylinder " +
                              std::to_string(track.cylinder) + " head " +
                              std::to_string(track.head) + ", not its own slot");
    }
    std::size_t p = home_address_bytes;
    for (std::size_t index = 0;; ++index) {
        if (p + count_bytes > slot.size()) {
            throw emu::InputError(at + ": record " + std::to_string(index) +
                                  ": no end-of-track marker before the end of the slot");
        }
        const std::uint8_t* c = &slot[p];
        if (std::all_of(c, c + end_marker_bytes, [](std::uint8_t b) { return b == 0xFF; })) {
            break;
        }
        const CkdCount count = ckd::decode_count(slot.subspan(p, count_bytes));
        if (count.cylinder == 0xFFFF && count.head == 0xFFFF) {
            throw emu::InputError(at + ": " + record_name(index, count) +
                                  ": count CCHH X'FFFFFFFF' without a full end-of-track marker");
        }
        const std::size_t body = std::size_t{count.key_length} + count.data_length;
        if (p + count_bytes + body + end_marker_bytes > slot.size()) {
            throw emu::InputError(
                at + ": " + record_name(index, count) + " (KL " + std::to_string(count.key_length) +
                ", DL " + std::to_string(count.data_length) + ", at byte " + std::to_string(p) +
                ") overruns the end-of-track marker: the slot has 7680 bytes");
        }
        p += count_bytes;
        CkdRecord record{.count = count,
                         .key = {slot.begin() + static_cast<std::ptrdiff_t>(p),
                                 slot.begin() + static_cast<std::ptrdiff_t>(p + count.key_length)},
                         .data = {}};
        p += count.key_length;
        record.data.assign(slot.begin() + static_cast<std::ptrdiff_t>(p),
                           slot.begin() + static_cast<std::ptrdiff_t>(p + count.data_length));
        p += count.data_length;
        track.records.push_back(std::move(record));
    }
    if (auto problem = structure_problem(track)) {
        throw emu::InputError(at + ": " + *problem);
    }
    return track;
}

CkdTrack CkdImage::read_track(std::uint16_t cylinder, std::uint16_t head) const {
    check_address(cylinder, head);
    std::vector<std::uint8_t> slot(track_slot_bytes);
    if (const auto problem = pread_all(m_fd, slot, slot_offset(cylinder, head))) {
        throw emu::InputError(place("2314 pack '" + m_path.string() + "'", cylinder, head) + ": " +
                              problem->text);
    }
    return decode_track(slot, cylinder, head, "2314 pack '" + m_path.string() + "'");
}

void CkdImage::write_track(const CkdTrack& track) {
    check_address(track.cylinder, track.head);
    const std::string at = place("2314 pack '" + m_path.string() + "'", track.cylinder, track.head);
    if (read_only()) {
        throw emu::ConfigError(at + ": the pack is open read-only");
    }
    if (track.flag != 0) {
        throw emu::InputError(at + ": home address flag byte must be 0");
    }
    if (auto problem = structure_problem(track)) {
        throw emu::InputError(at + ": not written: " + *problem);
    }
    const auto slot = encode_track(track);
    if (!pwrite_all(m_fd, slot, slot_offset(track.cylinder, track.head))) {
        throw emu::ConfigError(at + ": write failed: " + errno_text());
    }
    if (m_policy == SyncPolicy::every_track && ::fdatasync(m_fd) != 0) {
        throw emu::ConfigError(at + ": flush failed: " + errno_text());
    }
}

void CkdImage::sync() {
    if (!read_only() && ::fdatasync(m_fd) != 0) {
        throw emu::ConfigError("2314 pack '" + m_path.string() +
                               "': flush failed: " + errno_text());
    }
}

void CkdImage::verify() const {
    for (std::uint16_t cc = 0; cc < m_cylinders; ++cc) {
        for (std::uint16_t hh = 0; hh < heads; ++hh) {
            (void)read_track(cc, hh);
        }
    }
}

} // namespace dev
