#pragma once
// A CAN frame as 14 bytes, for recordings: u32 identifier, u8 flags (bit 0 extended,
// bit 1 remote), u8 dlc, 8 data bytes (unused ones zero), little-endian. The receive
// time is not kept: what a replay needs is which frames a poll took, not when they came.
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "drivers/byte_order.hpp"
#include "drivers/can_frame.hpp"

namespace talus::drivers {

inline constexpr std::size_t kCanFrameRecordBytes = 14;

inline std::array<std::byte, kCanFrameRecordBytes> encode_can_frame_record(const CanFrame& frame) noexcept {
  std::array<std::byte, kCanFrameRecordBytes> bytes{};
  store_le32(bytes.data(), frame.id);
  bytes[4] = static_cast<std::byte>((frame.extended ? 1u : 0u) | (frame.remote ? 2u : 0u));
  bytes[5] = static_cast<std::byte>(frame.dlc);
  for (std::size_t i = 0; i < kCanMaxDataBytes && i < frame.dlc && !frame.remote; ++i) bytes[6 + i] = static_cast<std::byte>(frame.data[i]);
  return bytes;
}

// Nullopt for a record of another length, unknown flags or an invalid frame.
inline std::optional<CanFrame> decode_can_frame_record(std::span<const std::byte> bytes) noexcept {
  if (bytes.size() != kCanFrameRecordBytes) return std::nullopt;
  const auto flags = static_cast<unsigned>(bytes[4]);
  if (flags > 3) return std::nullopt;
  CanFrame frame;
  frame.id = load_le32(bytes.data());
  frame.extended = flags & 1u;
  frame.remote = flags & 2u;
  frame.dlc = static_cast<std::uint8_t>(bytes[5]);
  for (std::size_t i = 0; i < kCanMaxDataBytes; ++i) frame.data[i] = static_cast<std::uint8_t>(bytes[6 + i]);
  if (!frame.valid()) return std::nullopt;
  return frame;
}

}  // namespace talus::drivers
