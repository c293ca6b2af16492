#pragma once
// The static task table (DESIGN.md §1): which tasks exist, their rate group, period
// divisor, offset, time budget and order. Parsed from config/schedule.yaml by platform/
// (rt/ reads no files), validated here before anything runs.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace talus::rt {

// Where a value came from, so a rejected table names the file, line and key.
struct SourceLocation {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
};

struct ConfigError {
  SourceLocation where;
  std::string key;  // dotted path, e.g. "tasks[2].offset"
  std::string message;
  // "FILE:LINE: KEY: MESSAGE"
  std::string to_string() const;
};

struct RateGroupSpec {
  std::string name;
  std::int64_t period_us = 0;
  int cpu = -1;  // CPU affinity, -1 for none
  SourceLocation where;
  std::map<std::string, int> key_lines;
};

struct TaskSpec {
  std::string name;
  std::string group;
  std::uint32_t divisor = 1;  // runs every divisor-th instance of its group
  std::uint32_t offset = 0;   // ... starting at this instance (< divisor)
  std::int64_t budget_us = 0;
  int order = 0;  // position in the group's chain: lower runs first, unique per group
  SourceLocation where;
  std::map<std::string, int> key_lines;
};

struct ScheduleSpec {
  std::string file;
  int fifo_priority_max = 80;  // SCHED_FIFO priority of the fastest group
  std::vector<RateGroupSpec> groups;
  std::vector<TaskSpec> tasks;
  std::string source_text;  // the table as written, kept in every log header
};

// A validated table with everything the executive derives from it.
struct Schedule {
  struct Group {
    std::string name;
    std::int64_t period_ns;
    std::uint64_t ticks_per_instance;  // period / base period
    int cpu;
    int fifo_priority;                 // rate-monotonic: shorter period, higher priority
    std::vector<std::size_t> tasks;    // indices into `tasks`, in chain order
  };
  struct Task {
    std::string name;
    std::size_t group;
    std::uint32_t divisor;
    std::uint32_t offset;
    std::int64_t budget_ns;
    std::int64_t period_ns;
    std::uint64_t period_ticks;
  };
  std::int64_t base_period_ns = 0;
  std::vector<Group> groups;  // fastest first
  std::vector<Task> tasks;
  std::string source_text;

  // The task runs in instance `instance` of its group.
  bool runs_in(const Task& task, std::uint64_t instance) const noexcept {
    return instance % task.divisor == task.offset;
  }
  std::optional<std::size_t> find_task(const std::string& name) const;
  // Both tasks run in one rate group, `upstream` earlier in its chain and in every instance
  // `downstream` runs in: the condition for handing data straight down the chain.
  bool chained(const std::string& upstream, const std::string& downstream) const;
  // Both tasks run in one rate group, so one thread: either may read what the other left
  // in an earlier instance (deterministically: the group's instances run in order).
  bool one_thread(const std::string& a, const std::string& b) const;
};

// Checks every rule — harmonic periods, offset < divisor, budgets fitting the period in
// every phase, unique names and orders, every task known to the application and every
// application task scheduled — and derives the Schedule. Returns the first violation.
// `known_tasks` are the tasks the application implements.
std::optional<ConfigError> validate_schedule(const ScheduleSpec& spec,
                                             const std::vector<std::string>& known_tasks,
                                             Schedule& out);

}  // namespace talus::rt
