#pragma once
// The simulated platform as the executive sees it: devices. A lidar emitting VLP-16 data
// packets, odometry sources emitting datagrams, and the drives: for a robot with a `can:`
// section, CiA 402 drive emulators on a virtual CAN bus whose wheel speeds move the robot
// (so every mission runs the CiA 402 master); for a legged robot, the body velocity
// datagram its controller takes — the same byte streams a robot's devices deliver, so
// everything from the ports inwards is the robot's code. Under virtual time the executive steps it tick by
// tick, either inline or one tick ahead on a thread of its own (the same results); in real
// time it runs on its own thread against the monotonic clock.
//
// Running ahead: the physics of the interval up to tick k + 1 needs only the drive
// commands sent by tick k, so once the commanding group has run at tick k the platform may
// advance to k + 1 while the sensing tasks of tick k run. Their input must then stay what
// it would have been: every packet and datagram is stamped with the simulated time it was
// made, and a task released at tick k takes only those stamped at or before k.
#include <array>
#include <atomic>
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/rigid_transform.hpp"
#include "drivers/velodyne_decoder.hpp"
#include "drivers/virtual_can_bus.hpp"
#include "platform/control/journaled_can_bus.hpp"
#include "platform/kinematics/drive_kinematics.hpp"
#include "platform/robot/robot_config.hpp"
#include "drivers/body_velocity_datagram.hpp"
#include "platform/sim/fault_injector.hpp"
#include "platform/sim/faulted_world.hpp"
#include "platform/sim/fork_join.hpp"
#include "platform/sim/lidar_sim.hpp"
#include "platform/sim/lossy_can_bus.hpp"
#include "platform/sim/odometry_sim.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/sim_config.hpp"
#include "platform/sim/world/map_render.hpp"
#include "rt/input_port.hpp"
#include "rt/output_port.hpp"
#include "rt/spsc_queue.hpp"

namespace talus::platform::sim {

class SimPlatform {
 public:
  // `faults`: injected as simulated time reaches them (platform/sim/fault_script.hpp).
  SimPlatform(const World& world, const RobotConfig& robot, const SimConfig& config, std::uint64_t seed,
              const std::vector<Fault>& faults = {});
  ~SimPlatform();

  // Physics, sensors and drive up to `time_ns` of simulated time. One thread only.
  void advance_to(std::int64_t time_ns);
  // Real time: advance on a thread of its own, paced by the monotonic clock; packets and
  // datagrams are visible to the tasks as soon as they are made.
  void start_thread();
  // Stops either thread, after the advance it is in.
  void stop_thread();

  // Virtual time, running ahead: advance_ahead_to() starts the advance to `time_ns` (on
  // the thread start_ahead_thread() made, or inline without one); catch_up_to() waits
  // for it before the tasks of tick `time_ns` run, advances inline what was not run
  // ahead, and publishes progress().
  void start_ahead_thread();
  void advance_ahead_to(std::int64_t time_ns);
  void catch_up_to(std::int64_t time_ns);
  // What the run's end condition looks at, as of the last catch_up_to (or stop_thread).
  struct Progress {
    bool disabled = false;
    double speed_mps = 0;
    std::size_t goals_reached = 0;
    std::size_t poses = 0;  // entries of the true-pose history published
  };
  const Progress& progress() const noexcept { return progress_; }

  // The packets of the robot's lidar `unit` (RobotConfig::lidars order).
  rt::LiveSource& lidar(std::size_t unit) noexcept { return lidars_[unit]->source; }
  rt::LiveSource& odometry() noexcept { return odometry_source_; }
  rt::LiveSink& drive() noexcept { return drive_sink_; }
  // The CAN bus of the drives as the control task's ports see it; null without CAN drives.
  rt::LiveSource* can_received() noexcept { return can_ ? &can_->source : nullptr; }
  rt::LiveSink* can_transmit() noexcept { return can_ ? &can_->sink : nullptr; }
  // The drives' end of the bus: what they received (the master's frames) and sent.
  drivers::CanBusCounters can_counters() const noexcept { return can_ ? can_->drive_end->counters() : drivers::CanBusCounters{}; }
  // Frames a can_drop fault lost, either way.
  std::uint64_t can_frames_lost() const noexcept { return can_ ? can_->lossy_end.lost() : 0; }
  // How often a drive's consumer found the master's heartbeat missing, all drives told.
  std::uint64_t drive_consumer_timeouts() const noexcept {
    std::uint64_t n = 0;
    if (can_) for (const auto& drive : can_->drives) n += drive.consumer_timeouts();
    return n;
  }

  const RobotSim& robot() const noexcept { return robot_; }
  // The world as the faults have left it so far (walls stood up, mud laid).
  const World& world() const noexcept { return world_; }
  const FaultInjector& faults() const noexcept { return faults_; }
  // The true pose at simulated time `time_ns` within the last 2.5 s of progress() (the
  // physics step at or before it), for scoring what the robot perceived then; false when
  // older.
  bool true_pose_at(std::int64_t time_ns, TruePose& pose) const noexcept;
  // The true path, a point every 0.1 s, for map.png.
  const std::vector<PathPoint>& path() const noexcept { return path_; }
  // Time the robot spent moving (speed over 5 cm/s): the seed's "average speed during traverse".
  double moving_time_s() const noexcept { return moving_time_s_; }
  // Goals of the world passed within kGoalRadiusM, in order.
  std::size_t goals_reached() const noexcept { return goals_reached_; }
  static constexpr double kGoalRadiusM = 1.0;
  std::uint64_t dropped_packets() const noexcept { return dropped_packets_.load(std::memory_order_relaxed); }
  // Spurious dust echoes over every lidar.
  std::uint64_t dust_returns() const noexcept;

