#pragma once
// Local kinodynamic planning (DESIGN.md §3, §7): every motion primitive of the library
// scored on the latest short-range costmap, and the first motion chosen that has the most
// safe continuations and the best of them — not a single best path, which a costmap
// blinder than it looks would make brittle.
//
// A primitive is safe when no entry of its sweep is lethal. What the short range has not
// seen is judged so:
//   - unseen but remembered — the short range last saw it traversable, or the mid-range
//     layer (the last scans registered, and what it saw before) has traversable ground
//     there at that heading or at both neighbouring ones, or it lies within
//     unknown_free_radius_m of where the robot started (ground the lidar could not see
//     from there, which the robot was set down on), or it lay below the beams of a body
//     tilted up and never in view unseen (past a crest, sight_lines.hpp: the lidar did not
//     look there, so its silence is no drop) — costs what the risk posture says,
//     unknown_cost (254: never enter one). The short range's ring is a second long, too
//     short to remember the ground just ahead at walking speed, and a single scan leaves
//     gaps between its rings;
//   - unseen and not remembered — no return where the lidar looked: a drop, a hole, a
//     shadow — is lethal, and so is every entry within rim_margin_m of such a cell: a
//     footprint barely overhanging a drop still finds ground under each of its parts, so
//     the costmap calls the last cells before the edge traversable;
//   - unseen within unknown_near_lethal_m of a lethal cell is lethal: a sparse lidar does
//     not see the near side of a wall beside it — unless the short range last saw the
//     cell traversable at every heading: then no heading's footprint reached an obstacle,
//     which the 45° steps between the costmap's headings and the odometry frame's cannot
//     misplace (a lane between poles, fallen into the lidars' blind radius), or the cell
//     lies within underneath_m of the robot: the ground under it now, where it stands —
//     among rocks the settling calls lethal, the robot was otherwise walled in where it stood;
//   - unseen where the short range last saw its cell lethal at every heading is lethal.
// What the short range saw last is kept entry by entry in the odometry frame, out to
// twice the sweeps' reach.
// The settling's negative reason on an unknown cell (ground around the footprint, none
// under part of it) is not trusted on its own: between a single scan's rings it looks the
// same as a rim; the mid range tells. Among the safe primitives, a score in metres per
// second:
//   progress   — how fast it brings the robot down the progress field: the mid-range cost
//                to go (cost_to_go.hpp), or a recovery behaviour's (recovery_field.hpp)
//   − cost     — the mean cost along its sweep, cost_weight for the worst traversable;
//   − clearance — up to clearance_weight as its sweep comes closer than clearance_m to a
//                 lethal cell (the settling counted the footprint; this is margin);
//   − smoothness — per rad/s of yaw rate away from the current command, and a penalty for
//                  backing up unless the field is for backing out;
// and a first motion's value is its best continuation's score plus safe_weight times the
// share of its continuations that are safe.
//
// Only the first motions the platform can follow from its measured twist are considered
// (a dynamic window). A sweep assumes its twist from the start; the tracker holds the
// robot to the primitive's path, not its clock, so a robot still speeding up is merely
// behind on the path the sweep covers (any speed it reaches within the first motion is
// allowed), but one that must slow down, or turn at another rate, is carried beyond it.
// So the first motion may slow the motion in each direction, and change the yaw rate, by
// no more than the platform does in reach_s at its accelerations (at least a step of the
// library; in yaw rate never more than the top rate — choosing hard left and hard right
// in turn, the robot once weaved through a pole field into a pole): the robot's lead over
// the sweep stays within half the acceleration times reach_s squared. Measured, not
// commanded: the drives lag the commands by half a second and more, and a window about
// the last command let the plans turn on the spot, the other way each plan, while the
// tracks still carried the robot on at 0.7 m/s — into a wall (the mine, the Telemax).
//
// When no first motion is safe the plan says so — kNothingSafe: the robot brakes along the
// last moving plan's path (primitive_tracker.hpp) — and so it does when the robot's own
// place has no way to the goal (kNoRoute): reasons the health monitor sees. Sized at
// construction; select() allocates nothing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nav/cost_to_go.hpp"
#include "nav/motion_primitives.hpp"
#include "nav/planar_motion.hpp"
#include "nav/progress_field.hpp"
#include "nav/rolling_grid.hpp"
#include "nav/short_range_layer.hpp"

