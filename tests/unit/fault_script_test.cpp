// The fault script: what the built-in set holds, what a wrong fault file is told, and how
// the injector turns faults into the simulator's devices' and world's state over time.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "../support/analytic_world.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/fault_injector.hpp"
#include "platform/sim/fault_script.hpp"
#include "platform/sim/lossy_can_bus.hpp"
#include "drivers/virtual_can_bus.hpp"

namespace talus::platform::sim {
namespace {

RobotConfig robot(const char* name) {
  return parse_robot_config(read_robot_files(std::string(TALUS_SOURCE_DIR) + "/config/robots/" + name + ".yaml"));
}
const std::vector<std::string> kTasks = {"short_range", "local_planner"};

TEST(FaultScript, TheBuiltInSetHasOneOfEachInTimeOrder) {
  const std::string file = std::string(TALUS_SOURCE_DIR) + "/config/faults/default.yaml";
  const std::vector<Fault> faults = parse_fault_script(read_config_text(file), file, robot("husky"), kTasks);
  ASSERT_EQ(faults.size(), 14u);
  EXPECT_EQ(faults.front().kind, FaultKind::kOdometryJump);
  EXPECT_DOUBLE_EQ(faults.front().at_s, 30.0);
  EXPECT_EQ(faults[5].kind, FaultKind::kHeartbeatLost);
  EXPECT_EQ(faults[5].node, 1);  // no node given: the Husky's first drive
  EXPECT_EQ(faults.back().kind, FaultKind::kObstacle);
  for (std::size_t i = 1; i < faults.size(); ++i) EXPECT_LE(faults[i - 1].at_s, faults[i].at_s);
  // Every kind of fault the simulator injects, once (odometry_stop twice: the LIO and the VIO).
  for (const FaultKind kind : {FaultKind::kLidarSilent, FaultKind::kLidarsSilent, FaultKind::kDust, FaultKind::kMud,
                               FaultKind::kOdometryJump, FaultKind::kOdometryDrift, FaultKind::kOdometryStop,
                               FaultKind::kHeartbeatLost, FaultKind::kDriveFault, FaultKind::kBusOff, FaultKind::kCanDrop,
                               FaultKind::kTaskOverrun, FaultKind::kObstacle}) {
    EXPECT_EQ(std::count_if(faults.begin(), faults.end(), [&](const Fault& f) { return f.kind == kind; }),
              kind == FaultKind::kOdometryStop ? 2 : 1)
        << to_string(kind);
  }
  // The Husky has one lidar: the one-of-two fault has none to silence.
  EXPECT_EQ(FaultInjector(faults, 1, true).not_applicable(), 1u);
  // The legged Spot has no CAN drive for the drive faults either: they are kept and act on none.
  const std::vector<Fault> spot = parse_fault_script(read_config_text(file), file, robot("spot"), kTasks);
  EXPECT_EQ(spot[5].node, 0);
  EXPECT_EQ(FaultInjector(spot, 1, false).not_applicable(), 5u);
  // The Telemax has two: the first goes silent.
  const std::vector<Fault> telemax = parse_fault_script(read_config_text(file), file, robot("telemax"), kTasks);
  EXPECT_EQ(telemax[11].kind, FaultKind::kLidarSilent);
  EXPECT_EQ(telemax[11].lidar, 0u);
  EXPECT_EQ(FaultInjector(telemax, 2, true).not_applicable(), 0u);
}

TEST(FaultScript, AWrongFaultNamesFileLineAndKey) {
  const auto error = [](const std::string& text) {
    try {
      parse_fault_script(text, "faults.yaml", robot("husky"), kTasks);
    } catch (const ConfigException& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("faults:\n  - {at_s: 1, fault: meteor}\n").rfind("faults.yaml:2: faults[0].fault: 'meteor'", 0), 0u);
  EXPECT_NE(error("faults:\n  - {at_s: 1, fault: lidar_silent, lidar: 1, for_s: 1}\n").find("the robot has 1 lidar(s)"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {at_s: 1, fault: heartbeat_lost, node: 9, for_s: 1}\n").find("no CAN drive with node 9"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {at_s: 1, fault: task_overrun, task: dream, us: 5, for_s: 1}\n").find("'dream' is not a task"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {at_s: 1, fault: odometry_stop, source: gps, for_s: 1}\n").find("'gps': lio or vio"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {at_s: 1, fault: bus_off}\n").find("faults[0].for_s: missing"), std::string::npos);
  EXPECT_TRUE(parse_fault_script("", "none", robot("husky"), kTasks).empty());
}

TEST(FaultInjector, OneLidarOfTwoWithoutANameIsTheFirstAndNoneOnARobotWithOne) {
  const std::string text = "faults:\n  - {at_s: 1, fault: lidar_silent, for_s: 1}\n";
  testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  FaultedWorld world(flat, 0, 0);
  const TruePose still{};
  FaultInjector telemax(parse_fault_script(text, "faults.yaml", robot("telemax"), kTasks), 2, true);
  telemax.step(1'500'000'000, 0.005, still, world);
  EXPECT_TRUE(telemax.lidar_silent(0));
  EXPECT_FALSE(telemax.lidar_silent(1));
  EXPECT_EQ(telemax.not_applicable(), 0u);
  FaultInjector husky(parse_fault_script(text, "faults.yaml", robot("husky"), kTasks), 1, true);
  husky.step(1'500'000'000, 0.005, still, world);
  EXPECT_FALSE(husky.lidar_silent(0));  // its only lidar sees on
  EXPECT_EQ(husky.not_applicable(), 1u);
}

TEST(FaultInjector, DriftsJumpsAndSilencesAsTimePasses) {
  const std::vector<Fault> faults = parse_fault_script(
      "faults:\n"
      "  - {at_s: 1, fault: odometry_drift, source: vio, mps: 0.5, for_s: 2}\n"
      "  - {at_s: 4, fault: odometry_jump, source: lio, m: 2}\n"
      "  - {at_s: 5, fault: lidar_silent, lidar: 0, for_s: 1}\n"
      "  - {at_s: 5.5, fault: bus_off, for_s: 0.2}\n"
      "  - {at_s: 6, fault: can_drop, fraction: 0.25, for_s: 0.5}\n",
      "faults.yaml", robot("husky"), kTasks);
  testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  FaultedWorld world(flat, FaultInjector::areas(faults), FaultInjector::walls(faults));
  FaultInjector injector(faults, 1, true);
  const TruePose facing_y{0, 0, 0, 0, 0, std::numbers::pi / 2};  // its left is -x
  for (std::int64_t t = 5'000'000; t <= 7'000'000'000; t += 5'000'000) {
    injector.step(t, 0.005, facing_y, world);
    if (t == 5'250'000'000) {
      EXPECT_TRUE(injector.lidar_silent(0));
      EXPECT_FALSE(injector.bus_off());
    }
    if (t == 5'600'000'000) {
      EXPECT_TRUE(injector.bus_off());
      EXPECT_EQ(injector.can_loss(), 0.0);
    }
    if (t == 6'250'000'000) {
      EXPECT_EQ(injector.can_loss(), 0.25);
    }
  }
  EXPECT_NEAR(injector.estimator(FaultedEstimator::kVio).x_m, -1.0, 1e-6);  // 0.5 m/s for 2 s, to its left
  EXPECT_NEAR(injector.estimator(FaultedEstimator::kVio).y_m, 0.0, 1e-6);
  EXPECT_NEAR(injector.estimator(FaultedEstimator::kLio).x_m, -2.0, 1e-9);
  EXPECT_FALSE(injector.lidar_silent(0));
  EXPECT_FALSE(injector.bus_off());
  EXPECT_EQ(injector.can_loss(), 0.0);
}

TEST(FaultInjector, DustAndMudTakeTheWorldsGroundRoundTheRobotWhereTheyBegin) {
  const std::vector<Fault> faults = parse_fault_script(
      "faults:\n"
      "  - {at_s: 1, fault: dust, radius_m: 5, density: 0.3, for_s: 1}\n"
      "  - {at_s: 3, fault: mud, radius_m: 2, slip: 0.6, sink_mps: 0.02}\n",
      "faults.yaml", robot("husky"), kTasks);
  testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  FaultedWorld world(flat, FaultInjector::areas(faults), FaultInjector::walls(faults));
  FaultInjector injector(faults, 1, true);
  const auto at = [&](double t_s, double x_m) {
    const auto t = static_cast<std::int64_t>(t_s * 1e9);
    EXPECT_EQ(injector.changes_world(t), t_s == 1.0 || t_s == 2.0 || t_s == 3.0) << t_s;
    injector.step(t, 0.5, {x_m, 0, 0, 0, 0, 0}, world);
  };
  at(0.5, 0);
  EXPECT_EQ(world.surface(0, 0).dust_density, 0.0);
  at(1.0, 10);  // the burst, round (10, 0)
  EXPECT_EQ(world.surface(14, 0).dust_density, 0.3);
  EXPECT_EQ(world.surface(0, 0).dust_density, 0.0);
  at(2.0, 10);  // over
  EXPECT_EQ(world.surface(14, 0).dust_density, 0.0);
  at(3.0, 20);  // mud round (20, 0), for good
  at(100.0, 30);
  EXPECT_EQ(world.surface(21, 0).slip, 0.6);
  EXPECT_EQ(world.surface(23, 0).slip, 0.0);
}

TEST(FaultInjector, AnObstacleStandsAcrossTheRobotsHeadingAheadOfItForTheLidarAndTheWheels) {
  const std::vector<Fault> faults = parse_fault_script(
      "faults:\n  - {at_s: 2, fault: obstacle, ahead_m: 6, width_m: 3, height_m: 1.5}\n", "faults.yaml", robot("husky"),
      kTasks);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_DOUBLE_EQ(faults[0].thickness_m, 0.3);  // the default
  testing::AnalyticWorld flat([](double, double) { return 0.2f; });
  FaultedWorld world(flat, FaultInjector::areas(faults), FaultInjector::walls(faults));
  FaultInjector injector(faults, 1, true);
  const TruePose facing_y{1, 2, 0.2, 0, 0, std::numbers::pi / 2};  // at (1, 2): the wall's centre (1, 8)
  const double origin[3] = {1, 2, 0.7}, north[3] = {0, 1, 0}, east[3] = {1, 0, 0};
  EXPECT_FALSE(injector.changes_world(1'000'000'000));
  injector.step(1'000'000'000, 0.005, facing_y, world);
  EXPECT_FALSE(world.cast(origin, north, 100).hit);  // the analytic world is open
  EXPECT_FALSE(world.surface(1, 8).solid);
  EXPECT_TRUE(injector.changes_world(2'000'000'000));
  injector.step(2'000'000'000, 0.005, facing_y, world);
  const RayHit hit = world.cast(origin, north, 100);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.range_m, 5.85, 1e-9);  // its face, half its 0.3 m short of 6 m
  EXPECT_FALSE(world.cast(origin, north, 5.0).hit);
  EXPECT_FALSE(world.cast(origin, east, 100).hit);
  const double over[3] = {0, 1, 0.25};  // climbing over its 1.7 m top
  EXPECT_FALSE(world.cast(origin, over, 100).hit);
  EXPECT_TRUE(world.surface(1, 8).solid);
  EXPECT_TRUE(world.surface(2.45, 8.1).solid);  // 1.5 m either side
  EXPECT_FALSE(world.surface(2.6, 8).solid);
  EXPECT_FALSE(world.surface(1, 8.2).solid);
  EXPECT_FLOAT_EQ(world.ground_z(1, 8), 1.7f);
  EXPECT_FLOAT_EQ(world.ground_z(1, 7), 0.2f);
  EXPECT_FALSE(injector.changes_world(3'000'000'000));  // it stays
}

TEST(LossyCanBus, LosesTheSetShareOfFramesBothWaysTheSameOnesForTheSameSeed) {
  const auto lost_of_2000 = [](std::uint64_t seed) {
    drivers::VirtualCanNetwork network;
    auto drives = network.attach("drives", 4096), master = network.attach("drives", 4096);
    LossyCanBus lossy(*drives, seed);
    drivers::CanFrame frame;
    frame.id = 0x181;
    frame.dlc = 8;
    for (int i = 0; i < 500; ++i) EXPECT_EQ(lossy.send(frame), drivers::CanSendResult::kSent);  // no loss set yet
    lossy.set_loss(0.25);
    for (int i = 0; i < 1000; ++i) EXPECT_EQ(lossy.send(frame), drivers::CanSendResult::kSent);  // the sender is not told
    for (int i = 0; i < 1000; ++i) master->send(frame);
    std::size_t received = 0;
    for (drivers::CanFrame in; lossy.receive(in);) ++received;
    std::size_t arrived = 0;
    for (drivers::CanFrame in; master->receive(in);) ++arrived;
    EXPECT_EQ(arrived + received + lossy.lost(), 2500u);
    return lossy.lost();
  };
  const std::uint64_t lost = lost_of_2000(1);
  EXPECT_EQ(lost, lost_of_2000(1));
  EXPECT_NE(lost, lost_of_2000(2));
  EXPECT_NEAR(static_cast<double>(lost), 500.0, 60.0);  // a quarter of 2,000, within 3 sigma
}

}  // namespace
}  // namespace talus::platform::sim
