#pragma once
// Turns one lidar's packet stream into scans: decodes each packet, cuts a new scan where
// the firing azimuth passes the cut angle, gives every point its time after the scan's
// first firing, de-skews every point into the sensor frame at the scan's end with the
// caller's motion source, then maps it through the fixed sensor-to-base extrinsics.
// Completed scans go to a preallocated ring. One assembler per lidar.
//
// Allocation-free after construction; no clock: packet times come from the packets, the
// caller's time (for rates and timeouts) from the caller.
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/lidar_health.hpp"
#include "drivers/lidar_model.hpp"
#include "drivers/rigid_transform.hpp"
#include "drivers/scan_ring.hpp"
#include "drivers/sensor_motion.hpp"
#include "drivers/velodyne_decoder.hpp"

namespace talus::drivers {

struct ScanAssemblerConfig {
  double cut_azimuth_rad = 0.0;  // a scan starts with the first firing at or past this
  std::size_t max_points_per_scan = 60'000;  // a VLP-16 revolution at 5 Hz, single return
  std::size_t ring_scans = 4;
  std::int64_t timeout_ns = 200'000'000;     // silence that ends the current scan
  std::int64_t rate_window_ns = 1'000'000'000;
  // Echoes dimmer than this are dropped (and counted): dust, fog and spray return a small
  // share of a pulse, a surface most of it. 0 keeps every echo.
  std::uint8_t min_intensity = 0;
  Pose3 base_from_sensor{};  // the sensor's pose in the base frame (extrinsics)
};

// Everything an operator or the health monitor needs about one lidar, as plain values.
struct LidarHealth {
  LidarLiveness liveness;
  VelodyneCounters decoder;
  std::uint64_t time_backwards = 0;      // packets older than their predecessor, dropped
  std::uint64_t scans = 0;               // scans published
  std::uint64_t scans_overwritten = 0;   // published scans the consumer never took
  std::uint64_t points_dropped = 0;      // echoes beyond a scan's capacity
  std::uint64_t dim_returns = 0;         // echoes under min_intensity: a rising share means dust
  std::uint64_t deskew_unavailable = 0;  // scans published without de-skew: no end pose
  std::uint64_t deskew_pose_misses = 0;  // columns de-skewed with a neighbour's pose
};

class ScanAssembler {
 public:
  // `motion` may be null (no de-skew); it must outlive the assembler.
  ScanAssembler(const LidarModel& model, const ScanAssemblerConfig& config,
                SensorMotion* motion = nullptr);

  // One UDP payload received at the caller's `now_ns`. Malformed packets are counted (by
  // reason, in health().decoder) and dropped.
  void add_packet(std::span<const std::byte> payload, std::int64_t now_ns) noexcept;
  // Lets time pass without packets: a timeout publishes the partial scan (incomplete).
  void update(std::int64_t now_ns) noexcept;

  // The oldest completed scan not yet taken, or nullptr; valid until the next take_scan().
  const Scan* take_scan() noexcept { return ring_.take(); }

  LidarHealth health() const noexcept;

 private:
  std::int64_t unwrap_hour(std::uint32_t timestamp_us) noexcept;
  void begin_scan(std::int64_t start_ns, bool at_cut) noexcept;
  // True when the sequence began a new scan at the cut angle.
  bool add_sequence(std::size_t index, std::int64_t packet_ns) noexcept;
  void finish_scan(bool at_cut) noexcept;
  void express_at_end(Scan& scan, std::span<ScanPoint> points) noexcept;

  VelodyneDecoder decoder_;
  ScanAssemblerConfig config_;
  SensorMotion* motion_;
  RigidTransform base_from_sensor_;
  ScanRing ring_;
  LidarHealthMonitor monitor_;
  DecodedPacket packet_;

  bool scan_open_ = false;
  bool scan_started_at_cut_ = false;
  std::size_t scan_points_ = 0;
  std::uint64_t next_scan_sequence_ = 0;
  double last_shifted_azimuth_rad_ = 0.0;

  bool have_time_ = false;
  std::int64_t hour_base_ns_ = 0;
  std::int64_t last_firing_ns_ = 0;

  LidarHealth counts_;
};

}  // namespace talus::drivers
