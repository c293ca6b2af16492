#include "platform/config/navigation_config.hpp"

#include <cmath>

#include "platform/config/config_reader.hpp"

namespace talus::platform {

nav::ShortRangeConfig parse_short_range_config(const std::string& text, const std::string& file,
                                               const RobotConfig& robot) {
  const ConfigReader r(text, file);
  r.allow_only(r.root(), "", {"short_range", "ground_segmentation"});
  nav::ShortRangeConfig c;
  const YAML::Node s = r.map(r.root(), "short_range", "");
  r.allow_only(s, "short_range", {"resolution_m", "radius_m", "ring", "max_roughness_m", "max_body_points",
                                  "min_support_points", "surround_m"});
  c.settling.resolution_m = r.required_in_range<double>(s, "resolution_m", "short_range", 0.02, 1.0);
  const double radius_m = r.required_in_range<double>(s, "radius_m", "short_range", 1.0, 50.0);
  c.settling.cells_per_side = static_cast<std::size_t>(std::lround(2 * radius_m / c.settling.resolution_m));
  c.ring = r.required_in_range<std::uint32_t>(s, "ring", "short_range", 1, 100);
  c.settling.max_roughness_m = r.required_in_range<double>(s, "max_roughness_m", "short_range", 0.001, 1.0);
  c.settling.max_body_points = r.required_in_range<std::uint32_t>(s, "max_body_points", "short_range", 0, 1000);
  c.settling.min_support_points = r.required_in_range<std::uint32_t>(s, "min_support_points", "short_range", 1, 1000);
  c.settling.surround_m = r.required_in_range<double>(s, "surround_m", "short_range", 0.0, 5.0);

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
  c.sensor_x_m = lidar.x_m;
  c.sensor_y_m = lidar.y_m;
  c.settling.length_m = robot.length_m;
  c.settling.width_m = robot.width_m;
  c.settling.clearance_m = robot.ground_clearance_m;
  c.settling.body_height_m = robot.height_m;
  c.settling.max_tilt_rad = robot.max_tilt_rad;
  c.settling.max_step_m = robot.max_step_m;
  c.settling.stair_mode = robot.stair_mode;
  return c;
}

}  // namespace talus::platform
