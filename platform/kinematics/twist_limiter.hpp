#pragma once
// Acceleration and jerk limits on the commanded body twist, per axis, so the drives are
// never asked for a step: the acceleration moves toward what would reach the target in
// one period, by at most jerk × dt per period, never beyond the acceleration limit, and
// eases off early enough (a²/2j + a dt/2 ≤ |error|) to arrive without overshoot. A safety
// stop does not pass through here: the CiA 402 master zeroes the drives directly.
#include "platform/kinematics/body_twist.hpp"

namespace talus::platform {

struct TwistLimits {
  double accel_mps2 = 1.0, jerk_mps3 = 4.0;                // speed and lateral speed
  double yaw_accel_radps2 = 4.0, yaw_jerk_radps3 = 16.0;   // yaw rate
};

class TwistLimiter {
 public:
  explicit TwistLimiter(TwistLimits limits) noexcept : limits_(limits) {}
  // The twist to command this period toward `target`.
  BodyTwist step(const BodyTwist& target, double dt_s) noexcept;
  // Starts again from `twist` at rest (after a safety stop: from what the drives do).
  void reset(const BodyTwist& twist = {}) noexcept;

 private:
  struct Axis {
    double value = 0, rate = 0;
    void step(double target, double dt_s, double accel_max, double jerk_max) noexcept;
  };
  TwistLimits limits_;
  Axis speed_, lateral_, yaw_;
};

}  // namespace talus::platform
