#include "drivers/body_velocity_datagram.hpp"

#include <cmath>

#include "drivers/byte_order.hpp"

namespace talus::drivers {

std::array<std::byte, kBodyVelocityBytes> encode_body_velocity(const BodyVelocity& velocity, std::uint32_t sequence) noexcept {
  std::array<std::byte, kBodyVelocityBytes> bytes{};
  store_le32(bytes.data(), kBodyVelocityMagic);
  store_le32(bytes.data() + 4, sequence);
  store_le_f64(bytes.data() + 8, velocity.speed_mps);
  store_le_f64(bytes.data() + 16, velocity.lateral_mps);
  store_le_f64(bytes.data() + 24, velocity.yaw_rate_radps);
  return bytes;
}

std::optional<BodyVelocityDatagram> decode_body_velocity(std::span<const std::byte> bytes) noexcept {
  if (bytes.size() != kBodyVelocityBytes || load_le32(bytes.data()) != kBodyVelocityMagic) return std::nullopt;
  BodyVelocityDatagram datagram;
  datagram.sequence = load_le32(bytes.data() + 4);
  datagram.velocity = {load_le_f64(bytes.data() + 8), load_le_f64(bytes.data() + 16), load_le_f64(bytes.data() + 24)};
  const BodyVelocity& v = datagram.velocity;
  if (!std::isfinite(v.speed_mps) || !std::isfinite(v.lateral_mps) || !std::isfinite(v.yaw_rate_radps)) return std::nullopt;
  return datagram;
}

}  // namespace talus::drivers
