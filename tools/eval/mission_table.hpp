#pragma once
// The mission table (issue 6): every simulated mission's summary.json gathered per robot
// into the figures the seed system's field table reports (DESIGN.md §8) — distance,
// average speed while moving, autonomous recoveries and critical failures per km — and
// how many missions reached every goal.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace talus::eval {

struct MissionResult {
  std::string platform, world;
  std::uint64_t seed = 0;
  double distance_m = 0, avg_speed_mps = 0, sim_time_s = 0;
  std::uint64_t goals = 0, goals_reached = 0, recoveries = 0, critical_failures = 0;
  bool completed() const noexcept { return goals > 0 && goals_reached == goals; }
};

// The fields of a summary.json text; nothing, and `error` naming the field, when one is missing.
std::optional<MissionResult> read_mission_summary(const std::string& json, std::string& error);

struct RobotTotals {
  std::string platform;
  std::size_t missions = 0, completed = 0;
  double distance_m = 0, moving_s = 0;
  std::uint64_t recoveries = 0, critical_failures = 0;
  double avg_speed_mps() const noexcept { return moving_s > 0 ? distance_m / moving_s : 0.0; }
  double recoveries_per_km() const noexcept { return distance_m > 0 ? 1000.0 * static_cast<double>(recoveries) / distance_m : 0.0; }
  double critical_failures_per_km() const noexcept {
    return distance_m > 0 ? 1000.0 * static_cast<double>(critical_failures) / distance_m : 0.0;
  }
  double success_rate() const noexcept { return missions > 0 ? static_cast<double>(completed) / static_cast<double>(missions) : 0.0; }
};

// Per robot, in the order the robots first appear.
std::vector<RobotTotals> tally(const std::vector<MissionResult>& missions);

// A line per robot, the seed system's figures under it where it has some.
std::string format_table(const std::vector<RobotTotals>& robots);
// One JSON object: the drive and, per robot, every figure of the table.
std::string format_json(const std::vector<RobotTotals>& robots, const std::string& drive);

}  // namespace talus::eval
