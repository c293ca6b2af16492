// Any bytes as a body velocity datagram: decoded only when its length and magic are right
// and every value is finite; a decoded one encodes to the very same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "drivers/body_velocity_datagram.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  const auto datagram = talus::drivers::decode_body_velocity(bytes);
  if (!datagram) return 0;
  const auto again = talus::drivers::encode_body_velocity(datagram->velocity, datagram->sequence);
  if (size != again.size() || std::memcmp(again.data(), data, size) != 0) std::abort();
  return 0;
}
