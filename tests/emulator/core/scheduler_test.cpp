// The installation's clock and event queue: ordering on (time, sequence), cancel, the clock's
// rules, dispatch to sinks, determinism and snapshots.
#include "emulator/core/scheduler.h"
#include "emulator/core/state_archive.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace emu {
namespace {

constexpr ComponentId sink0{0};
constexpr ComponentId sink1{1};

std::vector<std::uint32_t> drain_args(Scheduler& scheduler) {
    std::vector<std::uint32_t> out;
    while (const auto due = scheduler.next_due()) {
        out.push_back(scheduler.pop_due(*due)->arg);
    }
    return out;
}

TEST(Scheduler, EventsComeOutInTimeOrder) {
    Scheduler scheduler;
    scheduler.at(300, sink0, 1, 3);
    scheduler.at(100, sink0, 1, 1);
    scheduler.at(200, sink0, 1, 2);

    const auto first = scheduler.pop_due(1'000);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->when_ns, 100u);
    EXPECT_EQ(scheduler.now(), 100u);
    EXPECT_EQ(drain_args(scheduler), (std::vector<std::uint32_t>{2, 3}));
    EXPECT_EQ(scheduler.now(), 300u);
}

TEST(Scheduler, EventsAtTheSameNanosecondComeOutInSchedulingOrder) {
    Scheduler scheduler;
    scheduler.at(1'000, sink0, 1, 0);
    scheduler.at(500, sink0, 1, 99);
    for (std::uint32_t arg = 1; arg < 8; ++arg) {
        scheduler.at(1'000, sink0, 1, arg);
    }
    EXPECT_EQ(drain_args(scheduler), (std::vector<std::uint32_t>{99, 0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(Scheduler, SequenceNumbersGrowWithEachEvent) {
    Scheduler scheduler;
    const EventHandle a = scheduler.at(10, sink0, 1);
    const EventHandle b = scheduler.after(5, sink0, 1);
    EXPECT_LT(a.seq, b.seq);
    const auto first = scheduler.pop_due(100);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->seq, b.seq); // due at 5
}

TEST(Scheduler, CancelRemovesOnlyThePendingEvent) {
    Scheduler scheduler;
    scheduler.at(100, sink0, 1, 1);
    const EventHandle doomed = scheduler.at(200, sink0, 1, 2);
    scheduler.at(300, sink0, 1, 3);

    EXPECT_TRUE(scheduler.cancel(doomed));
    EXPECT_FALSE(scheduler.cancel(doomed));
    EXPECT_EQ(scheduler.pending(), 2u);
    const EventHandle fired = scheduler.at(50, sink0, 1, 0);
    ASSERT_TRUE(scheduler.pop_due(50));
    EXPECT_FALSE(scheduler.cancel(fired));
    EXPECT_EQ(drain_args(scheduler), (std::vector<std::uint32_t>{1, 3}));
}

TEST(Scheduler, NextDueIsTheEarliestPendingTime) {
    Scheduler scheduler;
    EXPECT_FALSE(scheduler.next_due());
    scheduler.at(500, sink0, 1);
    const EventHandle early = scheduler.at(200, sink0, 1);
    EXPECT_EQ(scheduler.next_due(), 200u);
    scheduler.cancel(early);
    EXPECT_EQ(scheduler.next_due(), 500u);
}

TEST(Scheduler, PopDueLeavesLaterEventsAndTheClockAlone) {
    Scheduler scheduler;
    scheduler.at(200, sink0, 1);
    EXPECT_FALSE(scheduler.pop_due(199));
    EXPECT_EQ(scheduler.now(), 0u);
    EXPECT_EQ(scheduler.pending(), 1u);
}

TEST(Scheduler, AdvanceToRefusesToPassAnEventOrGoBack) {
    Scheduler scheduler;
    scheduler.advance_to(100);
    EXPECT_EQ(scheduler.now(), 100u);
    scheduler.at(200, sink0, 1);
    scheduler.advance_to(200); // up to the event is allowed
    EXPECT_EQ(scheduler.now(), 200u);
    EXPECT_THROW(scheduler.advance_to(201), std::logic_error);
    EXPECT_THROW(scheduler.advance_to(150), std::logic_error);
    EXPECT_EQ(scheduler.now(), 200u);
}

TEST(Scheduler, SchedulingInThePastThrowsNamingBothTimes) {
    Scheduler scheduler;
    scheduler.advance_to(1'000);
    try {
        scheduler.at(999, sink0, 1);
        ADD_FAILURE() << "an event in the past was accepted";
    } catch (const std::logic_error& error) {
        const std::string text = error.what();
        EXPECT_NE(text.find("999"), std::string::npos) << text;
        EXPECT_NE(text.find("1000"), std::string::npos) << text;
    }
    EXPECT_EQ(scheduler.pending(), 0u);
    scheduler.after(0, sink0, 1); // now is not the past
    EXPECT_EQ(scheduler.next_due(), 1'000u);
}

// Records what it receives and, if told to, schedules follow-ups.
class RecordingSink : public EventSink {
public:
    RecordingSink(EventLoop& loop, int follow_ups) : m_loop(loop), m_follow_ups(follow_ups) {}
    void on_event(const Event& event) override {
        seen.emplace_back(m_loop.now(), event.target, event.kind, event.arg);
        if (m_follow_ups > 0) {
            --m_follow_ups;
            m_loop.scheduler().after(event.arg % 3 * 10, event.target, 2, event.arg * 7 % 11);
        }
    }
    std::vector<std::tuple<Ticks, ComponentId, std::uint16_t, std::uint32_t>> seen;

private:
    EventLoop& m_loop;
    int m_follow_ups;
};

TEST(EventLoop, DispatchesEachEventToItsSink) {
    EventLoop loop;
    RecordingSink first(loop, 0);
    RecordingSink second(loop, 0);
    EXPECT_EQ(loop.add_sink(first), sink0);
    EXPECT_EQ(loop.add_sink(second), sink1);
    loop.scheduler().at(20, sink1, 4, 40);
    loop.scheduler().at(10, sink0, 3, 30);

    EXPECT_TRUE(loop.run_next());
    EXPECT_TRUE(loop.run_next());
    EXPECT_FALSE(loop.run_next());

    using Seen = std::tuple<Ticks, ComponentId, std::uint16_t, std::uint32_t>;
    EXPECT_EQ(first.seen, (std::vector<Seen>{{10, sink0, 3, 30}}));
    EXPECT_EQ(second.seen, (std::vector<Seen>{{20, sink1, 4, 40}}));
    EXPECT_EQ(loop.events_fired(), 2u);
}

TEST(EventLoop, RunUntilFiresWhatIsDueAndSetsTheClock) {
    EventLoop loop;
    RecordingSink sink(loop, 0);
    loop.add_sink(sink);
    for (const Ticks when : {100u, 200u, 300u}) {
        loop.scheduler().at(when, sink0, 1, static_cast<std::uint32_t>(when));
    }

    loop.run_until(250);
    EXPECT_EQ(sink.seen.size(), 2u);
    EXPECT_EQ(loop.now(), 250u);
    loop.run_until(300);
    EXPECT_EQ(sink.seen.size(), 3u);
    EXPECT_EQ(loop.now(), 300u);
    loop.run_until(1'000);
    EXPECT_EQ(loop.now(), 1'000u);
}

TEST(EventLoop, FollowUpsScheduledNowFireInTheSameRun) {
    EventLoop loop;
    RecordingSink sink(loop, 1);
    loop.add_sink(sink);
    loop.scheduler().at(100, sink0, 1, 3); // follow-up after 3 % 3 * 10 = 0 ns

    loop.run_until(100);
    ASSERT_EQ(sink.seen.size(), 2u);
    EXPECT_EQ(std::get<0>(sink.seen[1]), 100u);
    EXPECT_EQ(std::get<3>(sink.seen[1]), 3u * 7 % 11);
}

TEST(EventLoop, EventForAnUnknownComponentThrows) {
    EventLoop loop;
    loop.scheduler().at(5, ComponentId{7}, 1);
    EXPECT_THROW(loop.run_next(), std::logic_error);
}

std::vector<std::tuple<Ticks, ComponentId, std::uint16_t, std::uint32_t>> run_workload() {
    EventLoop loop;
    RecordingSink a(loop, 40);
    RecordingSink b(loop, 40);
    loop.add_sink(a);
    loop.add_sink(b);
    for (std::uint32_t i = 0; i < 10; ++i) {
        loop.scheduler().at(i % 4 * 10, i % 2 == 0 ? sink0 : sink1, 1, i);
    }
    loop.run_until(10'000);
    auto all = a.seen;
    all.insert(all.end(), b.seen.begin(), b.seen.end());
    return all;
}

TEST(EventLoop, TwoIdenticalRunsFireIdenticalSequences) {
    const auto first = run_workload();
    const auto second = run_workload();
    EXPECT_EQ(first.size(), 90u);
    EXPECT_EQ(first, second);
}

TEST(Scheduler, SnapshotRoundTripKeepsTheClockTheQueueAndTheSequence) {
    Scheduler scheduler;
    scheduler.at(50, sink0, 1, 5);
    scheduler.pop_due(50);
    scheduler.at(300, sink1, 2, 3);
    scheduler.at(100, sink0, 1, 1);
    scheduler.at(100, sink1, 3, 2);
    const EventHandle gone = scheduler.at(200, sink0, 1, 9);
    scheduler.cancel(gone);
    auto save = StateArchive::for_save();
    scheduler.serialize(save);

    Scheduler restored;
    auto load = StateArchive::for_load(save.bytes());
    restored.serialize(load);

    EXPECT_TRUE(load.at_end());
    EXPECT_EQ(restored.now(), 50u);
    EXPECT_EQ(restored.pending(), 3u);
    auto again = StateArchive::for_save();
    restored.serialize(again);
    EXPECT_EQ(again.bytes(), save.bytes());
    EXPECT_EQ(restored.at(400, sink0, 1).seq, scheduler.at(400, sink0, 1).seq);
    EXPECT_EQ(drain_args(restored), drain_args(scheduler));
}

TEST(Scheduler, TruncatedSnapshotIsAStateError) {
    Scheduler scheduler;
    scheduler.at(100, sink0, 1, 1);
    auto save = StateArchive::for_save();
    scheduler.serialize(save);
    std::vector<std::uint8_t> bytes = save.bytes();
    bytes.resize(bytes.size() - 3);

    Scheduler restored;
    auto load = StateArchive::for_load(bytes);
    EXPECT_THROW(restored.serialize(load), StateError);
}

} // namespace
} // namespace emu
