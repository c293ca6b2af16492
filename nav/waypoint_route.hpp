#pragma once
// The route the planners drive, for now the world's goals in order (DESIGN.md §3: the
// long-range roadmap and mission planner will hand over a route of waypoints the same
// way). A waypoint counts as reached within tolerance_m; the route then goes on to the
// next. Copied at start-up; advancing allocates nothing.
#include <cmath>
#include <cstddef>
#include <vector>

#include "nav/planar_motion.hpp"

namespace talus::nav {

class WaypointRoute {
 public:
  WaypointRoute(std::vector<Pose2D> waypoints, double tolerance_m)
      : waypoints_(std::move(waypoints)), tolerance_m_(tolerance_m) {}

  // Past every waypoint the robot at (x_m, y_m) has reached, in order.
  void advance(double x_m, double y_m) noexcept {
    while (next_ < waypoints_.size() &&
           std::hypot(waypoints_[next_].x_m - x_m, waypoints_[next_].y_m - y_m) < tolerance_m_) {
      ++next_;
    }
  }
  bool done() const noexcept { return next_ == waypoints_.size(); }
  // The waypoint driven to (done() must be false).
  const Pose2D& current() const noexcept { return waypoints_[next_]; }
  std::size_t reached() const noexcept { return next_; }
  std::size_t size() const noexcept { return waypoints_.size(); }

 private:
  std::vector<Pose2D> waypoints_;
  double tolerance_m_;
  std::size_t next_ = 0;
};

}  // namespace talus::nav
