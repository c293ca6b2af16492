#pragma once
// The navigation executable's first tasks — the same on the robot and in simulation:
// odometry ingest, lidar ingest (decoder, scan assembly, de-skew) and the drive task,
// which for now plays the world's scripted velocity profile. Thin wrappers: the protocol
// work is in drivers/, the algorithms (later) in nav/.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "drivers/odometry_datagram.hpp"
#include "drivers/scan_assembler.hpp"
#include "drivers/sensor_motion.hpp"
#include "nav/odometry_mux.hpp"
#include "nav/route_follower.hpp"
#include "nav/wheel_inertial_odometry.hpp"
#include "platform/control/can_control_state.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world.hpp"
#include "rt/input_port.hpp"
#include "rt/output_port.hpp"
#include "rt/recorded_channel.hpp"

namespace talus::platform::sim {

struct PoseEstimate {
  double x_m, y_m, z_m, yaw_rad;
  double roll_rad, pitch_rad;  // the attitude: the IMU's, as the followed source carries it
  std::int64_t stamp_ns;
  std::uint32_t source;  // drivers::OdometrySource of the pose, 0 before the first
  std::uint32_t reserved;
  // The body's twist as measured, whatever the pose follows: the drives' speed (a legged
  // robot's: its legs') and the gyro's yaw rate — where the platform is, for the local
  // planner's choice of what it can reach next.
  double speed_mps, lateral_mps, yaw_rate_radps;
};

// Over every lidar.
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
  std::uint32_t route_point;  // progress along the route: its point (scripted), its waypoint (planned)
  std::uint32_t done;
};

// The odometry sources' health as the multiplexer judged them at the task's step.
struct OdometryHealth {
  std::uint16_t flags[nav::kOdometrySources];  // nav::odometry_flag bits, by nav::OdometrySourceId
  std::uint8_t followed;                        // nav::OdometrySourceId
  std::uint8_t has_pose;
  std::uint32_t switches;
  std::uint32_t dropped;  // datagrams out of order
};

// Decodes odometry datagrams — the IMU, the external LIO and VIO, and for a legged robot its
// controller's leg odometry — integrates Talus's own wheel-inertial source from the drives'
// feedback (or those leg speeds) and the gyro, and lets the multiplexer (nav/odometry_mux)
// judge the three and choose the one to follow. Publishes the pose and the sources' health,
// and keeps a short history of the base's pose from which every lidar's scans are de-skewed.
class OdometryIngestTask final : public rt::Task, public drivers::SensorMotion {
 public:
  OdometryIngestTask(rt::Journal& journal, const nav::OdometryMuxConfig& config, rt::LiveSource* source);
  // The drives' measured twist for the wheel-inertial source; without it (a legged robot)
  // the body speed the wheel datagrams carry.
  void use_drive_feedback(const rt::RecordedChannel<CanControlState>& feedback) noexcept { feedback_ = &feedback; }
  void step(const rt::TaskContext& context) override;
  // The base's pose (the sensor clock is the odometry's).
  bool sensor_pose_at(std::int64_t sensor_time_ns, drivers::Pose3& pose) override;
  rt::RecordedChannel<PoseEstimate>& output() noexcept { return output_; }
  rt::RecordedChannel<OdometryHealth>& health() noexcept { return health_; }
  std::uint64_t malformed() const noexcept { return malformed_; }
  // Over the run: how long each source was followed and flagged, and every flag it showed.
  struct SourceRecord {
    double followed_s = 0, flagged_s = 0;
    std::uint16_t flags_seen = 0;
  };
  const std::array<SourceRecord, nav::kOdometrySources>& record() const noexcept { return record_; }
  std::uint32_t switches() const noexcept { return mux_.switches(); }

