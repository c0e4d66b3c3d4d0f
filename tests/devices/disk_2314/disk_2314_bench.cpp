// How many dataset-like bytes a host second moves through 2314 channel programs: a pack whose
// tracks each hold two 3520-byte blocks (the classic 2314 half-track block), read a cylinder at
// a time with Seek, Search ID Equal / TIC, Read Data and 39 chained Read CKD multitrack CCWs,
// through the real channel, storage and CKD image. Not a test: run by hand (disk_bench).
#include "devices/disk_2314/ckd_image.h"
#include "devices/disk_2314/disk_2314.h"
#include "emulator/channel/channel.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <unistd.h>

namespace {

constexpr std::uint16_t block_bytes = 3520;
constexpr std::uint16_t cylinders_read = 10;

std::filesystem::path make_pack() {
    const auto path = std::filesystem::temp_directory_path() /
                      ("disk_bench_" + std::to_string(::getpid()) + ".2314");
    std::filesystem::remove(path);
    dev::CkdImage image = dev::CkdImage::create(path);
    for (std::uint16_t cc = 0; cc < cylinders_read; ++cc) {
        for (std::uint16_t hh = 0; hh < dev::CkdImage::heads; ++hh) {
            dev::CkdTrack track{.flag = 0, .cylinder = cc, .head = hh, .records = {}};
            for (std::uint8_t r = 0; r <= 2; ++r) {
                const std::uint16_t dl = r == 0 ? 8 : block_bytes;
                track.records.push_back(dev::CkdRecord{
                    .count = {.cylinder = cc,
                              .head = hh,
                              .record = r,
                              .key_length = 0,
                              .data_length = dl},
                    .key = {},
                    .data = std::vector<std::uint8_t>(dl, static_cast<std::uint8_t>(r + hh))});
            }
            image.write_track(track);
        }
    }
    return path;
}

void BM_ReadCylindersWithReadCkdMultitrack(benchmark::State& state) {
    const auto path = make_pack();
    emu::CoreStorage storage{262'144};
    emu::EventLoop loop;
    emu::Channel channel{1, emu::ChannelKind::high_speed_multiplexor, storage, loop};
    dev::Disk2314 disk;
    disk.mount(dev::CkdImage::open(path, dev::CkdImage::Access::read_only));
    channel.attach(0x90, disk);
    auto ccw = [&](std::uint32_t at, std::uint8_t command, std::uint32_t data, std::uint8_t flags,
                   std::uint16_t count) {
        storage.store_u64(
            at, emu::Ccw{.command = command, .data_address = data, .flags = flags, .count = count}
                    .encode());
    };
    const std::uint8_t cc = emu::Ccw::chain_command;
    std::uint64_t bytes = 0;
    emu::Ticks emulated_ns = 0;
    std::uint16_t cylinder = 0;
    for (auto _ : state) {
        const emu::Ticks began = loop.now();
        for (int i = 0; i < 6; ++i) {
            storage.store_u8(0x500 + i, 0);
        }
        storage.store_u8(0x503, static_cast<std::uint8_t>(cylinder));
        storage.store_u8(0x508, 0);
        storage.store_u8(0x509, static_cast<std::uint8_t>(cylinder));
        storage.store_u16(0x50A, 0);
        storage.store_u8(0x50C, 1);
        ccw(0x100, 0x07, 0x500, cc, 6);
        ccw(0x108, 0x31, 0x508, cc, 5);
        ccw(0x110, 0x08, 0x108, 0, 1);
        ccw(0x118, 0x06, 0x1000, cc, block_bytes);
        for (std::uint32_t k = 0; k < 39; ++k) {
            ccw(0x120 + 8 * k, 0x9E, 0x2000, k == 38 ? 0 : cc, 8 + block_bytes);
        }
        storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = 0x100}.encode());
        channel.start_io(emu::DeviceAddress{0x190});
        while (loop.run_next()) {
        }
        while (channel.interruption_pending()) {
            channel.accept_interruption();
        }
        bytes += 40ULL * block_bytes;
        emulated_ns += loop.now() - began;
        cylinder = static_cast<std::uint16_t>((cylinder + 1) % cylinders_read);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
    state.counters["emulated_ms_per_cylinder"] =
        static_cast<double>(emulated_ns) / 1e6 / static_cast<double>(state.iterations());
    std::filesystem::remove(path);
}
BENCHMARK(BM_ReadCylindersWithReadCkdMultitrack)->Unit(benchmark::kMillisecond);

} // namespace
