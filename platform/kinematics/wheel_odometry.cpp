#include "platform/kinematics/wheel_odometry.hpp"

#include <cmath>
#include <numbers>

namespace talus::platform {

void WheelOdometry::update(std::span<const DriveRole> roles, std::span<const double> wheel_rad, double steering_rad) noexcept {
  DriveSetpoints angles = gather_by_role(roles, wheel_rad);  // rad in the rad/s fields
  angles.steering_rad = steering_rad;
  if (!anchored_) {
    anchored_ = true;
    last_ = angles;
    return;
  }
  // One "second" of the increments: forward() maps rates, and increments are rates × dt.
  const DriveSetpoints increment{angles.left_radps - last_.left_radps, angles.right_radps - last_.right_radps,
                                 angles.traction_radps - last_.traction_radps, steering_rad};
  last_ = angles;
  const BodyTwist moved = kinematics_.forward(increment);
  const double heading = pose_.yaw_rad + 0.5 * moved.yaw_rate_radps;
  pose_.x_m += moved.speed_mps * std::cos(heading);
  pose_.y_m += moved.speed_mps * std::sin(heading);
  pose_.yaw_rad = std::remainder(pose_.yaw_rad + moved.yaw_rate_radps, 2 * std::numbers::pi);
  distance_m_ += std::abs(moved.speed_mps);
}

}  // namespace talus::platform
