#include "platform/sim/health_monitor_task.hpp"

#include <algorithm>
#include <cmath>

namespace talus::platform::sim {

HealthMonitorTask::HealthMonitorTask(rt::Journal& journal, const nav::HealthMonitorConfig& config,
                                     ShortRangeTask& short_range, MidRangeTask& mid_range, LongRangeTask& long_range,
                                     MidRangePlannerTask& mid_range_planner, LocalPlannerTask& local_planner,
                                     const rt::RecordedChannel<rt::HealthReport>& task_health,
                                     const rt::RecordedChannel<PoseEstimate>& pose,
                                     const rt::RecordedChannel<OdometryHealth>& odometry, bool plans_drive)
    : monitor_(config),
      short_range_(short_range),
      mid_range_(mid_range),
      long_range_(long_range),
      mid_range_planner_(mid_range_planner),
      local_planner_(local_planner),
      task_health_(task_health),
      pose_(pose),
      odometry_(odometry),
      plans_drive_(plans_drive),
      output_(journal, "health_decision", kName) {
  local_planner_.attach(monitor_.decision());
}

void HealthMonitorTask::step(const rt::TaskContext& context) {
  const PlanState& plan = local_planner_.state();
  const nav::ShortRangeLayer& layer = short_range_.layer();
  // Once per plan: the costmap it was made on gives the time and the pose.
  if (plans_drive_ && plan.plans > 0 && layer.size() > 0 && plan.plan.costmap_sequence >= judged_sequence_ &&
      layer.fused().sequence == plan.plan.costmap_sequence) {
    judged_sequence_ = plan.plan.costmap_sequence + 1;
    const nav::Costmap& costmap = layer.fused();
    rt::HealthReport health{};
    nav::HealthInput in;
    in.time_ns = costmap.pose.stamp_ns;
    in.pose = {costmap.pose.x_m, costmap.pose.y_m, costmap.pose.yaw_rad};
    in.plan = plan.plan.status;
    in.commanded = plan.plan.twist;
    in.costmap = &costmap;
    in.cells_per_side = layer.cells_per_side();
    in.resolution_m = layer.config().settling.resolution_m;
    in.route_done = plan.waypoints > 0 && plan.waypoint == plan.waypoints;
    PoseEstimate pose{};
    if (pose_.read(context, pose)) in.tilt_rad = std::acos(std::cos(pose.roll_rad) * std::cos(pose.pitch_rad));
    in.tasks_at_safe_stop = task_health_.read(context, health) &&
                            health.level >= static_cast<std::uint32_t>(rt::HealthLevel::kSafeStop);
    const std::uint32_t generation = monitor_.decision().clear_generation;
    if (monitor_.step(in).clear_generation != generation) {
      short_range_.clear();
      mid_range_.clear();
      long_range_.clear();
      mid_range_planner_.forget();
      local_planner_.forget();
    }
  }
  if (plans_drive_) {
    nav::InputHealth inputs;
    inputs.time_ns = context.time_ns;
    inputs.costmap_stamp_ns = layer.size() > 0 ? layer.fused().pose.stamp_ns : -1;
    CanControlState drives{};
    if (drives_ != nullptr && drives_->read(context, drives)) inputs.drives_enabled = drives.enabled != 0;
    OdometryHealth odometry{};
    if (odometry_.read(context, odometry)) {
      inputs.odometry_clean = odometry.has_pose != 0 && std::any_of(std::begin(odometry.flags), std::end(odometry.flags),
                                                                     [](std::uint16_t flags) { return flags == 0; });
    }
    monitor_.watch(inputs);
  }
  output_.publish(context, monitor_.decision());
}

}  // namespace talus::platform::sim
