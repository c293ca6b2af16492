#include "platform/config/planning_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "platform/config/config_reader.hpp"
#include "platform/config/navigation_config.hpp"

namespace talus::platform {

namespace {

// How far out the robot's lidars first see flat ground: the farthest of them, each at its
// height over the tangent of its lowest beam (a VLP-16 0.55 m up: 2.05 m).
double blind_radius_m(const RobotConfig& robot) {
  double farthest = 0;
  for (const LidarMount& lidar : robot.lidars) {
    double lowest_deg = 0;
    for (std::size_t i = 0; i < lidar.model.lasers; ++i) lowest_deg = std::min(lowest_deg, lidar.model.elevation_deg[i]);
    const double height_m = lidar.base_from_sensor.to_pose().z_m;
    if (lowest_deg < 0 && height_m > 0) farthest = std::max(farthest, height_m / std::tan(-lowest_deg * std::numbers::pi / 180));
  }
  return farthest;
}

}  // namespace

PlanningConfig parse_planning_config(const std::string& text, const std::string& file, const RobotConfig& robot) {
  const ConfigReader r(text, file);
  PlanningConfig c;
  // The primitives sweep the short range's grid and stay inside it.
  const nav::ShortRangeConfig short_range = parse_short_range_config(text, file, robot);
  nav::MotionPrimitiveConfig& p = c.primitives;
  p.cells_per_side = short_range.settling.cells_per_side;
  p.resolution_m = short_range.settling.resolution_m;
  p.max_speed_mps = robot.max_speed_mps;
  p.max_accel_mps2 = robot.max_accel_mps2;
  p.max_yaw_rate_radps = robot.max_yaw_rate_radps;
  p.max_yaw_accel_radps2 = robot.max_yaw_accel_radps2();
  p.min_turn_radius_m = robot.min_turn_radius_m;

  const YAML::Node l = r.map(r.root(), "local_planner", "");
  r.allow_only(l, "local_planner",
               {"speeds", "curvatures", "continuations", "turn_rates", "lateral_speeds", "first_s", "reach_s", "min_horizon_s",
                "max_horizon_s", "reach_fraction", "reverse_speed_fraction", "lateral_speed_fraction", "unknown_cost",
                "blind_margin_m", "unknown_near_lethal_m", "rim_margin_m",
                "cost_weight", "clearance_m", "clearance_weight", "smoothness_weight", "reverse_weight", "safe_weight",
                "waypoint_tolerance_m"});
  const std::string s = "local_planner";
  p.speeds = r.required_in_range<std::uint32_t>(l, "speeds", s, 1, 32);
  p.curvatures = r.required_in_range<std::uint32_t>(l, "curvatures", s, 1, 255);
  p.continuations = r.required_in_range<std::uint32_t>(l, "continuations", s, 1, 255);
  p.turn_rates = r.required_in_range<std::uint32_t>(l, "turn_rates", s, 0, 16);
  p.lateral_speeds = r.required_in_range<std::uint32_t>(l, "lateral_speeds", s, 0, 16);
  p.first_s = r.required_in_range<double>(l, "first_s", s, 0.1, 5.0);
  p.min_horizon_s = r.required_in_range<double>(l, "min_horizon_s", s, p.first_s + 0.1, 10.0);
  p.max_horizon_s = r.required_in_range<double>(l, "max_horizon_s", s, p.min_horizon_s, 10.0);
  // How far into the short range a primitive may reach: a fraction of its radius.
  const double radius_m = 0.5 * p.resolution_m * static_cast<double>(p.cells_per_side);
  p.max_length_m = radius_m * r.required_in_range<double>(l, "reach_fraction", s, 0.1, 0.95);
  const bool legged = robot.kind == PlatformKind::kLegged;
  const double reverse = r.required_in_range<double>(l, "reverse_speed_fraction", s, 0.0, 1.0);
  const double lateral = r.required_in_range<double>(l, "lateral_speed_fraction", s, 0.0, 1.0);
  p.reverse_speed_mps = legged ? 0.0 : reverse * robot.max_speed_mps;  // a legged robot turns instead
  p.max_lateral_mps = legged ? lateral * robot.max_speed_mps : 0.0;

  nav::LocalPlannerConfig& lp = c.local;
  lp.unknown_cost = static_cast<std::uint8_t>(r.required_in_range<std::uint32_t>(l, "unknown_cost", s, 0, nav::kCostLethal));
  lp.unknown_free_radius_m =
      std::min(radius_m, blind_radius_m(robot) + r.required_in_range<double>(l, "blind_margin_m", s, 0.0, radius_m));
  lp.underneath_m = 0.5 * robot.width_m;
  lp.unknown_near_lethal_m = r.required_in_range<double>(l, "unknown_near_lethal_m", s, 0.0, 5.0);
  lp.rim_margin_m = r.required_in_range<double>(l, "rim_margin_m", s, 0.0, 5.0);
  lp.cost_weight = r.required_in_range<double>(l, "cost_weight", s, 0.0, 100.0);
  lp.clearance_m = r.required_in_range<double>(l, "clearance_m", s, 0.0, 5.0);
  lp.clearance_weight = r.required_in_range<double>(l, "clearance_weight", s, 0.0, 100.0);
  lp.smoothness_weight = r.required_in_range<double>(l, "smoothness_weight", s, 0.0, 100.0);
  lp.reverse_weight = r.required_in_range<double>(l, "reverse_weight", s, 0.0, 100.0);
  lp.safe_weight = r.required_in_range<double>(l, "safe_weight", s, 0.0, 100.0);
  lp.reach_s = r.required_in_range<double>(l, "reach_s", s, 0.01, p.first_s);
  c.waypoint_tolerance_m = r.required_in_range<double>(l, "waypoint_tolerance_m", s, 0.05, 10.0);

  const YAML::Node m = r.map(r.root(), "mid_range_planner", "");
  r.allow_only(m, "mid_range_planner",
               {"cost_weight", "unknown_factor", "free_radius_m", "trusted_m", "slip_factor", "slip_mark_m"});
  c.mid_range.cost_weight = r.required_in_range<double>(m, "cost_weight", "mid_range_planner", 0.0, 100.0);
  c.mid_range.unknown_factor = r.required_in_range<double>(m, "unknown_factor", "mid_range_planner", 1.0, 100.0);
  c.mid_range.free_radius_m = r.required_in_range<double>(m, "free_radius_m", "mid_range_planner", 0.0, 10.0);
  c.mid_range.trusted_m = r.required_in_range<double>(m, "trusted_m", "mid_range_planner", 0.0, 1000.0);
  c.mid_range.slip_factor = r.required_in_range<double>(m, "slip_factor", "mid_range_planner", 1.0, 100.0);
  c.mid_range.slip_mark_m = r.required_in_range<double>(m, "slip_mark_m", "mid_range_planner", 0.0, 100.0);
  c.mid_range.reach_m = p.max_length_m + 1.0;

  const YAML::Node t = r.map(r.root(), "tracking", "");
  r.allow_only(t, "tracking", {"k_along", "k_cross", "k_yaw", "k_turn", "k_cross_lateral", "max_age_s"});
  c.tracking.k_along = r.required_in_range<double>(t, "k_along", "tracking", 0.0, 100.0);
  c.tracking.k_cross = r.required_in_range<double>(t, "k_cross", "tracking", 0.0, 100.0);
  c.tracking.k_yaw = r.required_in_range<double>(t, "k_yaw", "tracking", 0.0, 100.0);
  c.tracking.k_turn = r.required_in_range<double>(t, "k_turn", "tracking", 0.0, 100.0);
  c.tracking.k_cross_lateral = r.required_in_range<double>(t, "k_cross_lateral", "tracking", 0.0, 100.0);
  c.tracking.max_age_s = r.required_in_range<double>(t, "max_age_s", "tracking", 0.05, 10.0);
  c.tracking.lateral = legged;
  return c;
}

}  // namespace talus::platform
