#include "platform/kinematics/twist_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace talus::platform {

void TwistLimiter::Axis::step(double target, double dt_s, double accel_max, double jerk_max) noexcept {
  if (dt_s <= 0) return;
  const double error = target - value;
  // The fastest rate from which jerk-limited steps of dt still stop within the error:
  // a²/2j + a·dt/2 <= |error|.
  const double half_step = 0.5 * jerk_max * dt_s;
  const double stoppable = std::sqrt(half_step * half_step + 2 * jerk_max * std::abs(error)) - half_step;
  const double wanted = std::copysign(std::min({std::abs(error) / dt_s, accel_max, stoppable}), error);
  rate = std::clamp(wanted, rate - jerk_max * dt_s, rate + jerk_max * dt_s);
  const double before = value;
  value += rate * dt_s;
  // Arriving: no crossing of the target because of the jerk-limited approach.
  if ((before - target) * (value - target) < 0) {
    value = target;
    rate = 0;
  }
}

BodyTwist TwistLimiter::step(const BodyTwist& target, double dt_s) noexcept {
  speed_.step(target.speed_mps, dt_s, limits_.accel_mps2, limits_.jerk_mps3);
  lateral_.step(target.lateral_mps, dt_s, limits_.accel_mps2, limits_.jerk_mps3);
  yaw_.step(target.yaw_rate_radps, dt_s, limits_.yaw_accel_radps2, limits_.yaw_jerk_radps3);
  return {speed_.value, lateral_.value, yaw_.value};
}

void TwistLimiter::reset(const BodyTwist& twist) noexcept {
  speed_ = {twist.speed_mps, 0};
  lateral_ = {twist.lateral_mps, 0};
  yaw_ = {twist.yaw_rate_radps, 0};
}

}  // namespace talus::platform
