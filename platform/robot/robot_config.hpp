#pragma once
// A robot: config/robots/NAME.yaml (kind, lidars, motion limits) and the URDF beside it
// (body, contacts, sensor mounts; see robot_model.hpp). The body dimensions below are the
// URDF's, or the YAML's `body` box when the URDF has no chassis collision.
#include <optional>
#include <string>
#include <vector>

#include "drivers/lidar_model.hpp"
#include "drivers/rigid_transform.hpp"
#include "platform/config/can_config.hpp"
#include "platform/robot/robot_model.hpp"

namespace talus::platform {

enum class PlatformKind { kSkidSteer, kTracked, kAckermann, kLegged };
const char* to_string(PlatformKind kind) noexcept;

struct LidarMount {
  std::string frame;  // the URDF link of the sensor's optical centre
  drivers::LidarModel model;
  drivers::RigidTransform base_from_sensor;  // through the URDF's joint chain
  std::uint8_t min_intensity = 0;  // dimmer echoes (dust, fog) are dropped at ingest
};

struct RobotConfig {
  std::string name;
  PlatformKind kind = PlatformKind::kSkidSteer;
  RobotModel model;
  std::vector<LidarMount> lidars;
  // From the model: the footprint, the chassis' height above its clearance, the wheels.
  double length_m = 0, width_m = 0, height_m = 0, ground_clearance_m = 0;
  double wheel_radius_m = 0, track_width_m = 0, wheelbase_m = 0;
  // Skid-steer and tracked: the effective track width over the geometric one (skid in turns).
  double track_width_factor = 1.0;
  double max_speed_mps = 0, max_accel_mps2 = 0, max_yaw_rate_radps = 0;
  double max_tilt_rad = 0, max_step_m = 0, min_turn_radius_m = 0;
  // The drives reach the top yaw rate from standing in a quarter of a second.
  double max_yaw_accel_radps2() const noexcept { return 4 * max_yaw_rate_radps; }
  bool stair_mode = false;  // settle on the contact envelopes (nav/settling.hpp): tracks on stairs
  std::optional<CanConfig> can;  // its CiA 402 drives; none for a legged robot (body velocity over UDP)
  std::string text;  // the YAML as written, for log headers
  std::string file;
};

// The URDF file the robot's YAML names (`urdf:`, relative to the YAML's directory).
// Throws ConfigException naming file, line and key.
std::string robot_urdf_path(const std::string& yaml_text, const std::string& yaml_file);

// Throws ConfigException naming file, line and key, in the YAML or in the URDF.
RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& yaml_file,
                               const std::string& urdf_text, const std::string& urdf_file);
// A robot's YAML and the URDF it names, as read from disk (for a run's log header).
struct RobotFiles {
  std::string yaml_file, yaml_text, urdf_file, urdf_text;
};
// `yaml_file`: a path; `urdf_override`, when not empty, replaces the YAML's `urdf`.
RobotFiles read_robot_files(const std::string& yaml_file, const std::string& urdf_override = "");
RobotConfig parse_robot_config(const RobotFiles& files);
// A built-in name (config/robots/NAME.yaml) or a path, with the URDF it names.
RobotConfig load_robot_config(const std::string& name_or_file);

}  // namespace talus::platform
