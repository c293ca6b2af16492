#pragma once
// The progress fields of the recovery behaviours that move (progress_field.hpp): the
// local planner drives a recovery with the same primitives, swept over the same latest
// costmap, as it drives the route — only what counts as progress differs.
//   backtrack      — toward a pose of the trail the robot came by: metres to it in a
//                    straight line (the trail is spaced closely enough for that);
//   max clearance  — open loop along a bearing of the odometry frame: metres short of a
//                    line across it, however far off to the side;
//   wall follow    — along a wall, keeping wall_distance_m from it: metres short of a line
//                    across the wall's tangent, and every metre off the wanted distance
//                    counts one more. The wall is the nearest obstacle on one side, a
//                    straight line through it square to the robot's view of it, taken
//                    afresh from each costmap (clearance_scan.hpp).
// Backing up costs nothing extra in any of them: backing out is often the way.
#include <cstdint>

#include "nav/progress_field.hpp"

namespace talus::nav {

enum class FieldKind : std::uint8_t { kToward = 0, kAlong = 1, kAlongWall = 2 };

// Plain data, so that the health monitor's decision carries it in its recording.
struct RecoveryGoal {
  FieldKind kind = FieldKind::kToward;
  std::uint8_t reserved[7] = {};
  double x_m = 0, y_m = 0;  // kToward: the target; kAlong: where the line starts; kAlongWall: the wall's point
  double bearing_rad = 0;   // kAlong, kAlongWall: the direction to make progress in, odometry frame
  double wall_distance_m = 0;  // kAlongWall
};

class RecoveryField final : public ProgressField {
 public:
  explicit RecoveryField(const RecoveryGoal& goal) noexcept;
  double at(double x_m, double y_m) const noexcept override;
  bool penalises_reversing() const noexcept override { return false; }

 private:
  RecoveryGoal goal_;
  double cos_ = 1, sin_ = 0;
};

}  // namespace talus::nav
