// Dataset bytes per host second through channel programs on the 2401-6: chains of Write CCWs
// (8,000-byte blocks) and chains of Read CCWs, through a real emu::Channel, emu::CoreStorage and
// the AWSTAPE image on the host file system. Figures are recorded in docs/tape-2400.md.
#include "devices/tape_2400/tape_2400.h"
#include "emulator/channel/channel.h"
#include "emulator/storage/core_storage.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

constexpr std::uint32_t block_bytes = 8'000;
constexpr std::uint32_t blocks_per_chain = 16;
constexpr std::uint32_t data_area = 0x1000;

class Rig {
public:
    Rig() {
        m_path = std::filesystem::temp_directory_path() /
                 ("m44_tape_bench_" + std::to_string(::getpid()) + ".aws");
        std::ofstream(m_path, std::ios::trunc).close();
        m_drive.mount(m_path, true);
        m_channel.attach(0x80, m_drive);
        for (std::uint32_t i = 0; i < blocks_per_chain * block_bytes; ++i) {
            m_storage.store_u8(data_area + i, static_cast<std::uint8_t>(i * 7));
        }
    }
    ~Rig() {
        m_drive.unmount();
        std::error_code ignored;
        std::filesystem::remove(m_path, ignored);
    }
    // One channel program of blocks_per_chain commands, run to its interruption.
    void chain(std::uint8_t command) {
        for (std::uint32_t i = 0; i < blocks_per_chain; ++i) {
            const std::uint8_t flags = i + 1 < blocks_per_chain ? emu::Ccw::chain_command : 0;
            m_storage.store_u64(0x100 + 8 * i, emu::Ccw{.command = command,
                                                        .data_address = data_area + i * block_bytes,
                                                        .flags = flags,
                                                        .count = block_bytes}
                                                   .encode());
        }
        m_storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
        m_channel.start_io(emu::DeviceAddress{0x180});
        while (!m_channel.interruption_pending() && m_loop.run_next()) {
        }
        m_channel.accept_interruption();
    }
    void rewind() {
        m_storage.store_u64(
            0x100, emu::Ccw{.command = 0x07, .data_address = 0, .flags = 0, .count = 1}.encode());
        m_storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
        m_channel.start_io(emu::DeviceAddress{0x180});
        while (m_loop.run_next()) {
        }
        while (m_channel.interruption_pending()) {
            m_channel.accept_interruption();
        }
    }
    emu::Ticks now() const { return m_loop.now(); }

private:
    std::filesystem::path m_path;
    emu::CoreStorage m_storage{262'144};
    emu::EventLoop m_loop;
    emu::Channel m_channel{1, emu::ChannelKind::high_speed_multiplexor, m_storage, m_loop};
    dev::Tape2400 m_drive;
};

void BM_Tape2400WriteChain(benchmark::State& state) {
    Rig rig;
    std::uint64_t chains = 0;
    for (auto _ : state) {
        if (++chains % 64 == 0) {
            state.PauseTiming();
            rig.rewind();
            state.ResumeTiming();
        }
        rig.chain(0x01);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * blocks_per_chain *
                            block_bytes);
}
BENCHMARK(BM_Tape2400WriteChain);

void BM_Tape2400ReadChain(benchmark::State& state) {
    Rig rig;
    for (int i = 0; i < 8; ++i) {
        rig.chain(0x01);
    }
    rig.rewind();
    std::uint64_t chains = 0;
    for (auto _ : state) {
        if (chains++ % 8 == 0 && chains > 1) {
            state.PauseTiming();
            rig.rewind();
            state.ResumeTiming();
        }
        rig.chain(0x02);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * blocks_per_chain *
                            block_bytes);
}
BENCHMARK(BM_Tape2400ReadChain);

} // namespace
