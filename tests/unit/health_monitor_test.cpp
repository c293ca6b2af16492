// The health monitor's policy on made-up runs at the local planner's 10 Hz: which trouble
// it sees when, which recovery it starts, how the behaviour ends, and the safe stop.
#include "nav/health_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rt/allocation_counter.hpp"

namespace {

using namespace talus::nav;

constexpr std::int64_t kStepNs = 100'000'000;  // 10 Hz

HealthMonitorConfig config() {
  HealthMonitorConfig c;  // its defaults: 1.5 s nothing safe, 3 s / 25 % progress window, 2 m backtrack
  c.ladders[static_cast<std::size_t>(Trouble::kNothingSafe) - 1] = {{Recovery::kClearMaps, 1}, {Recovery::kMaxClearance, 1}};
  c.ladders[static_cast<std::size_t>(Trouble::kNoProgress) - 1] = {{Recovery::kBacktrack, 1}};
  c.ladders[static_cast<std::size_t>(Trouble::kTipOver) - 1] = {{Recovery::kBacktrack, 1}};
  return c;
}

// A run: each step() advances 0.1 s with the pose, plan and command given.
struct MadeUpRun {
  HealthMonitor monitor{config()};
  std::int64_t t_ns = 0;
  HealthInput in;
  const HealthDecision& step(double x_m, LocalPlanStatus plan = LocalPlanStatus::kMoving, double speed_mps = 0.5) {
    t_ns += kStepNs;
    in.time_ns = t_ns;
    in.pose = {x_m, 0, 0};
    in.plan = plan;
    in.commanded = {speed_mps, 0, 0};
    return monitor.step(in);
  }
};

TEST(HealthMonitor, NoProgressStartsABacktrackThatEndsWhereTheTrailWas) {
  MadeUpRun run;
  // 4 s at 0.5 m/s: x = 0 to 2 m, progress all along.
  for (int i = 1; i <= 40; ++i) EXPECT_EQ(run.step(0.05 * i).mode, NavMode::kNominal);
  // Then stuck at 2 m with the wheels told 0.5 m/s. The window (3.1 s: 32 samples 0.1 s
  // apart) holds 1.55 m commanded; 25 % of it, 0.39 m, is made good while the window still
  // reaches back before x = 1.61 m: until 6.4 s, 23 steps into the stall.
  int steps = 0;
  while (run.step(2.0).mode == NavMode::kNominal) ++steps;
  EXPECT_EQ(steps, 23);
  const HealthDecision& d = run.monitor.decision();
  EXPECT_EQ(d.trouble, Trouble::kNoProgress);
  EXPECT_EQ(d.behaviour, Recovery::kBacktrack);
  EXPECT_EQ(d.recoveries, 1u);
  EXPECT_EQ(d.troubles[static_cast<std::size_t>(Trouble::kNoProgress) - 1], 1u);
  EXPECT_EQ(d.goal.kind, FieldKind::kToward);
  EXPECT_NEAR(d.goal.x_m, 0.05, 1e-9);  // 2 m back along the trail (poses every 0.25 m from 0.05)
  EXPECT_FALSE(d.hold);
  // Backing out: not there yet at 0.4 m, arrived within 0.3 m.
  EXPECT_EQ(run.step(1.0, LocalPlanStatus::kMoving, -0.3).mode, NavMode::kRecovering);
  EXPECT_EQ(run.step(0.4, LocalPlanStatus::kMoving, -0.3).mode, NavMode::kRecovering);
  EXPECT_EQ(run.step(0.25, LocalPlanStatus::kMoving, -0.3).mode, NavMode::kNominal);
  EXPECT_EQ(d.succeeded, 1u);
  EXPECT_EQ(d.failed, 0u);
  EXPECT_EQ(run.monitor.trail().size(), 1u);  // only the pose backed out to is left
}

TEST(HealthMonitor, NothingSafeClearsTheMapsHoldingTheRobotWhileTheyRebuild) {
  MadeUpRun run;
  for (int i = 1; i <= 5; ++i) run.step(0.05 * i);
  // Nothing safe (the robot stopped) for 1.5 s: 15 steps after the first.
  int steps = 0;
  while (run.step(0.25, LocalPlanStatus::kNothingSafe, 0).mode == NavMode::kNominal) ++steps;
  EXPECT_EQ(steps, 15);
  const HealthDecision& d = run.monitor.decision();
  EXPECT_EQ(d.behaviour, Recovery::kClearMaps);
  EXPECT_EQ(d.clear_generation, 1u);
  EXPECT_TRUE(d.hold);
  // Held for the rebuild's 1 s whatever the planner says; then the first safe plan ends it.
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(run.step(0.25, LocalPlanStatus::kHeld, 0).hold);
  EXPECT_FALSE(run.step(0.25, LocalPlanStatus::kNothingSafe, 0).hold);
  EXPECT_EQ(d.mode, NavMode::kRecovering);
  EXPECT_EQ(run.step(0.25, LocalPlanStatus::kMoving, 0.2).mode, NavMode::kNominal);
  EXPECT_EQ(d.succeeded, 1u);
}

TEST(HealthMonitor, AFailedBehaviourClimbsTheLadderAndASpentLadderStopsSafelyForGood) {
  MadeUpRun run;
  // A dead end open to the rear, in the costmap the monitor aims max clearance with.
  Costmap costmap;
  constexpr std::size_t kSide = 100;
  constexpr double kRes = 0.1;
  costmap.cells.assign(kSide * kSide * kHeadings, CellCost{0, 0});
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * kRes - 5, y = (static_cast<double>(cy) + 0.5) * kRes - 5;
      if (x >= 1 || std::abs(y) >= 1) costmap.cells[(cy * kSide + cx) * kHeadings] = {kCostLethal, kReasonStep};
      if (x < 0 && std::abs(y) < 1) costmap.cells[(cy * kSide + cx) * kHeadings] = {0, 0};
    }
  }
  run.in.costmap = &costmap;
  run.in.cells_per_side = kSide;
  run.in.resolution_m = kRes;
  run.step(0);
  while (run.step(0, LocalPlanStatus::kNothingSafe, 0).mode == NavMode::kNominal) {
  }
  const HealthDecision& d = run.monitor.decision();
  ASSERT_EQ(d.behaviour, Recovery::kClearMaps);
  // The rebuilt maps show nothing safe either: after the rebuild, 1.5 s more fails it, and
  // the next rung starts at once — max clearance, aimed out of the dead end's open rear.
  int steps = 0;
  while (run.step(0, LocalPlanStatus::kNothingSafe, 0).behaviour == Recovery::kClearMaps) ++steps;
  EXPECT_EQ(steps, 24);  // 1 s held, then 15 steps of nothing safe after the first
  EXPECT_EQ(d.behaviour, Recovery::kMaxClearance);
  EXPECT_EQ(d.failed, 1u);
  EXPECT_EQ(d.recoveries, 2u);
  EXPECT_EQ(d.goal.kind, FieldKind::kAlong);
  EXPECT_NEAR(std::abs(d.goal.bearing_rad), std::numbers::pi, 1e-9);
  // Its 10 s limit runs out with the robot where it was: the ladder is spent.
  steps = 0;
  while (run.step(0, LocalPlanStatus::kMoving, 0).mode == NavMode::kRecovering) ++steps;
  EXPECT_EQ(steps, 99);
  EXPECT_EQ(d.mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kLadderSpent);
  EXPECT_TRUE(d.hold);
  EXPECT_EQ(d.failed, 2u);
  EXPECT_EQ(d.since_ns, run.t_ns);
  // For good: progress now changes nothing.
  for (int i = 1; i <= 20; ++i) EXPECT_EQ(run.step(0.1 * i).mode, NavMode::kSafeStop);
}

