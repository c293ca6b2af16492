// The odometry multiplexer: which source it follows, each check that takes a source out,
// and that no switch moves the output.
#include "nav/odometry_mux.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "nav/wheel_inertial_odometry.hpp"

namespace talus::nav {
namespace {

using Id = OdometrySourceId;
constexpr std::int64_t kMs = 1'000'000;

// The robot drives straight along +x at 1 m/s from the origin. Each source reports that
// motion in a frame of its own (where its frame's origin lies in the world), at its own
// rate, through a fault a test may put on it; every 20 ms the mux is updated, as the
// odometry ingest task does.
struct Bench {
  OdometryMux mux{OdometryMuxConfig{}};
  std::array<Pose2D, kOdometrySources> frames{Pose2D{}, Pose2D{}, Pose2D{5, -3, 0.5}};
  std::array<std::int64_t, kOdometrySources> period_ns{20 * kMs, 100 * kMs, 50 * kMs};
  std::array<std::function<bool(std::int64_t, OdometrySample&)>, kOdometrySources> fault{};
  std::function<double(std::int64_t)> speed_mps = [](std::int64_t) { return 1.0; };
  std::function<double(std::int64_t)> wheel_speed_mps = [](std::int64_t) { return 1.0; };
  std::array<double, kOdometrySources> speed_scale{1, 1, 1};  // how far each source thinks the robot went
  std::int64_t now_ns = 0;
  double true_x_m = 0, wheel_x_m = 0;
  void run_until(std::int64_t end_ns) {
    while (now_ns < end_ns) {
      now_ns += 20 * kMs;
      true_x_m += speed_mps(now_ns) * 0.02;
      wheel_x_m += wheel_speed_mps(now_ns) * 0.02;  // what the wheels turned
      for (std::size_t i = 0; i < kOdometrySources; ++i) {
        if (now_ns % period_ns[i] != 0) continue;
        const Pose2D p = relative(frames[i], {speed_scale[i] * (i == 0 ? wheel_x_m : true_x_m), 0, 0});
        OdometrySample s;
        s.stamp_ns = now_ns;
        s.x_m = p.x_m;
        s.y_m = p.y_m;
        s.yaw_rad = p.yaw_rad;
        if (fault[i] && !fault[i](now_ns, s)) continue;
        mux.observe(static_cast<Id>(i), s);
      }
      mux.update(now_ns);
    }
  }
};

TEST(OdometryMux, FollowsTheLidarInertialSourceWhenAllAreClean) {
  Bench b;
  b.run_until(3000 * kMs);
  ASSERT_TRUE(b.mux.has_pose());
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  EXPECT_EQ(b.mux.switches(), 0u);
  EXPECT_NEAR(b.mux.pose().x_m, 3.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
  for (std::size_t i = 0; i < kOdometrySources; ++i) EXPECT_EQ(b.mux.flags(static_cast<Id>(i)), 0) << i;
}

TEST(OdometryMux, ASilentSourceTimesOutAndTheVisualOneTakesOverWithoutAJump) {
  Bench b;
  b.fault[1] = [](std::int64_t t, OdometrySample&) { return t <= 3000 * kMs; };  // LIO stops at 3 s
  b.run_until(3400 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);  // 0.4 s of silence: not yet
  b.run_until(3520 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kTimedOut);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  EXPECT_EQ(b.mux.switches(), 1u);
  // The VIO's frame is 5 m and 0.5 rad away; the output goes on in the LIO's.
  b.run_until(5000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 5.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().yaw_rad, 0.0, 1e-9);
}

TEST(OdometryMux, ARelocalisationJumpIsRefusedAndTheSourceRejoinsOnceItsWindowIsClean) {
  Bench b;
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    if (t >= 3000 * kMs) s.y_m += 1.0;  // at 3 s the LIO jumps 1 m sideways, and stays there
    return true;
  };
  b.run_until(3000 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);  // 10 m/s from one sample to the next
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
  b.run_until(3100 * kMs);
  // The jump sits in its consistency window for 1.5 s; then 2 s clean before it is followed.
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kInconsistent);
  b.run_until(6400 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  b.run_until(6600 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  EXPECT_EQ(b.mux.switches(), 2u);
  // The jump never reached the output, and it moved the LIO's frame, not the robot: the
  // output does not glide onto the jumped frame.
  b.run_until(30000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 30.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
}

TEST(OdometryMux, AfterAnOutageOfTheMapSourceThePoseGlidesBackOntoIt) {
  Bench b;
  b.speed_scale = {1.1, 1.0, 1.1};  // the wheels and the VIO both see 10 % too far
  b.fault[1] = [](std::int64_t t, OdometrySample&) { return t <= 3000 * kMs || t > 4000 * kMs; };
  b.run_until(6080 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);  // from 3.52 s, the LIO silent
  b.run_until(6100 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);  // back from 4.1 s: 2 s later
  // From the LIO's last pose at 3 s to 6.1 s the VIO carried the output 3.41 m: 0.31 m long.
  EXPECT_NEAR(b.mux.pose().x_m, 6.41, 1e-9);
  b.run_until(8000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 8.0 + 0.31 - 0.05 * 1.9, 1e-9);  // gliding back at 5 cm/s
  b.run_until(14000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 14.0, 1e-9);
}

// Dust makes an estimator jump as well as say it is degraded: an outage, not a moved
// frame, so the pose glides back onto it as after silence.
TEST(OdometryMux, AfterADegradedSpellWithJumpsThePoseStillGlidesBack) {
  Bench b;
  b.speed_scale = {1.1, 1.0, 1.1};
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    s.degraded = t > 3000 * kMs && t <= 4000 * kMs;
    if (s.degraded) s.y_m += t % (200 * kMs) == 0 ? 0.5 : -0.5;  // 10 m/s from sample to sample
    return true;
  };
  b.run_until(3100 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  // Its jumps stay in its window until 5.5 s; followed again 2 s later, 0.45 m long
  // (the VIO's 10 % since 3 s), it glides back by 20 s.
  b.run_until(7580 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  b.run_until(7600 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  b.run_until(20000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 20.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
}

TEST(OdometryMux, ADriftingSourceIsOutvotedByTheTwoThatAgree) {
  Bench b;
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    if (t > 3000 * kMs) s.y_m += 0.5e-9 * static_cast<double>(t - 3000 * kMs);  // 0.5 m/s sideways from 3 s
    return true;
  };
  b.run_until(3500 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  b.run_until(3800 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kInconsistent);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  // What drifted in before the vote stays in the output: 0.5 m/s over the 0.7 s the
  // disagreement took to pass 0.15 m + 10 % of the window's 1.5 m (judged at LIO samples).
  b.run_until(5000 * kMs);
  EXPECT_GT(b.mux.pose().y_m, 0.29);
  EXPECT_LT(b.mux.pose().y_m, 0.36);
  EXPECT_NEAR(b.mux.pose().x_m, 5.0, 1e-9);
}

TEST(OdometryMux, AFrozenPoseIsOutvotedToo) {
  Bench b;
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    if (t > 3000 * kMs) s.x_m = 3.0;  // the estimator keeps sending its last pose
    return true;
  };
  b.run_until(4000 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kInconsistent);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
}

TEST(OdometryMux, WheelsTurningFasterThanTheRobotGoesAreSlip) {
  Bench b;
  b.speed_mps = [](std::int64_t t) { return t > 2000 * kMs ? 0.2 : 1.0; };  // mud from 2 s
  b.run_until(4000 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kWheelInertial), odometry_flag::kWheelSlip);
  EXPECT_EQ(b.mux.flags(Id::kLio), 0);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  b.speed_mps = [](std::int64_t) { return 1.0; };
  b.run_until(6000 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kWheelInertial), 0);
}

TEST(OdometryMux, ADegradedOrUncertainSourceIsLeftAndRejoinedAfterItsRecoveryTime) {
  Bench b;
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    s.degraded = t > 2000 * kMs && t <= 3000 * kMs;  // dust from 2 to 3 s
    s.position_variance_m2 = t > 6000 * kMs && t <= 6500 * kMs ? 0.25 : 0.0004;  // sigma 0.5 m from 6 to 6.5 s
    return true;
  };
  b.run_until(2100 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kDegraded);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  b.run_until(5080 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), 0);
  EXPECT_EQ(b.mux.followed(), Id::kVio);  // clean from 3.1 s: followed again from 5.1 s
  b.run_until(5100 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  b.run_until(6100 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kCovariance);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  b.run_until(8580 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kVio);
  b.run_until(8600 * kMs);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  EXPECT_EQ(b.mux.switches(), 4u);
  b.run_until(9000 * kMs);
  EXPECT_NEAR(b.mux.pose().x_m, 9.0, 1e-9);
  EXPECT_NEAR(b.mux.pose().y_m, 0.0, 1e-9);
}

TEST(OdometryMux, WithNothingCleanItStaysWithTheSourceThatStillDelivers) {
  Bench b;
  b.fault[0] = [](std::int64_t t, OdometrySample&) { return t <= 1000 * kMs; };
  b.fault[2] = [](std::int64_t t, OdometrySample&) { return t <= 1000 * kMs; };
  b.fault[1] = [](std::int64_t t, OdometrySample& s) {
    s.degraded = t > 2000 * kMs;
    return true;
  };
  b.run_until(4000 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kLio), odometry_flag::kDegraded);
  EXPECT_EQ(b.mux.followed(), Id::kLio);
  EXPECT_NEAR(b.mux.pose().x_m, 4.0, 1e-9);
  // The wheels speak again: clean, though not yet for 2 s, they beat a degraded LIO.
  b.fault[0] = nullptr;
  b.run_until(4040 * kMs);
  EXPECT_EQ(b.mux.flags(Id::kWheelInertial), 0);
  EXPECT_EQ(b.mux.followed(), Id::kWheelInertial);
}

TEST(OdometryMux, AnAccelerationNoPlatformMakesIsRefused) {
  OdometryMuxConfig config;
  config.glide_mps = 0;  // the LIO's frame is the output's: no gliding back onto it here
  OdometryMux mux{config};
  const auto at = [](std::int64_t t_ms, double x_m) {
    OdometrySample s;
    s.stamp_ns = t_ms * kMs;
    s.x_m = x_m;
    return s;
  };
  mux.observe(Id::kLio, at(0, 0));
  mux.update(0);
  EXPECT_TRUE(mux.observe(Id::kLio, at(100, 0.1)));  // 1 m/s
  // 1 m/s to 1.9 m/s in 0.1 s is 9 m/s^2, under the 10 allowed; to 1.9 from 0.5 is 14.
  EXPECT_TRUE(mux.observe(Id::kLio, at(200, 0.29)));
  EXPECT_FALSE(mux.observe(Id::kLio, at(300, 0.34)));
  EXPECT_EQ(mux.flags(Id::kLio), odometry_flag::kAcceleration);
  EXPECT_NEAR(mux.pose().x_m, 0.29, 1e-12);
  // Re-anchored on the refused sample: the next moves the output by its own step only.
  EXPECT_TRUE(mux.observe(Id::kLio, at(400, 0.39)));
  EXPECT_NEAR(mux.pose().x_m, 0.34, 1e-12);
}

TEST(OdometryMux, DropsSamplesNoNewerThanTheSourcesLast) {
  OdometryMux mux{OdometryMuxConfig{}};
  OdometrySample s;
  s.stamp_ns = 100;
  mux.observe(Id::kVio, s);
  mux.observe(Id::kVio, s);
  s.stamp_ns = 50;
  mux.observe(Id::kVio, s);
  EXPECT_EQ(mux.dropped(), 2u);
  EXPECT_FALSE(mux.update(100));  // the LIO, preferred, is waited for ...
  EXPECT_FALSE(mux.has_pose());
  s.stamp_ns = 600 * kMs;
  mux.observe(Id::kVio, s);
  EXPECT_TRUE(mux.update(600 * kMs));  // ... for 0.5 s
  EXPECT_EQ(mux.followed(), Id::kVio);
}

TEST(OdometryMux, NamesItsSourcesAndFlags) {
  Id id = Id::kLio;
  EXPECT_TRUE(odometry_source_named("wheel_inertial", id));
  EXPECT_EQ(id, Id::kWheelInertial);
  EXPECT_FALSE(odometry_source_named("gps", id));
  EXPECT_STREQ(to_string(Id::kVio), "vio");
  EXPECT_STREQ(odometry_flag::name(6), "wheel_slip");
}

TEST(WheelInertialOdometry, IntegratesTheMeasuredTwistAlongTheGyrosHeading) {
  WheelInertialOdometry odometry;
  odometry.step(0, {1.0, 0, 0.5}, 0.01, -0.02);
  const OdometrySample& p = odometry.step(2'000'000'000, {0, 0, 0}, 0.01, -0.02);
  // A 2 s arc at 1 m/s turning 0.5 rad/s: radius 2 m, 1 rad.
  EXPECT_NEAR(p.x_m, 2 * std::sin(1.0), 1e-12);
  EXPECT_NEAR(p.y_m, 2 * (1 - std::cos(1.0)), 1e-12);
  EXPECT_NEAR(p.yaw_rad, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.roll_rad, 0.01);
  EXPECT_EQ(p.stamp_ns, 2'000'000'000);
  EXPECT_EQ(odometry.step(1'000'000'000, {1, 0, 0}, 0, 0).stamp_ns, 2'000'000'000);  // older: ignored
}

}  // namespace
}  // namespace talus::nav
