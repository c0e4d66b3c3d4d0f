// Overlay segments on the system pack; see pack_segment_library.h.
#include "emulator/datasets/pack_segment_library.h"

#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>

namespace emu {

namespace {

constexpr std::uint16_t block_bytes = 3520;
constexpr std::uint32_t entry_bytes = 16;
constexpr std::uint32_t max_entries = block_bytes / entry_bytes;

std::uint32_t blocks_for(std::size_t bytes) {
    return static_cast<std::uint32_t>((bytes + block_bytes - 1) / block_bytes);
}

void put_f(emu::dasd::Bytes& b, std::size_t at, std::uint32_t v) {
    b[at] = static_cast<std::uint8_t>(v >> 24);
    b[at + 1] = static_cast<std::uint8_t>(v >> 16);
    b[at + 2] = static_cast<std::uint8_t>(v >> 8);
    b[at + 3] = static_cast<std::uint8_t>(v);
}

std::uint32_t get_f(const emu::dasd::Bytes& b, std::size_t at) {
    return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 |
           std::uint32_t{b[at + 2]} << 8 | b[at + 3];
}

} // namespace

void PackSegmentLibrary::install(DatasetServices& services, int drive,
                                 const std::vector<SegmentImage>& images,
                                 const std::string& dsname) {
    if (images.size() > max_entries) {
        throw ConfigError(dsname + ": " + std::to_string(images.size()) +
                          " segments; the directory block holds " + std::to_string(max_entries));
    }
    std::vector<emu::dasd::Bytes> blocks(1, emu::dasd::Bytes(block_bytes, 0));
    for (std::size_t i = 0; i < images.size(); ++i) {
        const SegmentImage& image = images[i];
        if (image.name.empty() || image.name.size() > 8) {
            throw ConfigError(dsname + ": segment name '" + image.name +
                              "' is not 1 to 8 characters");
        }
        emu::dasd::Bytes& directory = blocks[0];
        const std::string padded = (image.name + "        ").substr(0, 8);
        for (std::size_t c = 0; c < 8; ++c) {
            directory[i * entry_bytes + c] = ascii_to_ebcdic(padded[c]);
        }
        put_f(directory, i * entry_bytes + 8, static_cast<std::uint32_t>(blocks.size()));
        put_f(directory, i * entry_bytes + 12, static_cast<std::uint32_t>(image.bytes.size()));
        for (std::size_t at = 0; at < image.bytes.size(); at += block_bytes) {
            emu::dasd::Bytes block(block_bytes, 0);
            const std::size_t n = std::min<std::size_t>(block_bytes, image.bytes.size() - at);
            std::copy_n(image.bytes.begin() + static_cast<std::ptrdiff_t>(at), n, block.begin());
            blocks.push_back(std::move(block));
        }
    }
    services.put(drive, dsname,
                 emu::dasd::DatasetAttributes{.dsorg = emu::dasd::dsorg_ps,
                                              .recfm = emu::dasd::recfm_f,
                                              .lrecl = block_bytes,
                                              .blksize = block_bytes},
                 emu::dasd::SpaceRequest{}, blocks);
}

PackSegmentLibrary::PackSegmentLibrary(DatasetServices& services, const std::string& dsname)
    : m_services(services), m_dsname(dsname), m_handle(services.open(dsname)) {
    const std::uint32_t blocks = services.blocks(m_handle);
    emu::dasd::Bytes directory;
    try {
        directory = services.read_block(m_handle, 0);
    } catch (...) {
        services.close(m_handle);
        throw;
    }
    for (std::uint32_t i = 0; i < max_entries; ++i) {
        const std::size_t at = i * entry_bytes;
        if (directory[at] == 0) {
            break;
        }
        Entry e;
        for (std::size_t c = 0; c < 8; ++c) {
            e.name += ebcdic_to_ascii(directory[at + c]);
        }
        while (!e.name.empty() && e.name.back() == ' ') {
            e.name.pop_back();
        }
        e.first_block = get_f(directory, at + 8);
        e.length = get_f(directory, at + 12);
        if (e.first_block == 0 || e.first_block + blocks_for(e.length) > blocks) {
            services.close(m_handle);
            throw InputError(dsname + ": block 0, entry " + std::to_string(i + 1) + " (" + e.name +
                             "), field FIRST BLOCK: blocks " + std::to_string(e.first_block) +
                             " on for " + std::to_string(e.length) + " bytes run past the " +
                             std::to_string(blocks) + " blocks of the dataset");
        }
        m_directory.push_back(std::move(e));
    }
}

PackSegmentLibrary::~PackSegmentLibrary() {
    m_services.close(m_handle);
}

std::string PackSegmentLibrary::describe() const {
    return "the system pack (" + m_dsname + ")";
}

IoResult PackSegmentLibrary::read_segment(Supervisor& /*supervisor*/, const SegmentImage& image,
                                          std::uint32_t address) {
    for (const Entry& e : m_directory) {
        if (e.name == image.name) {
            if (e.length != image.bytes.size()) {
                throw InputError(m_dsname + ": segment " + image.name + " is " +
                                 std::to_string(e.length) + " bytes on the pack, " +
                                 std::to_string(image.bytes.size()) + " declared");
            }
            return m_services.read_into(m_handle, e.first_block, e.length, address);
        }
    }
    throw InputError(m_dsname + ": no segment " + image.name + " in the directory");
}

} // namespace emu
