// Benchmark: CCWs the channel executes per host second (docs/performance.md).
// A device that answers every command at once, so the figure is the channel's own cost: CCW
// fetch and checks, the data transfer through the subchannel, and command chaining.
#include "emulator/channel/channel.h"

#include <array>
#include <benchmark/benchmark.h>

namespace {

class InstantDevice final : public emu::IoDevice {
public:
    std::string_view model() const override { return "bench"; }
    std::uint32_t data_rate_bytes_per_s() const override { return 1'000'000; }
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& sub) override {
        if ((command & 0x03) == 0x02) {
            sub.to_storage(m_record);
        } else if ((command & 0x03) == 0x01) {
            std::array<std::uint8_t, 80> out{};
            sub.from_storage(out);
        }
        return emu::ce_de;
    }
    bool busy() const override { return false; }
    void on_event(std::uint16_t, std::uint32_t, emu::Subchannel&) override {}
    void halt(emu::Subchannel&) override {}
    void system_reset() override {}
    void serialize(emu::StateArchive&) override {}

private:
    std::array<std::uint8_t, 80> m_record{};
};

void BM_CommandChainedReads(benchmark::State& state) {
    const auto chain = static_cast<std::uint32_t>(state.range(0));
    emu::CoreStorage storage(262'144);
    emu::EventLoop loop;
    emu::Channel channel(0, emu::ChannelKind::multiplexor, storage, loop);
    InstantDevice device;
    channel.attach(0x0C, device);
    const std::uint32_t program = 0x1000;
    for (std::uint32_t i = 0; i < chain; ++i) {
        const std::uint8_t flags = i + 1 < chain ? emu::Ccw::chain_command : 0;
        storage.store_u64(program + 8 * i, emu::Ccw{.command = 0x02,
                                                    .data_address = 0x8000 + 80 * (i % 64),
                                                    .flags = flags,
                                                    .count = 80}
                                               .encode());
    }
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = program}.encode());
    std::uint64_t ccws = 0;
    for (auto _ : state) {
        const std::uint64_t before = channel.counters().ccws_executed;
        channel.start_io(emu::DeviceAddress{0x00C});
        while (loop.run_next()) {
        }
        while (channel.interruption_pending()) {
            channel.accept_interruption();
        }
        ccws += channel.counters().ccws_executed - before;
    }
    state.counters["CCWs/s"] =
        benchmark::Counter(static_cast<double>(ccws), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CommandChainedReads)->Arg(1)->Arg(64);

void BM_DataChainedRead(benchmark::State& state) {
    emu::CoreStorage storage(262'144);
    emu::EventLoop loop;
    emu::Channel channel(0, emu::ChannelKind::multiplexor, storage, loop);
    InstantDevice device;
    channel.attach(0x0C, device);
    // One 80-byte card split over 10 CCWs of 8 bytes.
    const std::uint32_t program = 0x1000;
    for (std::uint32_t i = 0; i < 10; ++i) {
        const std::uint8_t flags = i + 1 < 10 ? emu::Ccw::chain_data : 0;
        storage.store_u64(
            program + 8 * i,
            emu::Ccw{.command = 0x02, .data_address = 0x8000 + 8 * i, .flags = flags, .count = 8}
                .encode());
    }
    storage.store_u32(emu::caw_location, emu::Caw{.key = 0, .ccw_address = program}.encode());
    std::uint64_t ccws = 0;
    for (auto _ : state) {
        const std::uint64_t before = channel.counters().ccws_executed;
        channel.start_io(emu::DeviceAddress{0x00C});
        ccws += channel.counters().ccws_executed - before;
    }
    state.counters["CCWs/s"] =
        benchmark::Counter(static_cast<double>(ccws), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DataChainedRead);

} // namespace
