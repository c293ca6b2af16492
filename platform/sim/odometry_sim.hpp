#pragma once
// The odometry sources a robot carries, simulated from the true motion: wheel odometry
// (integrates what the wheels turned, so it drifts and is blind to slip in mud) — what a
// legged robot's controller reports; a robot with CAN drives has none, Talus reads its
// drives — an IMU, an external lidar-inertial estimator whose error wanders smoothly (a
// Gauss-Markov process), grows and drops poses in dust, and jumps at relocalisations, and
// an external visual-inertial estimator in a frame of its own (it starts at its origin)
// that drifts smoothly and loses most poses in dust.
// Each emits drivers::OdometryDatagram bytes at its own rate.
#include <array>
#include <cstdint>

#include "drivers/odometry_datagram.hpp"
#include "nav/planar_motion.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/sim_config.hpp"
#include "platform/sim/world/seeded_random.hpp"

namespace talus::platform::sim {

using DatagramBytes = std::array<std::byte, drivers::kOdometryDatagramBytes>;

// How an injected fault leaves an external estimator: off by this much in the world, or
// silent (platform/sim/fault_script.hpp).
struct EstimatorFault {
  double x_m = 0, y_m = 0;
  bool silent = false;
};

class OdometrySim {
 public:
  // `wheels`: whether the robot reports wheel odometry itself (a legged robot's controller does).
  OdometrySim(const OdometryNoise& noise, std::uint64_t seed, bool wheels);

  // The LIO's and the VIO's faults from now on.
  void set_faults(const EstimatorFault& lio, const EstimatorFault& vio) noexcept {
    lio_fault_ = lio;
    vio_fault_ = vio;
  }

  // Called after every physics step; `emit` receives each datagram that fell due.
  template <class Emit>
  void update(std::int64_t time_ns, double dt_s, const RobotSim& robot, const World& world, Emit&& emit) {
    integrate_wheels(dt_s, robot);
    integrate_vio(dt_s, robot);
    if (wheels_ && time_ns >= next_wheel_ns_) {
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
    if (time_ns >= next_vio_ns_) {
      next_vio_ns_ += period_ns(noise_.vio_rate_hz);
      DatagramBytes bytes;
      if (vio(time_ns, robot, world, bytes)) emit(bytes);
    }
  }

 private:
  static std::int64_t period_ns(double rate_hz) { return static_cast<std::int64_t>(1e9 / rate_hz); }
  void integrate_wheels(double dt_s, const RobotSim& robot);
  DatagramBytes wheel(std::int64_t time_ns);
  DatagramBytes imu(std::int64_t time_ns, const RobotSim& robot);
  bool lio(std::int64_t time_ns, const RobotSim& robot, const World& world, DatagramBytes& out);
  void integrate_vio(double dt_s, const RobotSim& robot);
  bool vio(std::int64_t time_ns, const RobotSim& robot, const World& world, DatagramBytes& out);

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
  EstimatorFault lio_fault_, vio_fault_;
  // The VIO: its own random stream (so adding it changed no other source's noise), the
  // true pose it last integrated from, its pose in the world and its frame's origin there,
  // and its error's two terms in units of their standard deviations.
  bool wheels_;
  SeededRandom vio_random_;
  std::int64_t next_vio_ns_ = 0;
  std::uint32_t vio_seq_ = 0;
  bool vio_started_ = false;
  nav::Pose2D vio_last_true_, vio_pose_, vio_origin_;
  double vio_origin_z_m_ = 0;
  double vio_scale_ = 0, vio_bias_ = 0;
};

}  // namespace talus::platform::sim