namespace talus::nav {

struct LocalPlannerConfig {
  std::uint8_t unknown_cost = 100;  // the risk posture: what an unseen cell costs (254: never enter one)
  double unknown_free_radius_m = 2.0;  // the lidars cannot see the ground this close (platform: from their mounts)
  double underneath_m = 0.3;           // the footprint's half width (platform: from the robot model)
  double unknown_near_lethal_m = 0.5;
  double rim_margin_m = 0.6;
  double cost_weight = 0.3;
  double clearance_m = 0.3;
  double clearance_weight = 0.3;
  double smoothness_weight = 0.1;  // per rad/s
  double reverse_weight = 0.4;
  double safe_weight = 0.2;
  double reach_s = 0.5;  // the dynamic window: the twists the platform reaches from the measured one in this time
};

// kHeld: the health monitor holds the robot still (rebuilding the maps, or a safe stop).
enum class LocalPlanStatus : std::uint8_t { kMoving = 0, kNothingSafe = 1, kNoRoute = 2, kHeld = 3 };
const char* to_string(LocalPlanStatus status) noexcept;

struct LocalPlan {
  LocalPlanStatus status = LocalPlanStatus::kNoRoute;
  std::uint8_t reserved[3] = {};
  std::uint32_t first = 0, continuation = 0;  // the primitive chosen
  std::uint32_t safe_first_motions = 0, safe_continuations = 0;
  std::uint32_t admissible_first_motions = 0;  // within reach of the current speed
  Twist2D twist;       // the first motion's; zero unless moving
  double score = 0;    // m/s
  Pose2D origin;       // where the primitive starts: the costmap's pose, odometry frame
  std::int64_t stamp_ns = 0;  // the costmap's
  std::uint64_t costmap_sequence = 0;
};

class LocalPlanner {
 public:
  LocalPlanner(const MotionPrimitiveLibrary& library, const LocalPlannerConfig& config);

  // `costmap`: the fused short-range costmap (the library's grid); `mid_range`: the
  // mid-range grid and `to_go` the field to make progress on, both in the odometry frame the
  // costmap's pose is given in; `command`: the command now; `measured`: the platform's
  // twist now.
  // Forgets what the short range saw (a recovery rebuilds the maps from fresh scans).
  void forget() noexcept { last_seen_.forget(); }

  LocalPlan select(const Costmap& costmap, const CostToGo::CostGrid& mid_range, const ProgressField& to_go,
                   const Twist2D& command, const Twist2D& measured) noexcept;
  // A platform moving as it was told.
  LocalPlan select(const Costmap& costmap, const CostToGo::CostGrid& mid_range, const ProgressField& to_go,
                   const Twist2D& steady) noexcept {
    return select(costmap, mid_range, to_go, steady, steady);
  }

  // select()'s two halves, apart for the benchmark: what it derives from the costmaps
  // once (the distance transforms, the mid range's memory), then the primitives scored.
  void prepare(const Costmap& costmap, const CostToGo::CostGrid& mid_range) noexcept;
  LocalPlan score(const Costmap& costmap, const ProgressField& to_go, const Twist2D& command,
                  const Twist2D& measured) const noexcept;

 private:
  const MotionPrimitiveLibrary& library_;
  LocalPlannerConfig config_;
  std::vector<std::uint8_t> clearance_;  // per cell, chamfer distance to a lethal one, in half cells
  std::vector<std::uint8_t> rim_;    // per cell, chamfer distance to an unseen one not remembered
  std::vector<std::uint8_t> reach_;  // per cell: within a sweep's reach
  std::vector<std::uint8_t> remembers_;  // per cell: within the memory's reach
  std::vector<std::uint8_t> underneath_;  // per cell: within underneath_m of the robot
  // Per entry, when unseen now: kForgotten, kSureGround (the short range last saw its
  // cell traversable at every heading, or it lies under the robot), kGround (the short
  // range last saw it traversable, or the mid range saw ground there) or kObstacle (the
  // short range last saw its cell lethal at every heading).
  std::vector<std::uint8_t> remembered_;
  // What the short range last saw in the odometry frame, at its resolution: per cell, bit
  // h set where heading h (the odometry frame's) was lethal, bit 8 + h where it was
  // traversable. The ring forgets in a second what a robot passes in several: a pole, or
  // the ground between poles, that drops into the lidars' blind radius.
  RollingGrid<std::uint32_t, 2> last_seen_;
  Pose2D start_;  // the first costmap's pose (prepare() takes it)
  bool has_start_ = false;
};

}  // namespace talus::nav
