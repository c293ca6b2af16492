#include "drivers/drive_event.hpp"

#include <cstdio>

#include "drivers/canopen_services.hpp"
#include "drivers/cia402_power_state.hpp"

namespace talus::drivers::cia402 {

std::string_view to_string(DriveEventKind kind) noexcept {
  switch (kind) {
    case DriveEventKind::kResetSent: return "reset sent";
    case DriveEventKind::kBootUp: return "boot-up";
    case DriveEventKind::kBootTimeout: return "boot timeout";
    case DriveEventKind::kConfigured: return "configured";
    case DriveEventKind::kSdoAborted: return "sdo aborted";
    case DriveEventKind::kSdoTimedOut: return "sdo timed out";
    case DriveEventKind::kWrongDevice: return "wrong device";
    case DriveEventKind::kModeMismatch: return "mode mismatch";
    case DriveEventKind::kStarted: return "started";
    case DriveEventKind::kPowerState: return "power state";
    case DriveEventKind::kEnabled: return "enabled";
    case DriveEventKind::kEnableRefused: return "enable refused";
    case DriveEventKind::kFault: return "fault";
    case DriveEventKind::kEmergency: return "emergency";
    case DriveEventKind::kFaultReset: return "fault reset";
    case DriveEventKind::kNodeReset: return "node reset";
    case DriveEventKind::kHeartbeatLost: return "heartbeat lost";
    case DriveEventKind::kHeartbeatBack: return "heartbeat back";
    case DriveEventKind::kFeedbackStale: return "feedback stale";
    case DriveEventKind::kFailed: return "failed";
    case DriveEventKind::kBusOff: return "bus-off";
    case DriveEventKind::kBusRecovered: return "bus recovered";
    case DriveEventKind::kBusRestart: return "bus restart requested";
    case DriveEventKind::kBusRestartRefused: return "bus restart refused";
    case DriveEventKind::kDeadlineMiss: return "deadline miss";
    case DriveEventKind::kSafetyStop: return "safety stop";
    case DriveEventKind::kSafetyStopCleared: return "safety stop cleared";
  }
  return "?";
}

std::string describe(const DriveEvent& event) {
  std::string line(to_string(event.kind));
  char buffer[160];
  const auto object = [&] {
    std::snprintf(buffer, sizeof buffer, " 0x%04X:%02X", event.object.index, event.object.subindex);
    line += buffer;
  };
  switch (event.kind) {
    case DriveEventKind::kSdoAborted:
      object();
      std::snprintf(buffer, sizeof buffer, ": 0x%08X ", event.detail);
      line += buffer;
      line += canopen::describe_sdo_abort(event.detail);
      break;
    case DriveEventKind::kSdoTimedOut: object(); break;
    case DriveEventKind::kWrongDevice:
      std::snprintf(buffer, sizeof buffer, ": device type 0x%08X is not a CiA 402 drive", event.detail);
      line += buffer;
      break;
    case DriveEventKind::kModeMismatch:
      std::snprintf(buffer, sizeof buffer, ": 0x6061 reports mode %d", static_cast<std::int8_t>(event.detail));
      line += buffer;
      break;
    case DriveEventKind::kPowerState:
      line += ": ";
      line += to_string(static_cast<PowerState>(event.detail));
      break;
    case DriveEventKind::kEmergency:
      std::snprintf(buffer, sizeof buffer, " 0x%04X (register 0x%02X) ", event.detail, event.object.index);
      line += buffer;
      line += canopen::describe_emergency_code(static_cast<std::uint16_t>(event.detail));
      break;
    case DriveEventKind::kHeartbeatBack:
      line += ": ";
      line += canopen::to_string(static_cast<canopen::NmtState>(event.detail));
      break;
    case DriveEventKind::kResetSent:
    case DriveEventKind::kFeedbackStale:
    case DriveEventKind::kBusRestart:
    case DriveEventKind::kBusRestartRefused:
    case DriveEventKind::kEnableRefused:
    case DriveEventKind::kFaultReset:
      std::snprintf(buffer, sizeof buffer, " (attempt %u)", event.detail);
      line += buffer;
      break;
    case DriveEventKind::kSafetyStop:
      if (event.detail & safety_reason::kDriveNotEnabled) line += ": a drive not enabled";
      if (event.detail & safety_reason::kBusOff) line += ": bus-off";
      if (event.detail & safety_reason::kDeadlineMiss) line += ": deadline miss";
      break;
    default: break;
  }
  return line;
}

}  // namespace talus::drivers::cia402
