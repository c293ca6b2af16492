#pragma once
// Fixed-order loads and stores on byte buffers. Wire and file formats state their byte
// order; the host's must not matter, and memcpy keeps unaligned access defined.
#include <bit>
#include <cstddef>
#include <cstdint>

namespace talus::drivers {

inline std::uint16_t load_le16(const std::byte* p) noexcept {
  return static_cast<std::uint16_t>(static_cast<unsigned>(p[0]) |
                                    static_cast<unsigned>(p[1]) << 8);
}

inline std::uint32_t load_le32(const std::byte* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

inline std::uint64_t load_le64(const std::byte* p) noexcept {
  return static_cast<std::uint64_t>(load_le32(p)) |
         static_cast<std::uint64_t>(load_le32(p + 4)) << 32;
}

inline std::uint16_t load_be16(const std::byte* p) noexcept {
  return static_cast<std::uint16_t>(static_cast<unsigned>(p[0]) << 8 |
                                    static_cast<unsigned>(p[1]));
}

inline std::uint32_t load_be32(const std::byte* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | static_cast<std::uint32_t>(p[3]);
}

inline float load_le_f32(const std::byte* p) noexcept {
  return std::bit_cast<float>(load_le32(p));
}

inline double load_le_f64(const std::byte* p) noexcept {
  return std::bit_cast<double>(load_le64(p));
}

inline void store_le16(std::byte* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::byte>(v);
  p[1] = static_cast<std::byte>(v >> 8);
}

inline void store_le32(std::byte* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::byte>(v >> (8 * i));
}

inline void store_le_f32(std::byte* p, float v) noexcept {
  store_le32(p, std::bit_cast<std::uint32_t>(v));
}

inline void store_le_f64(std::byte* p, double v) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  store_le32(p, static_cast<std::uint32_t>(bits));
  store_le32(p + 4, static_cast<std::uint32_t>(bits >> 32));
}

}  // namespace talus::drivers
