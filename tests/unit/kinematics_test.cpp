// Body twist to drives and back for each kind of robot, the acceleration and jerk
// limiter, and wheel odometry from encoder angles — on the shipped robots' geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "platform/kinematics/drive_kinematics.hpp"
#include "platform/kinematics/twist_limiter.hpp"
#include "platform/kinematics/wheel_odometry.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DriveKinematics, HuskyTurnsItsWheelsOverTheEffectiveTrackWidth) {
  const RobotConfig husky = load_robot_config("husky");
  const DriveKinematics k(husky);
  // 0.555 m between the wheels' contacts, × 1.875 for the skid.
  EXPECT_NEAR(k.effective_track_width_m(), 0.555 * 1.875, 1e-3);
  const DriveSetpoints straight = k.inverse({1.0, 0, 0});
  EXPECT_NEAR(straight.left_radps, 1.0 / 0.165, 1e-3);
  EXPECT_NEAR(straight.right_radps, 1.0 / 0.165, 1e-3);
  const DriveSetpoints spin = k.inverse({0, 0, 1.0});
  EXPECT_NEAR(spin.right_radps, 0.5 * k.effective_track_width_m() / 0.165, 1e-9);
  EXPECT_NEAR(spin.left_radps, -spin.right_radps, 1e-12);
  for (const BodyTwist twist : {BodyTwist{0.7, 0, 0.4}, BodyTwist{-0.3, 0, -1.2}, BodyTwist{1.0, 0, kPi / 2}}) {
    const BodyTwist back = k.forward(k.inverse(twist));
    EXPECT_NEAR(back.speed_mps, twist.speed_mps, 1e-12);
    EXPECT_NEAR(back.yaw_rate_radps, twist.yaw_rate_radps, 1e-12);
  }
  // Beyond the limits: 1 m/s and 90 deg/s at most; sideways never.
  const BodyTwist limited = k.limit({3.0, 0.5, 4.0});
  EXPECT_EQ(limited.speed_mps, 1.0);
  EXPECT_EQ(limited.lateral_mps, 0.0);
  EXPECT_NEAR(limited.yaw_rate_radps, kPi / 2, 1e-12);
  std::vector<double> wheels(2);
  k.drive_speeds(straight, husky.can->roles, wheels);
  EXPECT_EQ(wheels, (std::vector<double>{straight.left_radps, straight.right_radps}));
}

TEST(DriveKinematics, XmaxxSteersOnTheBicycleModelNoTighterThanItsRadius) {
  const RobotConfig xmaxx = load_robot_config("xmaxx");
  const DriveKinematics k(xmaxx);
  const double wheelbase = xmaxx.wheelbase_m;
  ASSERT_GT(wheelbase, 0.3);
  const DriveSetpoints turn = k.inverse({2.0, 0, 1.0});
  EXPECT_NEAR(turn.traction_radps, 2.0 / xmaxx.wheel_radius_m, 1e-9);
  EXPECT_NEAR(turn.steering_rad, std::atan(wheelbase * 1.0 / 2.0), 1e-12);
  const BodyTwist back = k.forward(turn);
  EXPECT_NEAR(back.yaw_rate_radps, 1.0, 1e-12);
  // 5 rad/s at 1 m/s is a 0.2 m radius: held to the 0.9 m minimum.
  EXPECT_NEAR(k.inverse({1.0, 0, 5.0}).steering_rad, std::atan(wheelbase / 0.9), 1e-12);
  EXPECT_NEAR(k.limit({1.0, 0, 5.0}).yaw_rate_radps, 1.0 / 0.9, 1e-12);
  // No turn without speed.
  const DriveSetpoints still = k.inverse({0, 0, 1.0});
  EXPECT_EQ(still.steering_rad, 0.0);
  EXPECT_EQ(still.traction_radps, 0.0);
}

TEST(DriveKinematics, SpotHasNoDrivesButMayWalkSideways) {
  const DriveKinematics k(load_robot_config("spot"));
  const DriveSetpoints s = k.inverse({1.0, 0.3, 0.5});
  EXPECT_EQ(s.left_radps, 0.0);
  EXPECT_EQ(s.traction_radps, 0.0);
  EXPECT_EQ(k.limit({1.0, 2.0, 0}).lateral_mps, 0.8);  // half of its 1.6 m/s
}

TEST(TwistLimiter, RampsWithinAccelerationAndJerkAndArrivesWithoutOvershoot) {
  TwistLimiter limiter({1.0, 4.0, 4.0, 16.0});
  const double dt = 0.01;
  double previous_speed = 0, previous_accel = 0, max_accel = 0, max_jerk = 0;
  int arrived_at = -1;
  for (int i = 1; i <= 300; ++i) {
    const BodyTwist now = limiter.step({1.0, 0, 0}, dt);
    const double accel = (now.speed_mps - previous_speed) / dt;
    max_accel = std::max(max_accel, std::abs(accel));
    max_jerk = std::max(max_jerk, std::abs(accel - previous_accel) / dt);
    EXPECT_LE(now.speed_mps, 1.0);
    if (arrived_at < 0 && now.speed_mps == 1.0) arrived_at = i;
    previous_speed = now.speed_mps;
    previous_accel = accel;
  }
  EXPECT_LE(max_accel, 1.0 + 1e-9);
  EXPECT_LE(max_jerk, 4.0 + 1e-6);
  // A 0.25 s jerk ramp at each end and the rest at 1 m/s²: 1.25 s, give or take a period.
  EXPECT_GE(arrived_at, 120);
  EXPECT_LE(arrived_at, 135);
  limiter.reset();
  EXPECT_EQ(limiter.step({0, 0, 0}, dt).speed_mps, 0.0);
}

TEST(WheelOdometry, IntegratesStraightRunsAndTurnsFromEncoderAngles) {
  const RobotConfig husky = load_robot_config("husky");
  const DriveKinematics k(husky);
  WheelOdometry odometry(k);
  const auto& roles = husky.can->roles;
  odometry.update(roles, std::vector<double>{5.0, 5.0});  // anchors: any start angle
  // One wheel revolution on both sides: 2 pi r straight ahead.
  odometry.update(roles, std::vector<double>{5.0 + 2 * kPi, 5.0 + 2 * kPi});
  EXPECT_NEAR(odometry.pose().x_m, 2 * kPi * 0.165, 1e-9);
  EXPECT_NEAR(odometry.pose().y_m, 0.0, 1e-12);
  // Spin in place by a quarter turn: each wheel covers B/2 × pi/2.
  const double wheel = 0.5 * k.effective_track_width_m() * (kPi / 2) / 0.165;
  const double left = 5.0 + 2 * kPi - wheel, right = 5.0 + 2 * kPi + wheel;
  for (int i = 1; i <= 10; ++i) {
    odometry.update(roles, std::vector<double>{5.0 + 2 * kPi - wheel * i / 10, 5.0 + 2 * kPi + wheel * i / 10});
  }
  EXPECT_NEAR(odometry.pose().yaw_rad, kPi / 2, 1e-9);
  EXPECT_NEAR(odometry.pose().x_m, 2 * kPi * 0.165, 1e-9);
  // Then a revolution forward goes along +y.
  odometry.update(roles, std::vector<double>{left + 2 * kPi, right + 2 * kPi});
  EXPECT_NEAR(odometry.pose().y_m, 2 * kPi * 0.165, 1e-9);
  EXPECT_NEAR(odometry.distance_m(), 2 * 2 * kPi * 0.165, 1e-9);
}

}  // namespace
}  // namespace talus::platform
