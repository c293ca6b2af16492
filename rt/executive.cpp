#include "rt/executive.hpp"

#include <cinttypes>
#include <cstdio>

#include "rt/allocation_counter.hpp"
#include "rt/monotonic_clock.hpp"
#include "rt/realtime_setup.hpp"
#include "rt/virtual_clock.hpp"

namespace talus::rt {

namespace {
constexpr std::size_t kStackPrefaultBytes = 256 * 1024;
}

struct Executive::GroupRuntime {
  std::counting_semaphore<> released{0};
  std::atomic<std::uint64_t> release_count{0};
  std::atomic<std::uint64_t> completed{0};
  std::atomic<bool> stop{false};
  std::int64_t start_ns = 0;  // real time of tick 0
  std::thread thread;
};

Executive::Executive(const Schedule& schedule, std::vector<Task*> tasks)
    : schedule_(schedule),
      tasks_(std::move(tasks)),
      accounting_(std::make_unique<TaskAccounting[]>(schedule.tasks.size())) {
  for (std::size_t g = 0; g < schedule_.groups.size(); ++g) {
    groups_.push_back(std::make_unique<GroupRuntime>());
  }
}

Executive::~Executive() = default;

void Executive::enter_run() {
  run_start_ns_.store(MonotonicClock::now_ns(), std::memory_order_relaxed);
  running_.store(true, std::memory_order_relaxed);
  allocation_counter::arm();
}

void Executive::leave_run() {
  allocation_counter::disarm();
  run_end_ns_.store(MonotonicClock::now_ns(), std::memory_order_relaxed);
  running_.store(false, std::memory_order_relaxed);
}

void Executive::run_instance(std::size_t group, std::uint64_t instance, std::int64_t release_ns,
                             bool realtime) {
  const Schedule::Group& g = schedule_.groups[group];
  const Tick tick = instance * g.ticks_per_instance;
  for (const std::size_t t : g.tasks) {
    const Schedule::Task& task = schedule_.tasks[t];
    if (!schedule_.runs_in(task, instance)) continue;
    TaskAccounting& acct = accounting_[t];
    TaskContext context;
    context.tick = tick;
    context.time_ns = static_cast<std::int64_t>(tick) * schedule_.base_period_ns;
    context.deadline = tick + task.period_ticks;
    // One thread runs every group under virtual time, so one recorder producer keeps the
    // log in execution order; any prefix of it then replays to within a tick.
    context.producer = realtime ? static_cast<std::uint16_t>(group) : 0;
    const std::int64_t start = MonotonicClock::now_ns();
    tasks_[t]->step(context);
    const std::int64_t end = MonotonicClock::now_ns();
    acct.execution.record(end - start);
    if (end - start > task.budget_ns) acct.overruns.fetch_add(1, std::memory_order_relaxed);
    if (realtime) {
      acct.release_latency.record(start - release_ns);
      if (end > release_ns + task.period_ns) {
        acct.deadline_misses.fetch_add(1, std::memory_order_relaxed);
      }
    }
    acct.completions.fetch_add(1, std::memory_order_release);
  }
}

template <class Clock, class Before, class Release>
void Executive::dispatch(Clock& clock, Tick ticks, Before&& before_tick, Release&& release,
                         const std::function<bool()>& keep_going) {
  for (Tick done = 0; done < ticks;) {
    const Tick tick = clock.wait_next();
    before_tick(clock.release_time_ns(tick));
    for (std::size_t g = 0; g < schedule_.groups.size(); ++g) {
      const std::uint64_t per = schedule_.groups[g].ticks_per_instance;
      if (tick % per != 0) continue;
      const std::uint64_t instance = tick / per;
      for (const std::size_t t : schedule_.groups[g].tasks) {
        if (schedule_.runs_in(schedule_.tasks[t], instance)) {
          accounting_[t].releases.fetch_add(1, std::memory_order_relaxed);
        }
      }
      release(g, instance, clock.release_time_ns(tick));
    }
    done = tick + 1;
    ticks_run_.store(done, std::memory_order_relaxed);
    missed_periods_.store(clock.missed_periods(), std::memory_order_relaxed);
    if (keep_going && !keep_going()) break;
  }
}

void Executive::run_virtual(Tick ticks, const VirtualRun& options) {
  VirtualClock clock(schedule_.base_period_ns);
  const std::function<bool()> check = [&] {
    const Tick done = ticks_run_.load(std::memory_order_relaxed);
    if (options.progress && options.progress_ticks > 0 && done % options.progress_ticks == 0) {
      options.progress(done);
    }
    return !options.keep_going || options.keep_going();
  };
  enter_run();
  dispatch(clock, ticks,
           [&](std::int64_t time_ns) {
             if (options.advance_devices) options.advance_devices(time_ns);
           },
           [&](std::size_t g, std::uint64_t instance, std::int64_t release_ns) {
             run_instance(g, instance, release_ns, false);
             const std::int64_t next_ns = release_ns + schedule_.base_period_ns;
             // Never past the run's end: the devices' last state is its last tick's.
             if (g == options.commanding_group && options.devices_commanded &&
                 next_ns < static_cast<std::int64_t>(ticks) * schedule_.base_period_ns) {
               options.devices_commanded(next_ns);
             }
           },
           check);
  leave_run();
}

std::string Executive::run_realtime(Tick ticks,
                                    const std::function<void(const ExecutiveStatus&)>& status) {
  RealtimeSetup setup;
  setup.lock_memory();
  // Start far enough ahead that every thread is up and waiting before tick 0.
  const std::int64_t start_ns = MonotonicClock::now_ns() + 50'000'000;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    GroupRuntime& rt = *groups_[g];
    rt.start_ns = start_ns;
    rt.thread = std::thread([this, g] {
      GroupRuntime& self = *groups_[g];
      prefault_stack(kStackPrefaultBytes);
      const std::uint64_t per = schedule_.groups[g].ticks_per_instance;
      for (;;) {
        self.released.acquire();
        const std::uint64_t next = self.completed.load(std::memory_order_relaxed);
        if (next >= self.release_count.load(std::memory_order_acquire)) {
          if (self.stop.load(std::memory_order_acquire)) return;
          continue;
        }
        run_instance(g, next,
                     self.start_ns + static_cast<std::int64_t>(next * per) * schedule_.base_period_ns,
                     true);
        self.completed.store(next + 1, std::memory_order_release);
      }
    });
    const Schedule::Group& spec = schedule_.groups[g];
    setup.configure_thread(rt.thread.native_handle(), ("talus-" + spec.name).substr(0, 15).c_str(),
                           spec.fifo_priority, spec.cpu);
  }

