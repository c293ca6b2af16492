#include "platform/config/navigation_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "platform/config/config_reader.hpp"

namespace talus::platform {

namespace {

void allow_sections(const ConfigReader& r) {
  r.allow_only(r.root(), "", {"short_range", "mid_range", "long_range", "ground_segmentation", "local_planner",
                              "mid_range_planner", "tracking", "recovery", "odometry"});
}

// How far a lidar's housing reaches above its optical centre (a VLP-16 is 72 mm tall).
constexpr double kLidarHousingAboveCentreM = 0.04;

// What every layer's settling takes from the robot. The body reaches up to the top of the
// highest lidar, not only the chassis: the robot is that tall, and a pole close beside
// the lidar shows only above the chassis (no beam reaches down to its foot there), so a
// body of the chassis alone would call the pole's cells free.
nav::SettlingConfig robot_settling(const RobotConfig& robot) {
  nav::SettlingConfig c;
  c.length_m = robot.length_m;
  c.width_m = robot.width_m;
  c.clearance_m = robot.ground_clearance_m;
  double top_m = robot.ground_clearance_m + robot.height_m;
  for (const LidarMount& lidar : robot.lidars) {
    top_m = std::max(top_m, lidar.base_from_sensor.to_pose().z_m + kLidarHousingAboveCentreM);
  }
  c.body_height_m = top_m - robot.ground_clearance_m;
  c.max_tilt_rad = robot.max_tilt_rad;
  c.max_step_m = robot.max_step_m;
  c.stair_mode = robot.stair_mode;
  return c;
}

// A square grid of 2 * radius / resolution cells a side, rounded to even so that the
// robot sits on a cell corner.
std::size_t even_cells(double radius_m, double resolution_m) {
  return 2 * static_cast<std::size_t>(std::lround(radius_m / resolution_m));
}

// resolution_m and radius_m of a layer's section: the grid its settling covers.
void read_grid(const ConfigReader& r, const YAML::Node& node, const std::string& section, double max_resolution_m,
               double max_radius_m, nav::SettlingConfig& settling) {
  settling.resolution_m = r.required_in_range<double>(node, "resolution_m", section, 0.02, max_resolution_m);
  const double radius_m = r.required_in_range<double>(node, "radius_m", section, 1.0, max_radius_m);
  settling.cells_per_side = even_cells(radius_m, settling.resolution_m);
}

// What a layer's settling tolerates, from its section.
void read_tolerances(const ConfigReader& r, const YAML::Node& node, const std::string& section,
                     nav::SettlingConfig& settling) {
  settling.max_roughness_m = r.required_in_range<double>(node, "max_roughness_m", section, 0.001, 1.0);
  settling.max_body_points = r.required_in_range<std::uint32_t>(node, "max_body_points", section, 0, 10000);
  settling.min_support_points = r.required_in_range<std::uint32_t>(node, "min_support_points", section, 1, 10000);
  settling.support_parts = r.required_in_range<std::uint32_t>(node, "support_parts", section, 1, 16);
  settling.surround_m = r.required_in_range<double>(node, "surround_m", section, 0.0, 10.0);
}

}  // namespace

nav::ShortRangeConfig parse_short_range_config(const std::string& text, const std::string& file,
                                               const RobotConfig& robot) {
  const ConfigReader r(text, file);
  allow_sections(r);
  nav::ShortRangeConfig c;
  c.settling = robot_settling(robot);
  const YAML::Node s = r.map(r.root(), "short_range", "");
  r.allow_only(s, "short_range", {"resolution_m", "radius_m", "ring", "max_roughness_m", "max_body_points",
                                  "min_support_points", "support_parts", "surround_m"});
  read_grid(r, s, "short_range", 1.0, 50.0, c.settling);
  c.ring = r.required_in_range<std::uint32_t>(s, "ring", "short_range", 1, 100);
  read_tolerances(r, s, "short_range", c.settling);

  const YAML::Node g = r.map(r.root(), "ground_segmentation", "");
  r.allow_only(g, "ground_segmentation", {"segments", "bin_m", "max_range_m", "max_slope", "max_fit_error_m",
                                          "max_jump_m", "below_ground_m"});
  c.segmentation.segments = r.required_in_range<std::uint32_t>(g, "segments", "ground_segmentation", 8, 3600);
  c.segmentation.bin_m = r.required_in_range<double>(g, "bin_m", "ground_segmentation", 0.05, 10.0);
  c.segmentation.max_range_m = r.required_in_range<double>(g, "max_range_m", "ground_segmentation", 1.0, 300.0);
  c.segmentation.max_slope = r.required_in_range<double>(g, "max_slope", "ground_segmentation", 0.0, 2.0);
  c.segmentation.max_fit_error_m = r.required_in_range<double>(g, "max_fit_error_m", "ground_segmentation", 0.001, 1.0);
  c.segmentation.max_jump_m = r.required_in_range<double>(g, "max_jump_m", "ground_segmentation", 0.001, 1.0);
  c.segmentation.below_ground_m = r.required_in_range<double>(g, "below_ground_m", "ground_segmentation", 0.0, 2.0);

  // What the robot says.
  const drivers::Pose3 lidar = robot.lidars.front().base_from_sensor.to_pose();
  c.segmentation.sensor_height_m = lidar.z_m;
  c.segmentation.step_height_m = robot.max_step_m;
  if (const drivers::LidarModel& model = robot.lidars.front().model; model.lasers > 0) {
    const auto beams = std::span(model.elevation_deg).first(model.lasers);
    const double lowest_rad = *std::min_element(beams.begin(), beams.end()) * std::numbers::pi / 180;
    c.segmentation.blind_radius_m = lowest_rad < 0 ? lidar.z_m / std::tan(-lowest_rad) : c.segmentation.max_range_m;
  }
  c.sensor_x_m = lidar.x_m;
  c.sensor_y_m = lidar.y_m;
  for (const LidarMount& mount : robot.lidars) {
    if (mount.model.lasers == 0) continue;
    const drivers::Pose3 at = mount.base_from_sensor.to_pose();
    const auto beams = std::span(mount.model.elevation_deg).first(mount.model.lasers);
    const auto [lowest_deg, highest_deg] = std::minmax_element(beams.begin(), beams.end());
    c.lidars.push_back({at.x_m, at.y_m, at.z_m, at.roll_rad, at.pitch_rad, at.yaw_rad,
                        *lowest_deg * std::numbers::pi / 180, *highest_deg * std::numbers::pi / 180});
  }
  return c;
}

nav::MidRangeConfig parse_mid_range_config(const std::string& text, const std::string& file,
                                           const RobotConfig& robot) {
  const ConfigReader r(text, file);
  allow_sections(r);
  nav::MidRangeConfig c;
  c.settling = robot_settling(robot);
  const YAML::Node m = r.map(r.root(), "mid_range", "");
  r.allow_only(m, "mid_range", {"resolution_m", "radius_m", "scans", "noise_floor_m", "max_roughness_m",
                                "max_body_points", "min_support_points", "support_parts", "surround_m"});
  read_grid(r, m, "mid_range", 2.0, 200.0, c.settling);
  c.scans = r.required_in_range<std::uint32_t>(m, "scans", "mid_range", 1, 100);
  const double noise_floor_m = r.required_in_range<double>(m, "noise_floor_m", "mid_range", 0.0, 2.0);
  const double body_top_m = c.settling.clearance_m + c.settling.body_height_m;
  c.settling.clearance_m = std::max(c.settling.clearance_m, noise_floor_m);
  c.settling.body_height_m = std::max(body_top_m - c.settling.clearance_m, c.settling.resolution_m);
  c.settling.max_step_m = std::max(c.settling.max_step_m, noise_floor_m);
  read_tolerances(r, m, "mid_range", c.settling);
  c.max_points_per_scan = nav::GroundSegmentationConfig{}.max_points;  // what the short range labels
  return c;
}

nav::LongRangeConfig parse_long_range_config(const std::string& text, const std::string& file) {
  const ConfigReader r(text, file);
  allow_sections(r);
  nav::LongRangeConfig c;
  const YAML::Node l = r.map(r.root(), "long_range", "");
  r.allow_only(l, "long_range", {"resolution_m", "radius_m", "height_m", "max_range_m", "wall_height_m",
                                 "merge_after_voxels"});
  c.resolution_m = r.required_in_range<double>(l, "resolution_m", "long_range", 0.1, 10.0);
  c.cells_per_side = even_cells(r.required_in_range<double>(l, "radius_m", "long_range", 10.0, 1000.0), c.resolution_m);
  c.cells_high = static_cast<std::size_t>(
      std::lround(r.required_in_range<double>(l, "height_m", "long_range", 2.0, 200.0) / c.resolution_m));
  c.max_range_m = r.required_in_range<double>(l, "max_range_m", "long_range", 1.0, 1000.0);
  c.wall_height_m = r.required_in_range<double>(l, "wall_height_m", "long_range", 0.5, 50.0);
  c.merge_after_voxels = r.required_in_range<std::uint32_t>(l, "merge_after_voxels", "long_range", 0, 1000);
  return c;
}

}  // namespace talus::platform
