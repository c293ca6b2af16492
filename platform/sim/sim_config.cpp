#include "platform/sim/sim_config.hpp"

#include <numbers>

#include "platform/config/config_reader.hpp"
#include "platform/config/escalation_config.hpp"

namespace talus::platform::sim {

SimConfig parse_sim_config(const std::string& text, const std::string& file) {
  const ConfigReader r(text, file);
  const YAML::Node& root = r.root();
  r.allow_only(root, "", {"seed", "physics_hz", "threads", "run_ahead", "lidar", "wheel_odometry", "imu", "lio", "vio", "recorder",
                           "health"});
  constexpr double kDeg = std::numbers::pi / 180.0;
  SimConfig c;
  c.text = text;
  c.file = file;
  c.seed = r.required<std::uint64_t>(root, "seed", "");
  c.physics_hz = r.required_in_range<double>(root, "physics_hz", "", 50, 2000);
  c.threads = r.required_in_range<std::size_t>(root, "threads", "", 1, 64);
  c.run_ahead = r.required<bool>(root, "run_ahead", "");

  const YAML::Node lidar = r.map(root, "lidar", "");
  r.allow_only(lidar, "lidar", {"rotation_hz", "max_range_m", "range_noise_m", "dropout", "dust_max_range_m"});
  c.lidar.rotation_hz = r.required_in_range<double>(lidar, "rotation_hz", "lidar", 5, 20);
  c.lidar.max_range_m = r.required_in_range<double>(lidar, "max_range_m", "lidar", 1, 300);
  c.lidar.range_noise_m = r.required_in_range<double>(lidar, "range_noise_m", "lidar", 0, 1);
  c.lidar.dropout = r.required_in_range<double>(lidar, "dropout", "lidar", 0, 1);
  c.lidar.dust_max_range_m = r.required_in_range<double>(lidar, "dust_max_range_m", "lidar", 0.6, 100);

  const YAML::Node wheel = r.map(root, "wheel_odometry", "");
  r.allow_only(wheel, "wheel_odometry", {"rate_hz", "scale_error", "yaw_rate_bias_degps"});
  c.odometry.wheel_rate_hz = r.required_in_range<double>(wheel, "rate_hz", "wheel_odometry", 1, 1000);
  c.odometry.wheel_scale_error = r.required_in_range<double>(wheel, "scale_error", "wheel_odometry", -0.5, 0.5);
  c.odometry.wheel_yaw_rate_bias_radps = r.required_in_range<double>(wheel, "yaw_rate_bias_degps", "wheel_odometry", -10, 10) * kDeg;

  const YAML::Node imu = r.map(root, "imu", "");
  r.allow_only(imu, "imu", {"rate_hz", "gyro_noise_degps", "attitude_noise_deg"});
  c.odometry.imu_rate_hz = r.required_in_range<double>(imu, "rate_hz", "imu", 1, 2000);
  c.odometry.gyro_noise_radps = r.required_in_range<double>(imu, "gyro_noise_degps", "imu", 0, 10) * kDeg;
  c.odometry.attitude_noise_rad = r.required_in_range<double>(imu, "attitude_noise_deg", "imu", 0, 10) * kDeg;

  const YAML::Node lio = r.map(root, "lio", "");
  r.allow_only(lio, "lio", {"rate_hz", "noise_m", "noise_time_s", "dust_noise_m", "dust_dropout", "dropout",
                            "jump_every_s", "jump_m"});
  c.odometry.lio_rate_hz = r.required_in_range<double>(lio, "rate_hz", "lio", 1, 200);
  c.odometry.lio_noise_m = r.required_in_range<double>(lio, "noise_m", "lio", 0, 10);
  c.odometry.lio_noise_time_s = r.required_in_range<double>(lio, "noise_time_s", "lio", 0, 1e6);
  c.odometry.lio_dust_noise_m = r.required_in_range<double>(lio, "dust_noise_m", "lio", 0, 10);
  c.odometry.lio_dust_dropout = r.required_in_range<double>(lio, "dust_dropout", "lio", 0, 1);
  c.odometry.lio_dropout = r.required_in_range<double>(lio, "dropout", "lio", 0, 1);
  c.odometry.lio_jump_every_s = r.required_in_range<double>(lio, "jump_every_s", "lio", 0, 1e6);
  c.odometry.lio_jump_m = r.required_in_range<double>(lio, "jump_m", "lio", 0, 100);

  const YAML::Node vio = r.map(root, "vio", "");
  r.allow_only(vio, "vio", {"rate_hz", "scale_error", "yaw_rate_bias_degps", "drift_time_s", "dust_dropout"});
  c.odometry.vio_rate_hz = r.required_in_range<double>(vio, "rate_hz", "vio", 1, 200);
  c.odometry.vio_scale_error = r.required_in_range<double>(vio, "scale_error", "vio", 0, 0.5);
  c.odometry.vio_yaw_rate_bias_radps = r.required_in_range<double>(vio, "yaw_rate_bias_degps", "vio", 0, 10) * kDeg;
  c.odometry.vio_drift_time_s = r.required_in_range<double>(vio, "drift_time_s", "vio", 0.1, 1e6);
  c.odometry.vio_dust_dropout = r.required_in_range<double>(vio, "dust_dropout", "vio", 0, 1);

  c.health = parse_escalation_config(r);
  return c;
}

}  // namespace talus::platform::sim