TEST(HealthMonitor, TaskHealthAtSafeStopStopsTheRobot) {
  MadeUpRun run;
  run.step(0.05);
  run.in.tasks_at_safe_stop = true;
  const HealthDecision& d = run.step(0.1);
  EXPECT_EQ(d.mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kTaskHealth);
  EXPECT_EQ(d.recoveries, 0u);
}

// Round a circle of 1.5 m radius about (2, 1.5) at 0.5 m/s from `run`'s time on, until the
// monitor is no longer nominal; returns the steps that took (at most 1,000).
int circle(MadeUpRun& run) {
  for (int i = 1; i <= 1000; ++i) {
    const double a = 0.05 * i / 1.5;
    run.t_ns += kStepNs;
    run.in.time_ns = run.t_ns;
    run.in.pose = {2 + 1.5 * std::sin(a), 1.5 - 1.5 * std::cos(a), a};
    run.in.plan = LocalPlanStatus::kMoving;
    run.in.commanded = {0.5, 0, 0.5 / 1.5};
    if (run.monitor.step(run.in).mode != NavMode::kNominal) return i;
  }
  return 1000;
}

// Over 3 s the circling robot moves 1.4 m of the 1.5 m it is told: progress by the short
// window. Over 30 s it drives 15 m and ends up 2.9 m from where it began: less than a fifth.
TEST(HealthMonitor, CirclingIsNoProgressToo) {
  MadeUpRun run;
  EXPECT_EQ(circle(run), 301);  // the first sample, at the first step, is 30 s old
  EXPECT_EQ(run.monitor.decision().trouble, Trouble::kNoProgress);
  EXPECT_EQ(run.monitor.decision().behaviour, Recovery::kBacktrack);
}

