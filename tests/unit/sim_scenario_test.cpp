// Closed-loop simulation end to end: the scripted drive meets a purpose-built hazard and
// the ground truth reports the right failure at the right place; every run replays bit
// for bit; bad worlds and unknown names stop with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/sim_run.hpp"

namespace {

using talus::testing::fresh_dir;
using talus::testing::read_text;
using talus::testing::record_sim;
using talus::testing::summary_number;
using talus::testing::test_world;


struct Expectation {
  const char* world;
  const char* kind;
  double x_m;  // where the centre of the robot is when it happens
};

class PurposeBuiltWorld : public testing::TestWithParam<Expectation> {};

TEST_P(PurposeBuiltWorld, ReportsTheFailureWhereTheHazardIs) {
  const Expectation e = GetParam();
  const std::string dir = fresh_dir(std::string("sim-") + e.world);
  ASSERT_EQ(record_sim(dir, test_world(e.world), "husky"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 1.0) << summary;
  EXPECT_NE(summary.find(std::string("\"kind\": \"") + e.kind + "\""), std::string::npos) << summary;
  EXPECT_NEAR(summary_number(summary, "x_m"), e.x_m, 0.08) << summary;  // the failure's x
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(dir + "/map.png"));
}

// The Husky: 0.99 m long, front wheels 0.40 m ahead of its centre, bumper 0.495 m. The
// cliff edge is at x = 15, the wall's face at 14.85, the 40-degree ramp's foot at 10: the
// plane settled on its six wheels passes 25 degrees when the front pair is 0.46 m up it.
INSTANTIATE_TEST_SUITE_P(Husky, PurposeBuiltWorld,
                         testing::Values(Expectation{"cliff_edge", "fall", 15.0 - 0.40},
                                         Expectation{"wall_ahead", "collision", 14.85 - 0.495},
                                         Expectation{"steep_ramp", "tip_over", 10.06}),
                         [](const auto& param_info) { return std::string(param_info.param.world); });

// CRC-32C over every lidar packet a run recorded: the sensor's whole output.
std::uint32_t lidar_digest(const std::string& log_path) {
  return talus::testing::stream_digest(log_path, "=input lidar/velodyne lidar_ingest");
}

TEST(SimScenario, SameSeedSameSensorDataDifferentSeedDifferentNoise) {
  const std::string a = fresh_dir("sim-seed-a"), b = fresh_dir("sim-seed-b"), c = fresh_dir("sim-seed-c");
  ASSERT_EQ(record_sim(a, "rough", "husky", 3, 5.0, false), 0);
  ASSERT_EQ(record_sim(b, "rough", "husky", 3, 5.0, false), 0);
  ASSERT_EQ(record_sim(c, "rough", "husky", 4, 5.0, false), 0);
  EXPECT_EQ(lidar_digest(a + "/run.tlog"), lidar_digest(b + "/run.tlog"));
  EXPECT_NE(lidar_digest(a + "/run.tlog"), lidar_digest(c + "/run.tlog"));
}

TEST(SimScenario, A128BeamLidarRunsClosedLoopAndReplaysBitForBit) {
  // The Husky with its VLP-16 swapped for a 128-beam lidar; record_sim verifies the
  // replay after recording and fails the run when it diverges.
  const std::string dir = fresh_dir("sim-nbeam");
  const std::string robots = std::string(TALUS_SOURCE_DIR) + "/config/robots/";
  std::string text = read_text(robots + "husky.yaml");
  const std::size_t model = text.find("model: vlp16");
  text.replace(model, 12, "model: nbeam, beams: 128, lowest_deg: -25, highest_deg: 15");
  const std::size_t urdf = text.find("urdf: husky.urdf");
  text.replace(urdf, 16, "urdf: " + robots + "husky.urdf");
  const std::string robot = dir + "-husky128.yaml";
  std::ofstream(robot) << text;
  ASSERT_EQ(record_sim(dir, "rough", robot, 0, 2.0, true), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "device_queue_drops"), 0.0);
  EXPECT_EQ(summary_number(summary, "lidar_malformed_packets"), 0.0);
  // 10 Hz for 2 s: the first scan starts mid-turn and is not counted until its cut.
  EXPECT_GE(summary_number(summary, "lidar_scans"), 19.0);
}

