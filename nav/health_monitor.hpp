#pragma once
// The navigation health monitor's policy (DESIGN.md §5; rt/health_task.hpp is the
// mechanism that judges the tasks' timing): from what the robot does, when to recover,
// with which behaviour, whether the behaviour worked, and when to give up and stop safely.
//
// Trouble, seen at the local planner's rate:
//   nothing safe — the local planner has found no safe first motion for nothing_safe_s;
//   no progress  — over the last progress_window_s the robot was told to move at least
//                  min_commanded_m and moved less than progress_fraction of it (a wheel
//                  spinning in mud, a track against a rock, dithering in a corner: told
//                  no less per second than the simulator's judge of stuck, or a robot
//                  dithering at 0.14 m/s is stuck before it is in trouble); or, over the last
//                  headway_window_s, it drove at least headway_min_m and ended up less than
//                  headway_fraction of that from where it began (circling), or ended up
//                  less than headway_least_m from there however little it drove (standing
//                  or turning on the spot with a route still to drive: with faults
//                  injected, the Husky held at the mine's crest for 24 minutes, told to
//                  move too little for a trouble);
//   no route     — the cost to go has had no way from the robot's place for no_route_s;
//   tip over     — the robot leans within tip_margin_rad of the platform's max_tilt_rad,
//                  which the simulator, like the robot, does not survive: the costmap let
//                  it onto ground steeper than it looked (a rock under a wheel, a slope
//                  seen from below), and it is to go back the way it came at once.
// Each has its ladder (recovery_ladder.hpp). The behaviours, each with its own success
// and failure and a time limit, driven by the local planner's primitives swept over the
// latest costmap like every other motion (recovery_field.hpp):
//   clear maps    — the layers forget what they saw and rebuild from fresh scans, the robot
//                   held still meanwhile; it worked if, clear_rebuild_s later, something is safe;
//   backtrack     — back to the pose backtrack_m back along the trail the robot came by
//                   (pose_trail.hpp); it worked if the robot gets within arrive_m of it;
//   max clearance — open loop along the bearing the latest costmap is clear the farthest;
//                   it worked once clearance_drive_m is made good along it;
//   wall follow   — along the nearest wall on the nearer side at wall_distance_m, needing
//                   no map or localisation; it worked after wall_follow_m of travel.
// A behaviour also fails if nothing is safe for nothing_safe_s during it; a failure goes
// straight on up the same trouble's ladder. Every ladder starts again once the robot,
// driving nominally, is reset_after_m from where the last trouble arose: progress, which
// circling on the spot of its trouble is not (the Husky circled so at the mine's first
// half-turn, 24 backtracks each reset by the circle's travel). A safe stop — a ladder
// spent, or the task health at safe stop — is for good: the robot is held where it is.
//
// Between plans the monitor also watches its inputs (watch()): the newest costmap's age,
// the drives and the odometry. Each of these stops the robot for good too:
//   blind       — no costmap for blind_s (every lidar silent);
//   drives down — not every drive in operation for drives_down_s after they first were;
//   no odometry — no source the multiplexer (odometry_mux.hpp) finds clean for
//                 odometry_lost_s after one first was: the pose is anybody's guess.
// Shorter gaps are someone else's to ride out: the tracker stops on a plan
// older than its max_age_s, the CiA 402 master stops and re-enables the drives; the monitor
// counts each episode.
//
// Sized at construction; step() allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>

#include "nav/local_planner.hpp"
#include "nav/planar_motion.hpp"
#include "nav/pose_trail.hpp"
#include "nav/recovery_field.hpp"
#include "nav/recovery_ladder.hpp"
#include "nav/short_range_layer.hpp"

