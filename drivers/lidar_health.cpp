#include "drivers/lidar_health.hpp"

namespace talus::drivers {
namespace {

std::uint32_t step_cdeg(std::uint16_t from, std::uint16_t to) noexcept {
  return (static_cast<std::uint32_t>(to) + 36000u - from) % 36000u;
}

}  // namespace

void LidarHealthMonitor::roll_window(std::int64_t now_ns) noexcept {
  if (!started_) {
    started_ = true;
    last_packet_ns_ = now_ns;
    window_start_ns_ = now_ns;
    return;
  }
  const std::int64_t elapsed_ns = now_ns - window_start_ns_;
  if (elapsed_ns >= rate_window_ns_) {
    liveness_.packet_rate_hz =
        static_cast<double>(window_packets_) * 1e9 / static_cast<double>(elapsed_ns);
    window_start_ns_ = now_ns;
    window_packets_ = 0;
  }
}

bool LidarHealthMonitor::on_packet(std::int64_t now_ns, const DecodedPacket& packet) noexcept {
  roll_window(now_ns);
  ++liveness_.packets;
  ++window_packets_;
  last_packet_ns_ = now_ns;
  liveness_.timed_out = false;

  // Blocks of one firing group share its azimuth (a dual pair, the banks of a sequence).
  const std::size_t stride = packet.blocks_per_group;
  const std::uint16_t first = packet.block_azimuth_cdeg[0];
  const std::uint16_t last = packet.block_azimuth_cdeg[kVelodyneBlocks - stride];
  const auto steps = static_cast<std::uint32_t>(kVelodyneBlocks / stride - 1);
  const std::uint32_t within_cdeg = step_cdeg(first, last);
  bool gap = false;
  if (have_azimuth_) {
    // More than 1.5 mean steps (plus encoder jitter) means at least one block is missing;
    // a lost packet is 12 (6 in dual mode) of them.
    const std::uint32_t between_cdeg = step_cdeg(last_azimuth_cdeg_, first);
    gap = 2 * between_cdeg * steps > 3 * within_cdeg + 20 * steps;
  }
  if (gap) ++liveness_.azimuth_gaps;
  have_azimuth_ = true;
  last_azimuth_cdeg_ = last;
  return gap;
}

bool LidarHealthMonitor::update(std::int64_t now_ns) noexcept {
  roll_window(now_ns);
  if (liveness_.timed_out || now_ns - last_packet_ns_ < timeout_ns_) return false;
  liveness_.timed_out = true;
  ++liveness_.timeouts;
  // The packet after a silence continues no azimuth sequence worth judging.
  have_azimuth_ = false;
  return true;
}

}  // namespace talus::drivers