// Told to turn on the spot, or nothing at all, with the route still to drive: too little
// commanded for the progress window, nothing driven for the circling one. Over 30 s it
// ended up less than headway_least_m (1 m) from where it began: no progress.
TEST(HealthMonitor, StandingStillWithARouteToDriveIsNoProgressToo) {
  MadeUpRun run;
  for (int i = 1; i <= 20; ++i) run.step(0.05 * i);
  int steps = 0;
  while (run.step(1.0, LocalPlanStatus::kMoving, 0.0).mode == NavMode::kNominal && steps < 1000) ++steps;
  EXPECT_EQ(steps, 280);  // the window's first sample, at the first step, 30 s old then
  EXPECT_EQ(run.monitor.decision().trouble, Trouble::kNoProgress);
  EXPECT_EQ(run.monitor.decision().behaviour, Recovery::kBacktrack);
}

TEST(HealthMonitor, BlindTooLongStopsTheRobotSafelyAndShorterIsAnEpisode) {
  HealthMonitor monitor{config()};
  const auto watch = [&](double t_s, double costmap_s) {
    InputHealth in;
    in.time_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    in.costmap_stamp_ns = static_cast<std::int64_t>(std::llround(costmap_s * 1e9));
    return monitor.watch(in);
  };
  EXPECT_EQ(watch(1.0, 0.9).blind, 0u);  // 0.1 s old: as the scans come
  EXPECT_EQ(watch(1.2, 0.9).blind, 1u);  // 0.3 s: an episode
  EXPECT_EQ(watch(2.0, 1.9).mode, NavMode::kNominal);
  // From the costmap at 3 s on, none: blind_s (10 s) after it, the safe stop.
  EXPECT_EQ(watch(12.9, 3.0).mode, NavMode::kNominal);
  const HealthDecision& d = watch(13.0, 3.0);
  EXPECT_EQ(d.mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kBlind);
  EXPECT_EQ(d.since_ns, 13'000'000'000);
  EXPECT_EQ(d.blind, 2u);
  EXPECT_EQ(watch(14.0, 13.9).mode, NavMode::kSafeStop);  // for good
}

TEST(HealthMonitor, DrivesDownTooLongStopsTheRobotSafelyAndNoTroubleIsJudgedMeanwhile) {
  MadeUpRun run;
  const auto watch = [&](bool enabled) {
    InputHealth in;
    in.time_ns = run.t_ns;
    in.drives_enabled = enabled;
    return run.monitor.watch(in);
  };
  watch(false);  // not yet brought up: not down
  EXPECT_EQ(run.monitor.decision().drives_down, 0u);
  for (int i = 1; i <= 20; ++i) {
    run.step(0.05 * i);
    watch(true);
  }
  // Down at 2.1 s, told to move and not moving: no trouble for a recovery, and at 12.1 s
  // (drives_down_s later) the safe stop.
  for (int i = 0; i < 100; ++i) {
    run.step(1.0);
    EXPECT_EQ(watch(false).mode, NavMode::kNominal) << i;
  }
  run.step(1.0);
  const HealthDecision& d = watch(false);
  EXPECT_EQ(d.mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kDrivesDown);
  EXPECT_EQ(d.since_ns, 12'100'000'000);
  EXPECT_EQ(d.drives_down, 1u);
  EXPECT_EQ(d.recoveries, 0u);
  EXPECT_EQ(d.troubles[static_cast<std::size_t>(Trouble::kNoProgress) - 1], 0u);
}

TEST(HealthMonitor, LeaningWithinTheMarginOfTheTiltLimitBacksTheRobotDownAtOnce) {
  MadeUpRun run;  // the default limit 0.44 rad less the 0.087 rad margin: 0.353 rad
  double x = 0;
  // Up a ramp steepening by 0.01 rad a step: 0.35 rad is within the limit, 0.36 is not.
  for (int i = 1; i <= 35; ++i) {
    run.in.tilt_rad = 0.01 * i;
    EXPECT_EQ(run.step(x += 0.05).mode, NavMode::kNominal) << i;
  }
  run.in.tilt_rad = 0.36;
  const HealthDecision& d = run.step(x += 0.05);
  EXPECT_EQ(d.mode, NavMode::kRecovering);
  EXPECT_EQ(d.trouble, Trouble::kTipOver);
  EXPECT_EQ(d.behaviour, Recovery::kBacktrack);
  EXPECT_NEAR(d.goal.x_m, 0.05, 1e-9);  // 2 m back down the trail it came up by
  EXPECT_EQ(d.troubles[static_cast<std::size_t>(Trouble::kTipOver) - 1], 1u);
  // Back down; once there, up again, and leaning again where it leant before: a ladder of
  // one backtrack is spent, and the robot stops rather than tip.
  run.in.tilt_rad = 0.0;
  EXPECT_EQ(run.step(0.1, LocalPlanStatus::kMoving, -0.3).mode, NavMode::kNominal);
  run.in.tilt_rad = 0.36;
  EXPECT_EQ(run.step(0.15).mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kLadderSpent);
}

TEST(HealthMonitor, NoCleanOdometryTooLongStopsTheRobotSafelyAndShorterIsAnEpisode) {
  HealthMonitor monitor{config()};
  const auto watch = [&](double t_s, bool clean) {
    InputHealth in;
    in.time_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    in.odometry_clean = clean;
    return monitor.watch(in);
  };
  EXPECT_EQ(watch(0.1, false).odometry_lost, 0u);  // no source clean yet: start-up, not a loss
  watch(0.2, true);
  EXPECT_EQ(watch(1.0, false).odometry_lost, 1u);
  EXPECT_EQ(watch(2.0, true).mode, NavMode::kNominal);
  // None clean from 3 s on: odometry_lost_s (10 s) later, the safe stop.
  EXPECT_EQ(watch(3.0, false).mode, NavMode::kNominal);
  EXPECT_EQ(watch(12.9, false).mode, NavMode::kNominal);
  const HealthDecision& d = watch(13.0, false);
  EXPECT_EQ(d.mode, NavMode::kSafeStop);
  EXPECT_EQ(d.stop, StopReason::kNoOdometry);
  EXPECT_EQ(d.since_ns, 13'000'000'000);
  EXPECT_EQ(d.odometry_lost, 2u);
}

TEST(HealthMonitor, GettingAwayFromTheTroubleResetsTheLadder) {
  MadeUpRun run;
  int backtracks = 0;
  double x = 0;
  // Three times: 8 m of driving — 6 m past where the last trouble arose, 2 m back along
  // the trail, more than reset_after_m — then stuck.
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 160; ++i) run.step(x += 0.05);
    while (run.step(x).mode == NavMode::kNominal) {
    }
    backtracks += run.monitor.decision().behaviour == Recovery::kBacktrack ? 1 : 0;
    x = run.monitor.decision().goal.x_m;
    run.step(x, LocalPlanStatus::kMoving, -0.3);  // arrives at once
    ASSERT_EQ(run.monitor.decision().mode, NavMode::kNominal);
  }
  EXPECT_EQ(backtracks, 3);  // a ladder of one backtrack, reset each time
}

// Circling on the spot of its trouble — 15 m of travel, never 5 m from where it arose —
// resets nothing, and is itself no progress: a ladder of one backtrack is spent.
TEST(HealthMonitor, CirclingWhereTheTroubleAroseDoesNotResetTheLadder) {
  MadeUpRun run;
  double x = 0;
  for (int i = 0; i < 40; ++i) run.step(x += 0.05);
  while (run.step(x).mode == NavMode::kNominal) {
  }
  ASSERT_EQ(run.monitor.decision().behaviour, Recovery::kBacktrack);
  const double back = run.monitor.decision().goal.x_m;
  run.step(back, LocalPlanStatus::kMoving, -0.3);
  ASSERT_EQ(run.monitor.decision().mode, NavMode::kNominal);
  EXPECT_EQ(circle(run), 301);
  EXPECT_EQ(run.monitor.decision().mode, NavMode::kSafeStop);
  EXPECT_EQ(run.monitor.decision().stop, StopReason::kLadderSpent);
}

TEST(HealthMonitor, StepsWithoutAllocating) {
  MadeUpRun run;
  const std::uint64_t before = talus::rt::allocation_counter::count();
  talus::rt::allocation_counter::arm();
  for (int i = 1; i <= 100; ++i) run.step(i < 50 ? 0.05 * i : 2.5);
  talus::rt::allocation_counter::disarm();
  EXPECT_EQ(talus::rt::allocation_counter::count(), before);
  EXPECT_EQ(run.monitor.decision().behaviour, Recovery::kBacktrack);
}

}  // namespace
