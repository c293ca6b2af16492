#pragma once
// Faults injected into a simulated run (DESIGN.md §5, `talus sim --faults FILE`): at given
// times, in the devices and the world the simulator owns — never in Talus's own code — so
// that what Talus does about each is its own reaction. A YAML file:
//
//   faults:
//     - {at_s: 60, fault: lidar_silent, lidar: 1, for_s: 30}
//
// with, per fault:
//   lidar_silent    lidar `lidar` (the robot YAML's order) sends nothing for for_s; without
//                   `lidar`, one of two: the first of a robot's lidars if it has more than one
//   lidars_silent   no lidar sends anything for for_s
//   dust            a dust burst of `density` within radius_m of where the robot is, for for_s
//   mud             the ground within radius_m of where the robot is turns to mud (`slip`,
//                   sinking at `sink_mps`), for good
//   odometry_jump   estimator `source` (lio or vio) relocalises `m` to the robot's left
//   odometry_drift  `source` drifts to the robot's left at `mps` for for_s, and stays off
//   odometry_stop   `source` sends nothing for for_s
//   heartbeat_lost  drive `node` sends no heartbeat for for_s
//   drive_fault     drive `node` faults with error `code` (default 0x2310, over-current)
//   bus_off         the drives' bus is bus-off for for_s, however often the master restarts it
//   can_drop        each frame on the drives' bus is lost with probability `fraction`, for for_s
//   task_overrun    task `task` (the schedule's name) takes `us` longer in every instance
//                   for for_s: a real overrun, which the task health judges
//   obstacle        a wall `width_m` wide, `height_m` high and thickness_m (default 0.3)
//                   thick stands ahead_m in front of the robot, across its heading, for good:
//                   an obstacle that appears after the plans were made, or a dead end
// A drive fault without `node` is the robot's first drive's. A robot without CAN drives (the
// legged one) has nothing for the four drive and bus faults to act on, nor one with a single
// lidar for a lidar_silent without `lidar`: they are kept, and counted as not applicable
// (FaultInjector::not_applicable()). A lidar or node named that the robot lacks is an error.
// Parsed at start-up; the simulator applies it as time passes, allocation-free.
#include <cstdint>
#include <string>
#include <vector>

#include "platform/robot/robot_config.hpp"

namespace talus::platform::sim {

enum class FaultKind : std::uint8_t {
  kLidarSilent, kLidarsSilent, kDust, kMud, kOdometryJump, kOdometryDrift, kOdometryStop, kHeartbeatLost,
  kDriveFault, kBusOff, kCanDrop, kTaskOverrun, kObstacle,
};
const char* to_string(FaultKind kind) noexcept;

enum class FaultedEstimator : std::uint8_t { kLio, kVio };

struct Fault {
  double at_s = 0, for_s = 0;
  FaultKind kind = FaultKind::kLidarsSilent;
  static constexpr std::size_t kNoLidar = static_cast<std::size_t>(-1);
  std::size_t lidar = 0;  // lidar_silent; kNoLidar: not applicable
  FaultedEstimator source = FaultedEstimator::kLio;
  double m = 0, mps = 0;                          // odometry_jump, odometry_drift
  double radius_m = 0, density = 0, slip = 0, sink_mps = 0;  // dust, mud
  double fraction = 0;                            // can_drop
  std::uint8_t node = 0;                          // heartbeat_lost, drive_fault; 0: none
  std::uint16_t code = 0x2310;
  std::string task;                               // task_overrun
  std::uint32_t us = 0;
  double ahead_m = 0, width_m = 0, height_m = 0, thickness_m = 0;  // obstacle
  bool active_at(double t_s) const noexcept { return t_s >= at_s && t_s < at_s + for_s; }
};

// In time order. An empty text is no faults. Throws ConfigException naming file, line and
// key, a lidar or drive the robot does not have and a task not in `tasks` included.
std::vector<Fault> parse_fault_script(const std::string& text, const std::string& file, const RobotConfig& robot,
                                      const std::vector<std::string>& tasks);

}  // namespace talus::platform::sim
