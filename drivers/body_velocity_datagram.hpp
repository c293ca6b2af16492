#pragma once
// The body velocity a legged robot's own controller takes from Talus (such robots are not
// CAN-driven), and the steering command of a car whose servo is not on CAN: one UDP
// datagram per control period, 32 bytes little-endian —
//
//   offset  type  field
//        0  u32   magic 0x31435444 ("TDC1" in memory order)
//        4  u32   sequence, +1 per datagram (a receiver drops a stale or repeated one)
//        8  f64   speed_mps        forward, base frame (REP-103)
//       16  f64   lateral_mps      to the left
//       24  f64   yaw_rate_radps   counter-clockwise seen from above
//
// A receiver should stop the robot when datagrams stop coming: Talus sends one every
// period, zero included.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace talus::drivers {

inline constexpr std::uint32_t kBodyVelocityMagic = 0x31435444;
inline constexpr std::size_t kBodyVelocityBytes = 32;

struct BodyVelocity {
  double speed_mps = 0, lateral_mps = 0, yaw_rate_radps = 0;
};

std::array<std::byte, kBodyVelocityBytes> encode_body_velocity(const BodyVelocity& velocity, std::uint32_t sequence) noexcept;

struct BodyVelocityDatagram {
  BodyVelocity velocity;
  std::uint32_t sequence = 0;
};
// Nullopt for the wrong length or magic, or a value that is not finite.
std::optional<BodyVelocityDatagram> decode_body_velocity(std::span<const std::byte> bytes) noexcept;

}  // namespace talus::drivers
