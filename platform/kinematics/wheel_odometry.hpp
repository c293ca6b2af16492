#pragma once
// Dead reckoning from the drives' encoders (TPDO 2's position, unwrapped by the master):
// each period's wheel-angle increments through the forward kinematics, integrated at the
// midpoint heading. Several drives on one side are averaged. What wheel odometry cannot
// know — slip, skid beyond the effective track width — is the odometry multiplexer's to
// judge against the other sources.
#include <span>

#include "platform/config/can_config.hpp"
#include "platform/kinematics/drive_kinematics.hpp"

namespace talus::platform {

struct PlanarPose {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

class WheelOdometry {
 public:
  explicit WheelOdometry(const DriveKinematics& kinematics) noexcept : kinematics_(kinematics) {}
  // The drives' wheel angles now (rad, unwrapped) in `roles` order, and the steering
  // angle (Ackermann). The first call only anchors.
  void update(std::span<const DriveRole> roles, std::span<const double> wheel_rad, double steering_rad = 0) noexcept;
  const PlanarPose& pose() const noexcept { return pose_; }
  double distance_m() const noexcept { return distance_m_; }

 private:
  const DriveKinematics& kinematics_;
  bool anchored_ = false;
  DriveSetpoints last_;  // the mean wheel angle per role (rad)
  PlanarPose pose_;
  double distance_m_ = 0;
};

}  // namespace talus::platform
