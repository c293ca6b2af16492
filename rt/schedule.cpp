#include "rt/schedule.hpp"

#include <algorithm>
#include <numeric>
#include <set>

namespace talus::rt {

std::string ConfigError::to_string() const {
  std::string text = where.file;
  if (where.line > 0) text += ":" + std::to_string(where.line);
  text += ": " + key + ": " + message;
  return text;
}

std::optional<std::size_t> Schedule::find_task(const std::string& name) const {
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (tasks[i].name == name) return i;
  }
  return std::nullopt;
}

bool Schedule::chained(const std::string& upstream, const std::string& downstream) const {
  const auto up = find_task(upstream), down = find_task(downstream);
  return up && down && tasks[*up].group == tasks[*down].group && *up < *down &&
         tasks[*down].divisor % tasks[*up].divisor == 0 &&
         tasks[*down].offset % tasks[*up].divisor == tasks[*up].offset;
}

bool Schedule::one_thread(const std::string& a, const std::string& b) const {
  const auto i = find_task(a), j = find_task(b);
  return i && j && tasks[*i].group == tasks[*j].group;
}

namespace {

SourceLocation at_key(const std::string& file, const std::map<std::string, int>& lines,
                      const std::string& key, const SourceLocation& fallback) {
  const auto it = lines.find(key);
  if (it == lines.end()) return fallback;
  return SourceLocation{file, it->second};
}

bool harmonic(std::int64_t a, std::int64_t b) { return a % b == 0 || b % a == 0; }

std::optional<ConfigError> check_groups(const ScheduleSpec& spec) {
  if (spec.groups.empty()) {
    return ConfigError{{spec.file, 1}, "rate_groups", "at least one rate group is required"};
  }
  if (spec.groups.size() > static_cast<std::size_t>(spec.fifo_priority_max)) {
    return ConfigError{{spec.file, 1}, "rate_groups",
                       std::to_string(spec.groups.size()) + " rate groups need distinct priorities below " +
                           "fifo_priority_max " + std::to_string(spec.fifo_priority_max)};
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < spec.groups.size(); ++i) {
    const RateGroupSpec& g = spec.groups[i];
    const std::string key = "rate_groups[" + std::to_string(i) + "]";
    if (g.name.empty()) return ConfigError{g.where, key + ".name", "missing"};
    if (!names.insert(g.name).second) {
      return ConfigError{at_key(spec.file, g.key_lines, "name", g.where), key + ".name",
                         "duplicate rate group '" + g.name + "'"};
    }
    if (g.period_us <= 0) {
      return ConfigError{at_key(spec.file, g.key_lines, "period_us", g.where),
                         key + ".period_us", "must be a positive number of microseconds"};
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!harmonic(g.period_us, spec.groups[j].period_us)) {
        return ConfigError{at_key(spec.file, g.key_lines, "period_us", g.where),
                           key + ".period_us",
                           "period " + std::to_string(g.period_us) + " us is not harmonic with " +
                               "rate group '" + spec.groups[j].name + "' (" +
                               std::to_string(spec.groups[j].period_us) +
                               " us): one must divide the other"};
      }
    }
  }
  return std::nullopt;
}

std::optional<ConfigError> check_tasks(const ScheduleSpec& spec,
                                       const std::vector<std::string>& known_tasks) {
  std::set<std::string> names;
  std::set<std::pair<std::string, int>> orders;
  for (std::size_t i = 0; i < spec.tasks.size(); ++i) {
    const TaskSpec& t = spec.tasks[i];
    const std::string key = "tasks[" + std::to_string(i) + "]";
    auto where = [&](const char* k) { return at_key(spec.file, t.key_lines, k, t.where); };
    if (t.name.empty()) return ConfigError{t.where, key + ".name", "missing"};
    if (!names.insert(t.name).second) {
      return ConfigError{where("name"), key + ".name", "duplicate task '" + t.name + "'"};
    }
    if (std::find(known_tasks.begin(), known_tasks.end(), t.name) == known_tasks.end()) {
      return ConfigError{where("name"), key + ".name",
                         "no task named '" + t.name + "' exists in this application"};
    }
    const auto group = std::find_if(spec.groups.begin(), spec.groups.end(),
                                    [&](const RateGroupSpec& g) { return g.name == t.group; });
    if (group == spec.groups.end()) {
      return ConfigError{where("group"), key + ".group", "unknown rate group '" + t.group + "'"};
    }
    if (t.divisor < 1) return ConfigError{where("divisor"), key + ".divisor", "must be >= 1"};
    if (t.offset >= t.divisor) {
      return ConfigError{where("offset"), key + ".offset",
                         "offset " + std::to_string(t.offset) + " must be less than divisor " +
                             std::to_string(t.divisor)};
    }
    if (t.budget_us <= 0) {
      return ConfigError{where("budget_us"), key + ".budget_us",
                         "must be a positive number of microseconds"};
    }
    if (!orders.insert({t.group, t.order}).second) {
      return ConfigError{where("order"), key + ".order",
                         "order " + std::to_string(t.order) + " is already taken in rate group '" +
                             t.group + "'; the chain order must be unambiguous"};
    }
    const std::int64_t period_us = group->period_us * t.divisor;
    for (std::size_t j = 0; j < i; ++j) {
      const TaskSpec& other = spec.tasks[j];
      const auto og = std::find_if(spec.groups.begin(), spec.groups.end(),
                                   [&](const RateGroupSpec& g) { return g.name == other.group; });
      if (og == spec.groups.end()) continue;
      const std::int64_t other_us = og->period_us * other.divisor;
      if (!harmonic(period_us, other_us)) {
        return ConfigError{where("divisor"), key + ".divisor",
                           "task period " + std::to_string(period_us) +
                               " us is not harmonic with task '" + other.name + "' (" +
                               std::to_string(other_us) + " us)"};
      }
    }
  }
  for (const std::string& known : known_tasks) {
    if (!names.count(known)) {
      return ConfigError{{spec.file, 1}, "tasks",
                         "the application's task '" + known + "' is not scheduled"};
    }
  }
  return std::nullopt;
}

