#include "platform/config/can_config.hpp"

#include <array>
#include <utility>

#include "drivers/can_bus_spec.hpp"

namespace talus::platform {
namespace {

using namespace drivers::cia402;

template <class T, std::size_t N>
T choose(const ConfigReader& r, const YAML::Node& map, const std::string& key, const std::string& path,
         const std::array<std::pair<const char*, T>, N>& choices, T fallback) {
  if (!map[key]) return fallback;
  const auto text = r.required<std::string>(map, key, path);
  std::string names;
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
    names += names.empty() ? name : std::string(", ") + name;
  }
  r.fail(map[key], ConfigReader::join(path, key), "'" + text + "' is not one of " + names);
}

constexpr std::array<std::pair<const char*, OperationMode>, 2> kModes{{
    {"cyclic_sync_velocity", OperationMode::kCyclicSyncVelocity}, {"profile_velocity", OperationMode::kProfileVelocity}}};
constexpr std::array<std::pair<const char*, VelocityUnit>, 3> kUnits{{
    {"rpm", VelocityUnit::kRpm}, {"0.1rpm", VelocityUnit::kDeciRpm}, {"counts_per_s", VelocityUnit::kCountsPerSecond}}};
constexpr std::array<std::pair<const char*, AbortConnectionOption>, 4> kAbortOptions{{
    {"no_action", AbortConnectionOption::kNoAction}, {"fault", AbortConnectionOption::kFault},
    {"disable_voltage", AbortConnectionOption::kDisableVoltage}, {"quick_stop", AbortConnectionOption::kQuickStop}}};
constexpr std::array<std::pair<const char*, DriveRole>, 3> kRoles{{
    {"left", DriveRole::kLeft}, {"right", DriveRole::kRight}, {"traction", DriveRole::kTraction}}};

std::int64_t milliseconds_ns(const ConfigReader& r, const YAML::Node& map, const std::string& key, const std::string& path,
                             std::int64_t fallback_ns, int low_ms, int high_ms) {
  const int ms = r.in_range<int>(map, key, path, r.optional<int>(map, key, path, static_cast<int>(fallback_ns / 1'000'000)), low_ms, high_ms);
  return std::int64_t{ms} * 1'000'000;
}

std::uint16_t milliseconds_u16(const ConfigReader& r, const YAML::Node& map, const std::string& key, const std::string& path,
                               std::uint16_t fallback, int low_ms) {
  return static_cast<std::uint16_t>(r.in_range<int>(map, key, path, r.optional<int>(map, key, path, fallback), low_ms, 65535));
}

DriveConfig parse_drive(const ConfigReader& r, const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) r.fail(node, path, "expected a map with name, node_id and wheel");
  r.allow_only(node, path, {"name", "node_id", "wheel", "mode", "velocity_unit", "counts_per_rev", "gear_ratio",
                            "polarity", "heartbeat_period_ms", "heartbeat_timeout_ms", "master_timeout_ms", "on_master_lost"});
  DriveConfig d;
  d.name = r.required<std::string>(node, "name", path);
  d.node = static_cast<drivers::canopen::NodeId>(r.required_in_range<int>(node, "node_id", path, 1, 127));
  d.mode = choose(r, node, "mode", path, kModes, d.mode);
  d.units.velocity_unit = choose(r, node, "velocity_unit", path, kUnits, d.units.velocity_unit);
  d.units.counts_per_motor_rev = r.required_in_range<double>(node, "counts_per_rev", path, 1.0, 1e9);
  d.units.gear_ratio = r.required_in_range<double>(node, "gear_ratio", path, 1e-3, 1e6);
  d.units.polarity = r.optional<int>(node, "polarity", path, 1);
  if (d.units.polarity != 1 && d.units.polarity != -1) r.fail(node["polarity"], path + ".polarity", "must be 1 or -1");
  d.heartbeat_period_ms = milliseconds_u16(r, node, "heartbeat_period_ms", path, d.heartbeat_period_ms, 1);
  d.heartbeat_timeout_ms = milliseconds_u16(r, node, "heartbeat_timeout_ms", path, d.heartbeat_timeout_ms, 1);
  if (d.heartbeat_timeout_ms <= d.heartbeat_period_ms) {
    r.fail(node["heartbeat_timeout_ms"] ? node["heartbeat_timeout_ms"] : node, path + ".heartbeat_timeout_ms",
           "must exceed heartbeat_period_ms (" + std::to_string(d.heartbeat_period_ms) + ")");
  }
  d.master_timeout_ms = milliseconds_u16(r, node, "master_timeout_ms", path, d.master_timeout_ms, 1);
  d.on_master_lost = choose(r, node, "on_master_lost", path, kAbortOptions, d.on_master_lost);
  return d;
}

}  // namespace

