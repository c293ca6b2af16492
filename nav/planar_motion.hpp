#pragma once
// Poses and body twists in the plane, and where a twist held for a while takes a pose:
// the arcs every planner and controller of nav/ reasons in (REP-103: x forward, y left).
#include <cmath>
#include <numbers>

namespace talus::nav {

// An angle in [-pi, pi].
inline double wrap_angle(double angle_rad) noexcept { return std::remainder(angle_rad, 2 * std::numbers::pi); }

struct Pose2D {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

struct Twist2D {
  double speed_mps = 0;    // forward
  double lateral_mps = 0;  // to the left; only a legged robot moves so
  double yaw_rate_radps = 0;
  bool operator==(const Twist2D&) const = default;
};

// The pose after holding `twist` for `t_s` from `start`: exact, along the arc (a straight
// line when the yaw rate is zero, a turn on the spot when the speeds are).
inline Pose2D advance(const Pose2D& start, const Twist2D& twist, double t_s) noexcept {
  const double turn = twist.yaw_rate_radps * t_s;
  double forward = twist.speed_mps * t_s, left = twist.lateral_mps * t_s;  // in the start's frame
  if (std::abs(turn) > 1e-9) {
    const double s = std::sin(turn) / twist.yaw_rate_radps, c = (1 - std::cos(turn)) / twist.yaw_rate_radps;
    forward = twist.speed_mps * s - twist.lateral_mps * c;
    left = twist.speed_mps * c + twist.lateral_mps * s;
  }
  const double cy = std::cos(start.yaw_rad), sy = std::sin(start.yaw_rad);
  return {start.x_m + cy * forward - sy * left, start.y_m + sy * forward + cy * left, start.yaw_rad + turn};
}

// `local`, given in the frame of `frame`, in the frame `frame` is given in.
inline Pose2D compose(const Pose2D& frame, const Pose2D& local) noexcept {
  const double c = std::cos(frame.yaw_rad), s = std::sin(frame.yaw_rad);
  return {frame.x_m + c * local.x_m - s * local.y_m, frame.y_m + s * local.x_m + c * local.y_m,
          frame.yaw_rad + local.yaw_rad};
}

// `pose` in the frame of `frame` (both given in one frame): compose's inverse, so that
// compose(frame, relative(frame, pose)) is `pose`.
inline Pose2D relative(const Pose2D& frame, const Pose2D& pose) noexcept {
  const double c = std::cos(frame.yaw_rad), s = std::sin(frame.yaw_rad);
  const double dx = pose.x_m - frame.x_m, dy = pose.y_m - frame.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, pose.yaw_rad - frame.yaw_rad};
}

}  // namespace talus::nav
