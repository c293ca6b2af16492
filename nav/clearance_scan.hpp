#pragma once
// The robot's surroundings in its latest costmap as two recoveries need them: which way
// is clear the farthest (max clearance), and the nearest obstacle on one side (wall
// follow). A cell is an obstacle where it is lethal at any heading; unseen cells are not
// (the lidars' blind radius is unseen): the sweeps that drive the recovery judge them.
// Bearings and points are in the costmap's frame, the robot's, +x forward, +y left.
#include <cstddef>

#include "nav/short_range_layer.hpp"

namespace talus::nav {

struct ClearBearing {
  double bearing_rad = 0;
  double clear_m = 0;  // to the nearest obstacle within the sector, at most half the costmap's side
};

// Of `bearings` evenly spaced ones (at most kMaxBearings), the one whose sector of
// ± sector_rad is clear the farthest, each ray walked out from `from_m` (cells under the
// robot are where it is, not where it may go). Ties go to the bearing nearest ahead.
inline constexpr std::size_t kMaxBearings = 360;
ClearBearing clearest_bearing(const Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                              std::size_t bearings, double sector_rad, double from_m) noexcept;

struct NearestObstacle {
  bool found = false;
  double x_m = 0, y_m = 0, distance_m = 0;
};

// The nearest obstacle cell centre on the left (y > 0) or the right (y < 0), no nearer
// than `from_m`.
NearestObstacle nearest_obstacle(const Costmap& costmap, std::size_t cells_per_side, double resolution_m, bool left,
                                 double from_m) noexcept;

}  // namespace talus::nav
