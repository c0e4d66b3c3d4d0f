// ANIM.WORK as the array area's work spill; see work_dataset.h.
#include "animsys/library/work_dataset.h"

#include "emulator/core/error.h"

#include <algorithm>

namespace anim {

namespace {

constexpr std::uint32_t work_block_bytes = 3520; // layouts.md section 12: RECFM F 3520

struct Opened {
    emu::DatasetServices& services;
    emu::DatasetHandle handle;
    Opened(emu::DatasetServices& s, const std::string& dsname)
        : services(s), handle(s.open(dsname)) {}
    ~Opened() { services.close(handle); }
    Opened(const Opened&) = delete;
    Opened& operator=(const Opened&) = delete;
};

} // namespace

void WorkDataset::save(std::span<const std::uint8_t> block) {
    const auto length = static_cast<std::uint32_t>(block.size());
    std::vector<std::uint8_t> stream(4 + block.size());
    stream[0] = static_cast<std::uint8_t>(length >> 24);
    stream[1] = static_cast<std::uint8_t>(length >> 16);
    stream[2] = static_cast<std::uint8_t>(length >> 8);
    stream[3] = static_cast<std::uint8_t>(length);
    std::copy(block.begin(), block.end(), stream.begin() + 4);
    Opened work(m_services, m_dsname);
    const std::uint32_t have = m_services.blocks(work.handle);
    std::vector<emu::dasd::Bytes> appended;
    for (std::uint32_t at = 0, n = 0; at < stream.size(); at += work_block_bytes, ++n) {
        emu::dasd::Bytes data(work_block_bytes, 0);
        const auto take = std::min<std::size_t>(work_block_bytes, stream.size() - at);
        std::copy_n(stream.begin() + at, take, data.begin());
        if (n < have) {
            m_services.write_block(work.handle, n, data); // rewritten in place
        } else {
            appended.push_back(std::move(data));
        }
        ++m_written;
    }
    if (!appended.empty()) {
        m_services.append_blocks(work.handle, appended);
    }
}

std::vector<std::uint8_t> WorkDataset::restore() {
    Opened work(m_services, m_dsname);
    const emu::dasd::Bytes first = m_services.read_block(work.handle, 0);
    ++m_read;
    if (first.size() < 4) {
        throw emu::InputError(m_dsname + ": block 0 is " + std::to_string(first.size()) +
                              " bytes; it must begin with the fullword length");
    }
    const std::uint32_t length = std::uint32_t{first[0]} << 24 | std::uint32_t{first[1]} << 16 |
                                 std::uint32_t{first[2]} << 8 | first[3];
    const std::uint32_t blocks = (4 + length + work_block_bytes - 1) / work_block_bytes;
    if (blocks > m_services.blocks(work.handle)) {
        throw emu::InputError(m_dsname + ": block 0, field LENGTH: " + std::to_string(length) +
                              " bytes runs past the dataset's " +
                              std::to_string(m_services.blocks(work.handle)) + " blocks");
    }
    std::vector<std::uint8_t> stream(first.begin(), first.end());
    for (std::uint32_t n = 1; n < blocks; ++n) {
        const emu::dasd::Bytes data = m_services.read_block(work.handle, n);
        ++m_read;
        stream.insert(stream.end(), data.begin(), data.end());
    }
    return {stream.begin() + 4, stream.begin() + 4 + length};
}

} // namespace anim
