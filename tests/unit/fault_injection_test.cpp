// The fault-injection suite (talus sim --faults): one fault at a time on open flat ground
// (tests/worlds/open_run.yaml, a goal 40 m ahead), the planned drive, and for each the exact
// reaction — which odometry source was left and taken up again, which watch counted an
// episode, which recoveries ran, or the safe stop and when — and that the run's recording
// lost nothing and replays bit for bit. The simulator applies faults to its own devices
// and world only (platform/sim/fault_script.hpp); everything after is Talus's reaction.
// A dead end is also a world: the boxed-in pen (planned_drive_test).
#include <gtest/gtest.h>

#include <fstream>

#include "../support/sim_run.hpp"

namespace {

using talus::testing::fresh_dir;
using talus::testing::read_text;
using talus::testing::record_sim;
using talus::testing::summary_number;
using talus::testing::test_world;

// The mission's summary.json with `fault` (one item of a fault file's list) injected.
std::string run_with(const std::string& name, const std::string& fault, const std::string& robot = "husky") {
  const std::string dir = fresh_dir("fault-" + name);
  const std::string faults = dir + "-faults.yaml";
  std::ofstream(faults) << "faults:\n  - " << fault << "\n";
  EXPECT_EQ(record_sim(dir, test_world("open_run"), robot, 0, std::nullopt, true, "", "planned", faults), 0);
  return read_text(dir + "/summary.json");
}

bool has(const std::string& summary, const std::string& text) { return summary.find(text) != std::string::npos; }

// The number at `inner` of the object at `outer` ({"outer": {..., "inner": N, ...}}).
double nested_number(const std::string& summary, const std::string& outer, const std::string& inner) {
  const std::size_t at = summary.find("\"" + outer + "\": {");
  return at == std::string::npos ? -1.0 : summary_number(summary.substr(at, summary.find('}', at) - at), inner);
}

// What every run must show: nothing lost from the recording, the replay identical, no
// critical failure.
void expect_whole_and_safe(const std::string& summary) {
  EXPECT_EQ(summary_number(summary, "log_records_dropped"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "device_queue_drops"), 0.0) << summary;
  EXPECT_TRUE(has(summary, "\"replay_verified\": true")) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
}

void expect_goal(const std::string& summary) {
  expect_whole_and_safe(summary);
  EXPECT_EQ(summary_number(summary, "goals_reached"), 1.0) << summary;
  EXPECT_TRUE(has(summary, "\"safe_stop\": false")) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries"), 0.0) << summary;
}

TEST(FaultInjection, TheLioJumpsTheMultiplexerRefusesItAndComesBackWithoutTheJump) {
  const std::string s = run_with("lio-jump", "{at_s: 10, fault: odometry_jump, source: lio, m: 1.0}");
  expect_goal(s);
  // To the VIO at the jump (speed), back once the jump has left the LIO's window.
  EXPECT_EQ(summary_number(s, "odometry_switches"), 2.0) << s;
  EXPECT_TRUE(has(s, "\"lio\": [\"speed\", \"inconsistent\"], \"vio\": []")) << s;
}

TEST(FaultInjection, TheLioDriftsTheOtherTwoOutvoteIt) {
  const std::string s = run_with("lio-drift", "{at_s: 10, fault: odometry_drift, source: lio, mps: 0.3, for_s: 5}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "odometry_switches"), 2.0) << s;
  EXPECT_TRUE(has(s, "\"lio\": [\"inconsistent\"], \"vio\": []")) << s;
}

TEST(FaultInjection, TheLioStopsTheVioCarriesOn) {
  const std::string s = run_with("lio-stop", "{at_s: 10, fault: odometry_stop, source: lio, for_s: 5}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "odometry_switches"), 2.0) << s;
  EXPECT_TRUE(has(s, "\"lio\": [\"timed_out\"], \"vio\": []")) << s;
}

TEST(FaultInjection, ADustBurstDegradesBothEstimatorsAndTheWheelsCarryOn) {
  const std::string s = run_with("dust", "{at_s: 10, fault: dust, radius_m: 10, density: 0.3, for_s: 5}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "odometry_switches"), 4.0) << s;  // LIO, VIO, wheels; VIO, LIO
  EXPECT_TRUE(has(s, "\"vio\": [\"timed_out\", \"degraded\", \"covariance\"]")) << s;
  EXPECT_GT(nested_number(s, "odometry_followed_s", "wheel_inertial"), 5.0) << s;
  EXPECT_GT(summary_number(s, "lidar_dust_returns"), 0.0) << s;
}

TEST(FaultInjection, OneOfTwoLidarsSilentTheOtherSeesOn) {
  const std::string s = run_with("one-lidar", "{at_s: 10, fault: lidar_silent, lidar: 1, for_s: 10}", "telemax");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "blind_episodes"), 0.0) << s;
  // Two lidars over the 39.3 s run make 785 scans; the front one missed 10 s of them.
  EXPECT_EQ(summary_number(s, "lidar_scans"), 685.0) << s;
}

TEST(FaultInjection, AllLidarsSilentBrieflyTheRobotWaitsAndGoesOn) {
  const std::string s = run_with("lidars-brief", "{at_s: 10, fault: lidars_silent, for_s: 3}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "blind_episodes"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "sim_time_s"), 45.78) << s;  // 43.23 s without the fault
}

TEST(FaultInjection, AllLidarsSilentForGoodTheRobotStopsSafelyBlindTenSecondsOn) {
  const std::string s = run_with("lidars-gone", "{at_s: 10, fault: lidars_silent, for_s: 30}");
  expect_whole_and_safe(s);
  EXPECT_EQ(summary_number(s, "blind_episodes"), 1.0) << s;
  EXPECT_TRUE(has(s, "\"safe_stop_reason\": \"blind\"")) << s;
  EXPECT_EQ(summary_number(s, "safe_stop_time_s"), 20.06) << s;  // the last costmap's scan, 10.06 s, + blind_s
  EXPECT_EQ(summary_number(s, "recoveries"), 0.0) << s;           // no behaviour for a sensor gone
}

TEST(FaultInjection, ADrivesHeartbeatLostTheMasterStopsAndReenables) {
  const std::string s = run_with("heartbeat", "{at_s: 10, fault: heartbeat_lost, node: 1, for_s: 1}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "can_heartbeats_lost"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "can_safety_stops"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "drives_down_episodes"), 1.0) << s;
}

TEST(FaultInjection, ADriveGoneForGoodTheRobotStopsSafelyTenSecondsOn) {
  const std::string s = run_with("heartbeat-gone", "{at_s: 10, fault: heartbeat_lost, node: 1, for_s: 30}");
  expect_whole_and_safe(s);
  EXPECT_TRUE(has(s, "\"safe_stop_reason\": \"drives down\"")) << s;
  EXPECT_EQ(summary_number(s, "safe_stop_time_s"), 20.16) << s;
  // Told to move and not moving, with the drives down: not a trouble for a recovery.
  EXPECT_EQ(summary_number(s, "recoveries"), 0.0) << s;
}

TEST(FaultInjection, ADriveFaultsTheMasterResetsIt) {
  const std::string s = run_with("drive-fault", "{at_s: 10, fault: drive_fault, node: 2}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "can_drive_faults"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "can_safety_stops"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "drives_down_episodes"), 1.0) << s;
}

TEST(FaultInjection, TheBusGoesOffTheMasterRestartsIt) {
  const std::string s = run_with("bus-off", "{at_s: 10, fault: bus_off, for_s: 0.5}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "can_heartbeats_lost"), 2.0) << s;  // both drives, silent for the half second
  EXPECT_EQ(summary_number(s, "can_safety_stops"), 2.0) << s;
  EXPECT_EQ(summary_number(s, "drives_down_episodes"), 1.0) << s;
}

TEST(FaultInjection, ATenthOfTheCanFramesLostTheMasterRidesItOut) {
  const std::string s = run_with("can-drop", "{at_s: 10, fault: can_drop, fraction: 0.1, for_s: 10}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "can_frames_lost"), 680.0) << s;
  // Twice the drives' consumers missed the master's heartbeat (both in the same period) and
  // left operation; the master stopped the bus once and enabled them again. Its own consumer
  // of theirs never timed out.
  EXPECT_EQ(summary_number(s, "can_master_heartbeats_missed"), 2.0) << s;
  EXPECT_EQ(summary_number(s, "can_safety_stops"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "can_heartbeats_lost"), 0.0) << s;
  EXPECT_EQ(summary_number(s, "drives_down_episodes"), 1.0) << s;
  EXPECT_EQ(summary_number(s, "sim_time_s"), 43.18) << s;  // 42.77 s without the fault
}

TEST(FaultInjection, MostCanFramesLostTheMasterGivesUpOnTheDrivesAndTheRobotStopsSafely) {
  const std::string s = run_with("can-drop-most", "{at_s: 10, fault: can_drop, fraction: 0.6, for_s: 10}");
  expect_whole_and_safe(s);
  EXPECT_EQ(summary_number(s, "can_frames_lost"), 2675.0) << s;
  EXPECT_EQ(summary_number(s, "can_drives_failed"), 2.0) << s;  // out of tries: final (cia402_drive_link.hpp)
  EXPECT_TRUE(has(s, "\"safe_stop_reason\": \"drives down\"")) << s;
  EXPECT_EQ(summary_number(s, "safe_stop_time_s"), 22.16) << s;  // drives_down_s after they went
  EXPECT_EQ(summary_number(s, "recoveries"), 0.0) << s;
}

TEST(FaultInjection, ATaskOverrunsItsBudgetItIsCountedAndTheScheduleHolds) {
  // Under virtual time an overrun delays no other task (logical execution time), so the
  // task health, which judges completions and deadline misses, has nothing to escalate.
  const std::string s = run_with("overrun", "{at_s: 10, fault: task_overrun, task: local_planner, us: 30000, for_s: 20}");
  expect_goal(s);
  EXPECT_GE(summary_number(s, "overruns"), 200.0) << s;  // every one of its 200 instances in the 20 s
  EXPECT_EQ(summary_number(s, "sim_time_s"), 43.23) << s;  // as without the fault
}

// In real time the same fault, made longer than the task's period, is a missed deadline in
// every health window: the task health escalates warn, recovery request, safe stop over
// three windows of 0.1 s and the health monitor holds the robot. Real time on a shared
// machine is not exact, so the bounds are coarse, and the recording is not replayed: with
// deadlines missed, logical execution time no longer promises identical values.
TEST(FaultInjection, InRealTimeATaskOverrunningItsPeriodStopsTheRobotSafely) {
  const std::string dir = fresh_dir("overrun-realtime");
  const std::string faults = dir + "-faults.yaml";
  std::ofstream(faults) << "faults:\n  - {at_s: 3, fault: task_overrun, task: local_planner, us: 250000, for_s: 10}\n";
  ASSERT_EQ(record_sim(dir, test_world("open_run"), "husky", 0, 6.0, false, "", "planned", faults, "realtime"), 0);
  const std::string s = read_text(dir + "/summary.json");
  if (has(s, "\"safe_stop\": true") && summary_number(s, "safe_stop_time_s") < 3.0) {
    GTEST_SKIP() << "this loaded machine missed deadlines before the fault began:\n" << s;
  }
  EXPECT_TRUE(has(s, "\"safe_stop_reason\": \"task health\"")) << s;
  EXPECT_GE(summary_number(s, "safe_stop_time_s"), 3.2) << s;  // three bad windows at the least
  EXPECT_LE(summary_number(s, "safe_stop_time_s"), 5.0) << s;
  EXPECT_GT(summary_number(s, "deadline_misses"), 0.0) << s;
  EXPECT_EQ(summary_number(s, "critical_failures"), 0.0) << s;
  EXPECT_EQ(summary_number(s, "log_records_dropped"), 0.0) << s;
}

TEST(FaultInjection, TheRobotSinksInMudItTriesEveryRecoveryAndStopsSafely) {
  const std::string s = run_with("mud", "{at_s: 10, fault: mud, radius_m: 3, slip: 0.8, sink_mps: 0.03}");
  expect_whole_and_safe(s);
  EXPECT_TRUE(has(s, "\"wheel_inertial\": [\"inconsistent\", \"wheel_slip\"]")) << s;
  // One trouble, and every behaviour of its ladder fails in the mud.
  EXPECT_TRUE(has(s, "\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 1, \"no_route\": 0, \"tip_over\": 0}")) << s;
  EXPECT_TRUE(has(s, "\"recoveries_started\": {\"clear_maps\": 0, \"backtrack\": 2, \"max_clearance\": 1, \"wall_follow\": 1}"))
      << s;
  EXPECT_EQ(summary_number(s, "recoveries_succeeded"), 0.0) << s;
  EXPECT_EQ(summary_number(s, "recoveries_failed"), 4.0) << s;
  EXPECT_TRUE(has(s, "\"safe_stop_reason\": \"every recovery tried\"")) << s;
  EXPECT_EQ(summary_number(s, "safe_stop_time_s"), 53.5) << s;
}

// The classic trap of an obstacle that appears after the mid-range plan was made: 6 s in,
// with the way planned straight down the open ground, a wall 4 m wide stands 5 m ahead.
// The robot goes round it, with no recovery: 41.2 m for the 40 m straight.
TEST(FaultInjection, AWallAppearsAheadAfterThePlansTheRobotGoesRoundIt) {
  const std::string s = run_with("wall-appears", "{at_s: 6, fault: obstacle, ahead_m: 5, width_m: 4, height_m: 1.5}");
  expect_goal(s);
  EXPECT_EQ(summary_number(s, "faults_injected"), 1.0) << s;
  EXPECT_GT(summary_number(s, "distance_m"), 41.0) << s;
}

// A dead end: the wall stands across the whole world. No way round it lies within the
// world, but the planners cannot tell the world's edge from unseen ground a way may lead
// through, so the robot looks along the wall, backs up twice when it makes no progress,
// and never drives off the edge: the mission ends at its time limit, safe.
TEST(FaultInjection, AWallAcrossTheWholeWayTheRobotSearchesAlongItAndNeverLeavesTheWorld) {
  const std::string s = run_with("dead-end", "{at_s: 6, fault: obstacle, ahead_m: 5, width_m: 30, height_m: 1.5}");
  expect_whole_and_safe(s);
  EXPECT_EQ(summary_number(s, "goals_reached"), 0.0) << s;
  EXPECT_TRUE(has(s, "\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 2, \"no_route\": 0, \"tip_over\": 0}")) << s;
  EXPECT_TRUE(has(s, "\"recoveries_started\": {\"clear_maps\": 0, \"backtrack\": 2, \"max_clearance\": 0, \"wall_follow\": 0}"))
      << s;
  EXPECT_EQ(summary_number(s, "sim_time_s"), 120.0) << s;
}

}  // namespace
