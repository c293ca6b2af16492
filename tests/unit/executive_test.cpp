// The executive under virtual and real time: release order, LET visibility across rate
// groups, and the accounting of a deliberately slow task.
#include <gtest/gtest.h>

#include <vector>

#include "platform/config/schedule_config.hpp"
#include "rt/deadline_miss_source.hpp"
#include "rt/executive.hpp"
#include "rt/let_channel.hpp"
#include "rt/monotonic_clock.hpp"

namespace {

using talus::rt::Executive;
using talus::rt::LetChannel;
using talus::rt::Task;
using talus::rt::TaskContext;
using talus::rt::Tick;

constexpr const char* kTable = R"(rate_groups:
  - name: fast
    period_us: 1000
  - name: slow
    period_us: 4000
tasks:
  - name: slow_writer
    group: slow
    budget_us: 1000
    order: 0
  - name: fast_b
    group: fast
    budget_us: 100
    order: 1
  - name: fast_a
    group: fast
    budget_us: 100
    order: 0
)";

struct Trace {
  std::vector<std::pair<Tick, char>> events;  // reserved up front
};

// Records its release and what it read of the other group's channel.
class Probe final : public Task {
 public:
  Probe(char id, Trace& trace, LetChannel<std::uint64_t>* publish, const LetChannel<std::uint64_t>* read)
      : id_(id), trace_(trace), publish_(publish), read_(read) {}
  void step(const TaskContext& c) override {
    trace_.events.emplace_back(c.tick, id_);
    if (publish_) publish_->publish(c.tick + 1000, c.deadline);  // value: release tick + 1000
    if (read_) {
      std::uint64_t v = 0;
      seen.push_back(read_->read(c.tick, v) ? v : 0);
    }
  }
  std::vector<std::uint64_t> seen;

 private:
  char id_;
  Trace& trace_;
  LetChannel<std::uint64_t>* publish_;
  const LetChannel<std::uint64_t>* read_;
};

TEST(Executive, ReleasesGroupsFastestFirstAndTasksInChainOrder) {
  const auto schedule = talus::platform::load_validated_schedule(kTable, "t.yaml", {"slow_writer", "fast_a", "fast_b"});
  Trace trace;
  trace.events.reserve(64);
  LetChannel<std::uint64_t> slow_to_fast;
  Probe writer('W', trace, &slow_to_fast, nullptr), a('a', trace, nullptr, &slow_to_fast), b('b', trace, nullptr, nullptr);
  // Schedule task order: fast_a, fast_b (group fast in chain order), then slow_writer.
  ASSERT_EQ(schedule.tasks[0].name, "fast_a");
  Executive executive(schedule, {&a, &b, &writer});
  a.seen.reserve(16);
  executive.run_virtual(9);

  const std::vector<std::pair<Tick, char>> expected = {
      {0, 'a'}, {0, 'b'}, {0, 'W'}, {1, 'a'}, {1, 'b'}, {2, 'a'}, {2, 'b'}, {3, 'a'}, {3, 'b'},
      {4, 'a'}, {4, 'b'}, {4, 'W'}, {5, 'a'}, {5, 'b'}, {6, 'a'}, {6, 'b'}, {7, 'a'}, {7, 'b'},
      {8, 'a'}, {8, 'b'}, {8, 'W'}};
  EXPECT_EQ(trace.events, expected);
  // The slow writer's tick-0 output becomes visible at its deadline, tick 4, and its
  // tick-4 output at tick 8 — although both were written long before.
  EXPECT_EQ(a.seen, (std::vector<std::uint64_t>{0, 0, 0, 0, 1000, 1000, 1000, 1000, 1004}));
  EXPECT_EQ(executive.ticks_run(), 9u);
  EXPECT_EQ(executive.accounting(2).releases.load(), 3u);
  EXPECT_EQ(executive.accounting(0).completions.load(), 9u);
}

