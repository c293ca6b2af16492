#pragma once
// The slab test of ray casting: where a ray lies between two planes across one axis.
#include <algorithm>

namespace talus::platform::sim {

// Narrows [t0, t1] to where o + t d lies in [0, size] along one axis; false when empty.
// `inverse` is 1 / d (any value when d is 0): a ray pays its divisions once, up front.
inline bool clip_slab(double o, double d, double inverse, double size, double& t0, double& t1) noexcept {
  if (d == 0.0) return o >= 0.0 && o <= size;
  double a = -o * inverse, b = (size - o) * inverse;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

}  // namespace talus::platform::sim
