// Buffer loads on the pack and played from there; see buffer_loads.h.
#include "animsys/display/buffer_loads.h"

#include "emulator/core/error.h"
#include "emulator/core/time_text.h"

#include <algorithm>
#include <cstdio>

namespace anim {

namespace {

constexpr std::uint32_t block_bytes = 3520; // RECFM F 3520, as the libraries (layouts.md 12)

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

BufferLoads::BufferLoads(emu::DatasetServices& services, int drive) : m_services(services) {
    const std::string dsname(buffer_loads_dsname);
    try {
        m_handle = services.open(dsname);
    } catch (const emu::InputError&) {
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
}

BufferLoads::~BufferLoads() {
    m_services.close(m_handle);
}

void BufferLoads::record(const emu::CoreStorage& core, std::uint32_t address, std::uint32_t bytes,
                         const std::string& label) {
    const auto list = core.view(address, bytes);
    std::vector<emu::dasd::Bytes> blocks;
    for (std::uint32_t at = 0; at < bytes; at += block_bytes) {
        emu::dasd::Bytes block(block_bytes, 0);
        const std::uint32_t n = std::min(block_bytes, bytes - at);
        std::copy_n(list.begin() + at, n, block.begin());
        blocks.push_back(std::move(block));
    }
    const std::uint32_t first = m_services.append_blocks(m_handle, blocks);
    m_loads.push_back(Stored{.label = label, .first_block = first, .bytes = bytes});
}

Playback BufferLoads::play(emu::graphics::DisplayLibrary& library, emu::Supervisor& supervisor,
                           std::uint32_t address, int frames_per_second) {
    Playback p;
    p.frames_per_second = std::clamp(frames_per_second, 1, 24);
    const emu::Ticks period = 1'000'000'000 / p.frames_per_second;
    const emu::Ticks start = supervisor.now();
    for (std::size_t k = 0; k < m_loads.size(); ++k) {
        const Stored& s = m_loads[k];
        const emu::Ticks due = start + static_cast<emu::Ticks>(k) * period;
        if (supervisor.now() < due) {
            supervisor.loop().run_until(due); // the program waits for its frame's time
        }
        PlayedFrame f{.label = s.label, .bytes = s.bytes};
        emu::Ticks t = supervisor.now();
        (void)m_services.read_into(m_handle, s.first_block, s.bytes, address);
        f.read_ns = supervisor.now() - t;
        t = supervisor.now();
        f.load_ns = library.execute_list(address, s.bytes);
        const emu::Ticks shown = supervisor.now();
        // A frame is on time when it is on the 2250 before the next frame's time.
        f.late_ns = shown > due + period ? shown - (due + period) : 0;
        p.frames.push_back(std::move(f));
    }
    // The playback lasts until the last frame's time is over, or longer when it fell behind.
    p.elapsed_ns =
        std::max(supervisor.now(), start + static_cast<emu::Ticks>(m_loads.size()) * period) -
        start;
    return p;
}

} // namespace anim
