#pragma once
// config/navigation.yaml's `recovery:` section and the robot together: the health
// monitor's trouble thresholds, its recovery behaviours' distances and time limits, and
// the escalation ladder of each trouble (nav/health_monitor.hpp).
#include <string>

#include "nav/health_monitor.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

// Throws ConfigException naming file, line and key.
nav::HealthMonitorConfig parse_recovery_config(const std::string& text, const std::string& file, const RobotConfig& robot);

}  // namespace talus::platform
