#pragma once
// The simulated platform as the executive sees it: devices. A lidar emitting VLP-16 data
// packets, odometry sources emitting datagrams, and a drive interface taking body velocity
// commands — the same byte streams a robot's devices deliver, so everything from the
// ports inwards is the robot's code. Under virtual time the executive steps it before each
// tick; in real time it runs on its own thread against the monotonic clock.
#include <array>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "drivers/rigid_transform.hpp"
#include "drivers/velodyne_decoder.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/drive_command.hpp"
#include "platform/sim/fork_join.hpp"
#include "platform/sim/lidar_sim.hpp"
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
  SimPlatform(const World& world, const RobotConfig& robot, const SimConfig& config, std::uint64_t seed);
  ~SimPlatform();

  // Physics, sensors and drive up to `time_ns` of simulated time. One thread only.
  void advance_to(std::int64_t time_ns);
  // Real time: advance on a thread of its own, paced by the monotonic clock.
  void start_thread();
  void stop_thread();

  // The packets of the robot's lidar `unit` (RobotConfig::lidars order).
  rt::LiveSource& lidar(std::size_t unit) noexcept { return lidars_[unit]->source; }
  rt::LiveSource& odometry() noexcept { return odometry_source_; }
  rt::LiveSink& drive() noexcept { return drive_sink_; }

  const RobotSim& robot() const noexcept { return robot_; }
  // The true pose at simulated time `time_ns` within the last 2.5 s (the physics step at
  // or before it), for scoring what the robot perceived then; false when older.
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
  using DriveBytes = std::array<std::byte, kDriveCommandBytes>;

  template <class T, std::size_t N>
  class QueueSource final : public rt::LiveSource {
   public:
    QueueSource(rt::SpscQueue<T>& queue) : queue_(queue) {}
    std::size_t pop(const rt::TaskContext&, std::span<std::byte> into) override {
      T item;
      if (into.size() < N || !queue_.pop(item)) return 0;
      std::memcpy(into.data(), item.data(), N);
      return N;
    }
    std::size_t max_packet_bytes() const override { return N; }

   private:
    rt::SpscQueue<T>& queue_;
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
    rt::SpscQueue<LidarPacket> queue;
    QueueSource<LidarPacket, drivers::kVelodyneDataBytes> source;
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

  drivers::RigidTransform world_from_base() const;
  // Casts the due packets on the pool, then emits them in the order they fell due.
  void emit_due_packets();

  const World& world_;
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
  rt::SpscQueue<DatagramBytes> odometry_queue_;
  rt::SpscQueue<DriveBytes> drive_queue_;
  QueueSource<DatagramBytes, drivers::kOdometryDatagramBytes> odometry_source_;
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
  std::atomic<std::uint64_t> dropped_packets_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace talus::platform::sim
