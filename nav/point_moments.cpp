#include "nav/point_moments.hpp"

#include <algorithm>

namespace talus::nav {

PlaneFit fit_plane(const PointMoments& m, double cx, double cy) noexcept {
  PlaneFit fit;
  if (m.n < 3) return fit;
  // Moments about (cx, cy), then the normal equations by Cramer's rule.
  const double sx = m.x - m.n * cx, sy = m.y - m.n * cy;
  const double sxx = m.xx - 2 * cx * m.x + m.n * cx * cx;
  const double syy = m.yy - 2 * cy * m.y + m.n * cy * cy;
  const double sxy = m.xy - cx * m.y - cy * m.x + m.n * cx * cy;
  const double sxz = m.xz - cx * m.z, syz = m.yz - cy * m.z;
  const double det = sxx * (syy * m.n - sy * sy) - sxy * (sxy * m.n - sy * sx) + sx * (sxy * sy - syy * sx);
  // Points on one line leave the plane undetermined: a scale-free test against the spread.
  if (!(std::abs(det) > 1e-9 * std::max(1e-12, sxx * syy * m.n))) return fit;
  const double a = (sxz * (syy * m.n - sy * sy) - sxy * (syz * m.n - sy * m.z) + sx * (syz * sy - syy * m.z)) / det;
  const double b = (sxx * (syz * m.n - m.z * sy) - sxz * (sxy * m.n - sy * sx) + sx * (sxy * m.z - syz * sx)) / det;
  const double c = (sxx * (syy * m.z - sy * syz) - sxy * (sxy * m.z - syz * sx) + sxz * (sxy * sy - syy * sx)) / det;
  const double sse = m.zz - a * sxz - b * syz - c * m.z;
  fit.valid = true;
  fit.slope_x = a;
  fit.slope_y = b;
  fit.offset_m = c - a * cx - b * cy;
  fit.rms_m = std::sqrt(std::max(0.0, sse) / m.n);
  return fit;
}

}  // namespace talus::nav
