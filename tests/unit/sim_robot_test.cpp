// The simulated robot's ground truth: settling, slip, and each critical failure detected
// at the right kind, place and time on analytic terrain.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "platform/robot/robot_config.hpp"
#include "platform/sim/robot_sim.hpp"
#include "../support/analytic_world.hpp"

namespace {

using talus::platform::RobotConfig;
using talus::platform::sim::BodyCommand;
using talus::platform::sim::FailureKind;
using talus::platform::sim::RobotSim;

using talus::testing::AnalyticWorld;

RobotConfig husky() { return talus::platform::load_robot_config("husky"); }

// Drives straight ahead at `speed` for up to `seconds` at 100 Hz.
void drive(RobotSim& robot, double speed, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 100) && !robot.disabled(); ++i) {
    robot.step(0.01, BodyCommand{speed, 0, 0});
  }
}

TEST(RobotSim, SettlesOnASlope) {
  const double slope = std::tan(10.0 * std::numbers::pi / 180.0);
  AnalyticWorld world([&](double x, double) { return static_cast<float>(slope * x); });
  RobotSim robot(world, husky(), {0, 0, 0});
  EXPECT_NEAR(robot.pose().pitch_rad, -10.0 * std::numbers::pi / 180.0, 1e-6);  // nose up
  EXPECT_NEAR(robot.pose().roll_rad, 0.0, 1e-9);
  drive(robot, 1.0, 3.0);
  EXPECT_FALSE(robot.disabled());
  EXPECT_NEAR(robot.pose().z_m, slope * robot.pose().x_m, 1e-6);
  EXPECT_NEAR(robot.max_speed_reached_mps(), 1.0, 1e-6);
}

TEST(RobotSim, DrivingOverACliffIsAFallAtTheEdge) {
  AnalyticWorld world([](double x, double) { return x < 5.0 ? 0.0f : -3.0f; });
  RobotSim robot(world, husky(), {0, 0, 0});
  drive(robot, 1.0, 20.0);
  ASSERT_EQ(robot.failures().size(), 1u);
  const auto& f = robot.failures()[0];
  EXPECT_EQ(f.kind, FailureKind::kFall);
  // The front wheels (0.40 m ahead of the centre) leave the edge: the centre is 0.4 m short.
  EXPECT_NEAR(f.x_m, 5.0 - 0.4, 0.03);
  EXPECT_NEAR(f.time_s, 4.6 + 0.5, 0.05);  // 0.5 s lost accelerating to 1 m/s at 1 m/s^2
}

TEST(RobotSim, DrivingIntoAWallIsACollision) {
  AnalyticWorld world([](double x, double) { return x < 5.0 ? 0.0f : 2.0f; });
  RobotSim robot(world, husky(), {0, 0, 0});
  drive(robot, 1.0, 20.0);
  ASSERT_EQ(robot.failures().size(), 1u);
  EXPECT_EQ(robot.failures()[0].kind, FailureKind::kCollision);
  // The bumper (half the 0.99 m body ahead of the centre) meets the wall, within a cell.
  EXPECT_NEAR(robot.failures()[0].x_m, 5.0 - 0.495, 0.06);
}

// A hole 0.3 m across and 0.5 m deep under the left wheels' track only: each left contact
// in turn hangs over it at the chassis' plane while the others carry the robot, and meets
// the far rim level with itself — no fall, no rise. (Measured from the hole's floor, the
// rim was once a 0.5 m rise: a collision.)
TEST(RobotSim, AContactHangsOverAHoleTheOthersBridge) {
  const RobotConfig robot_config = husky();
  const double left = 0.5 * robot_config.track_width_m;
  AnalyticWorld world([&](double x, double y) { return std::hypot(x - 3.0, y - left) < 0.15 ? -0.5f : 0.0f; });
  RobotSim robot(world, robot_config, {0, 0, 0});
  drive(robot, 1.0, 6.0);
  EXPECT_TRUE(robot.failures().empty()) << robot.failures()[0].detail.data();
  EXPECT_GT(robot.pose().x_m, 5.0);
  EXPECT_NEAR(robot.pose().z_m, 0.0, 1e-9);
}

TEST(RobotSim, ClimbingATooSteepRampIsATipOver) {
  const double slope = std::tan(40.0 * std::numbers::pi / 180.0);
  AnalyticWorld world([&](double x, double) { return x < 5.0 ? 0.0f : static_cast<float>(slope * (x - 5.0)); });
  RobotSim robot(world, husky(), {0, 0, 0});
  drive(robot, 1.0, 20.0);
  ASSERT_EQ(robot.failures().size(), 1u);
  EXPECT_EQ(robot.failures()[0].kind, FailureKind::kTipOver);
  // It tips once enough of the wheelbase is on the ramp for the plane to pass 25 degrees.
  EXPECT_GT(robot.failures()[0].x_m, 4.6);
  EXPECT_LT(robot.failures()[0].x_m, 5.4);
}

