// Host speed of the 835's film output: frames a second written as 1,024 x 1,024 PNG files for a
// frame of 2,000 vectors (the full raster, no lens mask), and the rendering alone. Run by hand;
// the figure is recorded in docs/plotter-835.md ("Benchmark").
#include "frontend/film/film_writer.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <unistd.h>

namespace {

dev::FilmFrame frame_of_2000_vectors() {
    dev::FilmFrame frame;
    frame.number = 1;
    frame.lens = dev::Lens::full_raster;
    frame.raster = 1024;
    std::uint32_t seed = 12345;
    const auto next = [&seed] {
        seed = seed * 1'103'515'245u + 12'345u;
        return static_cast<std::uint16_t>((seed >> 16) % 1024);
    };
    std::uint16_t x = 512, y = 512;
    for (int i = 0; i < 2000; ++i) {
        // Short and long vectors, as a line drawing with text mixes them.
        const std::uint16_t nx =
            i % 10 == 0 ? next()
                        : static_cast<std::uint16_t>(std::clamp(x + (next() % 81) - 40, 0, 1023));
        const std::uint16_t ny =
            i % 10 == 0 ? next()
                        : static_cast<std::uint16_t>(std::clamp(y + (next() % 81) - 40, 0, 1023));
        frame.strokes.push_back({x, y, nx, ny, 3});
        x = nx;
        y = ny;
    }
    return frame;
}

void BM_RenderFrame2000Vectors(benchmark::State& state) {
    const auto frame = frame_of_2000_vectors();
    for (auto _ : state) {
        benchmark::DoNotOptimize(front::render_frame(frame, 1, front::FilmLook::print));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderFrame2000Vectors)->Unit(benchmark::kMillisecond);

void BM_WritePngFrame2000Vectors(benchmark::State& state) {
    const auto frame = frame_of_2000_vectors();
    const auto dir =
        std::filesystem::temp_directory_path() / ("m44_plot_bench_" + std::to_string(::getpid()));
    front::FilmWriter writer({.folder = dir});
    for (auto _ : state) {
        writer.write(frame);
    }
    state.SetItemsProcessed(state.iterations()); // items/s = frames per host second
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WritePngFrame2000Vectors)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
