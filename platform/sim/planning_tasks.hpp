#pragma once
// The planners' tasks, thin wrappers over nav/ (DESIGN.md §3):
//   mid_range_planner — after mid_range, at its rate: the cost to go toward the route's
//     current waypoint over the mid-range grid, the short range's latest fused costmap
//     where it saw and the long range's walls (nav/cost_to_go.hpp);
//   local_planner — after short_range, at the scans' rate: advances the route, then picks
//     a primitive on the latest fused costmap (nav/local_planner.hpp), from the first
//     motion it chose last (what the robot is doing, as far as the plan goes), toward the
//     cost to go — or, while the health monitor recovers, toward its behaviour's field,
//     and not at all while it holds the robot (health_monitor_task.hpp);
// both in the sensing group, reading the layers and each other straight down its chain;
// and the planned drive task, `drive` in the control group, which tracks the plan
// (nav/primitive_tracker.hpp).
#include <cstdint>

#include "nav/cost_to_go.hpp"
#include "nav/health_monitor.hpp"
#include "nav/local_planner.hpp"
#include "nav/motion_primitives.hpp"
#include "nav/primitive_tracker.hpp"
#include "nav/waypoint_route.hpp"
#include "platform/sim/long_range_task.hpp"
#include "platform/sim/mid_range_task.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "platform/sim/short_range_task.hpp"
#include "rt/recorded_channel.hpp"

namespace talus::platform::sim {

struct PlanState {
  nav::LocalPlan plan;
  std::uint32_t waypoint = 0;  // the one driven to; == waypoints once all are reached
  std::uint32_t waypoints = 0;
  nav::NavMode mode = nav::NavMode::kNominal;  // the health monitor's (a safe stop ends the drive)
  std::uint8_t reserved[7] = {};
  std::uint64_t plans = 0, nothing_safe = 0, no_route = 0;  // so far, and how many said so
};

class MidRangePlannerTask final : public rt::Task {
 public:
  MidRangePlannerTask(const nav::CostToGoConfig& config, const ShortRangeTask& short_range, const MidRangeTask& mid_range,
                      const LongRangeTask& long_range, const nav::WaypointRoute& route);
  void step(const rt::TaskContext& context) override;
  const nav::CostToGo& cost_to_go() const noexcept { return cost_to_go_; }
  // Forgets what the short range saw (a recovery rebuilds the maps from fresh scans).
  void forget() noexcept { cost_to_go_.forget(); }
  // Where the odometry says the wheels slip, the cells round the robot are marked in the
  // cost to go (a non-geometric hazard: nav/cost_to_go.hpp).
  void watch_slip(const rt::RecordedChannel<OdometryHealth>& health, const rt::RecordedChannel<PoseEstimate>& pose) noexcept {
    odometry_health_ = &health;
    pose_ = &pose;
  }
  std::uint64_t slip_marks() const noexcept { return slip_marks_; }

 private:
  const ShortRangeTask& short_range_;
  const MidRangeTask& mid_range_;
  const LongRangeTask& long_range_;
  const nav::WaypointRoute& route_;
  nav::CostToGo cost_to_go_;
  const rt::RecordedChannel<OdometryHealth>* odometry_health_ = nullptr;
  const rt::RecordedChannel<PoseEstimate>* pose_ = nullptr;
  std::uint64_t slip_marks_ = 0;
};

class LocalPlannerTask final : public rt::Task {
 public:
  LocalPlannerTask(rt::Journal& journal, const nav::MotionPrimitiveLibrary& library, const nav::LocalPlannerConfig& config,
                   const ShortRangeTask& short_range, const MidRangeTask& mid_range,
                   const MidRangePlannerTask& mid_range_planner, nav::WaypointRoute& route);
  void step(const rt::TaskContext& context) override;
  rt::RecordedChannel<PlanState>& output() noexcept { return output_; }
  const PlanState& state() const noexcept { return state_; }
  // The health monitor, built after this task; until attached, the plan is nominal.
  void attach(const nav::HealthDecision& decision) noexcept { decision_ = &decision; }
  // Forgets what the planner remembers of the short range (a recovery clears the maps).
  void forget() noexcept { planner_.forget(); }
  // The pose estimate, for the platform's measured twist; without it the planner takes the
  // platform to move as it was last told.
  void measure_twist(const rt::RecordedChannel<PoseEstimate>& pose) noexcept { pose_ = &pose; }

 private:
  nav::LocalPlanner planner_;
  const ShortRangeTask& short_range_;
  const MidRangeTask& mid_range_;
  const MidRangePlannerTask& mid_range_planner_;
  nav::WaypointRoute& route_;
  std::uint64_t next_sequence_ = 0;  // the first fused costmap not yet planned on
  const nav::HealthDecision* decision_ = nullptr;
  const rt::RecordedChannel<PoseEstimate>* pose_ = nullptr;
  PlanState state_{};
  rt::RecordedChannel<PlanState> output_;
};

// Tracks the local plan on the pose estimate; stops when there is none to follow, and for
// good once the route is driven.
class TrackingTask final : public DriveCommandTask {
 public:
  TrackingTask(rt::Journal& journal, const nav::MotionPrimitiveLibrary& library,
               const nav::PrimitiveTrackerConfig& config, const rt::RecordedChannel<PlanState>& plan,
               const rt::RecordedChannel<PoseEstimate>& pose, rt::LiveSink* sink);
  void step(const rt::TaskContext& context) override;

 private:
  nav::PrimitiveTracker tracker_;
  const rt::RecordedChannel<PlanState>& plan_;
  const rt::RecordedChannel<PoseEstimate>& pose_;
};

}  // namespace talus::platform::sim
