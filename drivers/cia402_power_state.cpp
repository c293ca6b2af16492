#include "drivers/cia402_power_state.hpp"

namespace talus::drivers::cia402 {
namespace {

// Device control commands by their defining bits (IEC 61800-7-201 Table 28). Bit 7 is
// left out: the fault-reset edge is judged on its own.
bool is_disable_voltage(std::uint16_t c) noexcept { return (c & 0x0002u) == 0; }
bool is_quick_stop(std::uint16_t c) noexcept { return (c & 0x0006u) == 0x0002u; }
bool is_shutdown(std::uint16_t c) noexcept { return (c & 0x0007u) == 0x0006u; }
bool is_switch_on(std::uint16_t c) noexcept { return (c & 0x000Fu) == 0x0007u; }
bool is_enable_operation(std::uint16_t c) noexcept { return (c & 0x000Fu) == 0x000Fu; }
bool is_fault_reset_edge(std::uint16_t c, std::uint16_t previous) noexcept {
  return (c & controlword::kFaultReset) != 0 && (previous & controlword::kFaultReset) == 0;
}

}  // namespace

std::string_view to_string(PowerState state) noexcept {
  switch (state) {
    case PowerState::kNotReadyToSwitchOn: return "not ready to switch on";
    case PowerState::kSwitchOnDisabled: return "switch on disabled";
    case PowerState::kReadyToSwitchOn: return "ready to switch on";
    case PowerState::kSwitchedOn: return "switched on";
    case PowerState::kOperationEnabled: return "operation enabled";
    case PowerState::kQuickStopActive: return "quick stop active";
    case PowerState::kFaultReactionActive: return "fault reaction active";
    case PowerState::kFault: return "fault";
  }
  return "?";
}

PowerState decode_statusword(std::uint16_t s) noexcept {
  if ((s & 0x004Fu) == 0x0000u) return PowerState::kNotReadyToSwitchOn;
  if ((s & 0x004Fu) == 0x0040u) return PowerState::kSwitchOnDisabled;
  if ((s & 0x006Fu) == 0x0021u) return PowerState::kReadyToSwitchOn;
  if ((s & 0x006Fu) == 0x0023u) return PowerState::kSwitchedOn;
  if ((s & 0x006Fu) == 0x0027u) return PowerState::kOperationEnabled;
  if ((s & 0x006Fu) == 0x0007u) return PowerState::kQuickStopActive;
  if ((s & 0x004Fu) == 0x000Fu) return PowerState::kFaultReactionActive;
  if ((s & 0x004Fu) == 0x0008u) return PowerState::kFault;
  // Bit patterns the standard leaves undefined: the safe reading is that it is not ready.
  return PowerState::kNotReadyToSwitchOn;
}

std::uint16_t statusword_bits(PowerState state) noexcept {
  switch (state) {
    case PowerState::kNotReadyToSwitchOn: return 0x0000;
    case PowerState::kSwitchOnDisabled: return 0x0040;
    case PowerState::kReadyToSwitchOn: return 0x0021;
    case PowerState::kSwitchedOn: return 0x0023;
    case PowerState::kOperationEnabled: return 0x0027;
    case PowerState::kQuickStopActive: return 0x0007;
    case PowerState::kFaultReactionActive: return 0x000F;
    case PowerState::kFault: return 0x0008;
  }
  return 0x0000;
}

std::uint16_t controlword_toward_enabled(PowerState state, std::uint16_t previous) noexcept {
  switch (state) {
    case PowerState::kSwitchOnDisabled: return controlword::kShutdown;
    case PowerState::kReadyToSwitchOn: return controlword::kSwitchOn;
    case PowerState::kSwitchedOn:
    case PowerState::kOperationEnabled: return controlword::kEnableOperation;
    case PowerState::kFault:
      return (previous & controlword::kFaultReset) ? controlword::kDisableVoltage : controlword::kFaultReset;
    // Out of quick stop through switch on disabled: re-entering operation directly
    // (transition 16) depends on the drive's quick-stop option code.
    case PowerState::kQuickStopActive:
    case PowerState::kNotReadyToSwitchOn:
    case PowerState::kFaultReactionActive: return controlword::kDisableVoltage;
  }
  return controlword::kDisableVoltage;
}

PowerState apply_controlword(PowerState state, std::uint16_t c, std::uint16_t previous) noexcept {
  switch (state) {
    case PowerState::kSwitchOnDisabled:
      return is_shutdown(c) ? PowerState::kReadyToSwitchOn : state;  // 2
    case PowerState::kReadyToSwitchOn:
      if (is_switch_on(c) || is_enable_operation(c)) return PowerState::kSwitchedOn;  // 3
      if (is_disable_voltage(c) || is_quick_stop(c)) return PowerState::kSwitchOnDisabled;  // 7
      return state;
    case PowerState::kSwitchedOn:
      if (is_enable_operation(c)) return PowerState::kOperationEnabled;  // 4
      if (is_shutdown(c)) return PowerState::kReadyToSwitchOn;  // 6
      if (is_disable_voltage(c) || is_quick_stop(c)) return PowerState::kSwitchOnDisabled;  // 10
      return state;
    case PowerState::kOperationEnabled:
      if (is_switch_on(c)) return PowerState::kSwitchedOn;  // 5
      if (is_shutdown(c)) return PowerState::kReadyToSwitchOn;  // 8
      if (is_disable_voltage(c)) return PowerState::kSwitchOnDisabled;  // 9
      if (is_quick_stop(c)) return PowerState::kQuickStopActive;  // 11
      return state;
    case PowerState::kQuickStopActive:
      return is_disable_voltage(c) ? PowerState::kSwitchOnDisabled : state;  // 12
    case PowerState::kFault:
      return is_fault_reset_edge(c, previous) ? PowerState::kSwitchOnDisabled : state;  // 15
    case PowerState::kNotReadyToSwitchOn:
    case PowerState::kFaultReactionActive: return state;
  }
  return state;
}

}  // namespace talus::drivers::cia402
