#include "platform/control/can_control_task.hpp"

#include <numbers>

namespace talus::platform {
namespace {

using drivers::cia402::DriveEventKind;

constexpr std::size_t kFramesPerPoll = 128;

drivers::cia402::MasterConfig master_config(const RobotConfig& robot, std::int64_t period_ns) {
  drivers::cia402::MasterConfig config = robot.can->master;
  config.period_ns = period_ns;
  return config;
}

// The yaw axis ramps as fast, relative to its limit, as the simulator's drives allow.
TwistLimits limits_of(const RobotConfig& robot) {
  TwistLimits limits;
  limits.accel_mps2 = robot.max_accel_mps2;
  limits.jerk_mps3 = 4 * robot.max_accel_mps2;
  limits.yaw_accel_radps2 = robot.max_yaw_accel_radps2();
  limits.yaw_jerk_radps3 = 4 * robot.max_yaw_accel_radps2();
  return limits;
}

}  // namespace

CanControlTask::CanControlTask(rt::Journal& journal, const RobotConfig& robot, std::int64_t period_ns,
                               const rt::RecordedChannel<sim::DriveState>& command, rt::LiveSource* received,
                               rt::LiveSink* transmit)
    : robot_(robot),
      period_s_(static_cast<double>(period_ns) * 1e-9),
      command_(command),
      kinematics_(robot),
      limiter_(limits_of(robot)),
      odometry_(kinematics_),
      output_(journal, "can_control", "can_control") {
  if (!robot.can) return;
  const bool live = received != nullptr;
  missed_ = std::make_unique<rt::InputPort>(journal, "deadline_misses", "can_control", 64, live ? &misses_ : nullptr);
  bus_ = std::make_unique<JournaledCanBus>(journal, "can_control", received, transmit, kFramesPerPoll);
  master_ = std::make_unique<drivers::cia402::Cia402Master>(*bus_, master_config(robot, period_ns));
  wheel_radps_.resize(master_->drive_count());
  measured_radps_.resize(master_->drive_count());
  wheel_rad_.resize(master_->drive_count());
}

void CanControlTask::step(const rt::TaskContext& context) {
  CanControlState state{};
  if (!master_) {
    output_.publish(context, state);
    return;
  }
  bool deadline_missed = false;
  for (rt::PacketBatch batch = missed_->poll(context); batch.next();) deadline_missed = true;
  counters_.deadline_misses += deadline_missed;
  bus_->poll(context);
  if (!started_) {
    started_ = true;
    master_->start(context.time_ns);
  }

  sim::DriveState wanted{};
  command_.read(context, wanted);
  const BodyTwist twist = limiter_.step({wanted.speed_mps, wanted.lateral_mps, wanted.yaw_rate_radps}, period_s_);
  const DriveSetpoints setpoints = kinematics_.inverse(twist);
  kinematics_.drive_speeds(setpoints, robot_.can->roles, wheel_radps_);
  master_->step(context.time_ns, wheel_radps_, deadline_missed);

  for (std::size_t i = 0; i < master_->drive_count(); ++i) {
    measured_radps_[i] = master_->drive(i).feedback().wheel_radps;
    wheel_rad_[i] = master_->drive(i).feedback().wheel_rad;
  }
  DriveSetpoints measured = gather_by_role(robot_.can->roles, measured_radps_);
  measured.steering_rad = setpoints.steering_rad;  // the servo is not on CAN: as commanded
  const BodyTwist moving = kinematics_.forward(measured);
  odometry_.update(robot_.can->roles, wheel_rad_, measured.steering_rad);
  if (master_->stop_reasons() != 0) limiter_.reset({moving.speed_mps, 0, moving.yaw_rate_radps});

  drivers::cia402::DriveEvent event;
  while (master_->pop_event(event)) {
    ++counters_.events;
    counters_.safety_stops += event.kind == DriveEventKind::kSafetyStop;
    counters_.faults += event.kind == DriveEventKind::kFault;
    counters_.heartbeats_lost += event.kind == DriveEventKind::kHeartbeatLost;
    counters_.failed += event.kind == DriveEventKind::kFailed;
  }
  const bool enabled = master_->all_enabled();
  if (enabled && counters_.enabled_after_s < 0) counters_.enabled_after_s = static_cast<double>(context.time_ns) * 1e-9;
  state = {twist.speed_mps, twist.yaw_rate_radps, moving.speed_mps, moving.yaw_rate_radps,
           odometry_.pose().x_m, odometry_.pose().y_m, odometry_.pose().yaw_rad, master_->stop_reasons(), enabled ? 1u : 0u};
  output_.publish(context, state);
}

}  // namespace talus::platform
