#include "platform/config/odometry_config.hpp"

#include <numbers>

#include "platform/config/config_reader.hpp"

namespace talus::platform {

nav::OdometryMuxConfig parse_odometry_config(const std::string& text, const std::string& file, const RobotConfig& robot) {
  constexpr double kDeg = std::numbers::pi / 180;
  const ConfigReader r(text, file);
  const std::string s = "odometry";
  const YAML::Node n = r.map(r.root(), s, "");
  r.allow_only(n, s,
               {"preference", "timeout_s", "max_position_sigma_m", "limit_factor", "speed_noise_mps",
                "yaw_rate_noise_degps", "acceleration_noise_mps2", "consistency_window_s", "consistency_m",
                "consistency_ratio", "consistency_yaw_deg", "slip_ratio", "recover_s", "glide_mps", "glide_degps"});
  nav::OdometryMuxConfig c;
  const std::string ps = s + ".preference";
  const YAML::Node preference = r.sequence(n, "preference", s);
  if (preference.size() != nav::kOdometrySources) {
    r.fail(preference, ps, "names each of wheel_inertial, lio and vio once, the most trusted first");
  }
  for (std::size_t i = 0; i < nav::kOdometrySources; ++i) {
    const std::string at = ps + "[" + std::to_string(i) + "]";
    if (!preference[i].IsScalar()) r.fail(preference[i], at, "a source's name: wheel_inertial, lio or vio");
    const std::string name = preference[i].Scalar();
    if (!nav::odometry_source_named(name, c.preference[i])) {
      r.fail(preference[i], at, "'" + name + "': wheel_inertial, lio or vio");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (c.preference[j] == c.preference[i]) r.fail(preference[i], at, "'" + name + "' is named twice");
    }
  }
  c.timeout_s = r.required_in_range<double>(n, "timeout_s", s, 0.01, 60.0);
  c.max_position_sigma_m = r.required_in_range<double>(n, "max_position_sigma_m", s, 0.001, 100.0);
  const double factor = r.required_in_range<double>(n, "limit_factor", s, 1.0, 10.0);
  c.max_speed_mps = factor * robot.max_speed_mps + r.required_in_range<double>(n, "speed_noise_mps", s, 0.0, 10.0);
  c.max_yaw_rate_radps =
      factor * robot.max_yaw_rate_radps + r.required_in_range<double>(n, "yaw_rate_noise_degps", s, 0.0, 360.0) * kDeg;
  c.max_acceleration_mps2 =
      factor * robot.max_accel_mps2 + r.required_in_range<double>(n, "acceleration_noise_mps2", s, 0.0, 100.0);
  c.consistency_window_s = r.required_in_range<double>(n, "consistency_window_s", s, 0.1, 2.5);
  c.consistency_m = r.required_in_range<double>(n, "consistency_m", s, 0.0, 10.0);
  c.consistency_ratio = r.required_in_range<double>(n, "consistency_ratio", s, 0.0, 1.0);
  c.consistency_yaw_rad = r.required_in_range<double>(n, "consistency_yaw_deg", s, 0.0, 180.0) * kDeg;
  c.slip_ratio = r.required_in_range<double>(n, "slip_ratio", s, 0.0, 10.0);
  c.recover_s = r.required_in_range<double>(n, "recover_s", s, 0.0, 600.0);
  c.glide_mps = r.required_in_range<double>(n, "glide_mps", s, 0.0, 10.0);
  c.glide_radps = r.required_in_range<double>(n, "glide_degps", s, 0.0, 90.0) * kDeg;
  return c;
}

}  // namespace talus::platform
