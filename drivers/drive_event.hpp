#pragma once
// What the CiA 402 master reports as it happens: boot-ups, configuration refusals, power
// state changes, faults and emergencies, lost heartbeats, safety stops. Health events for
// the health monitor, transitions with timing for bench mode. Kept in a fixed ring; a
// consumer that falls behind loses the oldest, counted.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/sdo_codec.hpp"

namespace talus::drivers::cia402 {

enum class DriveEventKind : std::uint8_t {
  kResetSent,       // NMT reset communication (detail: attempt)
  kBootUp,          // the drive announced itself
  kBootTimeout,     // no boot-up, or no first heartbeat after start, within the boot timeout
  kConfigured,      // every SDO of the configuration accepted
  kSdoAborted,      // the drive refused a configuration SDO (object, detail: abort code)
  kSdoTimedOut,     // no reply after every retry (object)
  kWrongDevice,     // 0x1000 names no CiA 402 drive (detail: device type)
  kModeMismatch,    // 0x6061 does not confirm the mode written to 0x6060 (detail: 0x6061)
  kStarted,         // first heartbeat in operational: heartbeat monitoring begins
  kPowerState,      // the statusword's state changed (detail: PowerState)
  kEnabled,         // operation enabled
  kEnableRefused,   // no operation enabled within the timeout (detail: attempt)
  kFault,           // the drive entered fault
  kEmergency,       // an EMCY frame (detail: error code, object.index: error register)
  kFaultReset,      // a fault-reset edge sent (detail: attempt)
  kNodeReset,       // NMT reset node sent to leave a fault that resets did not clear
  kHeartbeatLost,   // no heartbeat within the drive's timeout
  kHeartbeatBack,   // a heartbeat after a loss (detail: NmtState)
  kFeedbackStale,   // heartbeats, but no TPDO within the heartbeat timeout: reconfigured (detail: attempt)
  kFailed,          // given up: the drive stays stopped until the master restarts
  kBusOff,          // the controller went bus-off (whole bus)
  kBusRecovered,    // it is error-active or passive again
  kBusRestart,      // the master asked the transport to restart the controller (detail: attempt)
  kBusRestartRefused,  // the transport could not (detail: attempt)
  kDeadlineMiss,    // the control task missed its deadline
  kSafetyStop,      // zero velocity commanded on every drive (detail: SafetyReason bits)
  kSafetyStopCleared,
};
std::string_view to_string(DriveEventKind kind) noexcept;

// Why the master is holding every drive at zero (bits of DriveEvent::detail).
namespace safety_reason {
inline constexpr std::uint32_t kDriveNotEnabled = 1u << 0;  // booting, lost, in fault, failed
inline constexpr std::uint32_t kBusOff = 1u << 1;
inline constexpr std::uint32_t kDeadlineMiss = 1u << 2;
}  // namespace safety_reason

inline constexpr std::uint8_t kWholeBus = 0xFF;  // DriveEvent::drive of bus-wide events

struct DriveEvent {
  std::int64_t time_ns = 0;
  std::uint8_t drive = kWholeBus;  // index into MasterConfig::drives
  DriveEventKind kind = DriveEventKind::kResetSent;
  canopen::ObjectAddress object;
  std::uint32_t detail = 0;
};

// One line for people ("sdo aborted 0x6060:00: 0x06090030 invalid value for parameter").
// Allocates: for tools and logs, not for tasks.
std::string describe(const DriveEvent& event);

class DriveEventLog {
 public:
  void push(const DriveEvent& event) noexcept {
    if (count_ == events_.size()) {
      head_ = (head_ + 1) % events_.size();
      --count_;
      ++lost_;
    }
    events_[(head_ + count_) % events_.size()] = event;
    ++count_;
  }
  bool pop(DriveEvent& event) noexcept {
    if (count_ == 0) return false;
    event = events_[head_];
    head_ = (head_ + 1) % events_.size();
    --count_;
    return true;
  }
  std::uint64_t lost() const noexcept { return lost_; }

 private:
  std::array<DriveEvent, 128> events_{};
  std::size_t head_ = 0, count_ = 0;
  std::uint64_t lost_ = 0;
};

}  // namespace talus::drivers::cia402
