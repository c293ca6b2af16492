#pragma once
// config/navigation.yaml's planner sections and the robot together: the motion-primitive
// library from the robot's limits and kind, the local planner's scoring, the mid-range
// planner's costs and the tracking controller.
#include <string>

#include "nav/cost_to_go.hpp"
#include "nav/local_planner.hpp"
#include "nav/motion_primitives.hpp"
#include "nav/primitive_tracker.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

struct PlanningConfig {
  nav::MotionPrimitiveConfig primitives;
  nav::LocalPlannerConfig local;
  nav::CostToGoConfig mid_range;
  nav::PrimitiveTrackerConfig tracking;
  double waypoint_tolerance_m = 0.75;
};

// Throws ConfigException naming file, line and key.
PlanningConfig parse_planning_config(const std::string& text, const std::string& file, const RobotConfig& robot);

}  // namespace talus::platform
