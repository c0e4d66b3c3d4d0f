// Benchmark: scheduler events per host second (docs/performance.md): schedule, pop and
// dispatch through the EventLoop, with a queue depth like a busy installation's.
#include "emulator/core/scheduler.h"

#include <benchmark/benchmark.h>

namespace {

class Rescheduler final : public emu::EventSink {
public:
    explicit Rescheduler(emu::EventLoop& loop) : m_loop(loop) { m_id = loop.add_sink(*this); }
    void on_event(const emu::Event& event) override {
        // Each event schedules its successor, a pseudo-random distance ahead.
        m_state = m_state * 1103515245u + 12345u;
        m_loop.scheduler().after(1 + (m_state >> 16) % 100'000, m_id, event.kind, event.arg);
    }
    emu::ComponentId id() const { return m_id; }

private:
    emu::EventLoop& m_loop;
    emu::ComponentId m_id{};
    std::uint32_t m_state = 1;
};

void BM_EventsPerSecond(benchmark::State& state) {
    emu::EventLoop loop;
    Rescheduler sink(loop);
    for (std::int64_t i = 0; i < state.range(0); ++i) {
        loop.scheduler().after(static_cast<emu::Ticks>(i), sink.id(), 1);
    }
    for (auto _ : state) {
        loop.run_next();
    }
    state.counters["events/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EventsPerSecond)->Arg(8)->Arg(64)->Arg(1024);

} // namespace
