#pragma once
// A wall a fault stood up in the simulated world (platform/sim/faulted_world.hpp): a box
// upright on the ground, `thickness_m` along its yaw and `width_m` across it, between two
// heights. Geometry only: whether a point lies under it, where a ray enters it.
#include <cmath>
#include <limits>

#include "platform/sim/ray_slab.hpp"

namespace talus::platform::sim {

class StandingWall {
 public:
  StandingWall() = default;  // not standing
  StandingWall(double x_m, double y_m, double yaw_rad, double thickness_m, double width_m, double bottom_z,
               double top_z) noexcept
      : x_m_(x_m),
        y_m_(y_m),
        cos_(std::cos(yaw_rad)),
        sin_(std::sin(yaw_rad)),
        half_{0.5 * thickness_m, 0.5 * width_m},
        bottom_z_(bottom_z),
        top_z_(top_z),
        standing_(true) {}

  bool standing() const noexcept { return standing_; }
  double top_z() const noexcept { return top_z_; }
  // Whether (x, y) lies within its footprint.
  bool covers(double x, double y) const noexcept {
    const double dx = x - x_m_, dy = y - y_m_;
    return std::abs(cos_ * dx + sin_ * dy) <= half_[0] && std::abs(-sin_ * dx + cos_ * dy) <= half_[1];
  }
  // The ray parameter where a ray from outside enters it (slabs along its two axes and in
  // height); 0 where the ray misses it or starts inside.
  double entry(const double o[3], const double d[3]) const noexcept {
    const double ox = o[0] - x_m_, oy = o[1] - y_m_;
    // In the wall's frame, from its lowest corner.
    const double origin[3] = {cos_ * ox + sin_ * oy + half_[0], -sin_ * ox + cos_ * oy + half_[1], o[2] - bottom_z_};
    const double direction[3] = {cos_ * d[0] + sin_ * d[1], -sin_ * d[0] + cos_ * d[1], d[2]};
    const double size[3] = {2 * half_[0], 2 * half_[1], top_z_ - bottom_z_};
    double near = 0, far = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double inverse = direction[a] != 0 ? 1 / direction[a] : 0;
      if (!clip_slab(origin[a], direction[a], inverse, size[a], near, far)) return 0;
    }
    return near;
  }

 private:
  double x_m_ = 0, y_m_ = 0, cos_ = 1, sin_ = 0;
  double half_[2] = {0, 0};
  double bottom_z_ = 0, top_z_ = 0;
  bool standing_ = false;
};

}  // namespace talus::platform::sim
