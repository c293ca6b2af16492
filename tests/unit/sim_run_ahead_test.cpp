// The simulated platform running a tick ahead on a thread of its own, its ray casts on two
// threads, records exactly the run it records inline on one: the same lidar packets, the
// same odometry datagrams and the same drive commands, each at the same tick. Run under
// ThreadSanitizer too (label "threads").
#include <gtest/gtest.h>

#include <fstream>

#include "../support/sim_run.hpp"

namespace {

using talus::testing::fresh_dir;
using talus::testing::read_text;
using talus::testing::record_sim;
using talus::testing::stream_digest;

// config/sim.yaml with other values for some of its top-level keys, written to `path`.
std::string sim_config_with(const std::string& path, std::initializer_list<std::pair<std::string, std::string>> values) {
  std::string config = read_text(std::string(TALUS_SOURCE_DIR) + "/config/sim.yaml");
  for (const auto& [key, value] : values) {
    const std::size_t at = config.find("\n" + key + ": ");
    EXPECT_NE(at, std::string::npos) << key;
    const std::size_t from = at + key.size() + 3;
    config.replace(from, config.find(' ', from) - from, value);
  }
  std::ofstream(path) << config;
  return path;
}

TEST(SimRunAhead, RecordsTheSameRunAsAdvancingInlineOnOneThread) {
  const std::string shipped = read_text(std::string(TALUS_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_NE(shipped.find("\nthreads: 2 "), std::string::npos);
  ASSERT_NE(shipped.find("\nrun_ahead: true "), std::string::npos);
  const std::string ahead = fresh_dir("sim-ahead"), inline_dir = fresh_dir("sim-inline");
  const std::string config = sim_config_with(inline_dir + "-sim.yaml", {{"threads", "1"}, {"run_ahead", "false"}});
  ASSERT_EQ(record_sim(inline_dir, "clutter", "husky", 5, 1.0, false, config), 0);
  ASSERT_EQ(record_sim(ahead, "clutter", "husky", 5, 1.0, true), 0);  // and its replay verifies
  for (const char* stream : {"=input lidar/velodyne lidar_ingest", "=input odometry odometry_ingest",
                             "=output drive_command drive"}) {
    EXPECT_EQ(stream_digest(ahead + "/run.tlog", stream), stream_digest(inline_dir + "/run.tlog", stream)) << stream;
  }
  const std::string summary = read_text(ahead + "/summary.json");
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(talus::testing::summary_number(summary, "device_queue_drops"), 0.0);
}

}  // namespace
