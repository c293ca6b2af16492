// The talus executable's contract (DESIGN.md §6): --help everywhere, exit code 2 with file,
// line and key for bad configuration, 1 for a divergent replay, 0 for success.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "../support/demo_run.hpp"
#include "../support/real_data.hpp"
#include "../support/run_command.hpp"

namespace {

using Result = talus::testing::CommandResult;

Result talus(const std::string& args) {
  return talus::testing::run_command(std::string(TALUS_BINARY_DIR) + "/talus " + args);
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(talus("--help").exit_code, 0);
  for (const char* command : {"demo", "replay"}) {
    const Result r = talus(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("usage: talus " + std::string(command)), std::string::npos) << r.output;
  }
  const Result v = talus("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("talus ", 0), 0u) << v.output;
}

TEST(Cli, BadUsageExitsTwo) {
  EXPECT_EQ(talus("").exit_code, 2);
  EXPECT_EQ(talus("fly").exit_code, 2);
  const Result r = talus("demo --out /tmp/x --tick 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown option '--tick'"), std::string::npos) << r.output;
  EXPECT_EQ(talus("demo").exit_code, 2);  // --out is required
  EXPECT_EQ(talus("demo --out /tmp/x --ticks -3").exit_code, 2);
  EXPECT_EQ(talus("replay").exit_code, 2);
}

TEST(Cli, BadScheduleStopsStartUpNamingFileLineAndKey) {
  const std::string dir = talus::testing::fresh_dir("cli-schedule");
  std::filesystem::create_directories(dir);
  std::string schedule = talus::testing::read_text(std::string(TALUS_SOURCE_DIR) + "/config/demo/schedule.yaml");
  const std::size_t at = schedule.find("period_us: 10000");
  ASSERT_NE(at, std::string::npos);
  schedule.replace(at, 16, "period_us: 15000");
  const std::string path = dir + "/schedule.yaml";
  std::ofstream(path) << schedule;
  const Result r = talus("demo --out " + dir + "/out --schedule " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path + ":19: rate_groups[2].period_us: period 100000 us is not harmonic "
                                 "with rate group 'control' (15000 us)"),
            std::string::npos) << r.output;
}

TEST(Cli, BadConfigurationValueNamesItsKey) {
  const std::string dir = talus::testing::fresh_dir("cli-config");
  std::filesystem::create_directories(dir);
  std::string config = talus::testing::read_text(std::string(TALUS_SOURCE_DIR) + "/config/demo/demo.yaml");
  const std::size_t at = config.find("alpha: 0.05");
  ASSERT_NE(at, std::string::npos);
  config.replace(at, 11, "alpha: 1.5");
  const std::string path = dir + "/demo.yaml";
  std::ofstream(path) << config;
  const Result r = talus("demo --out " + dir + "/out --config " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path + ":14: filter.alpha: value 1.500000 is outside [0.000000, 1.000000]"),
            std::string::npos) << r.output;
  EXPECT_EQ(talus("demo --out " + dir + "/out --config " + dir + "/absent.yaml").exit_code, 2);
}

TEST(Cli, DemoRecordsVerifiesAndSummarises) {
  const std::string dir = talus::testing::fresh_dir("cli-demo");
  const Result r = talus("demo --out " + dir + " --duration-s 5");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("replay: identical"), std::string::npos) << r.output;
  const std::string summary = talus::testing::read_text(dir + "/summary.json");
  for (const char* field : {"\"ticks\": 5000,", "\"sim_time_s\": 5.000000,", "\"wall_time_s\":",
                            "\"realtime_factor\":", "\"deadline_misses\": 0,",
                            "\"heap_allocations_after_init\": 0,", "\"replay_verified\": true,"}) {
    EXPECT_NE(summary.find(field), std::string::npos) << field << "\n" << summary;
  }
  EXPECT_EQ(talus("replay " + dir + "/run.tlog --verify").exit_code, 0);
}

}  // namespace

namespace {

TEST(Cli, RobotInfoPrintsTheDerivedModel) {
  const Result husky = talus("robot-info --robot husky");
  EXPECT_EQ(husky.exit_code, 0) << husky.output;
  EXPECT_NE(husky.output.find("footprint: 0.990 x 0.670 m"), std::string::npos) << husky.output;
  EXPECT_NE(husky.output.find("ground clearance: 0.130 m"), std::string::npos) << husky.output;
  EXPECT_NE(husky.output.find("velodyne       xyz (0.000, 0.000, 0.550)"), std::string::npos) << husky.output;
  EXPECT_EQ(talus("robot-info").exit_code, 2);
}

TEST(Cli, RobotInfoOnTheRealDescriptions) {
  TALUS_REQUIRE_DATA_FILE(published, "urdf/husky_as_published.urdf");
  TALUS_REQUIRE_DATA_FILE(racecar, "urdf/racecar.urdf");
  // The file as distributed, its xacro substitution unexpanded, stops start-up.
  const Result bad = talus("robot-info --urdf " + published);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find(published + ":97: joint imu_joint: origin xyz: '$(optenv"), std::string::npos) << bad.output;
  // So does a mission whose robot names it.
  const std::string robot = ::testing::TempDir() + "husky-as-published.yaml";
  std::ofstream(robot) << "name: husky\nkind: skid_steer\nurdf: " << published
                       << "\nlidars:\n  - {frame: base_link, model: vlp16}\nlimits: {max_speed_mps: 1, max_accel_mps2: 1, "
                          "max_yaw_rate_degps: 90, max_tilt_deg: 25, max_step_m: 0.1, min_turn_radius_m: 0}\n";
  const Result sim = talus("sim --platform " + robot + " --out " + ::testing::TempDir() + "husky-as-published");
  EXPECT_EQ(sim.exit_code, 2) << sim.output;
  EXPECT_NE(sim.output.find(published + ":97: joint imu_joint"), std::string::npos) << sim.output;
  // The racecar has no chassis collision: its YAML's body box, and the message says so.
  const std::string yaml = std::string(TALUS_SOURCE_DIR) + "/tests/robots/racecar.yaml";
  const Result car = talus("robot-info --urdf " + racecar + " --robot " + yaml);
  EXPECT_EQ(car.exit_code, 0) << car.output;
  EXPECT_NE(car.output.find("note: no collision geometry on the chassis (base_link): the footprint comes from " + yaml +
                            ":9"),
            std::string::npos)
      << car.output;
  EXPECT_NE(car.output.find("footprint: 0.500 x 0.300 m"), std::string::npos) << car.output;
}

}  // namespace
