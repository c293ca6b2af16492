#include "platform/sim/fault_script.hpp"

#include <algorithm>
#include <string_view>

#include "platform/config/config_reader.hpp"

namespace talus::platform::sim {

namespace {
constexpr FaultKind kKinds[] = {FaultKind::kLidarSilent,  FaultKind::kLidarsSilent,  FaultKind::kDust,
                                FaultKind::kMud,          FaultKind::kOdometryJump,  FaultKind::kOdometryDrift,
                                FaultKind::kOdometryStop, FaultKind::kHeartbeatLost, FaultKind::kDriveFault,
                                FaultKind::kBusOff,       FaultKind::kCanDrop,       FaultKind::kTaskOverrun,
                                FaultKind::kObstacle};
}  // namespace

const char* to_string(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::kLidarSilent: return "lidar_silent";
    case FaultKind::kLidarsSilent: return "lidars_silent";
    case FaultKind::kDust: return "dust";
    case FaultKind::kMud: return "mud";
    case FaultKind::kOdometryJump: return "odometry_jump";
    case FaultKind::kOdometryDrift: return "odometry_drift";
    case FaultKind::kOdometryStop: return "odometry_stop";
    case FaultKind::kHeartbeatLost: return "heartbeat_lost";
    case FaultKind::kDriveFault: return "drive_fault";
    case FaultKind::kBusOff: return "bus_off";
    case FaultKind::kCanDrop: return "can_drop";
    case FaultKind::kTaskOverrun: return "task_overrun";
    case FaultKind::kObstacle: return "obstacle";
  }
  return "?";
}