// Offsets spread a group's tasks over its instances, so the budget must fit the period in
// every phase of the group's hyperperiod, not merely on average.
std::optional<ConfigError> check_budgets(const ScheduleSpec& spec) {
  for (const RateGroupSpec& g : spec.groups) {
    std::uint64_t hyper = 1;
    for (const TaskSpec& t : spec.tasks) {
      if (t.group == g.name) hyper = std::lcm(hyper, static_cast<std::uint64_t>(t.divisor));
    }
    for (std::uint64_t phase = 0; phase < hyper; ++phase) {
      std::int64_t sum_us = 0;
      const TaskSpec* last = nullptr;
      for (const TaskSpec& t : spec.tasks) {
        if (t.group == g.name && phase % t.divisor == t.offset) {
          sum_us += t.budget_us;
          last = &t;
        }
      }
      if (sum_us > g.period_us) {
        return ConfigError{at_key(spec.file, last->key_lines, "budget_us", last->where),
                           "tasks." + last->name + ".budget_us",
                           "budgets of rate group '" + g.name + "' add up to " +
                               std::to_string(sum_us) + " us in instance phase " +
                               std::to_string(phase) + ", more than its period of " +
                               std::to_string(g.period_us) + " us"};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<ConfigError> validate_schedule(const ScheduleSpec& spec,
                                             const std::vector<std::string>& known_tasks,
                                             Schedule& out) {
  if (auto e = check_groups(spec)) return e;
  if (auto e = check_tasks(spec, known_tasks)) return e;
  if (auto e = check_budgets(spec)) return e;

  Schedule s;
  s.source_text = spec.source_text;
  std::vector<const RateGroupSpec*> groups;
  for (const RateGroupSpec& g : spec.groups) groups.push_back(&g);
  std::stable_sort(groups.begin(), groups.end(), [](auto* a, auto* b) {
    return a->period_us < b->period_us;
  });
  s.base_period_ns = groups.front()->period_us * 1000;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const RateGroupSpec& g = *groups[i];
    const std::int64_t period_ns = g.period_us * 1000;
    s.groups.push_back({g.name, period_ns,
                        static_cast<std::uint64_t>(period_ns / s.base_period_ns), g.cpu,
                        spec.fifo_priority_max - static_cast<int>(i), {}});
  }
  // Tasks numbered group by group, fastest group first, each group in chain order.
  auto group_index = [&](const TaskSpec* t) {
    std::size_t gi = 0;
    while (s.groups[gi].name != t->group) ++gi;
    return gi;
  };
  std::vector<const TaskSpec*> ordered;
  for (const TaskSpec& t : spec.tasks) ordered.push_back(&t);
  std::stable_sort(ordered.begin(), ordered.end(), [&](auto* a, auto* b) {
    return std::pair(group_index(a), a->order) < std::pair(group_index(b), b->order);
  });
  for (const TaskSpec* t : ordered) {
    const std::size_t gi = group_index(t);
    Schedule::Group& g = s.groups[gi];
    s.tasks.push_back({t->name, gi, t->divisor, t->offset, t->budget_us * 1000,
                       g.period_ns * t->divisor, g.ticks_per_instance * t->divisor});
    g.tasks.push_back(s.tasks.size() - 1);
  }
  out = std::move(s);
  return std::nullopt;
}

}  // namespace talus::rt