 private:
  using LidarPacket = std::array<std::byte, drivers::kVelodyneDataBytes>;
  using DriveBytes = std::array<std::byte, drivers::kBodyVelocityBytes>;

  // A device's output and the simulated time from which a task may take it.
  template <class Bytes>
  struct Stamped {
    std::int64_t visible_ns;
    Bytes bytes;
  };
  static constexpr std::int64_t kVisibleAtOnce = std::numeric_limits<std::int64_t>::min();

  template <class Bytes>
  class QueueSource final : public rt::LiveSource {
   public:
    QueueSource(rt::SpscQueue<Stamped<Bytes>>& queue) : queue_(queue) {}
    std::size_t pop(const rt::TaskContext& context, std::span<std::byte> into) override {
      const Stamped<Bytes>* next = queue_.front();
      if (into.size() < sizeof(Bytes) || next == nullptr || next->visible_ns > context.time_ns) return 0;
      std::memcpy(into.data(), next->bytes.data(), sizeof(Bytes));
      Stamped<Bytes> taken;
      queue_.pop(taken);
      return sizeof(Bytes);
    }
    std::size_t max_packet_bytes() const override { return sizeof(Bytes); }

   private:
    rt::SpscQueue<Stamped<Bytes>>& queue_;
  };

  class DriveSink final : public rt::LiveSink {
   public:
    explicit DriveSink(SimPlatform& sim) : sim_(sim) {}
    void send(const rt::TaskContext&, std::span<const std::byte> bytes) override;

   private:
    SimPlatform& sim_;
  };

  // One lidar on the robot: its simulation, its mount, its packets on their way to ingest.
  struct SimulatedLidar {
    SimulatedLidar(const LidarMount& mount, const LidarSimConfig& config, std::uint64_t seed, std::uint64_t unit);
    LidarSim sim;
    drivers::RigidTransform base_from_sensor;
    rt::SpscQueue<Stamped<LidarPacket>> queue;
    QueueSource<LidarPacket> source;
    std::int64_t next_packet_ns = 0;
  };

  // A packet due from lidar `unit`, cast with the batch and emitted after it.
  struct DuePacket {
    std::size_t unit = 0;
    std::int64_t first_firing_ns = 0;
    drivers::RigidTransform world_from_sensor;
    PacketCast cast;
  };
  static constexpr std::size_t kCastBatch = 64;

  // The drives on their bus: the emulators behind one endpoint, the master's endpoint
  // behind the control task's ports.
  struct SimulatedDrives {
    SimulatedDrives(const RobotConfig& robot, std::uint64_t seed);
    drivers::VirtualCanNetwork network;
    std::unique_ptr<drivers::VirtualCanBus> drive_end, master_end;
    LossyCanBus lossy_end;  // the drive end as the emulators use it
    std::vector<drivers::cia402::Cia402DriveEmulator> drives;
    std::vector<drivers::cia402::DriveUnits> units;
    std::vector<DriveRole> roles;
    std::vector<double> wheel_radps;  // each drive's, this physics step
    CanBusSource source;
    CanBusSink sink;
    std::optional<drivers::cia402::DriveFaultScript> faults;
  };
  // One physics step of the drives: their frames, their motors; the body twist the
  // wheels now make.
  BodyCommand step_drives();

  drivers::RigidTransform world_from_base() const;
  std::int64_t visible_from_ns() const noexcept { return realtime_ ? kVisibleAtOnce : time_ns_; }
  void publish_progress() noexcept;
  void ahead_loop();
  // Casts the due packets on the pool, then emits them in the order they fell due.
  void emit_due_packets();

  FaultedWorld world_;
  FaultInjector faults_;
  RobotSim robot_;
  std::vector<std::unique_ptr<SimulatedLidar>> lidars_;
  OdometrySim odometry_sim_;
  double physics_dt_s_;
  std::int64_t physics_dt_ns_;
  std::int64_t time_ns_ = 0;
  std::int64_t next_path_ns_ = 0;
  double moving_time_s_ = 0;
  std::size_t goals_reached_ = 0;
  BodyCommand command_;
  DriveKinematics kinematics_;
  std::unique_ptr<SimulatedDrives> can_;  // null for a robot without CAN drives
  rt::SpscQueue<Stamped<DatagramBytes>> odometry_queue_;
  rt::SpscQueue<DriveBytes> drive_queue_;
  QueueSource<DatagramBytes> odometry_source_;
  DriveSink drive_sink_;
  std::vector<PathPoint> path_;
  std::vector<DuePacket> due_;  // kCastBatch, preallocated
  std::size_t due_count_ = 0;
  ForkJoin cast_pool_;
  struct StampedPose {
    std::int64_t time_ns;
    TruePose pose;
  };
  static constexpr std::size_t kPoseHistory = 512;  // 2.56 s of physics steps at 200 Hz
  std::array<StampedPose, kPoseHistory> pose_history_{};
  std::size_t poses_ = 0;
  // The history's readers stay this many entries clear of the ones being written ahead.
  static constexpr std::size_t kPosesWrittenAhead = 64;
  Progress progress_;  // the tasks' thread's
  std::atomic<std::uint64_t> dropped_packets_{0};
  bool realtime_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  // Running ahead: the time to advance to and the time reached, under ahead_mutex_.
  std::mutex ahead_mutex_;
  std::condition_variable ahead_wake_, ahead_done_;
  std::int64_t ahead_target_ns_ = 0, ahead_reached_ns_ = 0;
  bool ahead_stop_ = false;
  std::thread ahead_thread_;
};

}  // namespace talus::platform::sim
