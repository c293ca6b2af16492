#pragma once
// Records simulated missions for tests through the same path `talus sim` takes.
#include <string>

#include "demo_run.hpp"
#include "platform/cli/sessions.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/config/named_config.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::testing {

// `world` and `robot`: built-in names or paths. Returns the exit code.
// `sim_config` replaces config/sim.yaml when given.
inline int record_sim(const std::string& dir, const std::string& world, const std::string& robot,
                      std::uint64_t seed = 0, std::optional<double> duration_s = std::nullopt,
                      bool verify_after = true, const std::string& sim_config = "") {
  using platform::ConfigReader;
  platform::cli::RecordRequest r;
  r.header.app = "sim";
  r.header.mode = "virtual";
  r.header.build = "test";
  r.header.seed = seed;
  const std::string config = std::string(TALUS_SOURCE_DIR) + "/config/";
  r.header.add("schedule", config + "schedule.yaml", read_text(config + "schedule.yaml"));
  const std::string sim_file = sim_config.empty() ? config + "sim.yaml" : sim_config;
  r.header.add("config", sim_file, read_text(sim_file));
  const std::string world_file = platform::resolve_named_config("worlds", world, "--world");
  const auto robot_files = platform::read_robot_files(platform::resolve_named_config("robots", robot, "--platform"));
  r.header.add("world", world_file, read_text(world_file));
  r.header.add("robot", robot_files.yaml_file, robot_files.yaml_text);
  r.header.add("urdf", robot_files.urdf_file, robot_files.urdf_text);
  r.header.add("navigation", config + "navigation.yaml", read_text(config + "navigation.yaml"));
  r.out_dir = dir;
  r.duration_s = duration_s;
  r.verify_after = verify_after;
  return platform::cli::record_run(r);
}

// The number after `"key": ` in a summary.json text (NaN when absent).
inline double summary_number(const std::string& summary, const std::string& key) {
  const std::size_t at = summary.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(summary.substr(at + key.size() + 4));
}

}  // namespace talus::testing
