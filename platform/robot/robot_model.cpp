#include "platform/robot/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "platform/config/config_reader.hpp"
#include "platform/robot/mesh_bounds.hpp"
#include "platform/robot/urdf_attribute_check.hpp"

namespace talus::platform {
namespace {

using drivers::RigidTransform;
using drivers::Vector3;

// urdfdom reports through console_bridge; while it parses, its messages are kept for the
// error instead of going to stderr.
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const noexcept { return first_error_; }

 private:
  std::string first_error_;
};

RigidTransform to_transform(const urdf::Pose& pose) {
  double roll = 0, pitch = 0, yaw = 0;
  pose.rotation.getRPY(roll, pitch, yaw);
  return RigidTransform::from_pose({pose.position.x, pose.position.y, pose.position.z, roll, pitch, yaw});
}

// The line of `<link name="NAME"` (or joint), for errors about an element urdfdom read.
int line_of(const std::string& text, const std::string& element, const std::string& name) {
  const std::size_t at = text.find("<" + element + " name=\"" + name + "\"");
  return at == std::string::npos ? 0 : static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
}

Aabb bounds_of_box(const RigidTransform& base_from_shape, const Vector3& centre, const Vector3& size) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Aabb box{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3 p = base_from_shape.apply({centre.x + ((corner & 1) ? 0.5 : -0.5) * size.x,
                                             centre.y + ((corner & 2) ? 0.5 : -0.5) * size.y,
                                             centre.z + ((corner & 4) ? 0.5 : -0.5) * size.z});
    box.min_m = {std::min(box.min_m.x, p.x), std::min(box.min_m.y, p.y), std::min(box.min_m.z, p.z)};
    box.max_m = {std::max(box.max_m.x, p.x), std::max(box.max_m.y, p.y), std::max(box.max_m.z, p.z)};
  }
  return box;
}

void grow(Aabb& into, const Aabb& box) {
  into.min_m = {std::min(into.min_m.x, box.min_m.x), std::min(into.min_m.y, box.min_m.y),
                std::min(into.min_m.z, box.min_m.z)};
  into.max_m = {std::max(into.max_m.x, box.max_m.x), std::max(into.max_m.y, box.max_m.y),
                std::max(into.max_m.z, box.max_m.z)};
}

std::string resolve_mesh(const std::string& filename, const std::string& urdf_file) {
  constexpr std::string_view kFileScheme = "file://";
  std::string path = filename;
  if (path.rfind(kFileScheme, 0) == 0) path = path.substr(kFileScheme.size());
  if (std::filesystem::path(path).is_relative()) {
    path = (std::filesystem::path(urdf_file).parent_path() / path).string();
  }
  return path;
}

bool is_moving(const urdf::Joint& joint) {
  return joint.type != urdf::Joint::FIXED;
}