TEST(RobotSim, TheTrackedRobotClimbsWhatStopsTheHusky) {
  // A 0.3 m kerb: over the Husky's 0.1 m step, under the Telemax's 0.4 m.
  AnalyticWorld world([](double x, double) { return x < 3.0 ? 0.0f : 0.3f; });
  RobotSim husky_robot(world, husky(), {0, 0, 0});
  drive(husky_robot, 1.0, 10.0);
  ASSERT_EQ(husky_robot.failures().size(), 1u);
  EXPECT_EQ(husky_robot.failures()[0].kind, FailureKind::kCollision);
  RobotSim telemax(world, talus::platform::load_robot_config("telemax"), {0, 0, 0});
  drive(telemax, 1.0, 10.0);
  EXPECT_FALSE(telemax.disabled());
  EXPECT_GT(telemax.pose().x_m, 6.0);
  EXPECT_NEAR(telemax.pose().z_m, 0.3, 1e-6);
  EXPECT_NEAR(telemax.pose().pitch_rad, 0.0, 1e-9);
}

TEST(RobotSim, ATrackRidesTheStairNosingsUpAFlight) {
  // Eight 0.17 m steps of 0.28 m from x = 3 to a landing 1.36 m up (the mine's flight). A
  // rigid track rests on the highest ground along it, so mid-flight it lies on the
  // nosings, at the flight's pitch; the Husky meets the first riser as a wall.
  const auto stairs = [](double x, double) {
    if (x < 3.0) return 0.0f;
    return static_cast<float>(0.17 * std::min(8.0, std::floor((x - 3.0) / 0.28) + 1.0));
  };
  AnalyticWorld world(stairs);
  RobotSim husky_robot(world, husky(), {0, 0, 0});
  drive(husky_robot, 0.3, 20.0);
  ASSERT_EQ(husky_robot.failures().size(), 1u);
  EXPECT_EQ(husky_robot.failures()[0].kind, FailureKind::kCollision);
  RobotSim telemax(world, talus::platform::load_robot_config("telemax"), {0, 0, 0});
  for (int i = 0; i < 3000 && telemax.pose().x_m < 4.12; ++i) telemax.step(0.01, BodyCommand{0.3, 0, 0});
  ASSERT_FALSE(telemax.disabled()) << telemax.failures()[0].detail.data();
  // Centre over the flight's middle, each third of the track on its highest tread:
  // 1.02 m at 0.32 m ahead, 0.85 m under the centre, 0.68 m at 0.275 m behind; the line
  // through them climbs at 0.570, within 2° of the flight's 0.17 / 0.28.
  EXPECT_NEAR(telemax.pose().pitch_rad, -std::atan(0.5695), 1e-3);
  drive(telemax, 0.3, 30.0);
  EXPECT_FALSE(telemax.disabled());
  EXPECT_GT(telemax.pose().x_m, 8.0);
  EXPECT_NEAR(telemax.pose().z_m, 1.36, 1e-5);
  EXPECT_NEAR(telemax.pose().pitch_rad, 0.0, 1e-9);
}

TEST(RobotSim, DeepMudSinksASlowRobotUntilItIsStuck) {
  AnalyticWorld world([](double, double) { return 0.0f; }, {0.6, 0.05, 0.0}, 2.0);
  RobotSim robot(world, husky(), {0, 0, 0});
  drive(robot, 0.15, 60.0);
  ASSERT_EQ(robot.failures().size(), 1u);
  EXPECT_EQ(robot.failures()[0].kind, FailureKind::kStuck);
  EXPECT_GT(robot.failures()[0].x_m, 2.0);
  // Wheel odometry still sees the wheels turning: the seed's non-geometric hazard.
  EXPECT_GT(robot.distance_m(), 2.0);
}

TEST(RobotSim, AckermannCannotTurnTighterThanItsRadius) {
  AnalyticWorld world([](double, double) { return 0.0f; });
  RobotSim car(world, talus::platform::load_robot_config("xmaxx"), {0, 0, 0});
  for (int i = 0; i < 300; ++i) car.step(0.01, BodyCommand{0.5, 0, 3.0});
  // |yaw rate| <= v / 0.9 m.
  EXPECT_LE(std::abs(car.yaw_rate_radps()), 0.5 / 0.9 + 1e-9);
  RobotSim husky_robot(world, husky(), {0, 0, 0});
  for (int i = 0; i < 300; ++i) husky_robot.step(0.01, BodyCommand{0.0, 0, 1.0});
  EXPECT_NEAR(husky_robot.pose().x_m, 0.0, 1e-9);  // turns in place
  EXPECT_NEAR(husky_robot.yaw_rate_radps(), 1.0, 1e-9);
}

}  // namespace
