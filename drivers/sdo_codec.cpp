#include "drivers/sdo_codec.hpp"

#include "drivers/byte_order.hpp"

namespace talus::drivers::canopen {
namespace {

// Command specifiers, the top three bits of byte 0 (CiA 301 §7.2.4.3).
enum ClientCommand : std::uint8_t { kCcsDownloadSegment = 0, kCcsInitiateDownload = 1, kCcsInitiateUpload = 2, kCcsUploadSegment = 3, kCcsBlockUpload = 5, kCcsBlockDownload = 6 };
enum ServerCommand : std::uint8_t { kScsUploadSegment = 0, kScsDownloadSegment = 1, kScsInitiateUpload = 2, kScsInitiateDownload = 3, kScsBlockDownload = 5, kScsBlockUpload = 6 };
constexpr std::uint8_t kAbortCommand = 4;

constexpr std::uint8_t kExpedited = 0x02, kSizeIndicated = 0x01;

// Byte 0 of a frame carrying up to four data bytes (initiate download request, upload
// response): n, the count of unused bytes, in bits 3-2.
std::uint8_t expedited_byte0(std::uint8_t command, std::uint8_t size_bytes) noexcept {
  std::uint8_t byte0 = static_cast<std::uint8_t>(command << 5 | kExpedited);
  if (size_bytes >= 1 && size_bytes <= 4) byte0 = static_cast<std::uint8_t>(byte0 | (4 - size_bytes) << 2 | kSizeIndicated);
  return byte0;
}

// The value and size of an expedited transfer, or kUnsupported for a segmented one.
SdoMessage expedited_data(SdoKind kind, std::uint8_t byte0, const CanFrame& frame, ObjectAddress object) noexcept {
  SdoMessage message{kind, object, 0, 0};
  if ((byte0 & kExpedited) == 0) {
    message.kind = SdoKind::kUnsupported;
    return message;
  }
  message.value = load_le32(payload(frame) + 4);
  if (byte0 & kSizeIndicated) {
    message.size_bytes = static_cast<std::uint8_t>(4 - ((byte0 >> 2) & 0x3u));
    if (message.size_bytes < 4) message.value &= (1u << (8 * message.size_bytes)) - 1;
  }
  return message;
}

}  // namespace

bool is_sdo_request(const CanFrame& frame) noexcept { return (frame.id & 0x780u) == kSdoRequestFunction; }

CanFrame encode_sdo(NodeId node, bool request, const SdoMessage& message) noexcept {
  CanFrame frame;
  frame.id = (request ? kSdoRequestFunction : kSdoResponseFunction) + node;
  frame.dlc = 8;
  std::uint8_t byte0 = 0;
  std::uint32_t value = 0;
  switch (message.kind) {
    case SdoKind::kDownloadRequest:
      byte0 = expedited_byte0(kCcsInitiateDownload, message.size_bytes);
      value = message.value;
      break;
    case SdoKind::kDownloadResponse: byte0 = kScsInitiateDownload << 5; break;
    case SdoKind::kUploadRequest: byte0 = kCcsInitiateUpload << 5; break;
    case SdoKind::kUploadResponse:
      byte0 = expedited_byte0(kScsInitiateUpload, message.size_bytes);
      value = message.value;
      break;
    case SdoKind::kAbort:
    case SdoKind::kUnsupported:
    case SdoKind::kMalformed:
      byte0 = kAbortCommand << 5;
      value = message.kind == SdoKind::kAbort ? message.value : sdo_abort::kUnknownCommand;
      break;
  }
  frame.data[0] = byte0;
  store_le16(payload(frame) + 1, message.object.index);
  frame.data[3] = message.object.subindex;
  store_le32(payload(frame) + 4, value);
  return frame;
}

SdoMessage decode_sdo(const CanFrame& frame) noexcept {
  SdoMessage message;
  const std::uint32_t function = frame.id & 0x780u;
  if (frame.extended || frame.remote || frame.id > kCanStandardIdMax || frame.dlc != 8 ||
      (function != kSdoRequestFunction && function != kSdoResponseFunction)) {
    return message;
  }
  const std::uint8_t byte0 = frame.data[0];
  const auto command = static_cast<std::uint8_t>(byte0 >> 5);
  const ObjectAddress object{load_le16(payload(frame) + 1), frame.data[3]};
  if (command == kAbortCommand) return SdoMessage{SdoKind::kAbort, object, load_le32(payload(frame) + 4), 4};
  if (function == kSdoRequestFunction) {
    switch (command) {
      case kCcsInitiateDownload: return expedited_data(SdoKind::kDownloadRequest, byte0, frame, object);
      case kCcsInitiateUpload: return SdoMessage{SdoKind::kUploadRequest, object, 0, 0};
      case kCcsDownloadSegment:
      case kCcsUploadSegment:
      case kCcsBlockUpload:
      case kCcsBlockDownload: return SdoMessage{SdoKind::kUnsupported, object, 0, 0};
      default: return message;
    }
  }
  switch (command) {
    case kScsInitiateDownload: return SdoMessage{SdoKind::kDownloadResponse, object, 0, 0};
    case kScsInitiateUpload: return expedited_data(SdoKind::kUploadResponse, byte0, frame, object);
    case kScsUploadSegment:
    case kScsDownloadSegment:
    case kScsBlockDownload:
    case kScsBlockUpload: return SdoMessage{SdoKind::kUnsupported, object, 0, 0};
    default: return message;
  }
}

std::string_view describe_sdo_abort(std::uint32_t code) noexcept {
  switch (code) {
    case 0x05030000: return "toggle bit not alternated";
    case 0x05040000: return "SDO protocol timed out";
    case 0x05040001: return "client/server command specifier not valid or unknown";
    case 0x05040002: return "invalid block size";
    case 0x05040003: return "invalid sequence number";
    case 0x05040004: return "CRC error";
    case 0x05040005: return "out of memory";
    case 0x06010000: return "unsupported access to an object";
    case 0x06010001: return "attempt to read a write only object";
    case 0x06010002: return "attempt to write a read only object";
    case 0x06020000: return "object does not exist in the object dictionary";
    case 0x06040041: return "object cannot be mapped to the PDO";
    case 0x06040042: return "the number and length of the objects to be mapped would exceed PDO length";
    case 0x06040043: return "general parameter incompatibility reason";
    case 0x06040047: return "general internal incompatibility in the device";
    case 0x06060000: return "access failed due to a hardware error";
    case 0x06070010: return "data type does not match, length of service parameter does not match";
    case 0x06070012: return "data type does not match, length of service parameter too high";
    case 0x06070013: return "data type does not match, length of service parameter too low";
    case 0x06090011: return "sub-index does not exist";
    case 0x06090030: return "invalid value for parameter";
    case 0x06090031: return "value of parameter written too high";
    case 0x06090032: return "value of parameter written too low";
    case 0x06090036: return "maximum value is less than minimum value";
    case 0x060A0023: return "resource not available: SDO connection";
    case 0x08000000: return "general error";
    case 0x08000020: return "data cannot be transferred or stored to the application";
    case 0x08000021: return "data cannot be transferred or stored to the application because of local control";
    case 0x08000022: return "data cannot be transferred or stored to the application because of the present device state";
    case 0x08000023: return "object dictionary dynamic generation fails or no object dictionary is present";
    case 0x08000024: return "no data available";
    default: return "unknown abort code";
  }
}

}  // namespace talus::drivers::canopen
