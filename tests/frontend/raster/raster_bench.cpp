// Host time to rasterise one 1024 x 1024 face of a full buffer's worth of vectors (~2000), for
// docs/display-rendering.md. Part of m44_bench: m44_bench --benchmark_filter=render
#include "frontend/raster/phosphor_raster.h"

#include <benchmark/benchmark.h>

namespace {

// A deterministic generator, so every run draws the same picture.
struct Lcg {
    std::uint32_t state = 12345;
    int next(int bound) {
        state = state * 1664525u + 1013904223u;
        return static_cast<int>((state >> 8) % static_cast<std::uint32_t>(bound));
    }
};

// 2000 vectors of a drawing: connected short strokes (10-60 RU), as pictures and characters are.
std::vector<dev::Stroke> drawing() {
    Lcg r;
    std::vector<dev::Stroke> out;
    int x = 512;
    int y = 512;
    for (int i = 0; i < 2000; ++i) {
        dev::Stroke s;
        s.x0 = static_cast<std::uint16_t>(x);
        s.y0 = static_cast<std::uint16_t>(y);
        x = std::clamp(x + r.next(121) - 60, 0, 1023);
        y = std::clamp(y + r.next(121) - 60, 0, 1023);
        s.x1 = static_cast<std::uint16_t>(x);
        s.y1 = static_cast<std::uint16_t>(y);
        s.intensity = static_cast<std::uint8_t>(128 + r.next(128));
        out.push_back(s);
    }
    return out;
}

// 2000 vectors with random ends anywhere on the face (mean length ~ 540 RU): the worst case.
std::vector<dev::Stroke> scattered() {
    Lcg r;
    std::vector<dev::Stroke> out;
    for (int i = 0; i < 2000; ++i) {
        dev::Stroke s;
        s.x0 = static_cast<std::uint16_t>(r.next(1024));
        s.y0 = static_cast<std::uint16_t>(r.next(1024));
        s.x1 = static_cast<std::uint16_t>(r.next(1024));
        s.y1 = static_cast<std::uint16_t>(r.next(1024));
        out.push_back(s);
    }
    return out;
}

void BM_render_drawing_2000(benchmark::State& state) {
    const auto strokes = drawing();
    for (auto _ : state) {
        benchmark::DoNotOptimize(front::render(strokes, 1024));
    }
}
BENCHMARK(BM_render_drawing_2000)->Unit(benchmark::kMillisecond);

void BM_render_scattered_2000(benchmark::State& state) {
    const auto strokes = scattered();
    for (auto _ : state) {
        benchmark::DoNotOptimize(front::render(strokes, 1024));
    }
}
BENCHMARK(BM_render_scattered_2000)->Unit(benchmark::kMillisecond);

void BM_screen_expose_drawing_2000(benchmark::State& state) {
    front::PhosphorScreen screen(1024);
    dev::Regeneration regen;
    regen.strokes = drawing();
    for (auto _ : state) {
        regen.started_ns += 25 * emu::ns_per_ms;
        screen.expose(regen);
        benchmark::DoNotOptimize(screen.image());
    }
}
BENCHMARK(BM_screen_expose_drawing_2000)->Unit(benchmark::kMillisecond);

void BM_render_empty_face(benchmark::State& state) {
    const std::vector<dev::Stroke> none;
    for (auto _ : state) {
        benchmark::DoNotOptimize(front::render(none, 1024));
    }
}
BENCHMARK(BM_render_empty_face)->Unit(benchmark::kMillisecond);

} // namespace