const char* joint_type(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, const std::string& text, const std::string& file,
               const RobotModelOptions& options)
      : urdf_(urdf), text_(text), file_(file), options_(options) {}

  RobotModel build() {
    model_.name = urdf_.getName();
    model_.file = file_;
    model_.root_link = urdf_.getRoot()->name;
    choose_base_link();
    place_links(urdf_.getRoot(), RigidTransform{});
    base_from_root_ = root_from_link_.at(model_.base_link).inverse();
    mark_chassis_links();
    for (const auto& [name, link] : urdf_.links_) add_collisions(*link);
    settle_on_contacts();
    find_footprint();
    for (const NamedLink& frame : options_.sensor_frames) add_sensor(frame);
    return model_;
  }

 private:
  [[noreturn]] void fail(const rt::SourceLocation& where, const std::string& key, const std::string& message) const {
    throw ConfigException({where, key, message});
  }
  [[noreturn]] void fail_in_urdf(const std::string& element, const std::string& name, const std::string& key,
                                 const std::string& message) const {
    fail({file_, line_of(text_, element, name)}, element + " " + name + (key.empty() ? "" : ": " + key), message);
  }

  void choose_base_link() {
    if (options_.base_link) {
      if (!urdf_.getLink(options_.base_link->name)) {
        fail(options_.base_link->where, "base_link",
             "no link '" + options_.base_link->name + "' in " + file_ + " (its root is '" + urdf_.getRoot()->name + "')");
      }
      model_.base_link = options_.base_link->name;
    } else {
      model_.base_link = urdf_.getLink("base_link") ? std::string("base_link") : urdf_.getRoot()->name;
    }
  }

  void place_links(const urdf::LinkConstSharedPtr& link, const RigidTransform& root_from_link) {
    root_from_link_[link->name] = root_from_link;
    for (const auto& joint : link->child_joints) {
      model_.joints.push_back({joint->name, joint_type(*joint), joint->parent_link_name, joint->child_link_name});
      const auto child = urdf_.getLink(joint->child_link_name);
      place_links(child, root_from_link * to_transform(joint->parent_to_joint_origin_transform));
    }
  }

  // The base link and the links it hangs from by fixed joints up to the root: the chassis.
  // Each link's `fixed_to_base`: no moving joint between it and the base link.
  void mark_chassis_links() {
    for (auto link = urdf_.getLink(model_.base_link); link; link = link->getParent()) {
      chassis_links_.push_back(link->name);
      if (link->parent_joint && is_moving(*link->parent_joint)) break;
    }
  }

  bool on_chassis(const std::string& link) const {
    return std::find(chassis_links_.begin(), chassis_links_.end(), link) != chassis_links_.end();
  }

  // No moving joint on the path from the base link (or from the root, for links above it).
  bool fixed_to_base(const urdf::Link& link) const {
    for (const urdf::Link* l = &link; l->parent_joint; l = l->getParent().get()) {
      if (l->name == model_.base_link) return true;
      if (is_moving(*l->parent_joint)) return false;
    }
    return true;
  }

  void add_collisions(const urdf::Link& link) {
    const RigidTransform base_from_link = base_from_root_ * root_from_link_.at(link.name);
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      const RigidTransform base_from_shape = base_from_link * to_transform(collision->origin);
      const urdf::Geometry& geometry = *collision->geometry;
      const bool moving = link.parent_joint && is_moving(*link.parent_joint);
      if (geometry.type == urdf::Geometry::CYLINDER && moving) {
        add_wheel(link, base_from_shape, static_cast<const urdf::Cylinder&>(geometry));
      } else if (geometry.type == urdf::Geometry::SPHERE && !fixed_to_base(link)) {
        const double r = static_cast<const urdf::Sphere&>(geometry).radius;
        const Vector3 centre = base_from_shape.apply({0, 0, 0});
        model_.contacts.push_back({ContactPoint::Kind::kFoot, link.name, {centre.x, centre.y, centre.z - r}, r, 0.0});
      } else {
        add_shape(link, base_from_shape, geometry);
      }
    }
  }

  void add_wheel(const urdf::Link& link, const RigidTransform& base_from_shape, const urdf::Cylinder& cylinder) {
    const Vector3 centre = base_from_shape.apply({0, 0, 0});
    const Vector3 axis = base_from_shape.rotate({0, 0, 1});
    // The lowest point of a cylinder: its rim below the axis, and the half length along a
    // tilted axis.
    const double drop = cylinder.radius * std::sqrt(std::max(0.0, 1.0 - axis.z * axis.z)) +
                        0.5 * cylinder.length * std::abs(axis.z);
    model_.contacts.push_back(
        {ContactPoint::Kind::kWheel, link.name, {centre.x, centre.y, centre.z - drop}, cylinder.radius, cylinder.length});
  }

  void add_shape(const urdf::Link& link, const RigidTransform& base_from_shape, const urdf::Geometry& geometry) {
    BodyShape shape{};
    shape.link = link.name;
    shape.base_from_shape = base_from_shape;
    shape.on_chassis = on_chassis(link.name);
    Vector3 centre{};
    switch (geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& dim = static_cast<const urdf::Box&>(geometry).dim;
        shape.kind = BodyShape::Kind::kBox;
        shape.size_m = {dim.x, dim.y, dim.z};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(geometry);
        shape.kind = BodyShape::Kind::kCylinder;
        shape.size_m = {2 * c.radius, 2 * c.radius, c.length};
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double d = 2 * static_cast<const urdf::Sphere&>(geometry).radius;
        shape.kind = BodyShape::Kind::kSphere;
        shape.size_m = {d, d, d};
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        const std::string path = resolve_mesh(mesh.filename, file_);
        std::string error;
        const auto bounds = stl_bounds(path, error);
        if (!bounds) fail_in_urdf("link", link.name, "collision mesh", "'" + path + "': " + error);
        shape.kind = BodyShape::Kind::kMesh;
        shape.size_m = {(bounds->max_m.x - bounds->min_m.x) * mesh.scale.x, (bounds->max_m.y - bounds->min_m.y) * mesh.scale.y,
                        (bounds->max_m.z - bounds->min_m.z) * mesh.scale.z};
        centre = {0.5 * (bounds->max_m.x + bounds->min_m.x) * mesh.scale.x,
                  0.5 * (bounds->max_m.y + bounds->min_m.y) * mesh.scale.y,
                  0.5 * (bounds->max_m.z + bounds->min_m.z) * mesh.scale.z};
        shape.base_from_shape = base_from_shape * RigidTransform::from_pose({centre.x, centre.y, centre.z, 0, 0, 0});
        centre = {};
        break;
      }
    }
    shape.bounds = bounds_of_box(shape.base_from_shape, centre, shape.size_m);
    model_.shapes.push_back(shape);
  }

  // Lift everything so that the lowest contact stands on z = 0.
  void settle_on_contacts() {
    if (model_.contacts.empty()) {
      fail({file_, line_of(text_, "robot", model_.name)}, "robot " + model_.name,
           "no wheel or foot contacts: a wheel is a cylinder on a continuous or revolute joint, a foot a sphere on "
           "a moving link");
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (const ContactPoint& c : model_.contacts) lowest = std::min(lowest, c.base_m.z);
    model_.base_link_height_m = -lowest;
    const RigidTransform lift = RigidTransform::from_pose({0, 0, -lowest, 0, 0, 0});
    base_from_root_ = lift * base_from_root_;
    for (ContactPoint& c : model_.contacts) c.base_m.z -= lowest;
    for (BodyShape& s : model_.shapes) {
      s.base_from_shape = lift * s.base_from_shape;
      s.bounds.min_m.z -= lowest;
      s.bounds.max_m.z -= lowest;
    }
  }

  // The chassis' extent, widened in plan by the wheels and feet.
  void find_footprint() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Aabb chassis{{inf, inf, inf}, {-inf, -inf, -inf}};
    std::string links;
    for (const BodyShape& s : model_.shapes) {
      if (s.on_chassis) grow(chassis, s.bounds);
    }
    for (const std::string& l : chassis_links_) links += (links.empty() ? "" : ", ") + l;
    model_.footprint_from_urdf = chassis.min_m.x <= chassis.max_m.x;
    if (!model_.footprint_from_urdf) {
      if (!options_.fallback) {
        fail({file_, line_of(text_, "link", model_.base_link)}, "link " + model_.base_link,
             "no collision geometry on the chassis (" + links + "): give the body box in the robot's YAML");
      }
      // Centred over the contacts: a base link may sit on an axle rather than mid-body.
      const FallbackFootprint& f = *options_.fallback;
      double x_sum = 0, y_sum = 0;
      for (const ContactPoint& c : model_.contacts) {
        x_sum += c.base_m.x;
        y_sum += c.base_m.y;
      }
      const double n = static_cast<double>(model_.contacts.size());
      const Vector3 centre{x_sum / n, y_sum / n, 0};
      chassis = {{centre.x - 0.5 * f.length_m, centre.y - 0.5 * f.width_m, f.ground_clearance_m},
                 {centre.x + 0.5 * f.length_m, centre.y + 0.5 * f.width_m, f.ground_clearance_m + f.height_m}};
      model_.notes.push_back("no collision geometry on the chassis (" + links + "): the footprint comes from " +
                             f.where.file + ":" + std::to_string(f.where.line));
    } else if (options_.fallback) {
      model_.notes.push_back("the body box of " + options_.fallback->where.file + ":" +
                             std::to_string(options_.fallback->where.line) +
                             " is not used: the URDF's chassis collision gives the footprint");
    }
    for (const ContactPoint& c : model_.contacts) {
      // Wheels turn about y: their radius reaches fore and aft, half their width sideways.
      const double along_y = c.kind == ContactPoint::Kind::kWheel ? 0.5 * c.width_m : c.radius_m;
      chassis.min_m.x = std::min(chassis.min_m.x, c.base_m.x - c.radius_m);
      chassis.max_m.x = std::max(chassis.max_m.x, c.base_m.x + c.radius_m);
      chassis.min_m.y = std::min(chassis.min_m.y, c.base_m.y - along_y);
      chassis.max_m.y = std::max(chassis.max_m.y, c.base_m.y + along_y);
    }
    model_.chassis = chassis;
  }

  void add_sensor(const NamedLink& frame) {
    auto link = urdf_.getLink(frame.name);
    if (!link) fail(frame.where, "frame", "no link '" + frame.name + "' in " + file_);
    SensorMount mount{frame.name, {}, base_from_root_ * root_from_link_.at(frame.name)};
    for (auto l = link; l->name != model_.base_link; l = l->getParent()) {
      if (!l->parent_joint) {
        fail(frame.where, "frame", "link '" + frame.name + "' is not below the base link '" + model_.base_link + "'");
      }
      if (is_moving(*l->parent_joint)) {
        fail_in_urdf("joint", l->parent_joint->name, "type",
                     "moves, and carries the sensor frame '" + frame.name + "': a sensor needs a fixed mount");
      }
      mount.joints.insert(mount.joints.begin(), l->parent_joint->name);
    }
    model_.sensors.push_back(std::move(mount));
  }

  const urdf::ModelInterface& urdf_;
  const std::string& text_;
  const std::string& file_;
  const RobotModelOptions& options_;
  RobotModel model_;
  std::map<std::string, RigidTransform> root_from_link_;
  RigidTransform base_from_root_;
  std::vector<std::string> chassis_links_;
};

}  // namespace

const char* to_string(BodyShape::Kind kind) noexcept {
  switch (kind) {
    case BodyShape::Kind::kBox: return "box";
    case BodyShape::Kind::kCylinder: return "cylinder";
    case BodyShape::Kind::kSphere: return "sphere";
    case BodyShape::Kind::kMesh: return "mesh";
  }
  return "?";
}

const SensorMount* RobotModel::sensor(const std::string& frame) const noexcept {
  for (const SensorMount& s : sensors) {
    if (s.frame == frame) return &s;
  }
  return nullptr;
}

RobotModel read_robot_model(const std::string& urdf_text, const std::string& urdf_file,
                            const RobotModelOptions& options) {
  check_urdf_attributes(urdf_text, urdf_file);
  urdf::ModelInterfaceSharedPtr urdf;
  std::string urdf_error;
  {
    CapturedLog log;
    urdf = urdf::parseURDF(urdf_text);
    urdf_error = log.first_error();
  }
  if (!urdf) {
    throw ConfigException({{urdf_file, 0}, "urdf", urdf_error.empty() ? "urdfdom could not read it" : urdf_error});
  }
  return ModelBuilder(*urdf, urdf_text, urdf_file, options).build();
}

}  // namespace talus::platform
