// The simulated odometry sources: wheel odometry drifts by its scale error and is blind to
// slip, the LIO jumps by its configured relocalisation and degrades in dust, the VIO
// drifts smoothly in a frame of its own.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "../support/analytic_world.hpp"
#include "drivers/odometry_datagram.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/odometry_sim.hpp"

namespace {

using talus::drivers::OdometryDatagram;
using talus::drivers::OdometrySource;

struct Drive {
  std::vector<OdometryDatagram> wheel, lio, vio;
};

// Drives the Husky straight at 1 m/s for `seconds` from `start`, collecting the datagrams.
Drive drive(const talus::platform::sim::World& world, const talus::platform::sim::OdometryNoise& noise,
            double seconds, talus::platform::sim::Pose2 start = {0, 0, 0}, bool wheels = true) {
  talus::platform::sim::RobotSim robot(world, talus::platform::load_robot_config("husky"), start);
  talus::platform::sim::OdometrySim odometry(noise, 1, wheels);
  Drive out;
  constexpr std::int64_t kStepNs = 5'000'000;
  for (std::int64_t t = kStepNs; t <= static_cast<std::int64_t>(seconds * 1e9); t += kStepNs) {
    robot.step(0.005, {1.0, 0, 0});
    odometry.update(t, 0.005, robot, world, [&](const talus::platform::sim::DatagramBytes& bytes) {
      OdometryDatagram d;
      ASSERT_EQ(talus::drivers::decode(bytes, d), talus::drivers::DatagramError::kNone);
      if (d.source == OdometrySource::kWheel) out.wheel.push_back(d);
      if (d.source == OdometrySource::kLio) out.lio.push_back(d);
      if (d.source == OdometrySource::kVio) out.vio.push_back(d);
    });
  }
  return out;
}

talus::platform::sim::OdometryNoise quiet() {
  talus::platform::sim::OdometryNoise n;
  n.wheel_yaw_rate_bias_radps = 0;
  n.lio_noise_m = 0;
  n.gyro_noise_radps = 0;
  n.attitude_noise_rad = 0;
  return n;
}

TEST(OdometrySim, WheelOdometryDriftsByItsScaleErrorAndMissesSlip) {
  talus::testing::AnalyticWorld mud([](double, double) { return 0.0f; }, {0.5, 0.0, 0.0}, 5.0);
  const Drive d = drive(mud, quiet(), 10.5);
  // 10 s at 1 m/s after 0.5 s of acceleration: the wheels turned 10.0 m, 2 % long; but from
  // x = 5 m the mud halves the ground covered while the wheels keep counting.
  ASSERT_FALSE(d.wheel.empty());
  EXPECT_NEAR(d.wheel.back().x_m, 10.0 * 1.02, 0.05);
  ASSERT_FALSE(d.lio.empty());
  EXPECT_NEAR(d.lio.back().x_m, 5.0 + 0.5 * 5.0, 0.1);
}

TEST(OdometrySim, LioErrorWandersSmoothlyWithItsConfiguredSpread) {
  // Driving along y = 0, the LIO's y is its error alone. Over 120 s (1,200 poses) it
  // spreads by about the configured 2 cm, but from one pose to the next it moves only
  // 2 cm x sqrt(2 (1 - exp(-0.1 s / 2 s))) = 6.2 mm; white noise (noise_time_s 0) would
  // move 2.8 cm.
  talus::testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  const auto spread = [&](double time_s) {
    talus::platform::sim::OdometryNoise noise = quiet();
    noise.lio_noise_m = 0.02;
    noise.lio_noise_time_s = time_s;
    const Drive d = drive(flat, noise, 120.0);
    double error2 = 0, step2 = 0;
    for (std::size_t i = 0; i < d.lio.size(); ++i) {
      error2 += d.lio[i].y_m * d.lio[i].y_m;
      if (i > 0) step2 += (d.lio[i].y_m - d.lio[i - 1].y_m) * (d.lio[i].y_m - d.lio[i - 1].y_m);
    }
    const auto n = static_cast<double>(d.lio.size());
    return std::pair{std::sqrt(error2 / n), std::sqrt(step2 / (n - 1))};
  };
  const auto [wander, wander_step] = spread(2.0);
  EXPECT_NEAR(wander, 0.02, 0.006);
  EXPECT_NEAR(wander_step, 0.0062, 0.0008);
  const auto [white, white_step] = spread(0.0);
  EXPECT_NEAR(white, 0.02, 0.002);
  EXPECT_NEAR(white_step, 0.02 * std::sqrt(2.0), 0.003);
}

TEST(OdometrySim, LioJumpsByItsRelocalisationStep) {
  talus::testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  talus::platform::sim::OdometryNoise noise = quiet();
  noise.lio_jump_every_s = 2.0;
  noise.lio_jump_m = 1.5;
  const Drive jumping = drive(flat, noise, 3.0);
  const Drive steady = drive(flat, quiet(), 3.0);
  ASSERT_EQ(jumping.lio.size(), steady.lio.size());
  const auto offset = [&](std::size_t i) {
    return std::hypot(jumping.lio[i].x_m - steady.lio[i].x_m, jumping.lio[i].y_m - steady.lio[i].y_m);
  };
  EXPECT_NEAR(offset(10), 0.0, 1e-9);   // t = 1.1 s
  EXPECT_NEAR(offset(25), 1.5, 1e-9);   // t = 2.6 s: one jump of 1.5 m
}

TEST(OdometrySim, LioAndVioDegradeAndDropOutInDust) {
  talus::testing::AnalyticWorld dusty([](double, double) { return 0.0f; }, {0.0, 0.0, 0.2}, 3.0);
  talus::platform::sim::OdometryNoise noise = quiet();
  noise.lio_dust_dropout = 0.5;
  noise.vio_dust_dropout = 0.8;
  const Drive d = drive(dusty, noise, 10.0);
  const auto count = [](const std::vector<OdometryDatagram>& poses) {
    std::pair<double, double> clear_degraded{0, 0};
    for (const auto& p : poses) (p.degraded ? clear_degraded.second : clear_degraded.first) += 1;
    return clear_degraded;
  };
  // About 3.5 s clear and 6.5 s in dust. The LIO at 10 Hz: 35 poses, then half of 65; the
  // VIO at 20 Hz: 70, then a fifth of 130.
  const auto [lio_clear, lio_degraded] = count(d.lio);
  EXPECT_NEAR(lio_clear, 35.0, 2.0);
  EXPECT_NEAR(lio_degraded, 32.0, 10.0);
  const auto [vio_clear, vio_degraded] = count(d.vio);
  EXPECT_NEAR(vio_clear, 70.0, 3.0);
  EXPECT_NEAR(vio_degraded, 26.0, 12.0);
}

TEST(OdometrySim, VioDriftsSmoothlyInAFrameOfItsOwn) {
  // Starting at (3, 4) facing +y: the VIO starts at its own origin facing its +x.
  talus::testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  talus::platform::sim::OdometryNoise noise = quiet();
  noise.vio_scale_error = 0.01;
  const Drive d = drive(flat, noise, 10.5, {3, 4, std::acos(0.0)}, false);
  EXPECT_TRUE(d.wheel.empty());  // a robot with CAN drives reports none: Talus reads its drives
  ASSERT_EQ(d.vio.size(), 211u);  // at the first step, then at 20 Hz
  EXPECT_NEAR(d.vio.front().x_m, 0.0, 0.01);
  const double travelled_m = d.lio.back().y_m - 4.0;  // the quiet LIO is the truth, in the world's frame
  EXPECT_NEAR(d.vio.back().x_m / travelled_m, 1.0, 0.03);  // 3 sigma of its 1 % scale error
  EXPECT_NEAR(d.vio.back().y_m, 0.0, 0.05);
  // Its error is in its motion: at a steady 1 m/s, its speed from pose to pose stays
  // within its scale error of 1 m/s — no jitter to mistake for acceleration.
  for (std::size_t i = 40; i < d.vio.size(); ++i) {
    const double speed = std::hypot(d.vio[i].x_m - d.vio[i - 1].x_m, d.vio[i].y_m - d.vio[i - 1].y_m) / 0.05;
    EXPECT_NEAR(speed, 1.0, 0.03) << i;
  }
}

}  // namespace
