#include "platform/sim/sim_platform.hpp"

#include <cmath>

#include "drivers/rigid_transform.hpp"
#include "rt/monotonic_clock.hpp"

namespace talus::platform::sim {

namespace {
constexpr std::int64_t kLidarQueueNs = 1'000'000'000;  // the lidar queue holds a second of packets
constexpr std::size_t kOdometryQueueDatagrams = 512;
constexpr std::size_t kDriveQueueCommands = 64;
constexpr std::int64_t kPathPeriodNs = 100'000'000;  // a path point every 0.1 s
constexpr double kMovingMps = 0.05;
}  // namespace

SimPlatform::SimPlatform(const World& world, const RobotConfig& robot, const SimConfig& config, std::uint64_t seed,
                         const std::vector<Fault>& faults)
    : world_(world, FaultInjector::areas(faults), FaultInjector::walls(faults)),
      faults_(faults, robot.lidars.size(), robot.can.has_value()),
      robot_(world_, robot, world.info().start),
      odometry_sim_(config.odometry, seed, !robot.can.has_value()),
      physics_dt_s_(1.0 / config.physics_hz),
      physics_dt_ns_(static_cast<std::int64_t>(1e9 / config.physics_hz)),
      kinematics_(robot),
      odometry_queue_(kOdometryQueueDatagrams),
      drive_queue_(kDriveQueueCommands),
      odometry_source_(odometry_queue_),
      drive_sink_(*this),
      due_(kCastBatch),
      cast_pool_(config.threads) {
  if (robot.can) {
    can_ = std::make_unique<SimulatedDrives>(robot, seed);
    if (auto drive_faults = faults_.drive_faults(); !drive_faults.empty()) can_->faults.emplace(std::move(drive_faults));
  }
  for (std::size_t unit = 0; unit < robot.lidars.size(); ++unit) {
    lidars_.push_back(std::make_unique<SimulatedLidar>(robot.lidars[unit], config.lidar, seed, unit));
  }
  path_.reserve(static_cast<std::size_t>(std::max(world.info().time_limit_s, 60.0) * 1e9 / kPathPeriodNs) + 2);
}

SimPlatform::SimulatedLidar::SimulatedLidar(const LidarMount& mount, const LidarSimConfig& config, std::uint64_t seed,
                                            std::uint64_t unit)
    : sim(mount.model, config, seed, unit),
      base_from_sensor(mount.base_from_sensor),
      queue(static_cast<std::size_t>(kLidarQueueNs / mount.model.packet_period_ns()) + 1),
      source(queue) {}

// Under virtual time the frames the drives make ahead of the polling tick wait for it
// (start_thread() lets real time see them at once, as it sees packets).
SimPlatform::SimulatedDrives::SimulatedDrives(const RobotConfig& robot, std::uint64_t seed)
    : drive_end(network.attach("drives")), master_end(network.attach("drives")), lossy_end(*drive_end, seed),
      roles(robot.can->roles),
      source(*master_end, true), sink(*master_end) {
  for (const auto& drive : robot.can->master.drives) {
    drives.emplace_back(drivers::cia402::DriveEmulatorConfig{drive.node, drive.units, 0.05, 20'000'000, true});
    drives.back().power_on(0);
    units.push_back(drive.units);
  }
  wheel_radps.resize(drives.size());
}

SimPlatform::~SimPlatform() { stop_thread(); }

BodyCommand SimPlatform::step_drives() {
  can_->network.set_time_ns(time_ns_);
  if (can_->faults) can_->faults->apply_due(time_ns_, can_->drives);
  // Bus-off is injected again every step it lasts: the master's restarts do not end it.
  if (faults_.bus_off()) can_->network.set_state("drives", drivers::CanBusState::kBusOff);
  can_->lossy_end.set_loss(faults_.can_loss());
  drivers::cia402::serve_drives(can_->lossy_end, can_->drives, time_ns_);
  for (std::size_t i = 0; i < can_->drives.size(); ++i) {
    const auto velocity = static_cast<std::int32_t>(std::lround(can_->drives[i].velocity()));
    can_->wheel_radps[i] = drivers::cia402::wheel_radps_from_drive(can_->units[i], velocity);
  }
  DriveSetpoints wheels = gather_by_role(can_->roles, can_->wheel_radps);
  // The steering servo is not on CAN: it follows the body velocity datagram's curvature.
  wheels.steering_rad = kinematics_.inverse(command_).steering_rad;
  return kinematics_.forward(wheels);
}

std::uint64_t SimPlatform::dust_returns() const noexcept {
  std::uint64_t total = 0;
  for (const auto& lidar : lidars_) total += lidar->sim.dust_returns();
  return total;
}

void SimPlatform::DriveSink::send(const rt::TaskContext&, std::span<const std::byte> bytes) {
  DriveBytes command{};
  if (bytes.size() != command.size()) return;
  std::memcpy(command.data(), bytes.data(), command.size());
  if (!sim_.drive_queue_.push(command)) sim_.dropped_packets_.fetch_add(1, std::memory_order_relaxed);
}

bool SimPlatform::true_pose_at(std::int64_t time_ns, TruePose& pose) const noexcept {
  const std::size_t published = progress_.poses;
  const std::size_t kept = std::min(published, kPoseHistory - kPosesWrittenAhead);
  for (std::size_t back = 1; back <= kept; ++back) {
    const StampedPose& s = pose_history_[(published - back) % kPoseHistory];
    if (s.time_ns <= time_ns) {
      pose = s.pose;
      return true;
    }
  }
  return false;
}

drivers::RigidTransform SimPlatform::world_from_base() const {
  const TruePose& p = robot_.pose();
  return drivers::RigidTransform::from_pose({p.x_m, p.y_m, p.z_m, p.roll_rad, p.pitch_rad, p.yaw_rad});
}

void SimPlatform::advance_to(std::int64_t time_ns) {
  while (time_ns_ + physics_dt_ns_ <= time_ns) {
    for (DriveBytes bytes; drive_queue_.pop(bytes);) {
      if (const auto d = drivers::decode_body_velocity(bytes)) {
        command_ = {d->velocity.speed_mps, d->velocity.lateral_mps, d->velocity.yaw_rate_radps};
      }
    }
    if (faults_.changes_world(time_ns_)) emit_due_packets();  // cast in the world as it was
    const bool was_bus_off = faults_.bus_off();
    faults_.step(time_ns_, physics_dt_s_, robot_.pose(), world_);
    if (can_ && was_bus_off && !faults_.bus_off()) can_->network.set_state("drives", drivers::CanBusState::kErrorActive);
    odometry_sim_.set_faults(faults_.estimator(FaultedEstimator::kLio), faults_.estimator(FaultedEstimator::kVio));
    robot_.step(physics_dt_s_, can_ ? step_drives() : command_);
    time_ns_ += physics_dt_ns_;
    pose_history_[poses_++ % kPoseHistory] = {time_ns_, robot_.pose()};
    if (std::abs(robot_.speed_mps()) > kMovingMps) moving_time_s_ += physics_dt_s_;
    const auto& goals = world_.info().goals;
    if (goals_reached_ < goals.size() &&
        std::hypot(robot_.pose().x_m - goals[goals_reached_].x_m, robot_.pose().y_m - goals[goals_reached_].y_m) <
            kGoalRadiusM) {
      ++goals_reached_;
    }
    odometry_sim_.update(time_ns_, physics_dt_s_, robot_, world_, [&](const DatagramBytes& d) {
      if (!odometry_queue_.push({visible_from_ns(), d})) dropped_packets_.fetch_add(1, std::memory_order_relaxed);
    });
    for (std::size_t unit = 0; unit < lidars_.size(); ++unit) {
      SimulatedLidar& lidar = *lidars_[unit];
      const drivers::RigidTransform world_from_sensor = world_from_base() * lidar.base_from_sensor;
      for (; lidar.next_packet_ns <= time_ns_; lidar.next_packet_ns += lidar.sim.packet_period_ns()) {
        if (faults_.lidar_silent(unit)) continue;
        if (due_count_ == due_.size()) emit_due_packets();
        DuePacket& due = due_[due_count_++];
        due.unit = unit;
        due.first_firing_ns = lidar.next_packet_ns;
        due.world_from_sensor = world_from_sensor;
      }
    }
    if (time_ns_ >= next_path_ns_ && path_.size() < path_.capacity()) {
      path_.push_back({robot_.pose().x_m, robot_.pose().y_m, std::abs(robot_.speed_mps())});
      next_path_ns_ += kPathPeriodNs;
    }
  }
  emit_due_packets();
}

void SimPlatform::emit_due_packets() {
  auto cast = [this](std::size_t i) {
    DuePacket& due = due_[i];
    lidars_[due.unit]->sim.cast_packet(due.first_firing_ns, due.world_from_sensor, world_, due.cast);
  };
  cast_pool_.run(due_count_, cast);
  for (std::size_t i = 0; i < due_count_; ++i) {
    SimulatedLidar& lidar = *lidars_[due_[i].unit];
    Stamped<LidarPacket> packet{visible_from_ns(), {}};
    lidar.sim.emit_packet(due_[i].cast, packet.bytes);
    if (!lidar.queue.push(packet)) dropped_packets_.fetch_add(1, std::memory_order_relaxed);
  }
  due_count_ = 0;
}

// The simulator stands for the robot's hardware: in real time it keeps its own time from
// rt/'s clock, on its own thread, exactly as a sensor runs on its own clock. No task does.
void SimPlatform::start_thread() {
  realtime_ = true;
  if (can_) can_->source.hold_later_frames(false);
  stop_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] {
    const std::int64_t start_ns = rt::MonotonicClock::now_ns();
    rt::PeriodicTimer timer(start_ns, physics_dt_ns_);
    while (!stop_.load(std::memory_order_relaxed)) {
      const std::uint64_t tick = timer.wait_next();
      advance_to(timer.release_time_ns(tick) - start_ns);
    }
  });
}

