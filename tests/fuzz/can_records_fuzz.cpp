// Any bytes as the records Talus reads back: a recorded CAN frame (can/rx, can/tx in a
// log) decodes to a valid frame or to nothing, and a decoded frame encodes to a record
// that decodes to the same frame on the wire; a netlink answer to a restart request
// parses to an errno, 0 or "not an answer", never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "drivers/can_frame_record.hpp"
#include "drivers/can_restart_request.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  if (const auto frame = talus::drivers::decode_can_frame_record(bytes)) {
    if (!frame->valid()) std::abort();
    const auto again = talus::drivers::decode_can_frame_record(talus::drivers::encode_can_frame_record(*frame));
    if (!again || !talus::drivers::same_on_the_wire(*again, *frame)) std::abort();
  }
  const int answer = talus::drivers::parse_netlink_ack(bytes);
  if (answer > 1) std::abort();
  return 0;
}
