#pragma once
// config/navigation.yaml's `odometry:` section and the robot together: the odometry
// multiplexer's preference and checks (nav/odometry_mux.hpp), its speed, turn and
// acceleration limits the robot's own widened by the file's factor and noise margins.
#include <string>

#include "nav/odometry_mux.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

// Throws ConfigException naming file, line and key.
nav::OdometryMuxConfig parse_odometry_config(const std::string& text, const std::string& file, const RobotConfig& robot);

}  // namespace talus::platform
