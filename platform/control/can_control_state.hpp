#pragma once
// What the CAN control task publishes each period (platform/control/can_control_task.hpp):
// the twist it commanded, what the drives' feedback says the robot does, and the drives'
// state. The odometry ingest reads it for Talus's wheel-inertial source.
#include <cstdint>

namespace talus::platform {

struct CanControlState {
  double speed_mps, yaw_rate_radps;                    // commanded, after the limits
  double measured_speed_mps, measured_yaw_rate_radps;  // from the drives' feedback
  double odometry_x_m, odometry_y_m, odometry_yaw_rad; // wheel odometry
  std::uint32_t stop_reasons;  // drivers::cia402::safety_reason bits
  std::uint32_t enabled;       // every drive in operation enabled
};

}  // namespace talus::platform
