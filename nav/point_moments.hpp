#pragma once
// Sums of point moments and the least-squares plane they determine: the algebra behind
// settling a footprint on the ground points beneath it.
#include <cmath>

namespace talus::nav {

struct PointMoments {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, yy = 0, xz = 0, yz = 0, zz = 0;

  void add(double px, double py, double pz) noexcept {
    n += 1, x += px, y += py, z += pz;
    xx += px * px, xy += px * py, yy += py * py, xz += px * pz, yz += py * pz, zz += pz * pz;
  }
  // Inline: a summed-area query is four of these.
  PointMoments& operator+=(const PointMoments& o) noexcept {
    n += o.n, x += o.x, y += o.y, z += o.z, xx += o.xx, xy += o.xy, yy += o.yy, xz += o.xz, yz += o.yz, zz += o.zz;
    return *this;
  }
  PointMoments& operator-=(const PointMoments& o) noexcept {
    n -= o.n, x -= o.x, y -= o.y, z -= o.z, xx -= o.xx, xy -= o.xy, yy -= o.yy, xz -= o.xz, yz -= o.yz, zz -= o.zz;
    return *this;
  }
};

// z = slope_x * x + slope_y * y + offset_m, least squares.
struct PlaneFit {
  bool valid = false;  // three points or more, not all on one line
  double slope_x = 0, slope_y = 0, offset_m = 0;
  double rms_m = 0;    // the points' residual about the plane
  double tilt_rad() const noexcept { return std::atan(std::sqrt(slope_x * slope_x + slope_y * slope_y)); }
  double z_at(double x, double y) const noexcept { return slope_x * x + slope_y * y + offset_m; }
};

// The fit of the points whose moments are `m`; (cx, cy), any point near them, keeps the
// normal equations well conditioned.
PlaneFit fit_plane(const PointMoments& m, double cx, double cy) noexcept;

}  // namespace talus::nav
