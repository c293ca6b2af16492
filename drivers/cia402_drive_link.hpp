#pragma once
// The master's side of one CiA 402 drive: boot, configure, start, enable, keep enabled,
// recover, and the feedback its TPDOs carry. A pure state machine on the caller's clock:
// frames addressed from this node come in through on_frame(), and update() once per
// control period advances timeouts and sends what the current phase needs. The
// Cia402Master owns one per drive and decides the velocity each RPDO carries.
//
// Phases and their exits:
//   awaiting boot ─boot-up→ configuring ─all SDOs accepted→ starting ─first heartbeat,
//   operational→ enabling ─statusword "operation enabled"→ enabled
//   enabled ─fault→ recovering ─fault cleared→ enabling;  any monitored phase ─heartbeat
//   timeout→ lost ─heartbeat→ (boot-up: configuring, pre-operational: starting,
//   operational: enabling); enabling, enabled or recovering ─heartbeats but no TPDO
//   within the heartbeat timeout→ configuring again. Failed is final until restart(): no boot-up after every
//   attempt (stale feedback counts as one), a refused SDO, a wrong device or mode,
//   enabling refused every attempt, a fault that neither resets nor NMT resets cleared.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "drivers/can_bus.hpp"
#include "drivers/canopen_services.hpp"
#include "drivers/cia402_config.hpp"
#include "drivers/cia402_power_state.hpp"
#include "drivers/drive_event.hpp"
#include "drivers/sdo_client.hpp"

namespace talus::drivers::cia402 {

enum class LinkPhase : std::uint8_t { kAwaitingBoot, kConfiguring, kStarting, kEnabling, kEnabled, kRecovering, kLost, kFailed };
std::string_view to_string(LinkPhase phase) noexcept;

struct DriveFeedback {
  PowerState power = PowerState::kNotReadyToSwitchOn;
  std::uint16_t statusword = 0;
  std::int32_t velocity_actual = 0;  // drive units (0x606C)
  std::int32_t position_actual = 0;  // counts (0x6064), as sent
  std::int64_t position_unwrapped = 0;  // counts since the first position received
  double wheel_radps = 0, wheel_rad = 0;
  std::int64_t velocity_time_ns = 0;  // when TPDO 1 last arrived; 0: never
};

class DriveLink {
 public:
  // `index`: this drive's place in the master's list, used in its events.
  DriveLink(const DriveConfig& drive, const MasterConfig& master, std::uint8_t index, DriveEventLog& events) noexcept;

  // Starts over from boot: NMT reset communication, then the whole sequence.
  void restart(CanBus& bus, std::int64_t now_ns) noexcept;
  // A frame from this node (heartbeat, SDO reply, TPDO 1 or 2, EMCY). Malformed frames
  // are counted and dropped.
  void on_frame(const CanFrame& frame, std::uint32_t function, std::int64_t now_ns) noexcept;
  // Once per control period, before the RPDO.
  void update(CanBus& bus, std::int64_t now_ns) noexcept;
  // RPDO 1: the controlword the phase needs and `target` (drive units), which the master
  // has already zeroed where it must. Sent only while the node is operational.
  void send_rpdo(CanBus& bus, std::int32_t target) noexcept;
  // An orderly end: RPDO 1 with shutdown (the power stage off) and zero.
  void send_shutdown(CanBus& bus) noexcept;

  LinkPhase phase() const noexcept { return phase_; }
  bool enabled() const noexcept { return phase_ == LinkPhase::kEnabled; }
  const DriveFeedback& feedback() const noexcept { return feedback_; }
  canopen::NmtState nmt_state() const noexcept { return nmt_state_; }  // its last heartbeat's
  const DriveConfig& config() const noexcept { return drive_; }
  std::uint64_t malformed_frames() const noexcept { return malformed_; }
  const canopen::SdoClient& sdo() const noexcept { return sdo_; }

 private:
  struct ConfigStep {
    bool read = false;
    canopen::ObjectAddress object;
    std::uint32_t value = 0;  // written, or expected under `mask` when read
    std::uint8_t size_bytes = 0;
    std::uint32_t mask = 0xFFFFFFFF;
    DriveEventKind on_mismatch = DriveEventKind::kWrongDevice;
  };
  static constexpr std::size_t kMaxConfigSteps = 32;
  void add_write(std::uint16_t index, std::uint8_t subindex, std::uint32_t value, std::uint8_t size_bytes) noexcept;
  void add_read(std::uint16_t index, std::uint8_t subindex, std::uint32_t expected, std::uint32_t mask, DriveEventKind on_mismatch) noexcept;
  void add_pdo(std::uint16_t communication, std::uint32_t cob_id, std::uint8_t transmission, std::initializer_list<std::uint32_t> mapping) noexcept;

  void emit(DriveEventKind kind, std::int64_t now_ns, std::uint32_t detail = 0, canopen::ObjectAddress object = {}) noexcept;
  void enter(LinkPhase phase, std::int64_t now_ns, std::int64_t timeout_ns) noexcept;
  void fail(std::int64_t now_ns) noexcept;
  void on_heartbeat(canopen::NmtState state, std::int64_t now_ns) noexcept;
  void on_statusword(std::uint16_t statusword, std::int64_t now_ns) noexcept;
  void forget_power_state() noexcept;
  void send_reset(CanBus& bus, std::int64_t now_ns) noexcept;
  void begin_boot(std::int64_t now_ns) noexcept;
  void begin_configuration(std::int64_t now_ns) noexcept;
  void begin_enabling(std::int64_t now_ns) noexcept;
  void begin_fault_reset(std::int64_t now_ns) noexcept;
  void advance_configuration(CanBus& bus, std::int64_t now_ns) noexcept;
  void send_rpdo_frame(CanBus& bus, std::uint16_t command, std::int32_t target) noexcept;

  DriveConfig drive_;
  const MasterConfig& master_;
  std::uint8_t index_;
  DriveEventLog& events_;
  canopen::SdoClient sdo_;

  std::array<ConfigStep, kMaxConfigSteps> steps_{};
  std::size_t step_count_ = 0, next_step_ = 0;

  LinkPhase phase_ = LinkPhase::kAwaitingBoot;
  std::int64_t phase_since_ns_ = 0;
  std::int64_t deadline_ns_ = 0;  // the current phase's timeout
  std::uint32_t boot_attempts_ = 0, enable_attempts_ = 0, fault_resets_ = 0, node_resets_ = 0;
  bool start_owed_ = false, node_reset_owed_ = false;  // NMT commands the next update() sends
  bool power_cycle_owed_ = false;  // the next RPDO disables voltage: a fresh enable attempt
  bool zero_owed_ = false;         // one zero RPDO while reconfiguring an operational drive

  bool heartbeat_monitored_ = false;
  std::int64_t last_heartbeat_ns_ = 0;
  canopen::NmtState nmt_state_ = canopen::NmtState::kBootUp;

  DriveFeedback feedback_;
  bool have_position_ = false;
  std::uint16_t controlword_ = controlword::kDisableVoltage;
  bool fault_reset_armed_ = false;  // this recovery window's edge is prepared
  std::uint64_t malformed_ = 0;
};

}  // namespace talus::drivers::cia402
