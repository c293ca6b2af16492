#pragma once
// One classic CAN 2.0 frame as every transport hands it over: an 11-bit (standard) or
// 29-bit (extended) identifier, data or remote, 0-8 bytes.
#include <array>
#include <cstddef>
#include <cstdint>

namespace talus::drivers {

inline constexpr std::uint32_t kCanStandardIdMax = 0x7FF;
inline constexpr std::uint32_t kCanExtendedIdMax = 0x1FFFFFFF;
inline constexpr std::uint8_t kCanMaxDataBytes = 8;

struct CanFrame {
  std::uint32_t id = 0;
  bool extended = false;  // 29-bit identifier
  bool remote = false;    // a remote request: dlc bytes asked for, none carried
  std::uint8_t dlc = 0;   // 0-8
  std::array<std::uint8_t, kCanMaxDataBytes> data{};
  // When it was received, on the transport's own time base (kernel receive time for
  // SocketCAN, the adapter's millisecond counter for slcan); 0 when it has none.
  std::int64_t stamp_ns = 0;

  // Identifier within its format's range and dlc within 0-8.
  bool valid() const noexcept { return id <= (extended ? kCanExtendedIdMax : kCanStandardIdMax) && dlc <= kCanMaxDataBytes; }
};

// The data bytes as bytes, for drivers/byte_order.hpp's loads and stores.
inline const std::byte* payload(const CanFrame& frame) noexcept { return reinterpret_cast<const std::byte*>(frame.data.data()); }
inline std::byte* payload(CanFrame& frame) noexcept { return reinterpret_cast<std::byte*>(frame.data.data()); }

// Same frame on the wire: identifier, format, kind, length and the carried bytes (the
// receive time is not part of it).
inline bool same_on_the_wire(const CanFrame& a, const CanFrame& b) noexcept {
  if (a.id != b.id || a.extended != b.extended || a.remote != b.remote || a.dlc != b.dlc) return false;
  if (a.remote) return true;
  for (std::uint8_t i = 0; i < a.dlc && i < kCanMaxDataBytes; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

}  // namespace talus::drivers
