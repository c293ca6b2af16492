#pragma once
// The `can:` section of a robot's YAML: which bus its drives are on, the CiA 402
// master's timeouts and retries, and each drive with the wheel or track it turns.
//
//   can:
//     bus: virtual:husky           # socketcan:can0 on the robot, slcan:/dev/ttyACM0 on a bench
//     boot_timeout_ms: 2000        # optional knobs: see cia402_config.hpp for each default
//     drives:
//       - {name: left, node_id: 1, wheel: left, mode: cyclic_sync_velocity,
//          velocity_unit: rpm, counts_per_rev: 4096, gear_ratio: 50, polarity: 1}
#include <string>
#include <vector>

#include "drivers/cia402_config.hpp"
#include "platform/config/config_reader.hpp"

namespace talus::platform {

// What a drive turns, for the kinematics: a side of a skid-steer or tracked robot, or
// the traction motor of an Ackermann car.
enum class DriveRole { kLeft, kRight, kTraction };
const char* to_string(DriveRole role) noexcept;

struct CanConfig {
  std::string bus;  // a bus spec (drivers/can_bus_spec.hpp)
  drivers::cia402::MasterConfig master;  // its period is the CAN task's, set by the wiring
  std::vector<DriveRole> roles;          // one per master.drives entry
};

// `kind` is the robot's (skid_steer, tracked, ackermann): it decides which roles a drive
// may have and which must be present. Throws ConfigException naming file, line and key.
CanConfig parse_can_config(const ConfigReader& r, const YAML::Node& can, const std::string& kind);

}  // namespace talus::platform