  std::atomic<bool> dispatcher_done{false};
  std::thread dispatcher([&] {
    prefault_stack(kStackPrefaultBytes);
    PeriodicTimer clock(start_ns, schedule_.base_period_ns);
    dispatch(clock, ticks, [](std::int64_t) {},
             [&](std::size_t g, std::uint64_t instance, std::int64_t) {
               GroupRuntime& rt = *groups_[g];
               if (rt.completed.load(std::memory_order_acquire) < instance) {
                 // The previous instance is still running: this release slips.
                 for (const std::size_t t : schedule_.groups[g].tasks) {
                   if (schedule_.runs_in(schedule_.tasks[t], instance)) {
                     accounting_[t].slips.fetch_add(1, std::memory_order_relaxed);
                   }
                 }
               }
               rt.release_count.store(instance + 1, std::memory_order_release);
               rt.released.release();
             },
             {});
    dispatcher_done.store(true, std::memory_order_release);
  });
  setup.configure_thread(dispatcher.native_handle(), "talus-dispatch",
                         schedule_.groups.front().fifo_priority + 1, schedule_.groups.front().cpu);

  enter_run();  // before tick 0: every thread exists, nothing more is allocated
  std::int64_t next_status_ns = start_ns + 1'000'000'000;
  while (!dispatcher_done.load(std::memory_order_acquire)) {
    MonotonicClock::sleep_until_ns(std::min(next_status_ns, MonotonicClock::now_ns() + 10'000'000));
    if (status && MonotonicClock::now_ns() >= next_status_ns) {
      status(this->status());
      next_status_ns += 1'000'000'000;
    }
  }
  dispatcher.join();
  for (auto& rt : groups_) {
    rt->stop.store(true, std::memory_order_release);
    rt->released.release();
  }
  for (auto& rt : groups_) rt->thread.join();
  leave_run();
  return setup.warning();
}

ExecutiveStatus Executive::status() const noexcept {
  const std::int64_t end = running() ? MonotonicClock::now_ns() : run_end_ns_.load(std::memory_order_relaxed);
  return {ticks_run_.load(std::memory_order_relaxed), missed_periods_.load(std::memory_order_relaxed),
          end - run_start_ns_.load(std::memory_order_relaxed)};
}

std::string Executive::accounting_table() const {
  std::string text =
      "task              group      releases    slips overruns  misses   exec p50/p99/max us   "
      "latency p50/p99/max us\n";
  char line[256];
  for (std::size_t t = 0; t < schedule_.tasks.size(); ++t) {
    const TaskAccounting& a = accounting_[t];
    auto us = [](std::int64_t ns) { return static_cast<double>(ns) / 1000.0; };
    std::snprintf(line, sizeof line,
                  "%-17s %-8s %10" PRIu64 " %8" PRIu64 " %8" PRIu64 " %7" PRIu64
                  "   %6.1f/%6.1f/%7.1f   %6.1f/%6.1f/%7.1f\n",
                  schedule_.tasks[t].name.c_str(),
                  schedule_.groups[schedule_.tasks[t].group].name.c_str(),
                  a.releases.load(), a.slips.load(), a.overruns.load(), a.deadline_misses.load(),
                  us(a.execution.quantile_ns(0.5)), us(a.execution.quantile_ns(0.99)),
                  us(a.execution.max_ns()), us(a.release_latency.quantile_ns(0.5)),
                  us(a.release_latency.quantile_ns(0.99)), us(a.release_latency.max_ns()));
    text += line;
  }
  return text;
}

}  // namespace talus::rt
