#pragma once
// The local planner's motion primitives, generated once at start-up for one robot from
// its limits. A primitive is a first motion — a body twist held for first_s — followed by
// one of a few continuations — another twist at the same speed for the rest of the
// horizon — so that the planner can ask of each first motion how many safe futures it
// leaves (DESIGN.md §3, §7). What the library holds, per robot kind:
//   forward arcs at `speeds` speeds and `curvatures` curvatures, never tighter than the
//     minimum turning radius nor faster in yaw than the platform turns;
//   turns on the spot, where the platform has no minimum radius (skid-steer, tracked,
//     legged);
//   reverse arcs, where it may back up (all but the legged robot);
//   sideways motion with and without forward speed, where it can (legged).
// The horizon grows with speed, from min_horizon_s to max_horizon_s (twice the stopping
// time, plus a second), and no primitive reaches farther than max_length_m: the speeds
// are capped to what the short range can check.
//
// Sweeps. The short-range costmap is settled at every cell and heading with the whole
// footprint and body (settling.hpp), so it is already the robot's configuration space:
// the robot's sweep along a path is the costmap entries (cell * kHeadings + heading) its
// centre passes through — at both neighbouring headings where its yaw lies between two of
// the eight. Each motion's entries, with the robot at the grid centre along heading 0 at
// the start, are a table built here; scoring a primitive is a walk over two tables. The
// entries of a table are sorted, so that the walk goes through memory in order.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nav/planar_motion.hpp"

namespace talus::nav {

struct MotionPrimitiveConfig {
  // The platform.
  double max_speed_mps = 1.0, max_accel_mps2 = 1.0, max_yaw_rate_radps = 1.5, max_yaw_accel_radps2 = 6.0;
  double min_turn_radius_m = 0;  // 0: turns on the spot
  double reverse_speed_mps = 0;  // backs up at this speed; 0: never
  double max_lateral_mps = 0;    // moves sideways up to this speed; 0: never
  // The library.
  std::size_t speeds = 4;          // forward speeds, evenly up to the top speed
  std::size_t curvatures = 31;     // of each first motion, odd so that straight is one
  std::size_t continuations = 11;  // after each first motion, their curvatures likewise
  std::size_t turn_rates = 2;      // turns on the spot, each way
  std::size_t lateral_speeds = 2;  // sideways speeds, each way
  double first_s = 1.0;
  double min_horizon_s = 2.0, max_horizon_s = 4.0;
  double max_length_m = 8.0;
  // The costmap grid the sweeps index (the short range's).
  std::size_t cells_per_side = 200;
  double resolution_m = 0.1;
};

struct Motion {
  Twist2D twist;
  double duration_s = 0;
};

class MotionPrimitiveLibrary {
 public:
  // Throws std::invalid_argument for a configuration that makes no primitive.
  explicit MotionPrimitiveLibrary(const MotionPrimitiveConfig& config);

  std::size_t first_motions() const noexcept { return firsts_.size(); }
  std::size_t continuations() const noexcept { return config_.continuations; }  // after each first motion
  std::size_t primitives() const noexcept { return firsts_.size() * config_.continuations; }

  const Motion& first(std::size_t f) const noexcept { return firsts_[f]; }
  const Motion& continuation(std::size_t f, std::size_t k) const noexcept { return continuations_[index(f, k)]; }
  std::span<const std::uint32_t> first_sweep(std::size_t f) const noexcept { return entries(first_sweeps_[f]); }
  std::span<const std::uint32_t> continuation_sweep(std::size_t f, std::size_t k) const noexcept {
    return entries(continuation_sweeps_[index(f, k)]);
  }
  // Where the first motion ends, and the whole primitive, from the origin along heading 0.
  const Pose2D& end_of_first(std::size_t f) const noexcept { return first_ends_[f]; }
  const Pose2D& end(std::size_t f, std::size_t k) const noexcept { return ends_[index(f, k)]; }
  // How far from the start the primitive's path ever gets.
  double reach_m(std::size_t f, std::size_t k) const noexcept { return reach_m_[index(f, k)]; }
  double duration_s(std::size_t f, std::size_t k) const noexcept {
    return firsts_[f].duration_s + continuations_[index(f, k)].duration_s;
  }
  // The pose `t_s` into primitive (f, k) (clamped to its end), and the twist held then.
  Pose2D pose_at(std::size_t f, std::size_t k, double t_s) const noexcept;
  const Twist2D& twist_at(std::size_t f, std::size_t k, double t_s) const noexcept;

  double top_speed_mps() const noexcept { return top_speed_mps_; }  // after the cap
  // The library's steps from standing: the slowest forward, reverse or sideways speed, the
  // slowest turn on the spot (0 where it has none) — a dynamic window is never narrower.
  double speed_step_mps() const noexcept { return speed_step_mps_; }
  double yaw_rate_step_radps() const noexcept { return yaw_rate_step_radps_; }
  std::size_t entries_total() const noexcept { return entries_.size(); }
  const MotionPrimitiveConfig& config() const noexcept { return config_; }

 private:
  struct Sweep {
    std::uint32_t offset = 0, size = 0;
  };
  std::size_t index(std::size_t f, std::size_t k) const noexcept { return f * config_.continuations + k; }
  std::span<const std::uint32_t> entries(const Sweep& s) const noexcept { return {entries_.data() + s.offset, s.size}; }
  double horizon_s(double speed_mps) const noexcept;
  void add_first(const Twist2D& twist);
  Sweep sweep(const Pose2D& start, const Motion& motion, std::vector<std::uint32_t>& scratch);

  MotionPrimitiveConfig config_;
  double top_speed_mps_ = 0, speed_step_mps_ = 0, yaw_rate_step_radps_ = 0;
  std::vector<Motion> firsts_, continuations_;
  std::vector<Sweep> first_sweeps_, continuation_sweeps_;
  std::vector<Pose2D> first_ends_, ends_;
  std::vector<double> reach_m_;
  std::vector<std::uint32_t> entries_;
};

}  // namespace talus::nav
