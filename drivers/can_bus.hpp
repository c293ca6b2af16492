#pragma once
// The one interface every CAN transport offers the CiA 402 master and the tools: send a
// frame, take the next received one, say how the bus is. Neither call blocks and neither
// allocates. There is no transmit queue in user space on purpose: a setpoint that cannot
// leave now (SocketCAN's ENOBUFS, a slcan stream that will not take more bytes) is
// dropped and counted, and the next control period sends a fresh one instead of a stale
// one queued behind it.
#include <cstdint>
#include <string_view>

#include "drivers/can_frame.hpp"

namespace talus::drivers {

enum class CanSendResult : std::uint8_t {
  kSent,
  kBackPressure,  // the transport is full: dropped, counted
  kInvalid,       // identifier or dlc out of range: dropped, counted
  kError,         // the transport failed (a closed stream, the interface down)
};

// The controller's fault confinement state, as its error frames or status flags report it.
enum class CanBusState : std::uint8_t { kErrorActive, kErrorWarning, kErrorPassive, kBusOff };

std::string_view to_string(CanBusState state) noexcept;

struct CanBusCounters {
  std::uint64_t sent = 0, received = 0;
  std::uint64_t back_pressure_drops = 0;  // frames not sent because the transport was full
  std::uint64_t invalid_frames = 0;       // refused by send(): identifier or dlc out of range
  std::uint64_t receive_overflows = 0;    // received frames lost: a receive ring was full
  std::uint64_t malformed = 0;            // bytes or frames from the transport that make no frame
  std::uint64_t transport_errors = 0;     // failed reads and writes
  std::uint64_t error_frames = 0;         // controller error reports (SocketCAN error frames)
  std::uint64_t bus_off_events = 0, restarts = 0;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  virtual CanSendResult send(const CanFrame& frame) noexcept = 0;
  // The oldest received frame not yet taken; false when none is waiting.
  virtual bool receive(CanFrame& frame) noexcept = 0;
  virtual CanBusState state() const noexcept = 0;
  virtual CanBusCounters counters() const noexcept = 0;
  // The spec it was opened from ("slcan-tcp:127.0.0.1:5000"), for messages.
  virtual std::string_view name() const noexcept = 0;
  // Asks the controller to leave bus-off now; false when this transport cannot or the
  // request was refused (the controller then restarts on its own, or not at all).
  virtual bool request_restart() noexcept { return false; }
};

}  // namespace talus::drivers
