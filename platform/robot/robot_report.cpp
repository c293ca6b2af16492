#include "platform/robot/robot_report.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <numbers>

namespace talus::platform {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

[[gnu::format(printf, 2, 3)]] void print(std::string& out, const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out += line;
}

void print_tree(std::string& out, const RobotModel& model, const std::string& link, int depth) {
  for (const JointInfo& joint : model.joints) {
    if (joint.parent != link) continue;
    print(out, "%*s%s  [%s, %s]\n", 2 + 2 * depth, "", joint.child.c_str(), joint.name.c_str(), joint.type.c_str());
    print_tree(out, model, joint.child, depth + 1);
  }
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : separator) + n;
  return text;
}

}  // namespace

std::string describe_robot_model(const RobotModel& m) {
  std::string out;
  print(out, "robot '%s' from %s\n", m.name.c_str(), m.file.c_str());
  print(out, "tree (%zu joints):\n  %s\n", m.joints.size(), m.root_link.c_str());
  print_tree(out, m, m.root_link, 1);
  print(out, "base link: %s, its origin %.3f m above the ground (the lowest contact, all joints at zero)\n",
        m.base_link.c_str(), m.base_link_height_m);
  print(out, "base frame: the base link's axes, origin on the ground below it; all figures below in it, metres\n");
  print(out, "footprint: %.3f x %.3f m (x %.3f .. %.3f, y %.3f .. %.3f), %s, widened by the contacts\n", m.length_m(),
        m.width_m(), m.chassis.min_m.x, m.chassis.max_m.x, m.chassis.min_m.y, m.chassis.max_m.y,
        m.footprint_from_urdf ? "from the chassis collision" : "from the robot's YAML");
  print(out, "ground clearance: %.3f m; chassis top %.3f m\n", m.ground_clearance_m(), m.chassis.max_m.z);
  print(out, "body shapes (%zu):\n", m.shapes.size());
  for (const BodyShape& s : m.shapes) {
    const drivers::Pose3 p = s.base_from_shape.to_pose();
    print(out, "  %-8s %-22s %.3f x %.3f x %.3f at (%.3f, %.3f, %.3f); z %.3f .. %.3f%s\n", to_string(s.kind),
          s.link.c_str(), s.size_m.x, s.size_m.y, s.size_m.z, p.x_m, p.y_m, p.z_m, s.bounds.min_m.z, s.bounds.max_m.z,
          s.on_chassis ? "  chassis" : "");
  }
  print(out, "contacts (%zu):\n", m.contacts.size());
  for (const ContactPoint& c : m.contacts) {
    print(out, "  %-5s %-22s (%.3f, %.3f, %.3f)  radius %.3f", c.kind == ContactPoint::Kind::kWheel ? "wheel" : "foot",
          c.link.c_str(), c.base_m.x, c.base_m.y, c.base_m.z, c.radius_m);
    if (c.kind == ContactPoint::Kind::kWheel) print(out, "  width %.3f", c.width_m);
    out += "\n";
  }
  print(out, "sensor mounts (%zu):\n", m.sensors.size());
  if (m.sensors.empty()) out += "  (none: the robot's YAML names its sensor frames; give --robot)\n";
  for (const SensorMount& s : m.sensors) {
    const drivers::Pose3 p = s.base_from_sensor.to_pose();
    print(out, "  %-14s xyz (%.3f, %.3f, %.3f)  rpy (%.1f, %.1f, %.1f) deg  via %s\n", s.frame.c_str(), p.x_m, p.y_m,
          p.z_m, p.roll_rad * kDegPerRad, p.pitch_rad * kDegPerRad, p.yaw_rad * kDegPerRad,
          s.joints.empty() ? "(the base link itself)" : joined(s.joints, " > ").c_str());
  }
  for (const std::string& note : m.notes) print(out, "note: %s\n", note.c_str());
  return out;
}

std::string describe_robot(const RobotConfig& robot) {
  std::string out = describe_robot_model(robot.model);
  print(out, "platform '%s' (%s) from %s\n", robot.name.c_str(), to_string(robot.kind), robot.file.c_str());
  for (const LidarMount& lidar : robot.lidars) {
    const auto* first = lidar.model.elevation_deg.data();
    const auto [lowest, highest] = std::minmax_element(first, first + lidar.model.lasers);
    print(out, "  lidar %-14s %s, %zu beams (%.1f .. %.1f deg), echoes under intensity %u dropped\n",
          lidar.frame.c_str(), std::string(lidar.model.name).c_str(), lidar.model.lasers, *lowest, *highest,
          unsigned{lidar.min_intensity});
  }
  print(out, "  wheel radius %.3f m, track width %.3f m, wheelbase %.3f m (from the contacts)\n", robot.wheel_radius_m,
        robot.track_width_m, robot.wheelbase_m);
  print(out,
        "  limits: speed %.2f m/s, acceleration %.2f m/s^2, yaw rate %.0f deg/s, tilt %.0f deg, step %.2f m, "
        "turn radius %.2f m\n",
        robot.max_speed_mps, robot.max_accel_mps2, robot.max_yaw_rate_radps * kDegPerRad, robot.max_tilt_rad * kDegPerRad,
        robot.max_step_m, robot.min_turn_radius_m);
  if (!robot.can) {
    print(out, "  no CAN drives%s\n", robot.kind == PlatformKind::kLegged ? " (legged: body velocity over UDP)" : "");
    return out;
  }
  const auto& master = robot.can->master;
  print(out, "  CAN bus %s, master node %u (heartbeat every %u ms)\n", robot.can->bus.c_str(), unsigned{master.master_node},
        unsigned{master.master_heartbeat_period_ms});
  for (std::size_t i = 0; i < master.drives.size(); ++i) {
    const auto& d = master.drives[i];
    const bool csv = d.mode == drivers::cia402::OperationMode::kCyclicSyncVelocity;
    print(out, "  drive %-12s node %3u  %-8s %s, %s, %.0f counts/rev, gear %g:1%s, heartbeat %u ms (lost after %u ms)\n",
          d.name.c_str(), unsigned{d.node}, to_string(robot.can->roles[i]), csv ? "cyclic sync velocity" : "profile velocity",
          std::string(drivers::cia402::to_string(d.units.velocity_unit)).c_str(), d.units.counts_per_motor_rev,
          d.units.gear_ratio, d.units.polarity < 0 ? ", reversed" : "", unsigned{d.heartbeat_period_ms},
          unsigned{d.heartbeat_timeout_ms});
  }
  return out;
}

}  // namespace talus::platform
