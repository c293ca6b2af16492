#pragma once
// The tracking controller (DESIGN.md §3): follows the local planner's chosen primitive
// from wherever the robot now is. The plan was made at the costmap's instant, a few
// periods ago, so the robot is already some way along it; the reference is the primitive's
// pose nearest the robot (in position, and in heading for a turn on the spot), and the
// command is that stretch's twist corrected by Kanayama's tracking law:
//   v = v_r cos(e_yaw) + k_along e_x,   ω = ω_r + v_r (k_cross e_y + k_yaw sin e_yaw) + k_turn sin e_yaw,
// with the errors in the robot's frame; a legged robot also corrects sideways,
// vy = vy_r + k_cross_lateral e_y. k_turn, with no speed in it, holds the heading of a turn
// on the spot.
//
// A plan that is not moving — nothing safe, no route, held — or one older than max_age_s
// brakes the robot along the last moving plan's path: its reference twist ramped down to
// rest, every axis together, in the time the platform needs to shed the fastest of them at
// its accelerations. Together, so that the curvature is held and the robot stays on a path
// the planner judged safe. Braking each axis on its own (a zero command through the twist
// limiter) stops a turn sooner than the run: from a turn the robot brakes straight on, off
// that path, toward what the turn kept it from. (A stop so at speed ran the Telemax 0.9 m
// on, into a corner of the mine's 1.1 m passage; braking along the path, the same run no
// longer met it.) With no moving plan to brake along, the command is to stand.
#include <cstdint>

#include "nav/local_planner.hpp"
#include "nav/motion_primitives.hpp"
#include "nav/planar_motion.hpp"

namespace talus::nav {

struct PrimitiveTrackerConfig {
  double k_along = 1.0;          // 1/s
  double k_cross = 2.0;          // rad/s of yaw rate per metre of cross error per m/s of speed
  double k_yaw = 2.0;            // per m/s
  double k_turn = 1.0;           // 1/s
  double k_cross_lateral = 1.0;  // 1/s, legged only
  double max_age_s = 0.6;
  bool lateral = false;          // the robot can move sideways
};

class PrimitiveTracker {
 public:
  PrimitiveTracker(const MotionPrimitiveLibrary& library, const PrimitiveTrackerConfig& config)
      : library_(library), config_(config) {}

  // The command at `now_ns` for a robot at `pose` (odometry frame) following `plan`.
  Twist2D command(const LocalPlan& plan, const Pose2D& pose, std::int64_t now_ns) noexcept;

 private:
  // Tracking `plan`'s path with its reference twist scaled by `scale` (1: as planned).
  Twist2D track(const LocalPlan& plan, const Pose2D& pose, double scale) const noexcept;

  const MotionPrimitiveLibrary& library_;
  PrimitiveTrackerConfig config_;
  LocalPlan last_moving_;  // kNoRoute until a moving plan comes, and once braked to rest
  bool braking_ = false;
  std::int64_t braking_since_ns_ = 0;
};

}  // namespace talus::nav
