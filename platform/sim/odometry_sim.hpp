#pragma once
// The odometry sources a robot carries, simulated from the true motion: wheel odometry
// (integrates what the wheels turned, so it drifts and is blind to slip in mud), an IMU,
// and an external lidar-inertial estimator whose error wanders smoothly (a Gauss-Markov
// process), grows and drops poses in dust, and jumps at relocalisations.
// Each emits drivers::OdometryDatagram bytes at its own rate.
#include <array>
#include <cstdint>

#include "drivers/odometry_datagram.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/sim_config.hpp"
#include "platform/sim/world/seeded_random.hpp"

namespace talus::platform::sim {

using DatagramBytes = std::array<std::byte, drivers::kOdometryDatagramBytes>;

class OdometrySim {
 public:
  OdometrySim(const OdometryNoise& noise, std::uint64_t seed);

  // Called after every physics step; `emit` receives each datagram that fell due.
  template <class Emit>
  void update(std::int64_t time_ns, double dt_s, const RobotSim& robot, const World& world, Emit&& emit) {
    integrate_wheels(dt_s, robot);
    if (time_ns >= next_wheel_ns_) {
      emit(wheel(time_ns));
      next_wheel_ns_ += period_ns(noise_.wheel_rate_hz);
    }
    if (time_ns >= next_imu_ns_) {
      emit(imu(time_ns, robot));
      next_imu_ns_ += period_ns(noise_.imu_rate_hz);
    }
    if (time_ns >= next_lio_ns_) {
      next_lio_ns_ += period_ns(noise_.lio_rate_hz);
      DatagramBytes bytes;
      if (lio(time_ns, robot, world, bytes)) emit(bytes);
    }
  }

 private:
  static std::int64_t period_ns(double rate_hz) { return static_cast<std::int64_t>(1e9 / rate_hz); }
  void integrate_wheels(double dt_s, const RobotSim& robot);
  DatagramBytes wheel(std::int64_t time_ns);
  DatagramBytes imu(std::int64_t time_ns, const RobotSim& robot);
  bool lio(std::int64_t time_ns, const RobotSim& robot, const World& world, DatagramBytes& out);

  OdometryNoise noise_;
  SeededRandom random_;
  std::int64_t next_wheel_ns_ = 0, next_imu_ns_ = 0, next_lio_ns_ = 0;
  bool started_ = false;
  double wheel_x_m_ = 0, wheel_y_m_ = 0, wheel_yaw_rad_ = 0, wheel_distance_m_ = 0;
  double wheel_speed_mps_ = 0, wheel_yaw_rate_radps_ = 0;
  std::uint32_t wheel_seq_ = 0, imu_seq_ = 0, lio_seq_ = 0;
  // The LIO's accumulated relocalisation jumps (its frame drifts away from the world's).
  double lio_offset_x_m_ = 0, lio_offset_y_m_ = 0;
  // Its error in x, y, z and yaw, in units of the configured standard deviation.
  std::array<double, 4> lio_error_{};
  std::int64_t next_jump_ns_ = 0;
};

}  // namespace talus::platform::sim
