#include "tools/eval/mission_table.hpp"

#include <cstdio>
#include <cstdlib>

namespace talus::eval {

namespace {

// The text after `"key": ` in a flat JSON object, or nothing.
std::optional<std::string> field(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t start = at + tag.size();
  const std::size_t end = json.find_first_of(",\n}", start);
  return json.substr(start, end - start);
}

// What the seed system reported in the field for a robot of this name (DESIGN.md §8).
const char* seed_figures(const std::string& platform) {
  if (platform == "husky") return "5.98 km, 0.93 m/s, recoveries/km 6.9, critical failures/km 0.2";
  if (platform == "telemax") return "0.76 km, 0.57 m/s, recoveries/km 0.16, critical failures/km 0.0";
  if (platform == "xmaxx") return "0.39 km, 0.83 m/s, recoveries/km 0.0, critical failures/km 0.0";
  if (platform == "spot") return "2.85 km, 0.65 m/s, recoveries/km 13.0, critical failures/km 1.1";
  return nullptr;
}

}  // namespace

std::optional<MissionResult> read_mission_summary(const std::string& json, std::string& error) {
  MissionResult r;
  const auto text = [&](const char* key, std::string& out) {
    const auto v = field(json, key);
    if (!v || v->size() < 2) return false;
    out = v->substr(1, v->size() - 2);  // without the quotes
    return true;
  };
  const auto number = [&](const char* key, double& out) {
    const auto v = field(json, key);
    if (!v) return false;
    char* end = nullptr;
    out = std::strtod(v->c_str(), &end);
    return end != v->c_str();
  };
  double goals = 0, reached = 0, recoveries = 0, failures = 0;
  for (const auto& [key, ok] : {std::pair{"platform", text("platform", r.platform)}, {"world", text("world", r.world)},
                                {"distance_m", number("distance_m", r.distance_m)},
                                {"avg_speed_mps", number("avg_speed_mps", r.avg_speed_mps)},
                                {"sim_time_s", number("sim_time_s", r.sim_time_s)}, {"goals", number("goals", goals)},
                                {"goals_reached", number("goals_reached", reached)},
                                {"recoveries", number("recoveries", recoveries)},
                                {"critical_failures", number("critical_failures", failures)}}) {
    if (!ok) {
      error = std::string("summary.json has no ") + key;
      return std::nullopt;
    }
  }
  r.goals = static_cast<std::uint64_t>(goals);
  r.goals_reached = static_cast<std::uint64_t>(reached);
  r.recoveries = static_cast<std::uint64_t>(recoveries);
  r.critical_failures = static_cast<std::uint64_t>(failures);
  return r;
}

std::vector<RobotTotals> tally(const std::vector<MissionResult>& missions) {
  std::vector<RobotTotals> robots;
  for (const MissionResult& m : missions) {
    RobotTotals* t = nullptr;
    for (RobotTotals& r : robots) t = r.platform == m.platform ? &r : t;
    if (t == nullptr) t = &robots.emplace_back(RobotTotals{m.platform});
    ++t->missions;
    t->completed += m.completed() ? 1 : 0;
    t->distance_m += m.distance_m;
    t->moving_s += m.avg_speed_mps > 0 ? m.distance_m / m.avg_speed_mps : 0.0;
    t->recoveries += m.recoveries;
    t->critical_failures += m.critical_failures;
  }
  return robots;
}

std::string format_table(const std::vector<RobotTotals>& robots) {
  std::string out;
  char line[400];
  for (const RobotTotals& r : robots) {
    std::snprintf(line, sizeof line,
                  "%-8s %3zu missions  distance %8.3f km  avg %5.2f m/s  recoveries/km %5.1f  critical failures/km "
                  "%5.1f  success %zu/%zu (%.0f %%)\n",
                  r.platform.c_str(), r.missions, r.distance_m / 1000.0, r.avg_speed_mps(), r.recoveries_per_km(),
                  r.critical_failures_per_km(), r.completed, r.missions, 100.0 * r.success_rate());
    out += line;
    if (const char* seed = seed_figures(r.platform)) {
      std::snprintf(line, sizeof line, "%-8s the seed system in the field: %s\n", "", seed);
      out += line;
    }
  }
  return out;
}

std::string format_json(const std::vector<RobotTotals>& robots, const std::string& drive) {
  std::string out = "{\"drive\": \"" + drive + "\", \"robots\": [";
  char item[400];
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotTotals& r = robots[i];
    std::snprintf(item, sizeof item,
                  "%s{\"platform\": \"%s\", \"missions\": %zu, \"completed\": %zu, \"distance_m\": %.3f, "
                  "\"avg_speed_mps\": %.3f, \"recoveries_per_km\": %.3f, \"critical_failures_per_km\": %.3f, "
                  "\"success_rate\": %.3f}",
                  i == 0 ? "" : ", ", r.platform.c_str(), r.missions, r.completed, r.distance_m, r.avg_speed_mps(),
                  r.recoveries_per_km(), r.critical_failures_per_km(), r.success_rate());
    out += item;
  }
  return out + "]}";
}

}  // namespace talus::eval
