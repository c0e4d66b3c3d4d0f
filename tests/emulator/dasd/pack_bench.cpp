// Dataset bytes per host second through the volume layer on an image (ImageVolumeStore): a new
// 1 MB sequential dataset put (data tracks, then the DSCB write order with its syncs) and read
// back. Built, not registered as a test.
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/volume.h"

#include <benchmark/benchmark.h>
#include <filesystem>

namespace {

constexpr std::size_t dataset_bytes = 1 << 20;

std::vector<emu::dasd::Bytes> blocks() {
    std::vector<emu::dasd::Bytes> out;
    for (std::size_t at = 0; at < dataset_bytes; at += 3520) {
        out.emplace_back(std::min<std::size_t>(3520, dataset_bytes - at) / 80 * 80, 0xC1);
    }
    return out;
}

struct Pack {
    std::filesystem::path path = std::filesystem::temp_directory_path() / "m44_pack_bench.2314";
    Pack() {
        std::filesystem::remove(path);
        dev::CkdImage image = dev::CkdImage::create(path);
        emu::dasd::ImageVolumeStore store(image);
        emu::dasd::Volume::init(store, "BENCH1", "BENCH");
    }
    ~Pack() { std::filesystem::remove(path); }
};

const emu::dasd::DatasetAttributes fb80{emu::dasd::dsorg_ps,
                                        emu::dasd::recfm_f | emu::dasd::recfm_blocked, 80, 3520};

void BM_PutSequential(benchmark::State& state) {
    Pack pack;
    dev::CkdImage image = dev::CkdImage::open(pack.path);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    const auto data = blocks();
    std::size_t bytes = 0;
    for (const auto& b : data) {
        bytes += b.size();
    }
    for (auto _ : state) {
        volume.put_sequential("BENCH.DATA", fb80, {}, data);
        state.PauseTiming();
        volume.remove("BENCH.DATA");
        state.ResumeTiming();
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_PutSequential)->Unit(benchmark::kMillisecond);

void BM_GetSequential(benchmark::State& state) {
    Pack pack;
    dev::CkdImage image = dev::CkdImage::open(pack.path);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    const auto data = blocks();
    volume.put_sequential("BENCH.DATA", fb80, {}, data);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const auto read = volume.read_sequential("BENCH.DATA");
        bytes += read.size() * 3520;
        benchmark::DoNotOptimize(read.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_GetSequential)->Unit(benchmark::kMillisecond);

} // namespace
