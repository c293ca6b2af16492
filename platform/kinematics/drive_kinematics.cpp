#include "platform/kinematics/drive_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace talus::platform {
namespace {

constexpr double kLeggedLateralShare = 0.5;  // sideways at most half the top speed

}  // namespace

DriveKinematics::DriveKinematics(const RobotConfig& robot)
    : kind_(robot.kind),
      max_speed_mps_(robot.max_speed_mps),
      max_yaw_rate_radps_(robot.max_yaw_rate_radps),
      min_turn_radius_m_(robot.min_turn_radius_m),
      wheel_radius_m_(robot.wheel_radius_m),
      track_m_(robot.track_width_m * robot.track_width_factor),
      wheelbase_m_(robot.wheelbase_m) {
  // Top wheel speed: the top body speed plus the turn the yaw-rate limit allows at it.
  max_wheel_radps_ = wheel_radius_m_ > 0 ? (max_speed_mps_ + 0.5 * track_m_ * max_yaw_rate_radps_) / wheel_radius_m_ : 0;
  max_steering_rad_ = min_turn_radius_m_ > 0 ? std::atan(wheelbase_m_ / min_turn_radius_m_) : 0;
}

BodyTwist DriveKinematics::limit(const BodyTwist& twist) const noexcept {
  BodyTwist out;
  out.speed_mps = std::clamp(twist.speed_mps, -max_speed_mps_, max_speed_mps_);
  const double lateral_max = kLeggedLateralShare * max_speed_mps_;
  out.lateral_mps = kind_ == PlatformKind::kLegged ? std::clamp(twist.lateral_mps, -lateral_max, lateral_max) : 0.0;
  double yaw_max = max_yaw_rate_radps_;
  if (kind_ == PlatformKind::kAckermann && min_turn_radius_m_ > 0) yaw_max = std::min(yaw_max, std::abs(out.speed_mps) / min_turn_radius_m_);
  out.yaw_rate_radps = std::clamp(twist.yaw_rate_radps, -yaw_max, yaw_max);
  return out;
}

DriveSetpoints DriveKinematics::inverse(const BodyTwist& wanted) const noexcept {
  const BodyTwist twist = limit(wanted);
  DriveSetpoints s;
  if (wheel_radius_m_ <= 0) return s;  // legged: no wheels
  switch (kind_) {
    case PlatformKind::kSkidSteer:
    case PlatformKind::kTracked: {
      const double half_turn = 0.5 * track_m_ * twist.yaw_rate_radps;
      s.left_radps = (twist.speed_mps - half_turn) / wheel_radius_m_;
      s.right_radps = (twist.speed_mps + half_turn) / wheel_radius_m_;
      const double fastest = std::max(std::abs(s.left_radps), std::abs(s.right_radps));
      if (fastest > max_wheel_radps_) {
        s.left_radps *= max_wheel_radps_ / fastest;
        s.right_radps *= max_wheel_radps_ / fastest;
      }
      return s;
    }
    case PlatformKind::kAckermann:
      s.traction_radps = twist.speed_mps / wheel_radius_m_;
      // Bicycle model: tan(steering) = wheelbase × curvature. Without speed there is no
      // curvature to ask for: the wheels stay straight.
      if (twist.speed_mps != 0) {
        s.steering_rad = std::clamp(std::atan(wheelbase_m_ * twist.yaw_rate_radps / twist.speed_mps), -max_steering_rad_, max_steering_rad_);
      }
      return s;
    case PlatformKind::kLegged: return s;
  }
  return s;
}

BodyTwist DriveKinematics::forward(const DriveSetpoints& measured) const noexcept {
  BodyTwist twist;
  switch (kind_) {
    case PlatformKind::kSkidSteer:
    case PlatformKind::kTracked:
      twist.speed_mps = 0.5 * wheel_radius_m_ * (measured.left_radps + measured.right_radps);
      twist.yaw_rate_radps = track_m_ > 0 ? wheel_radius_m_ * (measured.right_radps - measured.left_radps) / track_m_ : 0;
      return twist;
    case PlatformKind::kAckermann:
      twist.speed_mps = wheel_radius_m_ * measured.traction_radps;
      twist.yaw_rate_radps = wheelbase_m_ > 0 ? twist.speed_mps * std::tan(measured.steering_rad) / wheelbase_m_ : 0;
      return twist;
    case PlatformKind::kLegged: return twist;
  }
  return twist;
}

DriveSetpoints gather_by_role(std::span<const DriveRole> roles, std::span<const double> values) noexcept {
  DriveSetpoints sum;
  int left = 0, right = 0, traction = 0;
  for (std::size_t i = 0; i < roles.size() && i < values.size(); ++i) {
    switch (roles[i]) {
      case DriveRole::kLeft: sum.left_radps += values[i], ++left; break;
      case DriveRole::kRight: sum.right_radps += values[i], ++right; break;
      case DriveRole::kTraction: sum.traction_radps += values[i], ++traction; break;
    }
  }
  if (left) sum.left_radps /= left;
  if (right) sum.right_radps /= right;
  if (traction) sum.traction_radps /= traction;
  return sum;
}

void DriveKinematics::drive_speeds(const DriveSetpoints& setpoints, std::span<const DriveRole> roles,
                                   std::span<double> wheel_radps) const noexcept {
  for (std::size_t i = 0; i < roles.size() && i < wheel_radps.size(); ++i) {
    switch (roles[i]) {
      case DriveRole::kLeft: wheel_radps[i] = setpoints.left_radps; break;
      case DriveRole::kRight: wheel_radps[i] = setpoints.right_radps; break;
      case DriveRole::kTraction: wheel_radps[i] = setpoints.traction_radps; break;
    }
  }
}

}  // namespace talus::platform
