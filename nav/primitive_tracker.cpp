#include "nav/primitive_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace talus::nav {

namespace {
constexpr double kSearchStepS = 0.05;
// A radian of heading weighs as much as this many metres when finding the nearest pose.
constexpr double kHeadingWeightM = 0.3;
}  // namespace

Twist2D PrimitiveTracker::command(const LocalPlan& plan, const Pose2D& pose, std::int64_t now_ns) noexcept {
  const double age_s = static_cast<double>(now_ns - plan.stamp_ns) * 1e-9;
  if (plan.status == LocalPlanStatus::kMoving && age_s <= config_.max_age_s) {
    last_moving_ = plan;
    braking_ = false;
    return track(plan, pose, 1.0);
  }
  if (last_moving_.status != LocalPlanStatus::kMoving) return {};
  if (!braking_) {
    braking_ = true;
    braking_since_ns_ = now_ns;
  }
  // The robot is within the first motion: the plans come faster than it lasts.
  const MotionPrimitiveConfig& limits = library_.config();
  const Twist2D& u = library_.first(last_moving_.first).twist;
  const double braking_s = std::max({std::abs(u.speed_mps) / limits.max_accel_mps2, std::abs(u.lateral_mps) / limits.max_accel_mps2,
                                     std::abs(u.yaw_rate_radps) / limits.max_yaw_accel_radps2});
  const double left = 1 - static_cast<double>(now_ns - braking_since_ns_) * 1e-9 / braking_s;
  if (!(left > 0)) {
    last_moving_ = {};  // at rest
    return {};
  }
  return track(last_moving_, pose, left);
}

Twist2D PrimitiveTracker::track(const LocalPlan& plan, const Pose2D& pose, double scale) const noexcept {
  const std::size_t f = plan.first, k = plan.continuation;
  // The robot in the primitive's frame.
  Pose2D robot = relative(plan.origin, pose);
  robot.yaw_rad = wrap_angle(robot.yaw_rad);

  const double duration = library_.duration_s(f, k);
  double best_t = 0, best = std::numeric_limits<double>::infinity();
  for (double t = 0; t <= duration + 1e-9; t += kSearchStepS) {
    const Pose2D r = library_.pose_at(f, k, t);
    const double heading = kHeadingWeightM * wrap_angle(r.yaw_rad - robot.yaw_rad);
    const double d = (r.x_m - robot.x_m) * (r.x_m - robot.x_m) + (r.y_m - robot.y_m) * (r.y_m - robot.y_m) + heading * heading;
    if (d < best) {
      best = d;
      best_t = t;
    }
  }
  const Pose2D r = library_.pose_at(f, k, best_t);
  const Twist2D& planned = library_.twist_at(f, k, best_t);
  const Twist2D u{scale * planned.speed_mps, scale * planned.lateral_mps, scale * planned.yaw_rate_radps};
  // Errors in the robot's frame.
  const double cy = std::cos(robot.yaw_rad), sy = std::sin(robot.yaw_rad);
  const double ex = cy * (r.x_m - robot.x_m) + sy * (r.y_m - robot.y_m);
  const double ey = -sy * (r.x_m - robot.x_m) + cy * (r.y_m - robot.y_m);
  const double eyaw = wrap_angle(r.yaw_rad - robot.yaw_rad);
  Twist2D out;
  out.speed_mps = u.speed_mps * std::cos(eyaw) + config_.k_along * ex;
  out.yaw_rate_radps = u.yaw_rate_radps + u.speed_mps * (config_.k_cross * ey + config_.k_yaw * std::sin(eyaw)) +
                       config_.k_turn * std::sin(eyaw);
  if (config_.lateral) out.lateral_mps = u.lateral_mps + config_.k_cross_lateral * ey;
  return out;
}

}  // namespace talus::nav
