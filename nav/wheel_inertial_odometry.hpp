#pragma once
// Talus's own odometry source: the body speed the drives measure (or a legged robot's
// controller reports) integrated along the gyro's heading. Wheels skid in turns, the gyro
// does not, so the heading is the gyro's; what the wheels cannot know — slip — is the
// multiplexer's to judge against the other sources (nav/odometry_mux.hpp). Its frame
// starts where the first call finds it.
#include <cstdint>

#include "nav/odometry_mux.hpp"
#include "nav/planar_motion.hpp"

namespace talus::nav {

class WheelInertialOdometry {
 public:
  // The measured body twist (speed and lateral speed from the drives, yaw rate from the
  // gyro) and the IMU's attitude at `stamp_ns`; the twist is held since the last call.
  // Calls no newer than the last leave the pose as it is.
  const OdometrySample& step(std::int64_t stamp_ns, const Twist2D& measured, double roll_rad,
                             double pitch_rad) noexcept {
    if (started_ && stamp_ns > pose_.stamp_ns) {
      const Pose2D p =
          advance({pose_.x_m, pose_.y_m, pose_.yaw_rad}, twist_, static_cast<double>(stamp_ns - pose_.stamp_ns) * 1e-9);
      pose_.x_m = p.x_m;
      pose_.y_m = p.y_m;
      pose_.yaw_rad = wrap_angle(p.yaw_rad);
    }
    if (!started_ || stamp_ns > pose_.stamp_ns) pose_.stamp_ns = stamp_ns;
    started_ = true;
    twist_ = measured;
    pose_.roll_rad = roll_rad;
    pose_.pitch_rad = pitch_rad;
    return pose_;
  }
  const OdometrySample& pose() const noexcept { return pose_; }

 private:
  bool started_ = false;
  Twist2D twist_;
  OdometrySample pose_;
};

}  // namespace talus::nav