std::vector<Fault> parse_fault_script(const std::string& text, const std::string& file, const RobotConfig& robot,
                                      const std::vector<std::string>& tasks) {
  std::vector<Fault> faults;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return faults;
  const ConfigReader r(text, file);
  r.allow_only(r.root(), "", {"faults"});
  const YAML::Node list = r.sequence(r.root(), "faults", "");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string at = "faults[" + std::to_string(i) + "]";
    if (!n.IsMap()) r.fail(n, at, "a fault is {at_s: T, fault: KIND, ...}");
    Fault f;
    const std::string kind = r.required<std::string>(n, "fault", at);
    const auto* found = std::find_if(std::begin(kKinds), std::end(kKinds), [&](FaultKind k) { return kind == to_string(k); });
    if (found == std::end(kKinds)) {
      r.fail(n["fault"], at + ".fault",
             "'" + kind + "': lidar_silent, lidars_silent, dust, mud, odometry_jump, odometry_drift, odometry_stop, "
             "heartbeat_lost, drive_fault, bus_off, can_drop, task_overrun or obstacle");
    }
    f.kind = *found;
    f.at_s = r.required_in_range<double>(n, "at_s", at, 0.0, 1e6);
    const auto lasting = [&] { f.for_s = r.required_in_range<double>(n, "for_s", at, 0.001, 1e6); };
    const auto estimator = [&] {
      const std::string source = r.required<std::string>(n, "source", at);
      if (source != "lio" && source != "vio") r.fail(n["source"], at + ".source", "'" + source + "': lio or vio");
      f.source = source == "lio" ? FaultedEstimator::kLio : FaultedEstimator::kVio;
    };
    // A drive by its node; without one, the robot's first (none for a legged robot).
    const auto drive = [&] {
      if (!n["node"]) {
        f.node = robot.can && !robot.can->master.drives.empty() ? robot.can->master.drives.front().node : 0;
        return;
      }
      f.node = static_cast<std::uint8_t>(r.required_in_range<std::uint32_t>(n, "node", at, 1, 127));
      if (!robot.can || std::none_of(robot.can->master.drives.begin(), robot.can->master.drives.end(),
                                     [&](const auto& d) { return d.node == f.node; })) {
        r.fail(n["node"], at + ".node", "the robot has no CAN drive with node " + std::to_string(f.node));
      }
    };
    switch (f.kind) {
      case FaultKind::kLidarSilent:
        r.allow_only(n, at, {"at_s", "fault", "for_s", "lidar"});
        lasting();
        if (!n["lidar"]) {
          f.lidar = robot.lidars.size() > 1 ? 0 : Fault::kNoLidar;  // one of two, where there are two
          break;
        }
        f.lidar = r.required<std::size_t>(n, "lidar", at);
        if (f.lidar >= robot.lidars.size()) {
          r.fail(n["lidar"], at + ".lidar",
                 "the robot has " + std::to_string(robot.lidars.size()) + " lidar(s), numbered from 0");
        }
        break;
      case FaultKind::kLidarsSilent:
      case FaultKind::kBusOff:
        r.allow_only(n, at, {"at_s", "fault", "for_s"});
        lasting();
        break;
      case FaultKind::kDust:
        r.allow_only(n, at, {"at_s", "fault", "for_s", "radius_m", "density"});
        lasting();
        f.radius_m = r.required_in_range<double>(n, "radius_m", at, 0.1, 1000.0);
        f.density = r.required_in_range<double>(n, "density", at, 0.0, 10.0);
        break;
      case FaultKind::kMud:
        r.allow_only(n, at, {"at_s", "fault", "radius_m", "slip", "sink_mps"});
        f.for_s = 1e9;
        f.radius_m = r.required_in_range<double>(n, "radius_m", at, 0.1, 1000.0);
        f.slip = r.required_in_range<double>(n, "slip", at, 0.0, 1.0);
        f.sink_mps = r.required_in_range<double>(n, "sink_mps", at, 0.0, 1.0);
        break;
      case FaultKind::kOdometryJump:
        r.allow_only(n, at, {"at_s", "fault", "source", "m"});
        estimator();
        f.for_s = 1e9;
        f.m = r.required_in_range<double>(n, "m", at, -1000.0, 1000.0);
        break;
      case FaultKind::kOdometryDrift:
        r.allow_only(n, at, {"at_s", "fault", "source", "mps", "for_s"});
        estimator();
        lasting();
        f.mps = r.required_in_range<double>(n, "mps", at, -100.0, 100.0);
        break;
      case FaultKind::kOdometryStop:
        r.allow_only(n, at, {"at_s", "fault", "source", "for_s"});
        estimator();
        lasting();
        break;
      case FaultKind::kHeartbeatLost:
        r.allow_only(n, at, {"at_s", "fault", "node", "for_s"});
        drive();
        lasting();
        break;
      case FaultKind::kDriveFault:
        r.allow_only(n, at, {"at_s", "fault", "node", "code"});
        drive();
        f.code = static_cast<std::uint16_t>(r.in_range<std::uint32_t>(n, "code", at, r.optional<std::uint32_t>(n, "code", at, 0x2310), 0, 0xFFFF));
        break;
      case FaultKind::kCanDrop:
        r.allow_only(n, at, {"at_s", "fault", "fraction", "for_s"});
        lasting();
        f.fraction = r.required_in_range<double>(n, "fraction", at, 0.0, 1.0);
        break;
      case FaultKind::kTaskOverrun:
        r.allow_only(n, at, {"at_s", "fault", "task", "us", "for_s"});
        lasting();
        f.task = r.required<std::string>(n, "task", at);
        if (std::find(tasks.begin(), tasks.end(), f.task) == tasks.end()) {
          r.fail(n["task"], at + ".task", "'" + f.task + "' is not a task of the schedule");
        }
        f.us = r.required_in_range<std::uint32_t>(n, "us", at, 1, 10'000'000);
        break;
      case FaultKind::kObstacle:
        r.allow_only(n, at, {"at_s", "fault", "ahead_m", "width_m", "height_m", "thickness_m"});
        f.for_s = 1e9;
        f.ahead_m = r.required_in_range<double>(n, "ahead_m", at, 0.0, 1000.0);
        f.width_m = r.required_in_range<double>(n, "width_m", at, 0.01, 1000.0);
        f.height_m = r.required_in_range<double>(n, "height_m", at, 0.01, 100.0);
        f.thickness_m = r.in_range<double>(n, "thickness_m", at, r.optional<double>(n, "thickness_m", at, 0.3), 0.01, 100.0);
        break;
    }
    faults.push_back(f);
  }
  std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
  return faults;
}

}  // namespace talus::platform::sim
