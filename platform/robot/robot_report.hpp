#pragma once
// `talus robot-info`: what Talus derives from a URDF (and the robot's YAML), as text a
// person checks before driving — the tree as check_urdf prints it, then the footprint,
// clearance, body shapes, contacts and sensor mounts in the base frame.
#include <string>

#include "platform/robot/robot_config.hpp"
#include "platform/robot/robot_model.hpp"

namespace talus::platform {

std::string describe_robot_model(const RobotModel& model);
// The model, then the YAML's lidars and limits.
std::string describe_robot(const RobotConfig& robot);

}  // namespace talus::platform
