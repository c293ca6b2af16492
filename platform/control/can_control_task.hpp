#pragma once
// The CAN control task (issue 5): at the control rate it takes the body twist the drive
// task last published (a LET channel: the command of tick k is the one visible at k,
// whatever the scheduling), limits its acceleration and jerk, turns it into wheel speeds
// through the robot's kinematics, and runs one period of the CiA 402 master — feedback
// in, RPDOs and SYNC out — through the journaled bus. A thin wrapper: the protocol is in
// drivers/cia402_master, the kinematics in platform/kinematics.
//
// A deadline this task missed (counted by the executive when the late instance ends)
// reaches the next instance through a recorded input, which then sends zero to every
// drive. While the master holds the drives for safety the limiter restarts from what the wheels
// do, so driving resumes with a ramp, not a step. A robot without CAN drives (legged)
// has nothing to do here.
#include <memory>
#include <optional>
#include <vector>

#include "drivers/cia402_master.hpp"
#include "platform/control/can_control_state.hpp"
#include "platform/control/journaled_can_bus.hpp"
#include "platform/kinematics/drive_kinematics.hpp"
#include "platform/kinematics/twist_limiter.hpp"
#include "platform/kinematics/wheel_odometry.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "rt/deadline_miss_source.hpp"
#include "rt/input_port.hpp"
#include "rt/recorded_channel.hpp"
#include "rt/task.hpp"

namespace talus::platform {

struct CanControlCounters {
  std::uint64_t events = 0, safety_stops = 0, faults = 0, heartbeats_lost = 0, failed = 0, deadline_misses = 0;
  double enabled_after_s = -1;  // when every drive was first enabled
};

class CanControlTask final : public rt::Task {
 public:
  CanControlTask(rt::Journal& journal, const RobotConfig& robot, std::int64_t period_ns,
                 const rt::RecordedChannel<sim::DriveState>& command, rt::LiveSource* received, rt::LiveSink* transmit);
  void step(const rt::TaskContext& context) override;
  rt::RecordedChannel<CanControlState>& output() noexcept { return output_; }
  const CanControlCounters& counters() const noexcept { return counters_; }
  // Live: where this task's own deadline misses are counted (its index in the schedule).
  void attach(const rt::Executive& executive, std::size_t task) noexcept { misses_.attach(executive, task); }
  const drivers::cia402::Cia402Master* master() const noexcept { return master_.get(); }

 private:
  const RobotConfig& robot_;
  double period_s_;
  const rt::RecordedChannel<sim::DriveState>& command_;
  DriveKinematics kinematics_;
  TwistLimiter limiter_;
  WheelOdometry odometry_;
  rt::DeadlineMissSource misses_;
  std::unique_ptr<rt::InputPort> missed_;  // this task's own deadline misses
  std::unique_ptr<JournaledCanBus> bus_;
  std::unique_ptr<drivers::cia402::Cia402Master> master_;
  std::vector<double> wheel_radps_, measured_radps_, wheel_rad_;  // commanded, fed back, angles
  bool started_ = false;
  CanControlCounters counters_;
  rt::RecordedChannel<CanControlState> output_;
};

}  // namespace talus::platform
