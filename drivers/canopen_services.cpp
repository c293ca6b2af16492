#include "drivers/canopen_services.hpp"

#include "drivers/byte_order.hpp"

namespace talus::drivers::canopen {

std::string_view to_string(NmtCommand command) noexcept {
  switch (command) {
    case NmtCommand::kStart: return "start";
    case NmtCommand::kStop: return "stop";
    case NmtCommand::kEnterPreOperational: return "enter pre-operational";
    case NmtCommand::kResetNode: return "reset node";
    case NmtCommand::kResetCommunication: return "reset communication";
  }
  return "?";
}

std::string_view to_string(NmtState state) noexcept {
  switch (state) {
    case NmtState::kBootUp: return "boot-up";
    case NmtState::kStopped: return "stopped";
    case NmtState::kOperational: return "operational";
    case NmtState::kPreOperational: return "pre-operational";
  }
  return "?";
}

CanFrame nmt_frame(NmtCommand command, NodeId node) noexcept {
  CanFrame frame;
  frame.id = kNmtFunction;
  frame.dlc = 2;
  frame.data[0] = static_cast<std::uint8_t>(command);
  frame.data[1] = node;
  return frame;
}

std::optional<NmtRequest> decode_nmt(const CanFrame& frame) noexcept {
  if (frame.extended || frame.remote || frame.id != kNmtFunction || frame.dlc != 2) return std::nullopt;
  if (frame.data[1] > kMaxNodeId) return std::nullopt;
  switch (const auto command = static_cast<NmtCommand>(frame.data[0])) {
    case NmtCommand::kStart:
    case NmtCommand::kStop:
    case NmtCommand::kEnterPreOperational:
    case NmtCommand::kResetNode:
    case NmtCommand::kResetCommunication: return NmtRequest{command, frame.data[1]};
  }
  return std::nullopt;
}

CanFrame sync_frame() noexcept {
  CanFrame frame;
  frame.id = kSyncFunction;
  return frame;
}

CanFrame heartbeat_frame(NodeId node, NmtState state) noexcept {
  CanFrame frame;
  frame.id = kHeartbeatFunction + node;
  frame.dlc = 1;
  frame.data[0] = static_cast<std::uint8_t>(state);
  return frame;
}

std::optional<NmtState> decode_heartbeat_state(const CanFrame& frame) noexcept {
  if (frame.dlc != 1) return std::nullopt;
  switch (const auto state = static_cast<NmtState>(frame.data[0] & 0x7Fu)) {
    case NmtState::kBootUp:
    case NmtState::kStopped:
    case NmtState::kOperational:
    case NmtState::kPreOperational: return state;
  }
  return std::nullopt;
}

CanFrame emergency_frame(NodeId node, const Emergency& emergency) noexcept {
  CanFrame frame;
  frame.id = kSyncFunction + node;
  frame.dlc = 8;
  store_le16(payload(frame), emergency.error_code);
  frame.data[2] = emergency.error_register;
  for (std::size_t i = 0; i < emergency.vendor.size(); ++i) frame.data[3 + i] = emergency.vendor[i];
  return frame;
}

std::optional<Emergency> decode_emergency(const CanFrame& frame) noexcept {
  if (frame.dlc < 2) return std::nullopt;
  Emergency emergency;
  emergency.error_code = load_le16(payload(frame));
  if (frame.dlc > 2) emergency.error_register = frame.data[2];
  for (std::size_t i = 0; i < emergency.vendor.size() && 3 + i < frame.dlc; ++i) emergency.vendor[i] = frame.data[3 + i];
  return emergency;
}

std::string_view describe_emergency_code(std::uint16_t code) noexcept {
  if (code == 0x0000) return "error reset";
  if (code == 0x8130) return "heartbeat or life guard error";
  if (code == 0x8140) return "recovered from bus-off";
  if (code == 0x8611) return "following error";
  if ((code & 0xFF00u) == 0x8100u) return "communication";
  if ((code & 0xFF00u) == 0x8200u) return "protocol error";
  if ((code & 0xFF00u) == 0xFF00u) return "device specific";
  switch (code >> 12) {
    case 0x1: return "generic error";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return "monitoring";
    case 0x9: return "external error";
    case 0xF: return "additional functions";
    default: return "unknown";
  }
}

}  // namespace talus::drivers::canopen
