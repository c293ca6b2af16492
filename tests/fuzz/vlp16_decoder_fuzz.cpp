// Any bytes, as a stream of Velodyne payloads: the decoder classifies each without a crash,
// every decoded return is finite and inside its packet's geometry and timing, and the scan
// assembler (with de-skew) publishes only finite points with times inside their scan.
//
// Input: byte 0 picks the model (VLP-16, HDL-32E, 128-beam banked); the rest is cut into 1206-byte payloads, the remainder
// being one more payload of its own length.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <span>

#include "drivers/scan_assembler.hpp"
#include "drivers/velodyne_decoder.hpp"

namespace {

using namespace talus::drivers;

class Turning final : public SensorMotion {
 public:
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    pose = {};
    pose.yaw_rad = 0.5 * static_cast<double>(sensor_time_ns % 4'000'000'000) * 1e-9;
    // Unknown now and then, so both de-skew fallbacks run.
    return sensor_time_ns % 7 != 0;
  }
};

void check(bool ok) {
  if (!ok) std::abort();
}

void check_packet(const LidarModel& model, const DecodedPacket& packet) {
  check(packet.sequences * packet.returns_per_sequence == kVelodyneReturnsPerPacket);
  const std::int64_t span_ns = model.packet_period_ns();
  for (const LidarReturn& r : packet.returns) {
    check(r.azimuth_rad >= 0.0f && r.azimuth_rad < static_cast<float>(2 * std::numbers::pi));
    check(r.time_offset_ns >= model.first_firing_after_timestamp_ns &&
          r.time_offset_ns < model.first_firing_after_timestamp_ns + span_ns);
    check(r.laser < model.lasers);
    check(std::isfinite(r.x_m) && std::isfinite(r.y_m) && std::isfinite(r.z_m));
    check(!r.valid || r.distance_m > 0.0f);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const LidarModel nbeam128 = make_nbeam_model(128, -25.0, 15.0);
  const LidarModel& model = data[0] % 3 == 0 ? kVlp16 : data[0] % 3 == 1 ? kHdl32e : nbeam128;
  auto bytes = std::span(reinterpret_cast<const std::byte*>(data) + 1, size - 1);

  VelodyneDecoder decoder(model);
  DecodedPacket packet;
  Turning motion;
  ScanAssemblerConfig config;
  config.max_points_per_scan = 1000;
  config.ring_scans = 3;
  ScanAssembler assembler(model, config, &motion);
  std::int64_t now_ns = 0;
  while (!bytes.empty()) {
    const auto payload = bytes.first(std::min(bytes.size(), kVelodyneDataBytes));
    bytes = bytes.subspan(payload.size());
    if (decoder.decode(payload, packet) == DecodeStatus::kData) check_packet(model, packet);
    assembler.add_packet(payload, now_ns);
    now_ns += 150'000'000;
    assembler.update(now_ns);
    while (const Scan* scan = assembler.take_scan()) {
      check(scan->points.size() <= config.max_points_per_scan);
      const double length_s = static_cast<double>(scan->end_time_ns - scan->start_time_ns) * 1e-9;
      for (const ScanPoint& p : scan->points) {
        check(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.z_m));
        check(p.time_s >= 0.0f && p.time_s <= static_cast<float>(length_s) * 1.0001f + 1e-6f);
        check(p.column < scan->columns);
      }
    }
  }
  const VelodyneCounters& c = decoder.counters();
  check(c.data_packets + c.position_packets + c.malformed() ==
        (size - 1 + kVelodyneDataBytes - 1) / kVelodyneDataBytes);
  return 0;
}
