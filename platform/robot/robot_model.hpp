#pragma once
// What Talus believes about a robot's body, derived from its URDF (read with urdfdom) at
// zero joint positions: the chassis footprint and ground clearance, every collision shape
// (meshes reduced to their bounding boxes), the wheel and foot contacts, and the mount of
// each sensor frame through its joint chain.
//
// Base frame: REP-103 axes of the URDF's base link, origin on the ground under the base
// link's origin, the ground being the lowest contact (wheel or foot bottom).
#include <optional>
#include <string>
#include <vector>

#include "drivers/rigid_transform.hpp"
#include "rt/schedule.hpp"

namespace talus::platform {

struct Aabb {
  drivers::Vector3 min_m, max_m;
};

struct BodyShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind;
  std::string link;
  drivers::RigidTransform base_from_shape;
  // Box: its sides. Cylinder: diameter, diameter, length (along its z). Sphere: diameter
  // three times. Mesh: the sides of its bounding box, centred on base_from_shape.
  drivers::Vector3 size_m;
  Aabb bounds;  // in the base frame
  bool on_chassis;  // on the base link or the fixed chain from the root to it
};
const char* to_string(BodyShape::Kind kind) noexcept;

struct ContactPoint {
  enum class Kind { kWheel, kFoot };
  Kind kind;
  std::string link;
  drivers::Vector3 base_m;  // the lowest point of the wheel or foot, in the base frame
  double radius_m;
  double width_m;  // wheel width; 0 for a foot
};

struct SensorMount {
  std::string frame;
  std::vector<std::string> joints;  // from the base link down to the frame
  drivers::RigidTransform base_from_sensor;
};

// The chassis box the robot's YAML gives for a URDF without chassis collision, centred
// over the contacts.
struct FallbackFootprint {
  double length_m, width_m, height_m, ground_clearance_m;
  rt::SourceLocation where;
};

// A link name the robot's YAML gives, with where it gives it (for the error if absent).
struct NamedLink {
  std::string name;
  rt::SourceLocation where;
};

struct RobotModelOptions {
  std::optional<NamedLink> base_link;  // absent: "base_link" if present, else the root
  std::vector<NamedLink> sensor_frames;  // each must be a link below the base link
  std::optional<FallbackFootprint> fallback;
};

struct JointInfo {
  std::string name, type, parent, child;
};

struct RobotModel {
  std::string name;  // the URDF's robot name
  std::string root_link;
  std::vector<JointInfo> joints;  // in the file's tree order, parents first
  std::string file;
  std::string base_link;
  double base_link_height_m = 0;  // the base link's origin above the ground
  bool footprint_from_urdf = false;
  Aabb chassis;                    // the footprint and the chassis' vertical extent
  std::vector<BodyShape> shapes;   // every collision shape except the contacts
  std::vector<ContactPoint> contacts;
  std::vector<SensorMount> sensors;  // in RobotModelOptions::sensor_frames order
  std::vector<std::string> notes;    // what a user should know about the derivation

  double length_m() const noexcept { return chassis.max_m.x - chassis.min_m.x; }
  double width_m() const noexcept { return chassis.max_m.y - chassis.min_m.y; }
  double ground_clearance_m() const noexcept { return chassis.min_m.z; }
  const SensorMount* sensor(const std::string& frame) const noexcept;
};

// Throws ConfigException naming the file, the line, the link or joint and the attribute:
// malformed XML, numbers that do not parse (an unexpanded xacro `$(…)` among them), a base
// link or sensor frame that is not there, a sensor on a moving joint, an unreadable
// collision mesh, no contacts, no chassis collision and no fallback.
RobotModel read_robot_model(const std::string& urdf_text, const std::string& urdf_file,
                            const RobotModelOptions& options);

}  // namespace talus::platform
