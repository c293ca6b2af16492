#pragma once
// The navigation health monitor's task, a thin wrapper over nav/health_monitor.hpp: in the
// sensing group right after the local planner, at its rate, it judges the plan just made
// on the costmap it was made on, with the task health (rt/health_task.hpp), and decides
// for the local planner's next plan: nominal, a recovery's field, or hold still. Clearing
// the maps it does itself — every layer and the planner's memory are stepped by its own
// thread (SimApp checks), so between their steps nothing else touches them. Under the
// scripted drive nothing the planners decide moves the robot: the monitor judges nothing
// and recovers nothing. Every step it also watches its inputs: the newest costmap's age,
// the odometry's health and, with CAN drives, whether every drive is in operation
// (use_drive_state). The robot's tilt for the tip-over margin is the pose estimate's.
#include "nav/health_monitor.hpp"
#include "platform/control/can_control_state.hpp"
#include "platform/sim/long_range_task.hpp"
#include "platform/sim/mid_range_task.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "platform/sim/planning_tasks.hpp"
#include "platform/sim/short_range_task.hpp"
#include "rt/health_task.hpp"
#include "rt/recorded_channel.hpp"
#include "rt/task.hpp"

namespace talus::platform::sim {

class HealthMonitorTask final : public rt::Task {
 public:
  static constexpr const char* kName = "health_monitor";

  HealthMonitorTask(rt::Journal& journal, const nav::HealthMonitorConfig& config, ShortRangeTask& short_range,
                    MidRangeTask& mid_range, LongRangeTask& long_range, MidRangePlannerTask& mid_range_planner,
                    LocalPlannerTask& local_planner,
                    const rt::RecordedChannel<rt::HealthReport>& task_health,
                    const rt::RecordedChannel<PoseEstimate>& pose, const rt::RecordedChannel<OdometryHealth>& odometry,
                    bool plans_drive);
  void step(const rt::TaskContext& context) override;
  void use_drive_state(const rt::RecordedChannel<CanControlState>& drives) noexcept { drives_ = &drives; }

  const nav::HealthDecision& decision() const noexcept { return monitor_.decision(); }
  rt::RecordedChannel<nav::HealthDecision>& output() noexcept { return output_; }

 private:
  nav::HealthMonitor monitor_;
  ShortRangeTask& short_range_;
  MidRangeTask& mid_range_;
  LongRangeTask& long_range_;
  MidRangePlannerTask& mid_range_planner_;
  LocalPlannerTask& local_planner_;
  const rt::RecordedChannel<rt::HealthReport>& task_health_;
  const rt::RecordedChannel<PoseEstimate>& pose_;
  const rt::RecordedChannel<OdometryHealth>& odometry_;
  const rt::RecordedChannel<CanControlState>* drives_ = nullptr;
  bool plans_drive_;
  std::uint64_t judged_sequence_ = 0;  // the first plan's costmap not yet judged
  rt::RecordedChannel<nav::HealthDecision> output_;
};

}  // namespace talus::platform::sim
