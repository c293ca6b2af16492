#include "platform/sim/sim_documents.hpp"

#include "platform/config/config_reader.hpp"
#include "platform/config/named_config.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform::sim {

void add_sim_documents(RunHeader& header, const SimDocuments& documents) {
  const auto or_default = [](const std::string& path, const char* name) {
    return path.empty() ? std::string(TALUS_SOURCE_CONFIG_DIR) + "/" + name : path;
  };
  const auto add_file = [&](const char* name, const std::string& path) {
    header.add(name, path, read_config_text(path));
  };
  add_file("schedule", or_default(documents.schedule, "schedule.yaml"));
  add_file("config", or_default(documents.sim_config, "sim.yaml"));
  add_file("world", resolve_named_config("worlds", documents.world, "--world"));
  const RobotFiles robot = read_robot_files(resolve_named_config("robots", documents.robot, "--platform"));
  header.add("robot", robot.yaml_file, robot.yaml_text);
  header.add("urdf", robot.urdf_file, robot.urdf_text);
  add_file("navigation", or_default(documents.navigation, "navigation.yaml"));
  header.add("drive", "--drive", documents.drive);
  if (documents.faults.empty()) {
    header.add("faults", "--faults", "");
  } else {
    add_file("faults", resolve_named_config("faults", documents.faults, "--faults"));
  }
}

}  // namespace talus::platform::sim
