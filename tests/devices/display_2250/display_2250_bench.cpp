// Benchmark: IBM 2250 Model 1 regenerations per host second for a full 8K buffer of absolute
// vectors (Start Regeneration Timer, Set Mode absolute vector, 2,046 vectors, Transfer to 0):
// the order interpreter alone, and the device on a FakeSubchannel (events, commit, report).
#include "tests/devices/display_2250/display_rig.h"

#include <benchmark/benchmark.h>

namespace {

test::BufferImage full_buffer_of_vectors() {
    test::BufferImage image;
    image.order(dev::Order::start_regeneration_timer).order(dev::Order::absolute_vector);
    std::uint32_t seed = 12345;
    while (image.here() + 8 <= 8'192) {
        seed = seed * 1103515245 + 12345;
        const auto x = static_cast<std::uint16_t>((seed >> 8) % 1024);
        const auto y = static_cast<std::uint16_t>((seed >> 18) % 1024);
        image.draw(x, y);
    }
    image.order(dev::Order::transfer, 0);
    return image;
}

void BM_RegenerationPassFull8KVectors(benchmark::State& state) {
    const auto image = full_buffer_of_vectors();
    const dev::BeamState start{};
    dev::PassSetup setup;
    setup.limit_ns = emu::ns_per_s;
    for (auto _ : state) {
        auto pass = dev::run_regeneration(image.get(), start, setup);
        benchmark::DoNotOptimize(pass.duration_ns);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["regenerations_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RegenerationPassFull8KVectors);

void BM_DeviceRegenerationsFull8KVectors(benchmark::State& state) {
    test::DisplayRig rig;
    rig.load_and_start(full_buffer_of_vectors());
    rig.regenerations(1);
    for (auto _ : state) {
        rig.regenerations(1);
    }
    state.counters["regenerations_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["emulated_ms_per_pass"] =
        static_cast<double>(rig.display.last_regeneration().report.regeneration_ns) / 1e6;
}
BENCHMARK(BM_DeviceRegenerationsFull8KVectors);

} // namespace