TEST(SimScenario, TwoLidarsOnTheTelemaxEachRecordTheirOwnStream) {
  const std::string dir = fresh_dir("sim-two-lidars");
  ASSERT_EQ(record_sim(dir, "stairs", "telemax", 0, 2.0, true), 0);
  std::string error;
  const auto header = talus::platform::read_run_header(dir + "/run.tlog", error);
  ASSERT_TRUE(header) << error;
  EXPECT_NE(header->stream_table.find("=input lidar/top_lidar lidar_ingest"), std::string::npos);
  EXPECT_NE(header->stream_table.find("=input lidar/front_lidar lidar_ingest"), std::string::npos);
  const std::string summary = read_text(dir + "/summary.json");
  // Two sensors at 10 Hz for 2 s.
  EXPECT_GE(summary_number(summary, "lidar_scans"), 38.0);
  EXPECT_EQ(summary_number(summary, "device_queue_drops"), 0.0);
}

TEST(SimScenario, EveryMissionDrivesThroughTheCia402MasterAndReplaysItsFrames) {
  const std::string dir = fresh_dir("sim-can");
  ASSERT_EQ(record_sim(dir, "rough", "husky", 0, 3.0, true), 0);  // replay verified
  const std::string summary = read_text(dir + "/summary.json");
  // The same bring-up as `talus bench-can --emulate`: both drives enabled at 0.37 s, and
  // none lost or stopped after.
  EXPECT_EQ(summary_number(summary, "can_drives"), 2.0) << summary;
  EXPECT_EQ(summary_number(summary, "can_enabled_after_s"), 0.37);
  EXPECT_EQ(summary_number(summary, "can_safety_stops"), 0.0);
  EXPECT_EQ(summary_number(summary, "can_heartbeats_lost"), 0.0);
  EXPECT_EQ(summary_number(summary, "can_frames_foreign"), 0.0);
  EXPECT_EQ(summary_number(summary, "can_frames_malformed"), 0.0);
  EXPECT_GT(summary_number(summary, "distance_m"), 1.0);  // the wheels the master turns move it
  std::string error;
  const auto header = talus::platform::read_run_header(dir + "/run.tlog", error);
  ASSERT_TRUE(header) << error;
  EXPECT_NE(header->stream_table.find("=input can/rx can_control"), std::string::npos);
  EXPECT_NE(header->stream_table.find("=output can/tx can_control"), std::string::npos);
  // A legged robot has no CAN drives: its body velocity goes out as a datagram.
  const std::string spot = fresh_dir("sim-can-spot");
  ASSERT_EQ(record_sim(spot, "rough", "spot", 0, 1.0, false), 0);
  EXPECT_EQ(read_text(spot + "/summary.json").find("can_drives"), std::string::npos);
}

TEST(SimScenario, DustEchoesAreDroppedAtIngestAndNothingElseIs) {
  const std::string dir = fresh_dir("sim-dust");
  ASSERT_EQ(record_sim(dir, std::string(TALUS_SOURCE_DIR) + "/tests/worlds/dust_cloud.yaml", "husky", 0, 3.0, false), 0);
  const std::string summary = read_text(dir + "/summary.json");
  // The simulated lidar returned dust (at intensity 3) on thousands of beams; the ingest
  // dropped those, below the Husky's min_intensity of 5, and no surface's echo. The run
  // ends on a 10 ms control tick after the lidar task's last 20 ms poll: the dust of the
  // packets cast in between is never ingested, at most 20 ms of the 3 s.
  const double dust = summary_number(summary, "lidar_dust_returns");
  const double dropped = summary_number(summary, "lidar_dim_returns_dropped");
  EXPECT_GT(dust, 10'000.0) << summary;
  EXPECT_LE(dropped, dust);
  EXPECT_LE(dust - dropped, dust * 0.02 / 3.0 * 1.5) << summary;
}

TEST(SimScenario, UnknownWorldNameListsTheBuiltInOnes) {
  try {
    record_sim(fresh_dir("sim-unknown"), "moon", "husky");
    FAIL() << "accepted an unknown world";
  } catch (const talus::platform::ConfigException& e) {
    EXPECT_NE(std::string(e.what()).find("moon: no such built-in worlds entry (there are: clutter, mine, mud, "
                                         "narrow, negative, rough, slopes, stairs)"),
              std::string::npos) << e.what();
  }
}

}  // namespace
