#include "platform/sim/planning_tasks.hpp"

namespace talus::platform::sim {

MidRangePlannerTask::MidRangePlannerTask(const nav::CostToGoConfig& config, const ShortRangeTask& short_range,
                                         const MidRangeTask& mid_range, const LongRangeTask& long_range,
                                         const nav::WaypointRoute& route)
    : short_range_(short_range),
      mid_range_(mid_range),
      long_range_(long_range),
      route_(route),
      cost_to_go_(config, mid_range.layer().grid().sides()[0], mid_range.layer().grid().resolution_m()) {}

void MidRangePlannerTask::step(const rt::TaskContext& context) {
  OdometryHealth health{};
  PoseEstimate pose{};
  constexpr auto kWheels = static_cast<std::size_t>(nav::OdometrySourceId::kWheelInertial);
  if (odometry_health_ != nullptr && odometry_health_->read(context, health) &&
      (health.flags[kWheels] & nav::odometry_flag::kWheelSlip) != 0 && pose_->read(context, pose) && pose.source != 0) {
    cost_to_go_.mark_slip(pose.x_m, pose.y_m);
    ++slip_marks_;
  }
  const nav::MidRangeLayer& layer = mid_range_.layer();
  if (layer.updates() == 0 || route_.done()) return;
  const nav::Pose2D& goal = route_.current();
  const nav::ShortRangeLayer& short_range = short_range_.layer();
  const nav::CostToGo::NearView near{short_range.fused(), short_range.cells_per_side(),
                                     short_range.config().settling.resolution_m};
  cost_to_go_.plan(layer.grid(), long_range_.layer().walls(), short_range.size() > 0 ? &near : nullptr, goal.x_m,
                   goal.y_m, layer.pose().x_m, layer.pose().y_m);
}

LocalPlannerTask::LocalPlannerTask(rt::Journal& journal, const nav::MotionPrimitiveLibrary& library,
                                   const nav::LocalPlannerConfig& config, const ShortRangeTask& short_range,
                                   const MidRangeTask& mid_range, const MidRangePlannerTask& mid_range_planner,
                                   nav::WaypointRoute& route)
    : planner_(library, config),
      short_range_(short_range),
      mid_range_(mid_range),
      mid_range_planner_(mid_range_planner),
      route_(route),
      output_(journal, "local_plan", "local_planner") {
  state_.waypoints = static_cast<std::uint32_t>(route.size());
}

void LocalPlannerTask::step(const rt::TaskContext& context) {
  const nav::ShortRangeLayer& layer = short_range_.layer();
  const nav::HealthDecision nominal{};
  // The mode every step, costmap or none: a safe stop for want of one ends the mission too.
  state_.mode = (decision_ != nullptr ? *decision_ : nominal).mode;
  if (layer.size() > 0 && layer.fused().sequence >= next_sequence_) {
    const nav::Costmap& costmap = layer.fused();
    next_sequence_ = costmap.sequence + 1;
    route_.advance(costmap.pose.x_m, costmap.pose.y_m);
    state_.waypoint = static_cast<std::uint32_t>(route_.reached());
    const nav::HealthDecision& decision = decision_ != nullptr ? *decision_ : nominal;
    if (route_.done()) {
      state_.plan = {};
    } else if (decision.hold) {
      state_.plan = {};
      state_.plan.status = nav::LocalPlanStatus::kHeld;
      state_.plan.stamp_ns = costmap.pose.stamp_ns;
      state_.plan.costmap_sequence = costmap.sequence;
    } else {
      const nav::RecoveryField recovery(decision.goal);
      // Clearing the maps changes what the robot sees, not where it goes.
      const bool moving_recovery = decision.mode == nav::NavMode::kRecovering && decision.behaviour != nav::Recovery::kClearMaps;
      const nav::ProgressField& field = moving_recovery
                                            ? static_cast<const nav::ProgressField&>(recovery)
                                            : mid_range_planner_.cost_to_go();
      const nav::Twist2D command = state_.plan.twist;
      nav::Twist2D measured = command;
      PoseEstimate pose{};
      if (pose_ != nullptr && pose_->read(context, pose) && pose.source != 0) {
        measured = {pose.speed_mps, pose.lateral_mps, pose.yaw_rate_radps};
      }
      state_.plan = planner_.select(costmap, mid_range_.layer().grid(), field, command, measured);
      ++state_.plans;
      if (state_.plan.status == nav::LocalPlanStatus::kNothingSafe) ++state_.nothing_safe;
      if (state_.plan.status == nav::LocalPlanStatus::kNoRoute) ++state_.no_route;
    }
  }
  output_.publish(context, state_);
}

TrackingTask::TrackingTask(rt::Journal& journal, const nav::MotionPrimitiveLibrary& library,
                           const nav::PrimitiveTrackerConfig& config, const rt::RecordedChannel<PlanState>& plan,
                           const rt::RecordedChannel<PoseEstimate>& pose, rt::LiveSink* sink)
    : DriveCommandTask(journal, sink), tracker_(library, config), plan_(plan), pose_(pose) {}

void TrackingTask::step(const rt::TaskContext& context) {
  PoseEstimate pose{};
  PlanState plan{};
  DriveState state{0, 0, 0, 0, 0};
  if (plan_.read(context, plan)) {
    state.route_point = plan.waypoint;
    // A safe stop is for good: the mission is over, the route not driven.
    state.done = (plan.waypoints > 0 && plan.waypoint == plan.waypoints) || plan.mode == nav::NavMode::kSafeStop ? 1u : 0u;
    if (state.done == 0 && pose_.read(context, pose) && pose.source != 0) {
      const nav::Twist2D t = tracker_.command(plan.plan, {pose.x_m, pose.y_m, pose.yaw_rad}, context.time_ns);
      state.speed_mps = t.speed_mps;
      state.lateral_mps = t.lateral_mps;
      state.yaw_rate_radps = t.yaw_rate_radps;
    }
  }
  command(context, state);
}

}  // namespace talus::platform::sim
