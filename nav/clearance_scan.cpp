#include "nav/clearance_scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace talus::nav {

namespace {

bool obstacle(const Costmap& costmap, std::size_t cell) noexcept { return costmap.worst(cell).cost == kCostLethal; }

}  // namespace

ClearBearing clearest_bearing(const Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                              std::size_t bearings, double sector_rad, double from_m) noexcept {
  bearings = std::clamp<std::size_t>(bearings, 1, kMaxBearings);
  const double half_m = 0.5 * resolution_m * static_cast<double>(cells_per_side);
  const double step_rad = 2 * std::numbers::pi / static_cast<double>(bearings);
  std::array<double, kMaxBearings> ray{};
  for (std::size_t b = 0; b < bearings; ++b) {
    const double angle = static_cast<double>(b) * step_rad, c = std::cos(angle), s = std::sin(angle);
    double r = from_m;
    // Half a cell a step: no cell a ray crosses is skipped by more than a corner. Out to
    // the inscribed circle only, so that open ground is as clear one way as another.
    for (; r < half_m; r += 0.5 * resolution_m) {
      const double x = c * r + half_m, y = s * r + half_m;
      const auto cx = static_cast<std::size_t>(x / resolution_m), cy = static_cast<std::size_t>(y / resolution_m);
      if (obstacle(costmap, cy * cells_per_side + cx)) break;
    }
    ray[b] = r;
  }
  const auto span = static_cast<std::ptrdiff_t>(std::floor(sector_rad / step_rad));
  const auto n = static_cast<std::ptrdiff_t>(bearings);
  ClearBearing best{0, -1};
  double best_off_ahead = 0;
  for (std::ptrdiff_t b = 0; b < n; ++b) {
    double clear = ray[static_cast<std::size_t>(b)];
    for (std::ptrdiff_t k = -span; k <= span; ++k) clear = std::min(clear, ray[static_cast<std::size_t>(((b + k) % n + n) % n)]);
    const double angle = std::remainder(static_cast<double>(b) * step_rad, 2 * std::numbers::pi);
    if (clear > best.clear_m + 1e-9 || (clear > best.clear_m - 1e-9 && std::abs(angle) < best_off_ahead)) {
      best = {angle, clear};
      best_off_ahead = std::abs(angle);
    }
  }
  return best;
}

NearestObstacle nearest_obstacle(const Costmap& costmap, std::size_t cells_per_side, double resolution_m, bool left,
                                 double from_m) noexcept {
  // Square rings about the robot, outward, until a ring lies beyond the nearest found:
  // walls are near when a robot follows one, and the whole costmap is 40,000 cells.
  const auto side = static_cast<std::int64_t>(cells_per_side);
  const double half_m = 0.5 * resolution_m * static_cast<double>(cells_per_side);
  const std::int64_t centre = side / 2;  // the robot stands on this cell's lower corner
  NearestObstacle nearest;
  double best_sq = 0;
  const auto look = [&](std::int64_t cx, std::int64_t cy) {
    if (cx < 0 || cy < 0 || cx >= side || cy >= side) return;
    const double x = (static_cast<double>(cx) + 0.5) * resolution_m - half_m;
    const double y = (static_cast<double>(cy) + 0.5) * resolution_m - half_m;
    const double d_sq = x * x + y * y;
    if ((left ? y <= 0 : y >= 0) || d_sq < from_m * from_m || (nearest.found && d_sq >= best_sq)) return;
    if (!obstacle(costmap, static_cast<std::size_t>(cy * side + cx))) return;
    nearest = {true, x, y, std::sqrt(d_sq)};
    best_sq = d_sq;
  };
  for (std::int64_t ring = 0; ring < centre; ++ring) {
    // Ring r's cells are the square's edge from centre - 1 - r to centre + r; the nearest
    // of their centres lies r + 0.5 cells out.
    const double inner_m = (static_cast<double>(ring) + 0.5) * resolution_m;
    if (nearest.found && inner_m * inner_m > best_sq) break;
    const std::int64_t lo = centre - 1 - ring, hi = centre + ring;
    for (std::int64_t c = lo; c <= hi; ++c) {
      look(c, lo);
      look(c, hi);
    }
    for (std::int64_t c = lo + 1; c < hi; ++c) {
      look(lo, c);
      look(hi, c);
    }
  }
  return nearest;
}

}  // namespace talus::nav
