#include "drivers/scan_assembler.hpp"

#include <cmath>
#include <numbers>

namespace talus::drivers {
namespace {

constexpr std::int64_t kHourNs = std::int64_t{kMicrosecondsPerHour} * 1000;
constexpr double kTurnRad = 2.0 * std::numbers::pi;

double wrap_turn(double angle_rad) noexcept {
  const double wrapped = std::fmod(angle_rad, kTurnRad);
  return wrapped < 0.0 ? wrapped + kTurnRad : wrapped;
}

}  // namespace

ScanAssembler::ScanAssembler(const LidarModel& model, const ScanAssemblerConfig& config,
                             SensorMotion* motion)
    : decoder_(model),
      config_(config),
      motion_(motion),
      base_from_sensor_(RigidTransform::from_pose(config.base_from_sensor)),
      ring_(config.ring_scans, config.max_points_per_scan),
      monitor_(config.timeout_ns, config.rate_window_ns) {}

std::int64_t ScanAssembler::unwrap_hour(std::uint32_t timestamp_us) noexcept {
  std::int64_t time_ns = hour_base_ns_ + std::int64_t{timestamp_us} * 1000;
  if (!have_time_) return time_ns;
  // Consecutive packets are microseconds apart: a jump of more than half an hour is the
  // top of the hour, forwards (a new hour) or backwards (a late packet of the old one).
  if (time_ns < last_firing_ns_ - kHourNs / 2) {
    hour_base_ns_ += kHourNs;
    time_ns += kHourNs;
  } else if (time_ns > last_firing_ns_ + kHourNs / 2) {
    time_ns -= kHourNs;
  }
  return time_ns;
}

void ScanAssembler::add_packet(std::span<const std::byte> payload,
                               std::int64_t now_ns) noexcept {
  if (decoder_.decode(payload, packet_) != DecodeStatus::kData) return;
  const std::int64_t packet_ns = unwrap_hour(packet_.timestamp_us);
  if (have_time_ && packet_ns + packet_.sequence_time_offset_ns[0] <= last_firing_ns_) {
    ++counts_.time_backwards;
    return;
  }
  have_time_ = true;
  const bool gap = monitor_.on_packet(now_ns, packet_);
  if (gap && scan_open_) ++ring_.filling().azimuth_gaps;
  for (std::size_t sequence = 0; sequence < packet_.sequences; ++sequence) {
    // A gap that spans the cut angle leaves the new scan without its beginning as well.
    if (add_sequence(sequence, packet_ns) && gap && sequence == 0) ++ring_.filling().azimuth_gaps;
  }
}

void ScanAssembler::update(std::int64_t now_ns) noexcept {
  if (monitor_.update(now_ns) && scan_open_) finish_scan(false);
}

void ScanAssembler::begin_scan(std::int64_t start_ns, bool at_cut) noexcept {
  Scan& scan = ring_.filling();
  scan = Scan{};
  scan.sequence = next_scan_sequence_++;
  scan.start_time_ns = start_ns;
  scan.end_time_ns = start_ns;
  scan_open_ = true;
  scan_started_at_cut_ = at_cut;
  scan_points_ = 0;
}

bool ScanAssembler::add_sequence(std::size_t index, std::int64_t packet_ns) noexcept {
  const std::int64_t sequence_ns = packet_ns + packet_.sequence_time_offset_ns[index];
  // Azimuth measured from the cut angle: it falls back exactly once per revolution, at the
  // cut. Whole firing sequences go to one scan, so the echoes of one firing stay together.
  const double shifted_rad =
      wrap_turn(double{packet_.sequence_azimuth_rad[index]} - config_.cut_azimuth_rad);
  const bool cut = scan_open_ && shifted_rad < last_shifted_azimuth_rad_;
  if (cut) {
    finish_scan(true);
    begin_scan(sequence_ns, true);
  } else if (!scan_open_) {
    begin_scan(sequence_ns, false);
  }
  last_shifted_azimuth_rad_ = shifted_rad;

  Scan& scan = ring_.filling();
  const std::span<ScanPoint> points = ring_.filling_points();
  const std::uint32_t column = scan.columns++;
  for (const LidarReturn& r : packet_.sequence(index)) {
    const std::int64_t firing_ns = packet_ns + r.time_offset_ns;
    if (firing_ns > last_firing_ns_) last_firing_ns_ = firing_ns;
    if (firing_ns > scan.end_time_ns) scan.end_time_ns = firing_ns;
    if (!r.valid) continue;
    if (r.intensity < config_.min_intensity) {
      ++scan.dim_returns;
      ++counts_.dim_returns;
      continue;
    }
    if (scan_points_ == points.size()) {
      ++scan.points_dropped;
      ++counts_.points_dropped;
      continue;
    }
    points[scan_points_++] = ScanPoint{
        .x_m = r.x_m,
        .y_m = r.y_m,
        .z_m = r.z_m,
        .time_s = static_cast<float>(static_cast<double>(firing_ns - scan.start_time_ns) * 1e-9),
        .distance_m = r.distance_m,
        .azimuth_rad = r.azimuth_rad,
        .column = column,
        .intensity = r.intensity,
        .laser = r.laser,
        .kind = r.kind,
    };
  }
  return cut;
}

void ScanAssembler::express_at_end(Scan& scan, std::span<ScanPoint> points) noexcept {
  // base <- sensor(end) <- world <- sensor(t): one transform per firing sequence (column),
  // taken at its first echo's time. The lasers of a sequence fire within 37 µs, which
  // at 2 rad/s moves a point at 100 m by under 8 mm.
  RigidTransform end_from_world;
  Pose3 pose;
  const bool deskew = motion_ != nullptr && motion_->sensor_pose_at(scan.end_time_ns, pose);
  if (motion_ != nullptr && !deskew) ++counts_.deskew_unavailable;
  if (deskew) end_from_world = RigidTransform::from_pose(pose).inverse();
  scan.deskewed = deskew;

  RigidTransform base_from_point = base_from_sensor_;
  bool have_column = false;
  std::uint32_t column = 0;
  for (ScanPoint& p : points) {
    if (deskew && (!have_column || p.column != column)) {
      column = p.column;
      have_column = true;
      const std::int64_t time_ns =
          scan.start_time_ns + std::llround(static_cast<double>(p.time_s) * 1e9);
      if (motion_->sensor_pose_at(time_ns, pose)) {
        base_from_point = base_from_sensor_ * end_from_world * RigidTransform::from_pose(pose);
      } else {
        ++scan.deskew_pose_misses;
        ++counts_.deskew_pose_misses;
      }
    }
    const Vector3 q = base_from_point.apply({p.x_m, p.y_m, p.z_m});
    p.x_m = static_cast<float>(q.x);
    p.y_m = static_cast<float>(q.y);
    p.z_m = static_cast<float>(q.z);
  }
}

void ScanAssembler::finish_scan(bool at_cut) noexcept {
  Scan& scan = ring_.filling();
  scan.complete = scan_started_at_cut_ && at_cut;
  express_at_end(scan, ring_.filling_points().first(scan_points_));
  ring_.publish(scan_points_);
  ++counts_.scans;
  scan_open_ = false;
}

LidarHealth ScanAssembler::health() const noexcept {
  LidarHealth health = counts_;
  health.liveness = monitor_.liveness();
  health.decoder = decoder_.counters();
  health.scans_overwritten = ring_.overwritten();
  return health;
}

}  // namespace talus::drivers
