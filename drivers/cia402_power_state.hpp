#pragma once
// The CiA 402 power state machine (IEC 61800-7-201 §6.3), from both sides: the master
// reads a drive's state from its statusword (0x6041) and chooses the controlword (0x6040)
// that takes it one step toward operation enabled; a drive (the emulator) applies a
// controlword to its state. Masks and values are DESIGN.md §8's.
#include <cstdint>
#include <string_view>

namespace talus::drivers::cia402 {

enum class PowerState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};
std::string_view to_string(PowerState state) noexcept;

namespace controlword {
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;  // also "disable operation"
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;  // acts on its rising edge
}  // namespace controlword

namespace statusword {
inline constexpr std::uint16_t kVoltageEnabled = 0x0010;
inline constexpr std::uint16_t kWarning = 0x0080;
inline constexpr std::uint16_t kRemote = 0x0200;
inline constexpr std::uint16_t kTargetReached = 0x0400;
}  // namespace statusword

PowerState decode_statusword(std::uint16_t statusword) noexcept;
// The state bits a drive in `state` reports (bits 0-3, 5, 6); the other bits are its own.
std::uint16_t statusword_bits(PowerState state) noexcept;

// The master's side: the controlword for a drive now in `state` that moves it one
// transition toward operation enabled. A fault is left by a rising edge of bit 7: when
// `previous` (last period's controlword) already had it set, the edge is prepared by
// sending it clear first.
std::uint16_t controlword_toward_enabled(PowerState state, std::uint16_t previous) noexcept;

// The drive's side: the state a drive in `state` moves to on receiving `command` after
// `previous`. Transitions 2-12 and 15 of the standard; a drive in fault ignores all but
// the fault-reset edge. Transitions the drive makes by itself (faults, the end of a
// quick stop) are the drive's.
PowerState apply_controlword(PowerState state, std::uint16_t command, std::uint16_t previous) noexcept;

}  // namespace talus::drivers::cia402
