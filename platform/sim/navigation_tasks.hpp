#pragma once
// The navigation executable's first tasks — the same on the robot and in simulation:
// odometry ingest, lidar ingest (decoder, scan assembly, de-skew) and the drive task,
// which for now plays the world's scripted velocity profile. Thin wrappers: the protocol
// work is in drivers/, the algorithms (later) in nav/.
#include <array>
#include <cstdint>
#include <vector>

#include "drivers/odometry_datagram.hpp"
#include "drivers/scan_assembler.hpp"
#include "drivers/sensor_motion.hpp"
#include "nav/route_follower.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world.hpp"
#include "rt/input_port.hpp"
#include "rt/output_port.hpp"
#include "rt/recorded_channel.hpp"

namespace talus::platform::sim {

struct PoseEstimate {
  double x_m, y_m, z_m, yaw_rad;
  std::int64_t stamp_ns;
  std::uint32_t source;  // drivers::OdometrySource of the pose, 0 before the first
  std::uint32_t reserved;
};

struct ScanSummary {
  std::uint64_t scans;
  std::uint64_t last_sequence;
  std::uint32_t last_points;
  std::uint32_t last_columns;
  std::uint32_t complete;
  std::uint32_t deskewed;
  std::uint64_t malformed_packets;
  std::uint64_t points_total;
};

struct DriveState {
  double speed_mps, lateral_mps, yaw_rate_radps;
  std::uint32_t route_point;  // progress along the route
  std::uint32_t done;
};

// Decodes odometry datagrams and follows the lidar-inertial source while it is fresh and
// not degraded; without it, dead-reckons from its last pose with wheel speed and gyro, so
// the estimate never jumps to another source's frame (the multiplexer proper, with its
// confidence checks, comes with the health monitor). Keeps a short pose history from
// which the lidar's scans are de-skewed.
class OdometryIngestTask final : public rt::Task, public drivers::SensorMotion {
 public:
  OdometryIngestTask(rt::Journal& journal, const RobotConfig& robot, rt::LiveSource* source);
  void step(const rt::TaskContext& context) override;
  bool sensor_pose_at(std::int64_t sensor_time_ns, drivers::Pose3& pose) override;
  rt::RecordedChannel<PoseEstimate>& output() noexcept { return output_; }
  std::uint64_t malformed() const noexcept { return malformed_; }

 private:
  static constexpr std::size_t kHistory = 256;  // 2.5 s at the fastest source's 100 Hz
  struct Stamped {
    std::int64_t stamp_ns;
    drivers::Pose3 base;
  };
  rt::InputPort port_;
  drivers::Pose3 mount_;
  std::array<Stamped, kHistory> history_{};
  std::size_t history_count_ = 0, history_next_ = 0;
  double gyro_z_radps_ = 0;
  std::array<double, 2> attitude_{};  // roll, pitch of the last LIO pose
  std::int64_t last_lio_ns_ = -1, last_wheel_ns_ = -1;
  std::uint64_t malformed_ = 0;
  PoseEstimate estimate_{};
  rt::RecordedChannel<PoseEstimate> output_;
};

class LidarIngestTask final : public rt::Task {
 public:
  // `period_ns`: the task's period, which sizes its packet batch.
  LidarIngestTask(rt::Journal& journal, const RobotConfig& robot, const drivers::LidarModel& model,
                  std::int64_t period_ns, drivers::SensorMotion* motion, rt::LiveSource* source);
  void step(const rt::TaskContext& context) override;
  rt::RecordedChannel<ScanSummary>& output() noexcept { return output_; }
  // The latest complete scan, for the tasks further down the chain.
  const drivers::Scan* latest_scan() const noexcept { return latest_; }
  drivers::LidarHealth health() const noexcept { return assembler_.health(); }

 private:
  rt::InputPort port_;
  drivers::ScanAssembler assembler_;
  const drivers::Scan* latest_ = nullptr;
  ScanSummary summary_{};
  rt::RecordedChannel<ScanSummary> output_;
};

// Drives the world's scripted route: the path its velocity script traces, tracked by pure
// pursuit on the pose estimate at the script's speeds, so that slip in mud or on a slope
// does not carry the robot off it (an open-loop script would). Stops at the route's end.
class DriveTask final : public rt::Task {
 public:
  DriveTask(rt::Journal& journal, std::vector<nav::RoutePoint> route,
            const rt::RecordedChannel<PoseEstimate>& pose, rt::LiveSink* sink);
  void step(const rt::TaskContext& context) override;
  rt::RecordedChannel<DriveState>& output() noexcept { return output_; }
  bool done() const noexcept { return done_; }

 private:
  nav::RouteFollower follower_;
  bool done_ = false;
  const rt::RecordedChannel<PoseEstimate>& pose_;
  rt::OutputPort port_;
  std::uint32_t sequence_ = 0;
  rt::RecordedChannel<DriveState> output_;
};

}  // namespace talus::platform::sim
