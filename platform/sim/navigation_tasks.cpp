#include "platform/sim/navigation_tasks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drivers/rigid_transform.hpp"
#include "drivers/body_velocity_datagram.hpp"

namespace talus::platform::sim {

namespace {
constexpr std::size_t kOdometryBatchBytes = 64 * (2 + drivers::kOdometryDatagramBytes);

// Four times the packets one period brings (at least 8): room for a late tick or two.
std::size_t lidar_batch_bytes(const drivers::LidarModel& model, std::int64_t ingest_period_ns) {
  const auto per_period = static_cast<std::size_t>((ingest_period_ns + model.packet_period_ns() - 1) /
                                                   model.packet_period_ns());
  return std::max<std::size_t>(8, 4 * per_period) * (2 + drivers::kVelodyneDataBytes);
}
}  // namespace

OdometryIngestTask::OdometryIngestTask(rt::Journal& journal, const nav::OdometryMuxConfig& config,
                                       rt::LiveSource* source)
    : port_(journal, "odometry", "odometry_ingest", kOdometryBatchBytes, source),
      mux_(config),
      output_(journal, "pose_estimate", "odometry_ingest"),
      health_(journal, "odometry_health", "odometry_ingest") {}

void OdometryIngestTask::observe(nav::OdometrySourceId source, const nav::OdometrySample& sample) noexcept {
  if (mux_.observe(source, sample)) keep_output();
}

void OdometryIngestTask::keep_output() noexcept {
  // The history holds each pose once, in time order, for de-skew.
  const nav::OdometrySample& p = mux_.pose();
  const bool newer = history_count_ == 0 || p.stamp_ns > history_[(history_next_ + kHistory - 1) % kHistory].stamp_ns;
  if (!newer) return;
  history_[history_next_] = {p.stamp_ns, {p.x_m, p.y_m, p.z_m, p.roll_rad, p.pitch_rad, p.yaw_rad}};
  history_next_ = (history_next_ + 1) % kHistory;
  history_count_ = std::min(history_count_ + 1, kHistory);
}

void OdometryIngestTask::step(const rt::TaskContext& context) {
  using nav::OdometrySourceId;
  for (rt::PacketBatch batch = port_.poll(context); const auto packet = batch.next();) {
    drivers::OdometryDatagram d;
    if (drivers::decode(*packet, d) != drivers::DatagramError::kNone) {
      ++malformed_;
      continue;
    }
    const auto stamp = static_cast<std::int64_t>(d.stamp_ns);
    switch (d.source) {
      case drivers::OdometrySource::kImu:
        gyro_z_radps_ = d.wz_radps;
        roll_rad_ = d.roll_rad;
        pitch_rad_ = d.pitch_rad;
        break;
      case drivers::OdometrySource::kWheel:
        // A legged robot's controller: its leg odometry's body speed along the gyro's heading.
        if (feedback_ == nullptr) {
          body_ = {d.vx_mps, d.vy_mps, gyro_z_radps_};
          observe(OdometrySourceId::kWheelInertial, wheels_.step(stamp, body_, roll_rad_, pitch_rad_));
        }
        break;
      case drivers::OdometrySource::kLio:
      case drivers::OdometrySource::kVio:
        observe(d.source == drivers::OdometrySource::kLio ? OdometrySourceId::kLio : OdometrySourceId::kVio,
                {stamp, d.x_m, d.y_m, d.z_m, d.yaw_rad, d.roll_rad, d.pitch_rad, d.position_variance_m2, d.degraded});
        break;
    }
  }
  CanControlState drives{};
  if (feedback_ != nullptr && feedback_->read(context, drives)) {
    // What the drives measured, as of the control task's last period.
    body_ = {drives.measured_speed_mps, 0, gyro_z_radps_};
    observe(OdometrySourceId::kWheelInertial, wheels_.step(context.time_ns, body_, roll_rad_, pitch_rad_));
  }
  if (mux_.update(context.time_ns)) keep_output();

  if (last_step_ns_ >= 0) {
    const double dt_s = static_cast<double>(context.time_ns - last_step_ns_) * 1e-9;
    for (std::size_t i = 0; i < nav::kOdometrySources; ++i) {
      const std::uint16_t flags = mux_.flags(static_cast<OdometrySourceId>(i));
      record_[i].followed_s += mux_.has_pose() && static_cast<std::size_t>(mux_.followed()) == i ? dt_s : 0.0;
      record_[i].flagged_s += flags != 0 ? dt_s : 0.0;
      record_[i].flags_seen |= flags;
    }
  }
  last_step_ns_ = context.time_ns;

  PoseEstimate estimate{};
  if (mux_.has_pose()) {
    static constexpr drivers::OdometrySource kDatagramSource[nav::kOdometrySources] = {
        drivers::OdometrySource::kWheel, drivers::OdometrySource::kLio, drivers::OdometrySource::kVio};
    const nav::OdometrySample& p = mux_.pose();
    estimate = {p.x_m, p.y_m, p.z_m, p.yaw_rad, p.roll_rad, p.pitch_rad, p.stamp_ns,
                static_cast<std::uint32_t>(kDatagramSource[static_cast<std::size_t>(mux_.followed())]), 0,
                body_.speed_mps, body_.lateral_mps, gyro_z_radps_};
  }
  output_.publish(context, estimate);
  OdometryHealth health{};
  for (std::size_t i = 0; i < nav::kOdometrySources; ++i) health.flags[i] = mux_.flags(static_cast<OdometrySourceId>(i));
  health.followed = static_cast<std::uint8_t>(mux_.followed());
  health.has_pose = mux_.has_pose() ? 1 : 0;
  health.switches = mux_.switches();
  health.dropped = static_cast<std::uint32_t>(mux_.dropped());
  health_.publish(context, health);
}

bool OdometryIngestTask::sensor_pose_at(std::int64_t sensor_time_ns, drivers::Pose3& pose) {
  // Nearest pose at or before the instant, interpolated towards the next one.
  const Stamped* before = nullptr;
  const Stamped* after = nullptr;
  for (std::size_t i = 0; i < history_count_; ++i) {
    const Stamped& s = history_[(history_next_ + kHistory - 1 - i) % kHistory];
    if (s.stamp_ns <= sensor_time_ns) {
      before = &s;
      break;
    }
    after = &s;
  }
  if (before == nullptr) return false;
  drivers::Pose3 base = before->base;
  if (after != nullptr && after->stamp_ns > before->stamp_ns) {
    const double f = static_cast<double>(sensor_time_ns - before->stamp_ns) /
                     static_cast<double>(after->stamp_ns - before->stamp_ns);
    base.x_m += f * (after->base.x_m - base.x_m);
    base.y_m += f * (after->base.y_m - base.y_m);
    base.z_m += f * (after->base.z_m - base.z_m);
    base.yaw_rad += f * std::remainder(after->base.yaw_rad - base.yaw_rad, 2.0 * std::numbers::pi);
  }
  pose = base;
  return true;
}

LidarIngestTask::Lidar::Lidar(rt::Journal& journal, const LidarMount& mount, std::int64_t period_ns,
                              drivers::SensorMotion& base_motion, rt::LiveSource* source)
    : port(journal, "lidar/" + mount.frame, "lidar_ingest", lidar_batch_bytes(mount.model, period_ns), source),
      motion(base_motion, mount.base_from_sensor),
      assembler(mount.model,
                [&] {
                  drivers::ScanAssemblerConfig c;
                  c.base_from_sensor = mount.base_from_sensor.to_pose();
                  c.min_intensity = mount.min_intensity;
                  return c;
                }(),
                &motion) {}

LidarIngestTask::LidarIngestTask(rt::Journal& journal, const RobotConfig& robot, std::int64_t period_ns,
                                 drivers::SensorMotion& base_motion, const std::vector<rt::LiveSource*>& sources)
    : output_(journal, "scan_summary", "lidar_ingest") {
  for (std::size_t unit = 0; unit < robot.lidars.size(); ++unit) {
    lidars_.push_back(std::make_unique<Lidar>(journal, robot.lidars[unit], period_ns, base_motion,
                                              sources.empty() ? nullptr : sources[unit]));
  }
}

void LidarIngestTask::step(const rt::TaskContext& context) {
  std::uint64_t malformed = 0;
  for (const auto& lidar : lidars_) {
    for (rt::PacketBatch batch = lidar->port.poll(context); const auto packet = batch.next();) {
      lidar->assembler.add_packet(*packet, context.time_ns);
    }
    lidar->assembler.update(context.time_ns);
    while (const drivers::Scan* scan = lidar->assembler.take_scan()) {
      lidar->latest = scan;
      ++summary_.scans;
      summary_.last_sequence = scan->sequence;
      summary_.last_points = static_cast<std::uint32_t>(scan->points.size());
      summary_.last_columns = scan->columns;
      summary_.complete = scan->complete ? 1 : 0;
      summary_.deskewed = scan->deskewed ? 1 : 0;
      summary_.points_total += scan->points.size();
    }
    malformed += lidar->assembler.health().decoder.malformed();
  }
  summary_.malformed_packets = malformed;
  output_.publish(context, summary_);
}

DriveCommandTask::DriveCommandTask(rt::Journal& journal, rt::LiveSink* sink)
    : port_(journal, "drive_command", "drive", sink), output_(journal, "drive_state", "drive") {}

void DriveCommandTask::command(const rt::TaskContext& context, const DriveState& state) {
  done_ = state.done != 0;
  const auto bytes = drivers::encode_body_velocity({state.speed_mps, state.lateral_mps, state.yaw_rate_radps}, sequence_++);
  port_.emit(context, bytes);
  output_.publish(context, state);
}

DriveTask::DriveTask(rt::Journal& journal, std::vector<nav::RoutePoint> route,
                     const rt::RecordedChannel<PoseEstimate>& pose, rt::LiveSink* sink)
    : DriveCommandTask(journal, sink), follower_(std::move(route), {}), pose_(pose) {}

void DriveTask::step(const rt::TaskContext& context) {
  PoseEstimate pose{};
  DriveState state{0, 0, 0, 0, 0};
  // No command before the first pose: the robot stays where it is.
  if (pose_.read(context, pose) && pose.source != 0) {
    const nav::RouteCommand c = follower_.update({pose.x_m, pose.y_m, pose.yaw_rad});
    state = {c.speed_mps, 0.0, c.yaw_rate_radps, static_cast<std::uint32_t>(follower_.progress()), c.done ? 1u : 0u};
  }
  command(context, state);
}

}  // namespace talus::platform::sim
