#pragma once
// The fixed-format CANopen services of CiA 301's predefined connection set that a drive
// master and a drive speak besides SDO (sdo_codec.hpp): network management, SYNC,
// heartbeat and emergency. An identifier (COB-ID) is a function code plus the node id.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "drivers/can_frame.hpp"

namespace talus::drivers::canopen {

using NodeId = std::uint8_t;
inline constexpr NodeId kMaxNodeId = 127;
inline constexpr NodeId kAllNodes = 0;  // NMT's broadcast address

// Function codes (CiA 301 §7.3.5); the node id is added to all but NMT and SYNC.
inline constexpr std::uint32_t kNmtFunction = 0x000;
inline constexpr std::uint32_t kSyncFunction = 0x080;  // SYNC has node 0; EMCY is 0x080 + node
inline constexpr std::uint32_t kTpdo1Function = 0x180, kRpdo1Function = 0x200;
inline constexpr std::uint32_t kTpdo2Function = 0x280, kRpdo2Function = 0x300;
inline constexpr std::uint32_t kSdoResponseFunction = 0x580;  // server (drive) to client
inline constexpr std::uint32_t kSdoRequestFunction = 0x600;   // client (master) to server
inline constexpr std::uint32_t kHeartbeatFunction = 0x700;

struct CobId {
  std::uint32_t function = 0;
  NodeId node = 0;
};
// Standard frames only: CANopen's predefined set uses 11-bit identifiers.
inline std::optional<CobId> split_cob_id(const CanFrame& frame) noexcept {
  if (frame.extended || frame.remote || frame.id > kCanStandardIdMax) return std::nullopt;
  return CobId{frame.id & 0x780u, static_cast<NodeId>(frame.id & 0x7Fu)};
}

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,           // application and communication objects to their defaults
  kResetCommunication = 0x82,  // communication objects (0x1000-0x1FFF) only
};
std::string_view to_string(NmtCommand command) noexcept;

// What a heartbeat says about its producer.
enum class NmtState : std::uint8_t { kBootUp = 0x00, kStopped = 0x04, kOperational = 0x05, kPreOperational = 0x7F };
std::string_view to_string(NmtState state) noexcept;

CanFrame nmt_frame(NmtCommand command, NodeId node) noexcept;
struct NmtRequest {
  NmtCommand command;
  NodeId node;  // kAllNodes for every node
};
// An NMT frame (identifier 0, two bytes, a known command), or nullopt.
std::optional<NmtRequest> decode_nmt(const CanFrame& frame) noexcept;

CanFrame sync_frame() noexcept;

CanFrame heartbeat_frame(NodeId node, NmtState state) noexcept;
// The state of a heartbeat frame (one byte, a known state; the toggle bit of node
// guarding's replies is ignored), or nullopt. Identifier checks are the caller's.
std::optional<NmtState> decode_heartbeat_state(const CanFrame& frame) noexcept;

struct Emergency {
  std::uint16_t error_code = 0;  // 0x0000: error reset (the drive's errors have cleared)
  std::uint8_t error_register = 0;  // 0x1001
  std::array<std::uint8_t, 5> vendor{};
};
CanFrame emergency_frame(NodeId node, const Emergency& emergency) noexcept;
// An EMCY frame's content (eight bytes; shorter ones are padded by some drives, accepted
// from two bytes on), or nullopt. Identifier checks are the caller's.
std::optional<Emergency> decode_emergency(const CanFrame& frame) noexcept;
// The error-code class of CiA 301 Table 21 and CiA 402's refinements, for messages:
// "current", "voltage", "heartbeat or life guard error", ...
std::string_view describe_emergency_code(std::uint16_t error_code) noexcept;

}  // namespace talus::drivers::canopen