const char* to_string(DriveRole role) noexcept {
  switch (role) {
    case DriveRole::kLeft: return "left";
    case DriveRole::kRight: return "right";
    case DriveRole::kTraction: return "traction";
  }
  return "?";
}

CanConfig parse_can_config(const ConfigReader& r, const YAML::Node& can, const std::string& kind) {
  if (!can.IsMap()) r.fail(can, "can", "expected a map with bus and drives");
  r.allow_only(can, "can", {"bus", "master_node_id", "heartbeat_period_ms", "boot_timeout_ms", "boot_attempts",
                            "sdo_timeout_ms", "sdo_retries", "enable_timeout_ms", "enable_attempts", "fault_resets",
                            "node_resets", "drives"});
  CanConfig c;
  c.bus = r.required<std::string>(can, "bus", "can");
  if (std::string error; !drivers::parse_can_bus_spec(c.bus, error)) r.fail(can["bus"], "can.bus", error);
  MasterConfig& m = c.master;
  m.master_node = static_cast<drivers::canopen::NodeId>(
      r.in_range<int>(can, "master_node_id", "can", r.optional<int>(can, "master_node_id", "can", m.master_node), 1, 127));
  m.master_heartbeat_period_ms = milliseconds_u16(r, can, "heartbeat_period_ms", "can", m.master_heartbeat_period_ms, 1);
  m.boot_timeout_ns = milliseconds_ns(r, can, "boot_timeout_ms", "can", m.boot_timeout_ns, 10, 60'000);
  m.boot_attempts = r.in_range<std::uint32_t>(can, "boot_attempts", "can", r.optional<std::uint32_t>(can, "boot_attempts", "can", m.boot_attempts), 1, 100);
  m.sdo.timeout_ns = milliseconds_ns(r, can, "sdo_timeout_ms", "can", m.sdo.timeout_ns, 1, 10'000);
  m.sdo.retries = r.in_range<std::uint32_t>(can, "sdo_retries", "can", r.optional<std::uint32_t>(can, "sdo_retries", "can", m.sdo.retries), 0, 100);
  m.enable_timeout_ns = milliseconds_ns(r, can, "enable_timeout_ms", "can", m.enable_timeout_ns, 10, 60'000);
  m.enable_attempts = r.in_range<std::uint32_t>(can, "enable_attempts", "can", r.optional<std::uint32_t>(can, "enable_attempts", "can", m.enable_attempts), 1, 100);
  m.fault_resets = r.in_range<std::uint32_t>(can, "fault_resets", "can", r.optional<std::uint32_t>(can, "fault_resets", "can", m.fault_resets), 0, 100);
  m.node_resets = r.in_range<std::uint32_t>(can, "node_resets", "can", r.optional<std::uint32_t>(can, "node_resets", "can", m.node_resets), 0, 100);

  const YAML::Node drives = r.sequence(can, "drives", "can");
  if (drives.size() == 0) r.fail(drives, "can.drives", "a robot on CAN needs at least one drive");
  bool left = false, right = false;
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const std::string path = "can.drives[" + std::to_string(i) + "]";
    DriveConfig drive = parse_drive(r, drives[i], path);
    if (drive.node == m.master_node) r.fail(drives[i]["node_id"], path + ".node_id", "is the master's own node id");
    for (const DriveConfig& other : m.drives) {
      if (other.node == drive.node) r.fail(drives[i]["node_id"], path + ".node_id", std::to_string(drive.node) + " is '" + other.name + "''s already");
      if (other.name == drive.name) r.fail(drives[i]["name"], path + ".name", "'" + drive.name + "' names another drive already");
    }
    if (!drives[i]["wheel"]) r.fail(drives[i], path + ".wheel", "missing");
    const DriveRole role = choose(r, drives[i], "wheel", path, kRoles, DriveRole::kLeft);
    const bool differential = kind == "skid_steer" || kind == "tracked";
    if (differential == (role == DriveRole::kTraction)) {
      r.fail(drives[i]["wheel"], path + ".wheel", std::string("a ") + kind + " robot's drives are " + (differential ? "left or right" : "traction"));
    }
    left |= role == DriveRole::kLeft;
    right |= role == DriveRole::kRight;
    c.roles.push_back(role);
    m.drives.push_back(std::move(drive));
  }
  if ((kind == "skid_steer" || kind == "tracked") && !(left && right)) {
    r.fail(drives, "can.drives", "a " + kind + " robot needs a left and a right drive");
  }
  return c;
}

}  // namespace talus::platform
