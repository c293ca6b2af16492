#pragma once
// config/navigation.yaml and the robot together: the short-range layer's configuration.
#include <string>

#include "nav/short_range_layer.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

// The robot gives the footprint, clearance, body, limits, settling mode and the lidar the
// segments centre on (its first); the file the rest. Throws ConfigException naming file,
// line and key.
nav::ShortRangeConfig parse_short_range_config(const std::string& text, const std::string& file,
                                               const RobotConfig& robot);

}  // namespace talus::platform
