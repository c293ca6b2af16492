#pragma once
// config/navigation.yaml and the robot together: the three layers' configurations.
#include <string>

#include "nav/long_range_layer.hpp"
#include "nav/mid_range_layer.hpp"
#include "nav/short_range_layer.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {

// The robot gives the footprint, clearance, body, limits, settling mode and the lidar the
// segments centre on (its first); the file the rest. Throws ConfigException naming file,
// line and key.
nav::ShortRangeConfig parse_short_range_config(const std::string& text, const std::string& file,
                                               const RobotConfig& robot);
// The robot's model with the clearance raised to the noise floor (the body's top where
// it was), and the file's mid_range section.
nav::MidRangeConfig parse_mid_range_config(const std::string& text, const std::string& file,
                                           const RobotConfig& robot);
nav::LongRangeConfig parse_long_range_config(const std::string& text, const std::string& file);

}  // namespace talus::platform