void SimPlatform::stop_thread() {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
  if (ahead_thread_.joinable()) {
    {
      const std::lock_guard lock(ahead_mutex_);
      ahead_stop_ = true;
    }
    ahead_wake_.notify_one();
    ahead_thread_.join();
  }
  publish_progress();
}

void SimPlatform::start_ahead_thread() {
  ahead_thread_ = std::thread([this] { ahead_loop(); });
}

void SimPlatform::ahead_loop() {
  for (;;) {
    std::int64_t target_ns = 0;
    {
      std::unique_lock lock(ahead_mutex_);
      ahead_wake_.wait(lock, [this] { return ahead_stop_ || ahead_target_ns_ > ahead_reached_ns_; });
      // A target set before the stop is still reached, so the platform ends on a tick.
      if (ahead_target_ns_ <= ahead_reached_ns_) return;
      target_ns = ahead_target_ns_;
    }
    advance_to(target_ns);
    {
      const std::lock_guard lock(ahead_mutex_);
      ahead_reached_ns_ = target_ns;
    }
    ahead_done_.notify_one();
  }
}

void SimPlatform::advance_ahead_to(std::int64_t time_ns) {
  // The true-pose history's readers keep clear of kPosesWrittenAhead entries; a longer
  // stride (a long tick, fast physics) is advanced inline instead.
  if (!ahead_thread_.joinable() || (time_ns - time_ns_) / physics_dt_ns_ > std::int64_t{kPosesWrittenAhead}) {
    advance_to(time_ns);
    return;
  }
  {
    const std::lock_guard lock(ahead_mutex_);
    ahead_target_ns_ = time_ns;
  }
  ahead_wake_.notify_one();
}

void SimPlatform::catch_up_to(std::int64_t time_ns) {
  if (ahead_thread_.joinable()) {
    std::unique_lock lock(ahead_mutex_);
    ahead_done_.wait(lock, [this] { return ahead_reached_ns_ >= ahead_target_ns_; });
  }
  advance_to(time_ns);
  publish_progress();
}

void SimPlatform::publish_progress() noexcept {
  progress_ = {robot_.disabled(), robot_.speed_mps(), goals_reached_, poses_};
}

}  // namespace talus::platform::sim
