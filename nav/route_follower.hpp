#pragma once
// Follows a route of waypoints by pure pursuit: steer along the arc through a point one
// lookahead distance ahead on the route, at the speed the route asks for there. Progress
// along the route only moves forward, so a route that passes near itself cannot make the
// follower jump ahead or back. Until the local planner exists this closes the loop around
// the scripted drive; afterwards it is the tracking controller's geometric core.
#include <cstddef>
#include <vector>

#include "nav/planar_motion.hpp"

namespace talus::nav {

struct RoutePoint {
  double x_m = 0, y_m = 0;
  double speed_mps = 0;  // speed on the leg that ends at this point
};

struct RouteCommand {
  double speed_mps = 0;
  double yaw_rate_radps = 0;
  bool done = false;  // the route's end is reached: the command is a stop
};

struct RouteFollowerConfig {
  double lookahead_min_m = 1.0;
  double lookahead_s = 1.5;          // lookahead grows with speed: this many seconds ahead
  double goal_tolerance_m = 0.5;     // the end counts as reached within this distance
  std::size_t search_window = 64;    // route points examined per update for progress
};

class RouteFollower {
 public:
  // Start-up: the route is copied once; update() allocates nothing.
  RouteFollower(std::vector<RoutePoint> route, RouteFollowerConfig config);

  RouteCommand update(const Pose2D& pose) noexcept;
  std::size_t progress() const noexcept { return progress_; }

 private:
  std::vector<RoutePoint> route_;
  RouteFollowerConfig config_;
  std::size_t progress_ = 0;
};

}  // namespace talus::nav
