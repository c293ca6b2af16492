#pragma once
// Expedited SDO (CiA 301 §7.2.4): reading and writing one object-dictionary entry of up
// to four bytes in a single request and reply, which is all that configuring a CiA 402
// drive needs. Segmented and block transfers (strings, firmware) are recognised and
// refused rather than half-spoken. The direction is the identifier's: requests go to
// 0x600 + node, replies come from 0x580 + node.
#include <cstdint>
#include <string_view>

#include "drivers/can_frame.hpp"
#include "drivers/canopen_services.hpp"

namespace talus::drivers::canopen {

struct ObjectAddress {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  friend bool operator==(const ObjectAddress&, const ObjectAddress&) = default;
};

enum class SdoKind : std::uint8_t {
  kDownloadRequest,   // write: client to server, carries the value
  kDownloadResponse,  // the server wrote it
  kUploadRequest,     // read: client to server
  kUploadResponse,    // the server's value
  kAbort,             // either side gives up; carries the abort code
  kUnsupported,       // a well-formed SDO this codec does not speak (segmented, block)
  kMalformed,         // not an SDO: wrong length, unknown command specifier
};

struct SdoMessage {
  SdoKind kind = SdoKind::kMalformed;
  ObjectAddress object;
  std::uint32_t value = 0;     // data (download request, upload response) or abort code
  std::uint8_t size_bytes = 0;  // 1-4; 0 when the sender left the size unspecified
};

// `request` true: client to server (0x600 + node); false: server to client (0x580 + node).
CanFrame encode_sdo(NodeId node, bool request, const SdoMessage& message) noexcept;
// Decodes by the frame's identifier; any other identifier is kMalformed.
SdoMessage decode_sdo(const CanFrame& frame) noexcept;
// True for a request (0x600 + node), false for a reply; the node is the identifier's.
bool is_sdo_request(const CanFrame& frame) noexcept;

// Abort codes (CiA 301 Table 22) the client and the server use here.
namespace sdo_abort {
inline constexpr std::uint32_t kTimeout = 0x05040000;
inline constexpr std::uint32_t kUnknownCommand = 0x05040001;
inline constexpr std::uint32_t kUnsupportedAccess = 0x06010000;
inline constexpr std::uint32_t kWriteOnly = 0x06010001;
inline constexpr std::uint32_t kReadOnly = 0x06010002;
inline constexpr std::uint32_t kNoObject = 0x06020000;
inline constexpr std::uint32_t kNotMappable = 0x06040041;
inline constexpr std::uint32_t kPdoTooLong = 0x06040042;
inline constexpr std::uint32_t kLengthMismatch = 0x06070010;
inline constexpr std::uint32_t kNoSubindex = 0x06090011;
inline constexpr std::uint32_t kInvalidValue = 0x06090030;
inline constexpr std::uint32_t kDeviceState = 0x08000022;
}  // namespace sdo_abort

// The standard's wording for an abort code ("object does not exist in the object
// dictionary"), or "unknown abort code".
std::string_view describe_sdo_abort(std::uint32_t code) noexcept;

}  // namespace talus::drivers::canopen