 private:
  static constexpr std::size_t kHistory = 256;  // 2.5 s at the fastest source's 100 Hz
  struct Stamped {
    std::int64_t stamp_ns;
    drivers::Pose3 base;
  };
  void observe(nav::OdometrySourceId source, const nav::OdometrySample& sample) noexcept;
  void keep_output() noexcept;
  rt::InputPort port_;
  const rt::RecordedChannel<CanControlState>* feedback_ = nullptr;
  nav::OdometryMux mux_;
  nav::WheelInertialOdometry wheels_;
  std::array<Stamped, kHistory> history_{};
  std::size_t history_count_ = 0, history_next_ = 0;
  double gyro_z_radps_ = 0, roll_rad_ = 0, pitch_rad_ = 0;  // the IMU's latest
  nav::Twist2D body_;  // the drives' (or legs') latest speeds with the gyro's yaw rate
  std::uint64_t malformed_ = 0;
  std::int64_t last_step_ns_ = -1;
  std::array<SourceRecord, nav::kOdometrySources> record_{};
  rt::RecordedChannel<PoseEstimate> output_;
  rt::RecordedChannel<OdometryHealth> health_;
};

// Every lidar of the robot: its packets (stream "lidar/FRAME"), decoded, assembled into
// scans in the base frame through the sensor's URDF mount, de-skewed with the base motion.
class LidarIngestTask final : public rt::Task {
 public:
  // `period_ns`: the task's period, which sizes each packet batch. `sources`: one per
  // lidar, or empty in replay.
  LidarIngestTask(rt::Journal& journal, const RobotConfig& robot, std::int64_t period_ns,
                  drivers::SensorMotion& base_motion, const std::vector<rt::LiveSource*>& sources);
  void step(const rt::TaskContext& context) override;
  rt::RecordedChannel<ScanSummary>& output() noexcept { return output_; }
  std::size_t lidars() const noexcept { return lidars_.size(); }
  // The latest complete scan of lidar `unit`, for the tasks further down the chain.
  const drivers::Scan* latest_scan(std::size_t unit) const noexcept { return lidars_[unit]->latest; }
  drivers::LidarHealth health(std::size_t unit) const noexcept { return lidars_[unit]->assembler.health(); }

 private:
  struct Lidar {
    Lidar(rt::Journal& journal, const LidarMount& mount, std::int64_t period_ns, drivers::SensorMotion& base_motion,
          rt::LiveSource* source);
    rt::InputPort port;
    drivers::MountedSensorMotion motion;
    drivers::ScanAssembler assembler;
    const drivers::Scan* latest = nullptr;
  };
  std::vector<std::unique_ptr<Lidar>> lidars_;
  ScanSummary summary_{};
  rt::RecordedChannel<ScanSummary> output_;
};

// What a drive task — scripted or planned — hands the control group at each step: the
// body twist with the route's progress, as the channel can_control reads and as the
// TDC1 datagram the legged controller (and the simulator's steering) takes.
class DriveCommandTask : public rt::Task {
 public:
  DriveCommandTask(rt::Journal& journal, rt::LiveSink* sink);
  rt::RecordedChannel<DriveState>& output() noexcept { return output_; }
  const rt::RecordedChannel<DriveState>& output() const noexcept { return output_; }
  bool done() const noexcept { return done_; }

 protected:
  void command(const rt::TaskContext& context, const DriveState& state);

 private:
  rt::OutputPort port_;
  std::uint32_t sequence_ = 0;
  bool done_ = false;
  rt::RecordedChannel<DriveState> output_;
};

// Drives the world's scripted route: the path its velocity script traces, tracked by pure
// pursuit on the pose estimate at the script's speeds, so that slip in mud or on a slope
// does not carry the robot off it (an open-loop script would). Stops at the route's end.
// What the traversability evaluation drives; `talus sim --drive scripted`.
class DriveTask final : public DriveCommandTask {
 public:
  DriveTask(rt::Journal& journal, std::vector<nav::RoutePoint> route,
            const rt::RecordedChannel<PoseEstimate>& pose, rt::LiveSink* sink);
  void step(const rt::TaskContext& context) override;

 private:
  nav::RouteFollower follower_;
  const rt::RecordedChannel<PoseEstimate>& pose_;
};

}  // namespace talus::platform::sim
