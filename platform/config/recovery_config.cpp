#include "platform/config/recovery_config.hpp"

#include <numbers>

#include "platform/config/config_reader.hpp"

namespace talus::platform {

nav::HealthMonitorConfig parse_recovery_config(const std::string& text, const std::string& file, const RobotConfig& robot) {
  const ConfigReader r(text, file);
  const std::string s = "recovery";
  const YAML::Node n = r.map(r.root(), s, "");
  r.allow_only(n, s,
               {"nothing_safe_s", "no_route_s", "progress_window_s", "progress_fraction", "min_commanded_m",
                "headway_window_s", "headway_min_m", "headway_fraction", "headway_least_m",
                "reset_after_m", "trail_spacing_m", "trail_poses", "clear_rebuild_s", "backtrack_m", "arrive_m",
                "clearance_drive_m", "clearance_sector_deg", "wall_follow_m", "wall_distance_m", "time_limit_s",
                "ladder", "blind_s", "drives_down_s", "odometry_lost_s", "tip_margin_deg"});
  nav::HealthMonitorConfig c;
  c.nothing_safe_s = r.required_in_range<double>(n, "nothing_safe_s", s, 0.1, 60.0);
  c.no_route_s = r.required_in_range<double>(n, "no_route_s", s, 0.1, 60.0);
  c.progress_window_s = r.required_in_range<double>(n, "progress_window_s", s, 0.5, 60.0);
  c.progress_fraction = r.required_in_range<double>(n, "progress_fraction", s, 0.0, 1.0);
  c.min_commanded_m = r.required_in_range<double>(n, "min_commanded_m", s, 0.01, 100.0);
  c.headway_window_s = r.required_in_range<double>(n, "headway_window_s", s, 1.0, 600.0);
  c.headway_min_m = r.required_in_range<double>(n, "headway_min_m", s, 0.1, 1000.0);
  c.headway_fraction = r.required_in_range<double>(n, "headway_fraction", s, 0.0, 1.0);
  c.headway_least_m = r.required_in_range<double>(n, "headway_least_m", s, 0.0, 1000.0);
  c.reset_after_m = r.required_in_range<double>(n, "reset_after_m", s, 0.0, 1000.0);
  c.trail_spacing_m = r.required_in_range<double>(n, "trail_spacing_m", s, 0.01, 10.0);
  c.trail_poses = r.required_in_range<std::uint32_t>(n, "trail_poses", s, 2, 100'000);
  c.clear_rebuild_s = r.required_in_range<double>(n, "clear_rebuild_s", s, 0.0, 60.0);
  c.backtrack_m = r.required_in_range<double>(n, "backtrack_m", s, 0.1, 100.0);
  c.arrive_m = r.required_in_range<double>(n, "arrive_m", s, 0.05, 10.0);
  c.clearance_drive_m = r.required_in_range<double>(n, "clearance_drive_m", s, 0.1, 100.0);
  c.clearance_sector_rad = r.required_in_range<double>(n, "clearance_sector_deg", s, 0.0, 90.0) * std::numbers::pi / 180;
  c.wall_follow_m = r.required_in_range<double>(n, "wall_follow_m", s, 0.1, 1000.0);
  c.wall_distance_m = r.required_in_range<double>(n, "wall_distance_m", s, 0.0, 10.0);
  c.underneath_m = 0.5 * robot.width_m;
  c.blind_s = r.required_in_range<double>(n, "blind_s", s, 0.1, 600.0);
  c.drives_down_s = r.required_in_range<double>(n, "drives_down_s", s, 0.1, 600.0);
  c.odometry_lost_s = r.required_in_range<double>(n, "odometry_lost_s", s, 0.1, 600.0);
  c.max_tilt_rad = robot.max_tilt_rad;
  c.tip_margin_rad = r.required_in_range<double>(n, "tip_margin_deg", s, 0.0, 45.0) * std::numbers::pi / 180;

  const std::string ls = s + ".time_limit_s";
  const YAML::Node limits = r.map(n, "time_limit_s", s);
  r.allow_only(limits, ls, {"clear_maps", "backtrack", "max_clearance", "wall_follow"});
  for (std::size_t i = 1; i <= nav::kRecoveries; ++i) {
    const char* name = nav::to_string(static_cast<nav::Recovery>(i));
    c.time_limit_s[i - 1] = r.required_in_range<double>(limits, name, ls, 0.1, 600.0);
  }

  const std::string ladder_path = s + ".ladder";
  const YAML::Node ladders = r.map(n, "ladder", s);
  r.allow_only(ladders, ladder_path, {"nothing_safe", "no_progress", "no_route", "tip_over"});
  for (std::size_t t = 1; t <= nav::kTroubles; ++t) {
    const char* trouble = nav::to_string(static_cast<nav::Trouble>(t));
    const std::string path = ladder_path + "." + trouble;
    const YAML::Node rungs = r.sequence(ladders, trouble, ladder_path);
    for (std::size_t i = 0; i < rungs.size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (!rungs[i].IsMap()) r.fail(rungs[i], at, "a rung is {recovery: NAME, tries: N}");
      r.allow_only(rungs[i], at, {"recovery", "tries"});
      nav::LadderRung rung;
      const std::string name = r.required<std::string>(rungs[i], "recovery", at);
      if (!nav::recovery_named(name, rung.behaviour)) {
        r.fail(rungs[i]["recovery"], at + ".recovery", "'" + name + "': clear_maps, backtrack, max_clearance or wall_follow");
      }
      rung.tries = r.required_in_range<std::uint32_t>(rungs[i], "tries", at, 1, 100);
      c.ladders[t - 1].push_back(rung);
    }
  }
  return c;
}

}  // namespace talus::platform
