#pragma once
// The executive: releases the schedule's rate groups tick by tick and accounts for every
// task instance. One dispatch loop serves both ways of running:
//   - virtual time: single-threaded, each group instance runs inline, as fast as it can;
//   - real time: one thread per rate group (rate-monotonic SCHED_FIFO, affinity where
//     permitted) released by a dispatcher sleeping on absolute deadlines.
// Logical execution time makes both compute the same values (see let_channel.hpp).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <semaphore>
#include <string>
#include <thread>
#include <vector>

#include "rt/schedule.hpp"
#include "rt/task.hpp"
#include "rt/task_accounting.hpp"
#include "rt/tick.hpp"

namespace talus::rt {

// A snapshot for status lines, taken from another thread while running.
struct ExecutiveStatus {
  Tick ticks = 0;
  std::uint64_t missed_periods = 0;  // dispatcher woke more than a period late
  std::int64_t wall_ns = 0;          // real time since the run entered RUN
};

class Executive {
 public:
  // `tasks[i]` implements `schedule.tasks[i]`; none may be null.
  Executive(const Schedule& schedule, std::vector<Task*> tasks);
  ~Executive();
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  struct VirtualRun {
    // Devices stepped by virtual time (a simulator): brought up to each tick's time
    // before the tick's tasks are released.
    std::function<void(std::int64_t time_ns)> advance_devices;
    // Devices that may run ahead of the tasks (a simulator on a core of its own): called
    // with the next tick's time as soon as `commanding_group`, the only group that sends
    // the devices commands, has run at a tick. The devices may then advance to that time
    // while the other groups run, so tasks must read only device input stamped at or
    // before their own tick. Not called at the run's last tick.
    std::function<void(std::int64_t next_time_ns)> devices_commanded;
    std::size_t commanding_group = 0;
    // Asked after every tick; false stops the run (a verifying replay's first divergence).
    std::function<bool()> keep_going;
    // Called from this thread every `progress_ticks`.
    std::function<void(Tick)> progress;
    Tick progress_ticks = 0;
  };

  // Runs ticks [0, ticks) under virtual time, single-threaded.
  void run_virtual(Tick ticks, const VirtualRun& options);
  void run_virtual(Tick ticks) { run_virtual(ticks, VirtualRun{}); }

  // Runs ticks [0, ticks) in real time. `status` is called on the calling thread about once
  // a second. Returns the real-time bring-up warning ("" when all was granted).
  std::string run_realtime(Tick ticks, const std::function<void(const ExecutiveStatus&)>& status = {});

  const Schedule& schedule() const noexcept { return schedule_; }
  const TaskAccounting& accounting(std::size_t task) const noexcept { return accounting_[task]; }
  ExecutiveStatus status() const noexcept;
  Tick ticks_run() const noexcept { return ticks_run_.load(std::memory_order_relaxed); }
  bool running() const noexcept { return running_.load(std::memory_order_relaxed); }

  // Per-task accounting table, one line per task (for status output and logs).
  std::string accounting_table() const;

 private:
  struct GroupRuntime;
  template <class Clock, class Before, class Release>
  void dispatch(Clock& clock, Tick ticks, Before&& before_tick, Release&& release,
                const std::function<bool()>& keep_going);
  void run_instance(std::size_t group, std::uint64_t instance, std::int64_t release_ns, bool realtime);
  void enter_run();
  void leave_run();

  Schedule schedule_;
  std::vector<Task*> tasks_;
  std::unique_ptr<TaskAccounting[]> accounting_;
  std::vector<std::unique_ptr<GroupRuntime>> groups_;
  std::atomic<Tick> ticks_run_{0};
  std::atomic<std::uint64_t> missed_periods_{0};
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> run_start_ns_{0};
  std::atomic<std::int64_t> run_end_ns_{0};
};

}  // namespace talus::rt
