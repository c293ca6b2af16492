// The motion-primitive library: what each robot kind gets, the horizons and caps, and the
// sweep tables against the costmap grid.
#include "nav/motion_primitives.hpp"

#include <gtest/gtest.h>

#include "../support/husky_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nav/settling.hpp"

namespace {

using talus::nav::kHeadings;
using talus::nav::MotionPrimitiveConfig;
using talus::nav::MotionPrimitiveLibrary;

MotionPrimitiveConfig husky() { return talus::testing::husky_primitives(); }

std::size_t count_if_first(const MotionPrimitiveLibrary& lib, auto predicate) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < lib.first_motions(); ++f) n += predicate(lib.first(f).twist) ? 1 : 0;
  return n;
}

TEST(MotionPrimitives, SkidSteerHasArcsTurnsOnTheSpotAndReverse) {
  const MotionPrimitiveLibrary lib(husky());
  // 4 speeds x 31 curvatures, 2 x 2 turns on the spot, 31 reverse arcs; 11 continuations each.
  EXPECT_EQ(lib.first_motions(), 4u * 31 + 4 + 31);
  EXPECT_EQ(lib.primitives(), (4u * 31 + 4 + 31) * 11);
  EXPECT_GE(lib.primitives(), 1000u);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.speed_mps == 0 && t.yaw_rate_radps != 0; }), 4u);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.speed_mps < 0; }), 31u);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.lateral_mps != 0; }), 0u);
  EXPECT_DOUBLE_EQ(lib.top_speed_mps(), 1.0);
  // No first motion turns faster than the platform.
  for (std::size_t f = 0; f < lib.first_motions(); ++f) {
    EXPECT_LE(std::abs(lib.first(f).twist.yaw_rate_radps), std::numbers::pi / 2 + 1e-12);
  }
}

TEST(MotionPrimitives, HorizonGrowsWithSpeedFromTwoToFourSeconds) {
  const MotionPrimitiveLibrary lib(husky());
  // Straight ahead at each speed: first motion 15, 46, 77, 108 (the middle curvature).
  // 2 * v / a + 1, clamped to [2, 4]: 0.25 -> 2, 0.5 -> 2, 0.75 -> 2.5, 1.0 -> 3.
  const double expected[] = {2.0, 2.0, 2.5, 3.0};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t f = i * 31 + 15;
    EXPECT_DOUBLE_EQ(lib.first(f).twist.yaw_rate_radps, 0.0);
    EXPECT_DOUBLE_EQ(lib.first(f).twist.speed_mps, 0.25 * static_cast<double>(i + 1));
    EXPECT_DOUBLE_EQ(lib.duration_s(f, 5), expected[i]) << "speed " << lib.first(f).twist.speed_mps;
    // The straight continuation ends straight ahead at speed times horizon.
    EXPECT_NEAR(lib.end(f, 5).x_m, lib.first(f).twist.speed_mps * expected[i], 1e-9);
    EXPECT_NEAR(lib.end(f, 5).y_m, 0.0, 1e-9);
  }
}

TEST(MotionPrimitives, FastRobotIsCappedToWhatTheShortRangeChecks) {
  MotionPrimitiveConfig c = husky();
  c.max_speed_mps = 22.0;  // X-Maxx
  c.max_accel_mps2 = 4.0;
  c.min_turn_radius_m = 1.2;
  c.max_yaw_rate_radps = 3.0;
  const MotionPrimitiveLibrary lib(c);
  EXPECT_DOUBLE_EQ(lib.top_speed_mps(), 4.0);  // 8 m in the minimum horizon of 2 s
  for (std::size_t f = 0; f < lib.first_motions(); ++f) {
    for (std::size_t k = 0; k < lib.continuations(); ++k) {
      const auto& end = lib.end(f, k);
      EXPECT_LE(std::hypot(end.x_m, end.y_m), 8.0 + 1e-9);
    }
  }
}

TEST(MotionPrimitives, AckermannNeverTurnsTighterThanItsRadiusNorOnTheSpot) {
  MotionPrimitiveConfig c = husky();
  c.min_turn_radius_m = 1.2;
  const MotionPrimitiveLibrary lib(c);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.speed_mps == 0; }), 0u);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.speed_mps < 0; }), 31u);
  for (std::size_t f = 0; f < lib.first_motions(); ++f) {
    const auto& t = lib.first(f).twist;
    EXPECT_LE(std::abs(t.yaw_rate_radps), std::abs(t.speed_mps) / 1.2 + 1e-12);
    for (std::size_t k = 0; k < lib.continuations(); ++k) {
      const auto& n = lib.continuation(f, k).twist;
      EXPECT_LE(std::abs(n.yaw_rate_radps), std::abs(n.speed_mps) / 1.2 + 1e-12);
      EXPECT_EQ(n.speed_mps, t.speed_mps);  // a continuation keeps the speed, and the direction
    }
  }
}

