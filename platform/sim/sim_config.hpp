#pragma once
// Knobs of the simulated platform, read from config/sim.yaml.
#include <cstdint>
#include <string>

#include "platform/sim/lidar_sim.hpp"
#include "rt/watchdog.hpp"

namespace talus::platform::sim {

struct OdometryNoise {
  double wheel_rate_hz = 50, wheel_scale_error = 0.02, wheel_yaw_rate_bias_radps = 0.005;
  double imu_rate_hz = 100, gyro_noise_radps = 0.001, attitude_noise_rad = 0.003;
  double lio_rate_hz = 10, lio_noise_m = 0.02, lio_dust_noise_m = 0.5, lio_dust_dropout = 0.5;
  double lio_dropout = 0.0, lio_jump_every_s = 0.0, lio_jump_m = 0.0;
  double lio_noise_time_s = 2.0;  // correlation time of the LIO's error (0: white)
  // The VIO's error is in its motion, not its pose: a scale error and a yaw-rate bias, each
  // wandering (Gauss-Markov) with drift_time_s, so its pose drifts smoothly away.
  double vio_rate_hz = 20, vio_scale_error = 0.01, vio_yaw_rate_bias_radps = 0.002, vio_drift_time_s = 30;
  double vio_dust_dropout = 0.8;
};

struct SimConfig {
  std::uint64_t seed = 1;
  double physics_hz = 200;
  std::size_t threads = 1;  // the lidar's ray casts run on this many (results do not depend on it)
  bool run_ahead = false;   // virtual time: advance a tick ahead on a thread of its own (nor on this)
  LidarSimConfig lidar;
  OdometryNoise odometry;
  rt::EscalationConfig health;
  std::string text;
  std::string file;
};

// Throws ConfigException naming file, line and key.
SimConfig parse_sim_config(const std::string& text, const std::string& file);

}  // namespace talus::platform::sim