namespace talus::nav {

struct HealthMonitorConfig {
  double nothing_safe_s = 1.5;
  double no_route_s = 3.0;
  double progress_window_s = 3.0;
  double progress_fraction = 0.25;
  double min_commanded_m = 0.3;
  double headway_window_s = 30.0;
  double headway_min_m = 10.0;
  double headway_fraction = 0.2;
  double headway_least_m = 1.0;
  double reset_after_m = 5.0;
  double trail_spacing_m = 0.25;
  std::size_t trail_poses = 400;
  double clear_rebuild_s = 1.0;
  double backtrack_m = 2.0;
  double arrive_m = 0.3;
  double clearance_drive_m = 2.0;
  double clearance_sector_rad = 0.35;  // a bearing counts as clear as its sector ± this
  double wall_follow_m = 4.0;
  double wall_distance_m = 0.5;  // from the nearest lethal cell, which already counts the footprint
  double underneath_m = 0.3;     // the footprint's half width: no obstacle is looked for closer
  std::array<double, kRecoveries> time_limit_s = {5.0, 15.0, 10.0, 20.0};  // [recovery - 1]
  Ladders ladders;
  double blind_s = 10.0;
  double drives_down_s = 10.0;
  double odometry_lost_s = 10.0;
  double max_tilt_rad = 0.44;    // the platform's
  double tip_margin_rad = 0.087;
};

enum class NavMode : std::uint8_t { kNominal = 0, kRecovering = 1, kSafeStop = 2 };
enum class StopReason : std::uint8_t {
  kNone = 0, kLadderSpent = 1, kTaskHealth = 2, kBlind = 3, kDrivesDown = 4, kNoOdometry = 5
};
const char* to_string(NavMode mode) noexcept;
const char* to_string(StopReason reason) noexcept;

// What the monitor sees at each of its steps.
struct HealthInput {
  std::int64_t time_ns = 0;
  Pose2D pose;                  // the pose estimate, odometry frame
  double tilt_rad = 0;          // the robot's tilt from gravity, as its attitude estimate says
  LocalPlanStatus plan = LocalPlanStatus::kNoRoute;  // the latest plan's
  Twist2D commanded;            // what the robot is told to do now
  const Costmap* costmap = nullptr;  // the latest fused short-range costmap, if any
  std::size_t cells_per_side = 0;
  double resolution_m = 0;
  bool route_done = false;
  bool tasks_at_safe_stop = false;  // the task health (rt/watchdog.hpp) has reached safe stop
};

// What the monitor watches between plans.
struct InputHealth {
  std::int64_t time_ns = 0;
  std::int64_t costmap_stamp_ns = -1;  // the newest short-range costmap's; -1: none yet
  bool drives_enabled = true;          // every drive in operation (always, without CAN drives)
  bool odometry_clean = true;          // a pose, and a source that passes every check
};

// Plain data: the monitor's decision is recorded and replayed like any task's output.
struct HealthDecision {
  NavMode mode = NavMode::kNominal;
  Recovery behaviour = Recovery::kNone;  // running, when recovering
  Trouble trouble = Trouble::kNone;      // that it answers
  StopReason stop = StopReason::kNone;
  bool hold = false;  // the robot is to stand still: a safe stop, or the maps rebuilding
  std::uint8_t reserved[3] = {};  // keeps the layout free of padding (digests hash every byte)
  std::uint32_t clear_generation = 0;  // bumped by each clear maps: the layers forget on a change
  std::uint32_t recoveries = 0;        // behaviours started, all told
  std::uint32_t succeeded = 0, failed = 0;
  std::array<std::uint32_t, kTroubles> troubles{};     // how often each was seen, [trouble - 1]
  std::array<std::uint32_t, kRecoveries> started{};    // each behaviour, [recovery - 1]
  std::uint32_t blind = 0;        // episodes without a fresh costmap for longer than a scan period
  std::uint32_t drives_down = 0;  // episodes of a drive out of operation
  std::uint32_t odometry_lost = 0;  // episodes without a clean odometry source
  std::uint32_t reserved2 = 0;
  RecoveryGoal goal;  // the moving behaviours' field
  std::int64_t since_ns = 0;  // when the behaviour started, or the safe stop
};

class HealthMonitor {
 public:
  explicit HealthMonitor(const HealthMonitorConfig& config);

  const HealthDecision& step(const HealthInput& in) noexcept;
  // Between plans, at the monitor's rate: blind, drives down or no odometry too long, a safe stop.
  const HealthDecision& watch(const InputHealth& in) noexcept;
  const HealthDecision& decision() const noexcept { return decision_; }
  const PoseTrail& trail() const noexcept { return trail_; }

 private:
  // A distance all told (commanded, or driven) and the pose, sampled over a window: 32
  // samples a 31st of it apart, the oldest at least a window old once it has filled.
  class SampleWindow {
   public:
    struct Sample {
      std::int64_t time_ns = 0;
      double distance_m = 0;
      Pose2D pose;
    };
    // Adds a sample if the last is a spacing old; the oldest, or nullptr while the samples
    // span less than the window.
    const Sample* add(std::int64_t time_ns, double distance_m, const Pose2D& pose, double window_s) noexcept {
      const auto spacing_ns = static_cast<std::int64_t>(window_s * 1e9 / (kSamples - 1));
      if (held_ == 0 || time_ns - samples_[newest_].time_ns >= spacing_ns) {
        newest_ = (newest_ + 1) % kSamples;
        samples_[newest_] = {time_ns, distance_m, pose};
        if (held_ < kSamples) ++held_;
      }
      const Sample& oldest = samples_[(newest_ + kSamples - held_ + 1) % kSamples];
      return static_cast<double>(time_ns - oldest.time_ns) * 1e-9 < window_s ? nullptr : &oldest;
    }
    void clear() noexcept { held_ = 0; }

   private:
    static constexpr std::size_t kSamples = 32;
    std::array<Sample, kSamples> samples_{};
    std::size_t held_ = 0, newest_ = 0;
  };

  Trouble trouble(const HealthInput& in) noexcept;
  void start(Trouble trouble, const HealthInput& in) noexcept;
  // Whether the running behaviour has worked (1), failed (-1) or goes on (0); updates its goal.
  int judge(const HealthInput& in) noexcept;
  void end(bool worked, const HealthInput& in) noexcept;
  void restart_watch() noexcept;  // the trouble timers and the progress window, from now
  bool wall_goal(const HealthInput& in, bool left) noexcept;

  HealthMonitorConfig config_;
  RecoveryLadder ladder_;
  PoseTrail trail_;
  HealthDecision decision_;
  SampleWindow progress_, headway_;
  double commanded_m_ = 0, driven_m_ = 0;  // all told
  std::int64_t last_time_ns_ = 0;
  std::int64_t unsafe_since_ns_ = -1, no_route_since_ns_ = -1;
  // The running behaviour's bookkeeping.
  Pose2D started_at_;
  std::size_t backtrack_age_ = 0;
  bool wall_on_left_ = false;
  double travelled_m_ = 0;  // since the running behaviour started
  Pose2D trouble_at_;       // where the last trouble arose
  Pose2D last_pose_;  // the previous step's
  // The inputs' watch: since when each has been missing (-1: it is not), and whether the
  // drives have ever been in operation and the odometry ever clean.
  std::int64_t blind_since_ns_ = -1, drives_down_since_ns_ = -1, odometry_lost_since_ns_ = -1;
  bool drives_seen_ = false, odometry_seen_ = false;
  void stop(StopReason reason, std::int64_t time_ns) noexcept;
};

}  // namespace talus::nav