TEST(MotionPrimitives, LeggedRobotMovesSideways) {
  MotionPrimitiveConfig c = husky();
  c.reverse_speed_mps = 0;
  c.max_lateral_mps = 0.6;
  const MotionPrimitiveLibrary lib(c);
  // 2 sideways speeds each way x 2 forward speeds x 3 yaw rates.
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.lateral_mps != 0; }), 24u);
  EXPECT_EQ(count_if_first(lib, [](const auto& t) { return t.speed_mps < 0; }), 0u);
  // Straight sideways to the left at 0.6 m/s for the first second.
  const auto pure_left = [&] {
    for (std::size_t f = 0; f < lib.first_motions(); ++f) {
      const auto& t = lib.first(f).twist;
      if (t.speed_mps == 0 && t.lateral_mps == 0.6 && t.yaw_rate_radps == 0) return f;
    }
    return lib.first_motions();
  }();
  ASSERT_LT(pure_left, lib.first_motions());
  EXPECT_NEAR(lib.end_of_first(pure_left).x_m, 0.0, 1e-12);
  EXPECT_NEAR(lib.end_of_first(pure_left).y_m, 0.6, 1e-12);
}

TEST(MotionPrimitives, StraightSweepIsTheCellsAheadAtHeadingZero) {
  const MotionPrimitiveLibrary lib(husky());
  const std::size_t f = 2 * 31 + 15;  // 0.75 m/s straight: the first second covers x in (0, 0.75] m
  const auto sweep = lib.first_sweep(f);
  // The robot stands at the corner of cells 99 and 100 of both axes; y = 0 falls in row 100.
  // Samples at most 5 cm apart from 0.047 to 0.75 m: columns 100 to 107.
  ASSERT_EQ(sweep.size(), 8u);
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    EXPECT_EQ(sweep[i] % kHeadings, 0u);
    EXPECT_EQ(sweep[i] / kHeadings, 100u * 200 + 100 + i);
  }
}

TEST(MotionPrimitives, TurnOnTheSpotSweepsTheHeadingsOfOneCell) {
  const MotionPrimitiveLibrary lib(husky());
  const std::size_t f = 4 * 31 + 2;  // the faster turn to the left: pi/2 rad/s for 1 s
  ASSERT_DOUBLE_EQ(lib.first(f).twist.yaw_rate_radps, std::numbers::pi / 2);
  const auto sweep = lib.first_sweep(f);
  // Yaw 0 to 90°: headings 0 (up to 33.75°), 1 (from 11.25° to 78.75°), 2 (from 56.25°).
  ASSERT_EQ(sweep.size(), 3u);
  for (std::size_t h = 0; h < 3; ++h) EXPECT_EQ(sweep[h], (100u * 200 + 100) * kHeadings + h);
}

TEST(MotionPrimitives, SweepsAreSortedAndInsideTheGrid) {
  const MotionPrimitiveLibrary lib(husky());
  const auto check = [](std::span<const std::uint32_t> s) {
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_TRUE(std::adjacent_find(s.begin(), s.end()) == s.end());
    for (const auto e : s) EXPECT_LT(e, 200u * 200 * kHeadings);
  };
  for (std::size_t f = 0; f < lib.first_motions(); ++f) {
    check(lib.first_sweep(f));
    for (std::size_t k = 0; k < lib.continuations(); ++k) check(lib.continuation_sweep(f, k));
  }
}

TEST(MotionPrimitives, PoseAtFollowsTheFirstMotionThenTheContinuation) {
  const MotionPrimitiveLibrary lib(husky());
  for (const std::size_t f : {std::size_t{0}, std::size_t{50}, std::size_t{126}, std::size_t{140}}) {
    for (std::size_t k = 0; k < lib.continuations(); ++k) {
      const auto at_first = lib.pose_at(f, k, lib.first(f).duration_s);
      EXPECT_NEAR(at_first.x_m, lib.end_of_first(f).x_m, 1e-12);
      EXPECT_NEAR(at_first.y_m, lib.end_of_first(f).y_m, 1e-12);
      const auto at_end = lib.pose_at(f, k, 100.0);
      EXPECT_NEAR(at_end.x_m, lib.end(f, k).x_m, 1e-12);
      EXPECT_NEAR(at_end.y_m, lib.end(f, k).y_m, 1e-12);
      EXPECT_EQ(lib.twist_at(f, k, 0.5), lib.first(f).twist);
      EXPECT_EQ(lib.twist_at(f, k, 1.5), lib.continuation(f, k).twist);
    }
  }
}

TEST(MotionPrimitives, RefusesALibraryOfNothing) {
  MotionPrimitiveConfig c = husky();
  c.min_horizon_s = 0.5;  // shorter than the first motion
  EXPECT_THROW(MotionPrimitiveLibrary{c}, std::invalid_argument);
  c = husky();
  c.continuations = 0;
  EXPECT_THROW(MotionPrimitiveLibrary{c}, std::invalid_argument);
}

}  // namespace
