#pragma once
// Records simulated missions for tests through the same path `talus sim` takes.
#include <string>

#include "demo_run.hpp"
#include "platform/cli/sessions.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/config/named_config.hpp"
#include "platform/sim/sim_documents.hpp"

namespace talus::testing {

// `world` and `robot`: built-in names or paths. Returns the exit code.
// `sim_config` replaces config/sim.yaml when given.
inline int record_sim(const std::string& dir, const std::string& world, const std::string& robot,
                      std::uint64_t seed = 0, std::optional<double> duration_s = std::nullopt,
                      bool verify_after = true, const std::string& sim_config = "") {
  platform::cli::RecordRequest r;
  r.header.app = "sim";
  r.header.mode = "virtual";
  r.header.build = "test";
  r.header.seed = seed;
  platform::sim::add_sim_documents(r.header, {world, robot, sim_config, "", ""});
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
