#pragma once
// A robot's body twist to and from what its drives turn, by its kind:
//   skid-steer and tracked — differential: left and right wheel (sprocket) speeds over an
//     effective track width, wider than the geometric one because the wheels or tracks
//     skid sideways in a turn (Husky: Clearpath's 1.875 × the wheel separation);
//   Ackermann — a traction speed and a steering angle on the bicycle model, never tighter
//     than the minimum turning radius (so no turn without speed);
//   legged — none: the body twist itself goes to the legged controller
//     (body_velocity_datagram.hpp).
// The platform's limits are applied first (limit()), the same ones the simulator obeys.
// Wheel speeds beyond the drives' top speed are scaled down together, keeping the curve.
#include <span>

#include "platform/config/can_config.hpp"
#include "platform/kinematics/body_twist.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

struct DriveSetpoints {
  double left_radps = 0, right_radps = 0;  // differential
  double traction_radps = 0;               // Ackermann
  double steering_rad = 0;                 // Ackermann, positive to the left
};

// Per role, the mean of `values` (wheel speeds or angles, one per drive in `roles` order):
// what drive_speeds() spread over the drives, gathered back. The steering is left at 0.
DriveSetpoints gather_by_role(std::span<const DriveRole> roles, std::span<const double> values) noexcept;

class DriveKinematics {
 public:
  explicit DriveKinematics(const RobotConfig& robot);

  // The twist the platform can be asked for: speed, yaw rate and (legged only) lateral
  // speed within the robot's limits; for Ackermann the yaw rate within speed / radius.
  BodyTwist limit(const BodyTwist& twist) const noexcept;
  // What the drives must turn for `twist` (limited first).
  DriveSetpoints inverse(const BodyTwist& twist) const noexcept;
  // The twist the drives' measured speeds (and the steering) make.
  BodyTwist forward(const DriveSetpoints& measured) const noexcept;
  // Each drive's wheel speed in the order of `roles` (CanConfig::roles).
  void drive_speeds(const DriveSetpoints& setpoints, std::span<const DriveRole> roles, std::span<double> wheel_radps) const noexcept;

  double effective_track_width_m() const noexcept { return track_m_; }
  double max_wheel_radps() const noexcept { return max_wheel_radps_; }
  double max_steering_rad() const noexcept { return max_steering_rad_; }

 private:
  PlatformKind kind_;
  double max_speed_mps_, max_yaw_rate_radps_, min_turn_radius_m_;
  double wheel_radius_m_, track_m_, wheelbase_m_;
  double max_wheel_radps_, max_steering_rad_;
};

}  // namespace talus::platform