TEST(Executive, VirtualDevicesAdvanceBeforeEachTickAndRunAheadOnceTheirCommandingGroupHasRun) {
  const auto schedule = talus::platform::load_validated_schedule(kTable, "t.yaml", {"slow_writer", "fast_a", "fast_b"});
  Trace trace;
  trace.events.reserve(64);
  Probe writer('W', trace, nullptr, nullptr), a('a', trace, nullptr, nullptr), b('b', trace, nullptr, nullptr);
  Executive executive(schedule, {&a, &b, &writer});
  Executive::VirtualRun run;
  // Devices events are logged with the tick of the time they are given: 'D' before a
  // tick's tasks, 'N' (for the next tick) once the commanding group, fast, has run.
  run.advance_devices = [&](std::int64_t time_ns) { trace.events.emplace_back(static_cast<Tick>(time_ns / 1'000'000), 'D'); };
  run.devices_commanded = [&](std::int64_t next_ns) { trace.events.emplace_back(static_cast<Tick>(next_ns / 1'000'000), 'N'); };
  run.commanding_group = 0;
  executive.run_virtual(5, run);
  const std::vector<std::pair<Tick, char>> expected = {
      {0, 'D'}, {0, 'a'}, {0, 'b'}, {1, 'N'}, {0, 'W'}, {1, 'D'}, {1, 'a'}, {1, 'b'}, {2, 'N'},
      {2, 'D'}, {2, 'a'}, {2, 'b'}, {3, 'N'}, {3, 'D'}, {3, 'a'}, {3, 'b'}, {4, 'N'},
      {4, 'D'}, {4, 'a'}, {4, 'b'}, {4, 'W'}};  // none at the last tick: nothing follows it
  EXPECT_EQ(trace.events, expected);
}

// Sleeps through `slow_ns` on every `every`-th instance.
class Sluggard final : public Task {
 public:
  Sluggard(std::uint64_t every, std::int64_t slow_ns) : every_(every), slow_ns_(slow_ns) {}
  void step(const TaskContext&) override {
    if (n_++ % every_ == every_ - 1) {
      talus::rt::MonotonicClock::sleep_until_ns(talus::rt::MonotonicClock::now_ns() + slow_ns_);
    }
  }

 private:
  std::uint64_t every_;
  std::int64_t slow_ns_;
  std::uint64_t n_ = 0;
};

constexpr const char* kSlowTable = R"(rate_groups:
  - name: fast
    period_us: 2000
tasks:
  - name: sluggard
    group: fast
    budget_us: 500
    order: 0
)";

TEST(Executive, VirtualTimeCountsOverrunsButNeverMissesDeadlines) {
  const auto schedule = talus::platform::load_validated_schedule(kSlowTable, "t.yaml", {"sluggard"});
  Sluggard task(5, 1'000'000);
  Executive executive(schedule, {&task});
  executive.run_virtual(20);
  const auto& a = executive.accounting(0);
  EXPECT_EQ(a.releases.load(), 20u);
  EXPECT_EQ(a.overruns.load(), 4u);
  EXPECT_EQ(a.deadline_misses.load(), 0u);
  EXPECT_EQ(a.slips.load(), 0u);
}

// Real-time smoke test: coarse bounds only. Every 5th instance takes 3 ms in a 2 ms period:
// it overruns its 0.5 ms budget, misses its deadline and makes the next release slip; and
// no tick is lost however late the group runs.
TEST(Executive, RealTimeAccountsSlipsOverrunsAndDeadlineMisses) {
  const auto schedule = talus::platform::load_validated_schedule(kSlowTable, "t.yaml", {"sluggard"});
  Sluggard task(5, 3'000'000);
  Executive executive(schedule, {&task});
  executive.run_realtime(100);
  const auto& a = executive.accounting(0);
  EXPECT_EQ(executive.ticks_run(), 100u);
  EXPECT_EQ(a.releases.load(), 100u);
  EXPECT_EQ(a.completions.load(), 100u);
  EXPECT_GE(a.overruns.load(), 20u);
  EXPECT_LE(a.overruns.load(), 40u);
  EXPECT_GE(a.deadline_misses.load(), 20u);
  EXPECT_GE(a.slips.load(), 19u);  // the last slow instance has no successor to delay
  EXPECT_EQ(a.execution.count(), 100u);
  EXPECT_GE(a.execution.max_ns(), 3'000'000);
  // The task's own misses as an input (the CAN control task's): the count once, when it
  // has grown, then nothing until it grows again.
  talus::rt::DeadlineMissSource misses;
  misses.attach(executive, 0);
  std::uint64_t reported = 0;
  EXPECT_EQ(misses.pop({}, std::as_writable_bytes(std::span(&reported, 1))), 8u);
  EXPECT_EQ(reported, a.deadline_misses.load());
  EXPECT_EQ(misses.pop({}, std::as_writable_bytes(std::span(&reported, 1))), 0u);
}

}  // namespace
