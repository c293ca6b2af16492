// The tracking controller on the Husky's primitives, closing the loop over a platform that
// does what it is told: following a plan, and braking along the last moving one.
#include "nav/primitive_tracker.hpp"

#include <gtest/gtest.h>

#include "../support/husky_primitives.hpp"

#include <cmath>
#include <limits>

namespace {

using namespace talus::nav;

constexpr std::int64_t kTickNs = 20'000'000;  // the drive task's 50 Hz

LocalPlan moving(std::size_t first, std::int64_t stamp_ns) {
  LocalPlan plan;
  plan.status = LocalPlanStatus::kMoving;
  plan.first = static_cast<std::uint32_t>(first);
  plan.continuation = 5;  // straight on at the first motion's speed
  plan.stamp_ns = stamp_ns;
  return plan;
}

LocalPlan nothing_safe(std::int64_t stamp_ns) {
  LocalPlan plan;
  plan.status = LocalPlanStatus::kNothingSafe;
  plan.stamp_ns = stamp_ns;
  return plan;
}

// How far `pose` lies from the primitive's path.
double off_path_m(const MotionPrimitiveLibrary& library, const LocalPlan& plan, const Pose2D& pose) {
  double nearest = std::numeric_limits<double>::infinity();
  for (double t = 0; t <= library.duration_s(plan.first, plan.continuation); t += 0.001) {
    const Pose2D p = library.pose_at(plan.first, plan.continuation, t);
    nearest = std::min(nearest, std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m));
  }
  return nearest;
}

struct Tracker {
  MotionPrimitiveLibrary library{talus::testing::husky_primitives()};
  PrimitiveTracker tracker{library, PrimitiveTrackerConfig{}};
};

TEST(PrimitiveTracker, OnThePathCommandsThePlannedTwist) {
  Tracker t;
  const std::size_t f = 3 * 31 + 20;  // 1 m/s, turning left
  const Twist2D planned = t.library.first(f).twist;
  ASSERT_GT(planned.yaw_rate_radps, 0.0);
  const Twist2D command = t.tracker.command(moving(f, 0), {}, kTickNs);
  EXPECT_NEAR(command.speed_mps, planned.speed_mps, 1e-9);
  EXPECT_NEAR(command.yaw_rate_radps, planned.yaw_rate_radps, 1e-9);
}

TEST(PrimitiveTracker, WithNoMovingPlanStandsStill) {
  Tracker t;
  EXPECT_EQ(t.tracker.command(nothing_safe(0), {}, kTickNs), Twist2D{});
  LocalPlan no_route = nothing_safe(0);
  no_route.status = LocalPlanStatus::kNoRoute;
  EXPECT_EQ(t.tracker.command(no_route, {}, kTickNs), Twist2D{});
}

// 0.2 s along a left turn at 1 m/s, then nothing is safe: the robot brakes along the
// turn — speed and yaw rate ramped down together over the 1 s the Husky needs to shed
// 1 m/s at 1 m/s², the turn's curvature held — and stands 0.5 m on, on the path.
TEST(PrimitiveTracker, NothingSafeBrakesAlongTheLastMovingPlansPath) {
  Tracker t;
  const std::size_t f = 3 * 31 + 20;
  const LocalPlan plan = moving(f, 0);
  const double curvature = t.library.first(f).twist.yaw_rate_radps / t.library.first(f).twist.speed_mps;
  Pose2D pose;
  std::int64_t now_ns = 0;
  for (; now_ns < 200'000'000; now_ns += kTickNs) pose = advance(pose, t.tracker.command(plan, pose, now_ns), 0.02);
  const Pose2D told_to_stop = pose;
  const LocalPlan stop = nothing_safe(now_ns);
  double braked_m = 0;
  int ticks = 0;
  for (;; now_ns += kTickNs, ++ticks) {
    const Twist2D command = t.tracker.command(stop, pose, now_ns);
    if (command == Twist2D{}) break;
    if (ticks == 25) {  // 0.5 s on: half the speed, the same curvature
      EXPECT_NEAR(command.speed_mps, 0.5, 0.03);  // give or take the tracking law's corrections
      EXPECT_NEAR(command.yaw_rate_radps / command.speed_mps, curvature, 0.05 * curvature);
    }
    pose = advance(pose, command, 0.02);
    braked_m += command.speed_mps * 0.02;
    ASSERT_LT(ticks, 100);
  }
  EXPECT_EQ(ticks, 50);  // 1 s at 50 Hz
  EXPECT_NEAR(braked_m, 0.5, 0.02);
  EXPECT_GT(std::hypot(pose.x_m - told_to_stop.x_m, pose.y_m - told_to_stop.y_m), 0.45);
  EXPECT_LT(off_path_m(t.library, plan, pose), 0.01);
  // At rest it stays so, and a moving plan sets it off again.
  EXPECT_EQ(t.tracker.command(stop, pose, now_ns + kTickNs), Twist2D{});
  EXPECT_GT(t.tracker.command(moving(f, now_ns + kTickNs), pose, now_ns + 2 * kTickNs).speed_mps, 0.9);
}

// A plan that stops coming (the planner late, or gone) brakes the robot the same way.
TEST(PrimitiveTracker, AStalePlanBrakesAlongItsPath) {
  Tracker t;
  const std::size_t f = 3 * 31 + 20;
  const LocalPlan plan = moving(f, 0);
  EXPECT_GT(t.tracker.command(plan, {}, kTickNs).speed_mps, 0.99);
  const std::int64_t stale_ns = 700'000'000;  // past max_age_s, 0.6 s
  const Twist2D first = t.tracker.command(plan, t.library.pose_at(f, 5, 0.7), stale_ns);
  EXPECT_NEAR(first.speed_mps, 1.0, 0.05);
  const Twist2D later = t.tracker.command(plan, t.library.pose_at(f, 5, 1.0), stale_ns + 500'000'000);
  EXPECT_NEAR(later.speed_mps, 0.5, 0.05);
  EXPECT_EQ(t.tracker.command(plan, t.library.pose_at(f, 5, 1.2), stale_ns + 1'000'000'000), Twist2D{});
}

}  // namespace
