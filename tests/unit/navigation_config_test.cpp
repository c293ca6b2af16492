// config/navigation.yaml with the Husky: each layer's configuration as derived (the body
// up to the lidar's top, the mid-range clearance raised to the noise floor with the
// body's top kept, even grids),
// and a bad value stopping start-up with file, line and key; the health monitor's
// recovery ladders as shipped, and a behaviour it does not have refused the same way.
#include "platform/config/navigation_config.hpp"
#include "platform/config/odometry_config.hpp"
#include "platform/config/recovery_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "platform/config/config_reader.hpp"

namespace talus::platform {
namespace {

const std::string kFile = std::string(TALUS_SOURCE_DIR) + "/config/navigation.yaml";

RobotConfig husky() { return parse_robot_config(read_robot_files(std::string(TALUS_SOURCE_DIR) + "/config/robots/husky.yaml")); }

TEST(NavigationConfig, TheShippedFileGivesEachLayerItsGrid) {
  const std::string text = read_config_text(kFile);
  const RobotConfig robot = husky();
  const nav::ShortRangeConfig short_range = parse_short_range_config(text, kFile, robot);
  EXPECT_EQ(short_range.settling.cells_per_side, 200u);
  EXPECT_DOUBLE_EQ(short_range.settling.clearance_m, robot.ground_clearance_m);
  // The body reaches up to the lidar's housing (its optical centre + 4 cm), above the chassis.
  const double lidar_m = robot.lidars.at(0).base_from_sensor.to_pose().z_m;
  ASSERT_GT(lidar_m + 0.04, robot.ground_clearance_m + robot.height_m);
  EXPECT_NEAR(short_range.settling.clearance_m + short_range.settling.body_height_m, lidar_m + 0.04, 1e-12);
  EXPECT_EQ(short_range.settling.support_parts, 2u);  // quarters
  EXPECT_DOUBLE_EQ(short_range.segmentation.max_slope, 0.30);
  // Where the lidars look from: the Husky's one VLP-16, level, its beams 15° either side.
  ASSERT_EQ(short_range.lidars.size(), 1u);
  EXPECT_DOUBLE_EQ(short_range.lidars[0].z_m, lidar_m);
  EXPECT_DOUBLE_EQ(short_range.lidars[0].pitch_rad, 0.0);
  EXPECT_NEAR(short_range.lidars[0].lowest_rad, -15 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(short_range.lidars[0].highest_rad, 15 * std::numbers::pi / 180, 1e-9);

  const nav::MidRangeConfig mid = parse_mid_range_config(text, kFile, robot);
  EXPECT_EQ(mid.settling.cells_per_side, 334u);
  EXPECT_EQ(mid.scans, 10u);
  EXPECT_DOUBLE_EQ(mid.settling.clearance_m, 0.3);
  EXPECT_DOUBLE_EQ(mid.settling.clearance_m + mid.settling.body_height_m,
                   std::max(robot.ground_clearance_m + robot.height_m, 0.3 + 0.3));
  EXPECT_DOUBLE_EQ(mid.settling.max_step_m, 0.3);
  EXPECT_EQ(mid.settling.support_parts, 2u);

  const nav::LongRangeConfig far = parse_long_range_config(text, kFile);
  EXPECT_EQ(far.cells_per_side, 256u);
  EXPECT_EQ(far.cells_high, 32u);
  EXPECT_EQ(far.merge_after_voxels, 2u);
}

// The Telemax's second lidar looks 20° down from its mount: the sight lines know both.
TEST(NavigationConfig, EveryLidarsMountGoesToTheSightLines) {
  const std::string text = read_config_text(kFile);
  const RobotConfig telemax =
      parse_robot_config(read_robot_files(std::string(TALUS_SOURCE_DIR) + "/config/robots/telemax.yaml"));
  const nav::ShortRangeConfig short_range = parse_short_range_config(text, kFile, telemax);
  ASSERT_EQ(short_range.lidars.size(), 2u);
  EXPECT_DOUBLE_EQ(short_range.lidars[0].pitch_rad, 0.0);
  EXPECT_NEAR(short_range.lidars[1].pitch_rad, 20 * std::numbers::pi / 180, 1e-6);
  EXPECT_NEAR(short_range.lidars[1].x_m, 0.50, 1e-9);
}

TEST(NavigationConfig, TheSegmentationsBlindRadiusIsTheFirstLidarsHeightOverItsLowestBeam) {
  // The Husky's VLP-16, 0.55 m up, 15° down at its lowest: 2.05 m.
  const nav::ShortRangeConfig short_range = parse_short_range_config(read_config_text(kFile), kFile, husky());
  EXPECT_NEAR(short_range.segmentation.blind_radius_m, 0.55 / std::tan(15 * std::numbers::pi / 180), 1e-6);
}

TEST(NavigationConfig, ABadValueNamesFileLineAndKey) {
  std::string text = read_config_text(kFile);
  const std::string good = "  scans: 10", bad = "  scans: 0 ";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, good.size(), bad);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  try {
    parse_mid_range_config(text, "navigation.yaml", husky());
    FAIL() << "accepted scans: 0";
  } catch (const ConfigException& e) {
    EXPECT_EQ(e.error().where.line, line);
    EXPECT_EQ(e.error().key, "mid_range.scans");
    EXPECT_EQ(std::string(e.what()).rfind("navigation.yaml:" + std::to_string(line) + ": mid_range.scans", 0), 0u)
        << e.what();
  }
}

TEST(NavigationConfig, TheShippedRecoveryLaddersAndThresholds) {
  const nav::HealthMonitorConfig c = parse_recovery_config(read_config_text(kFile), kFile, husky());
  EXPECT_DOUBLE_EQ(c.nothing_safe_s, 1.5);
  EXPECT_DOUBLE_EQ(c.progress_window_s, 3.0);
  EXPECT_EQ(c.trail_poses, 400u);
  EXPECT_DOUBLE_EQ(c.underneath_m, 0.5 * husky().width_m);
  EXPECT_NEAR(c.clearance_sector_rad, 20 * 3.14159265358979 / 180, 1e-9);
  EXPECT_DOUBLE_EQ(c.time_limit_s[static_cast<std::size_t>(nav::Recovery::kWallFollow) - 1], 20.0);
  const nav::Ladder& no_progress = c.ladders[static_cast<std::size_t>(nav::Trouble::kNoProgress) - 1];
  ASSERT_EQ(no_progress.size(), 3u);
  EXPECT_EQ(no_progress[0].behaviour, nav::Recovery::kBacktrack);
  EXPECT_EQ(no_progress[0].tries, 2u);
  EXPECT_EQ(no_progress[2].behaviour, nav::Recovery::kWallFollow);
  const nav::Ladder& no_route = c.ladders[static_cast<std::size_t>(nav::Trouble::kNoRoute) - 1];
  ASSERT_EQ(no_route.size(), 2u);
  EXPECT_EQ(no_route[0].behaviour, nav::Recovery::kClearMaps);
}

TEST(NavigationConfig, ARecoveryTheMonitorDoesNotHaveNamesFileLineAndKey) {
  std::string text = read_config_text(kFile);
  const std::string good = "      - {recovery: max_clearance, tries: 1}\n      - {recovery: wall_follow, tries: 1}\n    no_route:";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("      - {recovery: max_clearance").size(), "      - {recovery: reboot");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  try {
    parse_recovery_config(text, "navigation.yaml", husky());
    FAIL() << "accepted a recovery named reboot";
  } catch (const ConfigException& e) {
    EXPECT_EQ(e.error().where.line, line);
    EXPECT_EQ(e.error().key, "recovery.ladder.no_progress[1].recovery");
    EXPECT_NE(std::string(e.what()).find("'reboot'"), std::string::npos) << e.what();
  }
}

TEST(NavigationConfig, TheShippedOdometryChecksWidenTheRobotsLimits) {
  const nav::OdometryMuxConfig c = parse_odometry_config(read_config_text(kFile), kFile, husky());
  EXPECT_EQ(c.preference[0], nav::OdometrySourceId::kLio);
  EXPECT_EQ(c.preference[1], nav::OdometrySourceId::kVio);
  EXPECT_EQ(c.preference[2], nav::OdometrySourceId::kWheelInertial);
  // The Husky: 1 m/s, 1 m/s^2 and 90 deg/s, each doubled plus its noise margin.
  EXPECT_DOUBLE_EQ(c.max_speed_mps, 2.5);
  EXPECT_DOUBLE_EQ(c.max_acceleration_mps2, 7.0);
  EXPECT_NEAR(c.max_yaw_rate_radps, 210 * 3.14159265358979 / 180, 1e-9);
  EXPECT_DOUBLE_EQ(c.recover_s, 2.0);
  EXPECT_DOUBLE_EQ(c.glide_mps, 0.05);
}

TEST(NavigationConfig, AnOdometrySourceNamedTwiceNamesFileLineAndKey) {
  std::string text = read_config_text(kFile);
  const std::string good = "preference: [lio, vio, wheel_inertial]";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, good.size(), "preference: [lio, vio, lio]");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  try {
    parse_odometry_config(text, "navigation.yaml", husky());
    FAIL() << "accepted the LIO twice";
  } catch (const ConfigException& e) {
    EXPECT_EQ(e.error().where.line, line);
    EXPECT_EQ(e.error().key, "odometry.preference[2]");
    EXPECT_NE(std::string(e.what()).find("'lio' is named twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace talus::platform
