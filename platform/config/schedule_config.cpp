#include "platform/config/schedule_config.hpp"

#include "platform/config/config_reader.hpp"

namespace talus::platform {

namespace {
std::map<std::string, int> key_lines(const ConfigReader& reader, const YAML::Node& map) {
  std::map<std::string, int> lines;
  for (const auto& entry : map) lines[entry.first.as<std::string>()] = reader.line_of(entry.first);
  return lines;
}
}  // namespace

rt::ScheduleSpec parse_schedule(const std::string& text, const std::string& file) {
  const ConfigReader reader(text, file);
  const YAML::Node& root = reader.root();
  reader.allow_only(root, "", {"fifo_priority_max", "rate_groups", "tasks"});
  rt::ScheduleSpec spec;
  spec.file = file;
  spec.source_text = text;
  spec.fifo_priority_max = reader.in_range(root, "fifo_priority_max", "",
                                           reader.optional<int>(root, "fifo_priority_max", "", 80), 2, 98);
  const YAML::Node groups = reader.sequence(root, "rate_groups", "");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const YAML::Node g = groups[i];
    const std::string path = "rate_groups[" + std::to_string(i) + "]";
    if (!g.IsMap()) reader.fail(g, path, "expected a map");
    reader.allow_only(g, path, {"name", "period_us", "cpu"});
    rt::RateGroupSpec spec_group;
    spec_group.name = reader.required<std::string>(g, "name", path);
    spec_group.period_us = reader.required<std::int64_t>(g, "period_us", path);
    spec_group.cpu = reader.in_range(g, "cpu", path, reader.optional<int>(g, "cpu", path, -1), -1, 1023);
    spec_group.where = {file, reader.line_of(g)};
    spec_group.key_lines = key_lines(reader, g);
    spec.groups.push_back(std::move(spec_group));
  }
  const YAML::Node tasks = reader.sequence(root, "tasks", "");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const YAML::Node t = tasks[i];
    const std::string path = "tasks[" + std::to_string(i) + "]";
    if (!t.IsMap()) reader.fail(t, path, "expected a map");
    reader.allow_only(t, path, {"name", "group", "divisor", "offset", "budget_us", "order"});
    rt::TaskSpec task;
    task.name = reader.required<std::string>(t, "name", path);
    task.group = reader.required<std::string>(t, "group", path);
    task.divisor = reader.optional<std::uint32_t>(t, "divisor", path, 1);
    task.offset = reader.optional<std::uint32_t>(t, "offset", path, 0);
    task.budget_us = reader.required<std::int64_t>(t, "budget_us", path);
    task.order = reader.required<int>(t, "order", path);
    task.where = {file, reader.line_of(t)};
    task.key_lines = key_lines(reader, t);
    spec.tasks.push_back(std::move(task));
  }
  return spec;
}

rt::Schedule load_validated_schedule(const std::string& text, const std::string& file,
                                     const std::vector<std::string>& known_tasks) {
  const rt::ScheduleSpec spec = parse_schedule(text, file);
  rt::Schedule schedule;
  if (auto error = rt::validate_schedule(spec, known_tasks, schedule)) throw ConfigException(*error);
  return schedule;
}

void require_chain(const rt::Schedule& schedule, const std::string& file, const std::string& upstream,
                   const std::string& downstream) {
  if (!schedule.chained(upstream, downstream)) {
    throw ConfigException({{file, 0}, "tasks." + downstream,
                           "takes " + upstream + "'s output down the chain: both must be in one rate group, " +
                               upstream + " first (lower order) and running in every instance " + downstream + " runs in"});
  }
}

void require_one_thread(const rt::Schedule& schedule, const std::string& file, const std::string& writer,
                        const std::string& reader) {
  if (!schedule.one_thread(writer, reader)) {
    throw ConfigException({{file, 0}, "tasks." + reader,
                           "reads what " + writer + " leaves between instances: both must be in one rate group"});
  }
}

}  // namespace talus::platform
