#include "platform/robot/robot_config.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numbers>

#include "platform/config/config_reader.hpp"
#include "platform/config/lidar_model_config.hpp"
#include "platform/config/named_config.hpp"

namespace talus::platform {

const char* to_string(PlatformKind kind) noexcept {
  switch (kind) {
    case PlatformKind::kSkidSteer: return "skid_steer";
    case PlatformKind::kTracked: return "tracked";
    case PlatformKind::kAckermann: return "ackermann";
    case PlatformKind::kLegged: return "legged";
  }
  return "?";
}

namespace {

rt::SourceLocation where(const ConfigReader& r, const YAML::Node& node) { return {r.file(), r.line_of(node)}; }

// Wheel radius, track width and wheelbase from the contacts: the spread of their points.
void take_contacts(RobotConfig& c) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x_min = inf, x_max = -inf, y_min = inf, y_max = -inf;
  for (const ContactPoint& contact : c.model.contacts) {
    if (contact.kind == ContactPoint::Kind::kWheel) c.wheel_radius_m = std::max(c.wheel_radius_m, contact.radius_m);
    x_min = std::min(x_min, contact.base_m.x);
    x_max = std::max(x_max, contact.base_m.x);
    y_min = std::min(y_min, contact.base_m.y);
    y_max = std::max(y_max, contact.base_m.y);
  }
  c.track_width_m = y_max - y_min;
  c.wheelbase_m = x_max - x_min;
}

}  // namespace

std::string robot_urdf_path(const std::string& yaml_text, const std::string& yaml_file) {
  const ConfigReader r(yaml_text, yaml_file);
  const auto urdf = r.required<std::string>(r.root(), "urdf", "");
  return std::filesystem::path(urdf).is_absolute()
             ? urdf
             : (std::filesystem::path(yaml_file).parent_path() / urdf).lexically_normal().string();
}

RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& yaml_file,
                               const std::string& urdf_text, const std::string& urdf_file) {
  const ConfigReader r(yaml_text, yaml_file);
  const YAML::Node& root = r.root();
  r.allow_only(root, "", {"name", "kind", "urdf", "base_link", "body", "lidars", "limits", "settling", "can",
                          "track_width_factor"});
  RobotConfig c;
  c.text = yaml_text;
  c.file = yaml_file;
  c.name = r.required<std::string>(root, "name", "");
  const std::string kind = r.required<std::string>(root, "kind", "");
  bool known = false;
  for (PlatformKind k : {PlatformKind::kSkidSteer, PlatformKind::kTracked, PlatformKind::kAckermann,
                         PlatformKind::kLegged}) {
    if (kind == to_string(k)) {
      c.kind = k;
      known = true;
    }
  }
  if (!known) r.fail(root["kind"], "kind", "'" + kind + "' is not one of skid_steer, tracked, ackermann, legged");
  r.required<std::string>(root, "urdf", "");
  if (root["can"]) {
    if (c.kind == PlatformKind::kLegged) {
      r.fail(root["can"], "can", "a legged robot takes its body velocity from Talus over UDP, not from CAN drives");
    }
    c.can = parse_can_config(r, root["can"], kind);
  }

  RobotModelOptions options;
  if (root["base_link"]) options.base_link = NamedLink{r.required<std::string>(root, "base_link", ""), where(r, root["base_link"])};
  if (root["body"]) {
    const YAML::Node body = r.map(root, "body", "");
    r.allow_only(body, "body", {"length_m", "width_m", "height_m", "ground_clearance_m"});
    options.fallback = FallbackFootprint{r.required_in_range<double>(body, "length_m", "body", 0.05, 20.0), r.required_in_range<double>(body, "width_m", "body", 0.05, 20.0),
                                         r.required_in_range<double>(body, "height_m", "body", 0.01, 10.0),
                                         r.required_in_range<double>(body, "ground_clearance_m", "body", 0.0, 5.0), where(r, body)};
  }
  const YAML::Node lidars = r.sequence(root, "lidars", "");
  if (lidars.size() == 0) r.fail(lidars, "lidars", "a robot needs at least one lidar");
  for (std::size_t i = 0; i < lidars.size(); ++i) {
    const std::string path = "lidars[" + std::to_string(i) + "]";
    const YAML::Node lidar = lidars[i];
    if (!lidar.IsMap()) r.fail(lidar, path, "expected a map with frame and model");
    r.allow_only(lidar, path, {"frame", "model", "beams", "lowest_deg", "highest_deg", "min_intensity"});
    const auto frame = r.required<std::string>(lidar, "frame", path);
    for (const LidarMount& other : c.lidars) {
      if (other.frame == frame) r.fail(lidar["frame"], path + ".frame", "'" + frame + "' carries another lidar already");
    }
    const auto min_intensity = r.in_range<int>(lidar, "min_intensity", path,
                                               r.optional<int>(lidar, "min_intensity", path, 0), 0, 255);
    c.lidars.push_back({frame, parse_lidar_model(r, lidar, path), {}, static_cast<std::uint8_t>(min_intensity)});
    options.sensor_frames.push_back({frame, where(r, lidar["frame"])});
  }

  const auto settling = r.optional<std::string>(root, "settling", "", "average");
  if (settling != "average" && settling != "stair") {
    r.fail(root["settling"], "settling", "'" + settling + "' is not average or stair");
  }
  c.stair_mode = settling == "stair";
  c.track_width_factor = r.in_range<double>(root, "track_width_factor", "", r.optional<double>(root, "track_width_factor", "", 1.0), 1.0, 4.0);

  const YAML::Node limits = r.map(root, "limits", "");
  r.allow_only(limits, "limits", {"max_speed_mps", "max_accel_mps2", "max_yaw_rate_degps", "max_tilt_deg",
                                  "max_step_m", "min_turn_radius_m"});
  constexpr double kDeg = std::numbers::pi / 180.0;
  c.max_speed_mps = r.required_in_range<double>(limits, "max_speed_mps", "limits", 0.01, 100.0);
  c.max_accel_mps2 = r.required_in_range<double>(limits, "max_accel_mps2", "limits", 0.01, 100.0);
  c.max_yaw_rate_radps = r.required_in_range<double>(limits, "max_yaw_rate_degps", "limits", 1.0, 1000.0) * kDeg;
  c.max_tilt_rad = r.required_in_range<double>(limits, "max_tilt_deg", "limits", 1.0, 89.0) * kDeg;
  c.max_step_m = r.required_in_range<double>(limits, "max_step_m", "limits", 0.0, 5.0);
  c.min_turn_radius_m = r.required_in_range<double>(limits, "min_turn_radius_m", "limits", 0.0, 100.0);

  c.model = read_robot_model(urdf_text, urdf_file, options);
  for (LidarMount& lidar : c.lidars) lidar.base_from_sensor = c.model.sensor(lidar.frame)->base_from_sensor;
  c.length_m = c.model.length_m();
  c.width_m = c.model.width_m();
  c.ground_clearance_m = c.model.ground_clearance_m();
  c.height_m = c.model.chassis.max_m.z - c.model.chassis.min_m.z;
  take_contacts(c);
  return c;
}

RobotFiles read_robot_files(const std::string& yaml_file, const std::string& urdf_override) {
  RobotFiles files;
  files.yaml_file = yaml_file;
  files.yaml_text = read_config_text(yaml_file);
  files.urdf_file = urdf_override.empty() ? robot_urdf_path(files.yaml_text, yaml_file) : urdf_override;
  files.urdf_text = read_config_text(files.urdf_file);
  return files;
}

RobotConfig parse_robot_config(const RobotFiles& files) {
  return parse_robot_config(files.yaml_text, files.yaml_file, files.urdf_text, files.urdf_file);
}

RobotConfig load_robot_config(const std::string& name_or_file) {
  return parse_robot_config(read_robot_files(resolve_named_config("robots", name_or_file, "--platform")));
}

}  // namespace talus::platform
