// Benchmark: the main job (the 23-card demo deck listed on the 1403) per host second, and the
// ratio of emulated to host time (docs/performance.md).
#include "emulator/jobs/list_job.h"
#include "tapes/embedded_decks.h"

#include <benchmark/benchmark.h>
#include <sstream>

namespace {

void BM_ListJobDemoDeck(benchmark::State& state) {
    emu::Ticks emulated_ns = 0;
    for (auto _ : state) {
        std::ostringstream paper;
        std::ostringstream typewriter;
        emu::Installation machine({}, emu::HostBindings{.printer_paper = &paper,
                                                        .console_paper = &typewriter,
                                                        .console_keyboard = nullptr});
        const emu::ListJobReport report =
            emu::run_list_job(machine, emu::embedded_demo_deck(), "DEMO");
        emulated_ns += report.elapsed_ns;
        benchmark::DoNotOptimize(report.cards);
    }
    state.counters["emulated s/s"] =
        benchmark::Counter(static_cast<double>(emulated_ns) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ListJobDemoDeck)->Unit(benchmark::kMillisecond);

} // namespace
