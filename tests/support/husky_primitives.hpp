#pragma once
// The Husky's motion-primitive limits as config/robots/husky.yaml and navigation.yaml
// give them (1.0 m/s, 1.0 m/s², 90°/s, backing up at 0.3 m/s), for the planners' tests.
#include <numbers>

#include "nav/motion_primitives.hpp"

namespace talus::testing {

inline nav::MotionPrimitiveConfig husky_primitives() {
  nav::MotionPrimitiveConfig c;
  c.max_speed_mps = 1.0;
  c.max_accel_mps2 = 1.0;
  c.max_yaw_rate_radps = std::numbers::pi / 2;
  c.max_yaw_accel_radps2 = 4 * c.max_yaw_rate_radps;  // RobotConfig::max_yaw_accel_radps2()
  c.reverse_speed_mps = 0.3;
  return c;
}

}  // namespace talus::testing
