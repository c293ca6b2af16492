#include "drivers/cia402_drive_link.hpp"

#include <algorithm>

#include "drivers/byte_order.hpp"

namespace talus::drivers::cia402 {
namespace {

constexpr std::uint32_t kPdoInvalid = 0x80000000;  // COB-ID bit 31: the PDO does not exist
constexpr std::uint32_t kCia402DeviceProfile = 402;
// Transmission types (CiA 301 §7.5.2.36): on every SYNC, or as soon as received.
constexpr std::uint8_t kEverySync = 1, kAsynchronous = 255;

bool in_fault(PowerState power) noexcept {
  return power == PowerState::kFault || power == PowerState::kFaultReactionActive;
}

// 0x60C2, CSV's interpolation period: a mantissa and a power of ten in seconds.
struct InterpolationPeriod {
  std::uint8_t mantissa;
  std::int8_t exponent;
};
InterpolationPeriod interpolation_period(std::int64_t period_ns) noexcept {
  if (period_ns % 1'000'000 == 0 && period_ns / 1'000'000 <= 255) {
    return {static_cast<std::uint8_t>(period_ns / 1'000'000), -3};
  }
  const std::int64_t tenths_ms = period_ns / 100'000;
  return {static_cast<std::uint8_t>(tenths_ms > 255 ? 255 : tenths_ms), -4};
}

}  // namespace

std::string_view to_string(LinkPhase phase) noexcept {
  switch (phase) {
    case LinkPhase::kAwaitingBoot: return "awaiting boot";
    case LinkPhase::kConfiguring: return "configuring";
    case LinkPhase::kStarting: return "starting";
    case LinkPhase::kEnabling: return "enabling";
    case LinkPhase::kEnabled: return "enabled";
    case LinkPhase::kRecovering: return "recovering";
    case LinkPhase::kLost: return "lost";
    case LinkPhase::kFailed: return "failed";
  }
  return "?";
}

DriveLink::DriveLink(const DriveConfig& drive, const MasterConfig& master, std::uint8_t index, DriveEventLog& events) noexcept
    : drive_(drive), master_(master), index_(index), events_(events), sdo_(drive.node, master.sdo) {
  const canopen::NodeId node = drive_.node;
  add_read(0x1000, 0, kCia402DeviceProfile, 0xFFFF, DriveEventKind::kWrongDevice);
  add_write(0x1017, 0, drive_.heartbeat_period_ms, 2);
  add_write(0x1016, 1, std::uint32_t{master_.master_node} << 16 | drive_.master_timeout_ms, 4);
  add_write(0x6007, 0, static_cast<std::uint16_t>(drive_.on_master_lost), 2);
  const bool synchronous = drive_.mode == OperationMode::kCyclicSyncVelocity;
  add_pdo(0x1400, canopen::kRpdo1Function + node, synchronous ? kEverySync : kAsynchronous, {0x60400010, 0x60FF0020});
  add_pdo(0x1800, canopen::kTpdo1Function + node, kEverySync, {0x60410010, 0x606C0020});
  add_pdo(0x1801, canopen::kTpdo2Function + node, kEverySync, {0x60640020});
  const auto mode = static_cast<std::uint8_t>(drive_.mode);
  add_write(0x6060, 0, mode, 1);
  if (synchronous) {
    const InterpolationPeriod period = interpolation_period(master_.period_ns);
    add_write(0x60C2, 1, period.mantissa, 1);
    add_write(0x60C2, 2, static_cast<std::uint8_t>(period.exponent), 1);
  }
  add_read(0x6061, 0, mode, 0xFF, DriveEventKind::kModeMismatch);
}

void DriveLink::add_write(std::uint16_t index, std::uint8_t subindex, std::uint32_t value, std::uint8_t size_bytes) noexcept {
  if (step_count_ < kMaxConfigSteps) steps_[step_count_++] = ConfigStep{false, {index, subindex}, value, size_bytes};
}

void DriveLink::add_read(std::uint16_t index, std::uint8_t subindex, std::uint32_t expected, std::uint32_t mask, DriveEventKind on_mismatch) noexcept {
  if (step_count_ < kMaxConfigSteps) steps_[step_count_++] = ConfigStep{true, {index, subindex}, expected, 0, mask, on_mismatch};
}

// CiA 301's order for remapping a PDO: invalidate it, set its transmission type, clear
// its mapping, write the entries, set their count, validate it again.
void DriveLink::add_pdo(std::uint16_t communication, std::uint32_t cob_id, std::uint8_t transmission, std::initializer_list<std::uint32_t> mapping) noexcept {
  const auto mapping_index = static_cast<std::uint16_t>(communication + 0x200);
  add_write(communication, 1, kPdoInvalid | cob_id, 4);
  add_write(communication, 2, transmission, 1);
  add_write(mapping_index, 0, 0, 1);
  std::uint8_t entry = 0;
  for (const std::uint32_t object : mapping) add_write(mapping_index, ++entry, object, 4);
  add_write(mapping_index, 0, entry, 1);
  add_write(communication, 1, cob_id, 4);
}

void DriveLink::emit(DriveEventKind kind, std::int64_t now_ns, std::uint32_t detail, canopen::ObjectAddress object) noexcept {
  events_.push(DriveEvent{now_ns, index_, kind, object, detail});
}

void DriveLink::enter(LinkPhase phase, std::int64_t now_ns, std::int64_t timeout_ns) noexcept {
  phase_ = phase;
  phase_since_ns_ = now_ns;
  deadline_ns_ = now_ns + timeout_ns;
}

void DriveLink::fail(std::int64_t now_ns) noexcept {
  emit(DriveEventKind::kFailed, now_ns);
  heartbeat_monitored_ = false;
  enter(LinkPhase::kFailed, now_ns, 0);
}

void DriveLink::restart(CanBus& bus, std::int64_t now_ns) noexcept {
  boot_attempts_ = fault_resets_ = node_resets_ = 0;
  send_reset(bus, now_ns);
}

// The drive's own state is unknown from here until its next TPDO.
void DriveLink::forget_power_state() noexcept {
  feedback_.power = PowerState::kNotReadyToSwitchOn;
  feedback_.statusword = 0;
}

void DriveLink::send_reset(CanBus& bus, std::int64_t now_ns) noexcept {
  ++boot_attempts_;
  bus.send(canopen::nmt_frame(canopen::NmtCommand::kResetCommunication, drive_.node));
  emit(DriveEventKind::kResetSent, now_ns, boot_attempts_);
  begin_boot(now_ns);
}

void DriveLink::begin_boot(std::int64_t now_ns) noexcept {
  heartbeat_monitored_ = false;
  have_position_ = false;  // a reset node restarts the drive's count: re-anchor on it
  sdo_.clear();
  forget_power_state();
  enter(LinkPhase::kAwaitingBoot, now_ns, master_.boot_timeout_ns);
}

void DriveLink::begin_configuration(std::int64_t now_ns) noexcept {
  heartbeat_monitored_ = false;
  next_step_ = 0;
  sdo_.clear();
  forget_power_state();
  enter(LinkPhase::kConfiguring, now_ns, 0);
}

void DriveLink::begin_enabling(std::int64_t now_ns) noexcept {
  enable_attempts_ = 1;
  enter(LinkPhase::kEnabling, now_ns, master_.enable_timeout_ns);
}

void DriveLink::begin_fault_reset(std::int64_t now_ns) noexcept {
  ++fault_resets_;
  emit(DriveEventKind::kFaultReset, now_ns, fault_resets_);
  fault_reset_armed_ = false;
  enter(LinkPhase::kRecovering, now_ns, master_.enable_timeout_ns);
}

void DriveLink::on_frame(const CanFrame& frame, std::uint32_t function, std::int64_t now_ns) noexcept {
  const bool pdo_expected = phase_ == LinkPhase::kStarting || phase_ == LinkPhase::kEnabling ||
                            phase_ == LinkPhase::kEnabled || phase_ == LinkPhase::kRecovering || phase_ == LinkPhase::kLost;
  switch (function) {
    case canopen::kHeartbeatFunction:
      if (const auto state = canopen::decode_heartbeat_state(frame)) {
        on_heartbeat(*state, now_ns);
      } else {
        ++malformed_;
      }
      return;
    case canopen::kSdoResponseFunction: sdo_.on_reply(canopen::decode_sdo(frame)); return;
    case canopen::kTpdo1Function:
      if (frame.dlc != 6) {
        ++malformed_;
      } else if (pdo_expected) {
        feedback_.velocity_actual = static_cast<std::int32_t>(load_le32(payload(frame) + 2));
        feedback_.wheel_radps = wheel_radps_from_drive(drive_.units, feedback_.velocity_actual);
        feedback_.velocity_time_ns = now_ns;
        on_statusword(load_le16(payload(frame)), now_ns);
      }
      return;
    case canopen::kTpdo2Function:
      if (frame.dlc != 4) {
        ++malformed_;
      } else if (pdo_expected) {
        const auto position = static_cast<std::int32_t>(load_le32(payload(frame)));
        // Counts wrap at 2^32; the step between two TPDOs is far below half of that.
        if (have_position_) {
          feedback_.position_unwrapped += static_cast<std::int32_t>(static_cast<std::uint32_t>(position) -
                                                                    static_cast<std::uint32_t>(feedback_.position_actual));
        }
        have_position_ = true;
        feedback_.position_actual = position;
        feedback_.wheel_rad = wheel_rad_from_counts(drive_.units, feedback_.position_unwrapped);
      }
      return;
    case canopen::kSyncFunction:  // EMCY: 0x080 + node
      if (const auto emergency = canopen::decode_emergency(frame)) {
        emit(DriveEventKind::kEmergency, now_ns, emergency->error_code, {emergency->error_register, 0});
      } else {
        ++malformed_;
      }
      return;
    default: return;
  }
}

void DriveLink::on_heartbeat(canopen::NmtState state, std::int64_t now_ns) noexcept {
  using canopen::NmtState;
  last_heartbeat_ns_ = now_ns;
  nmt_state_ = state;
  if (phase_ == LinkPhase::kFailed) return;
  if (state == NmtState::kBootUp) {
    // Expected after a reset; anywhere else the drive restarted by itself (a supply dip)
    // and has lost its configuration.
    if (phase_ == LinkPhase::kLost) emit(DriveEventKind::kHeartbeatBack, now_ns, static_cast<std::uint32_t>(state));
    emit(DriveEventKind::kBootUp, now_ns);
    begin_configuration(now_ns);
    return;
  }
  switch (phase_) {
    case LinkPhase::kAwaitingBoot:  // a heartbeat from before the reset took effect
    case LinkPhase::kConfiguring: return;
    case LinkPhase::kStarting:
      if (state == NmtState::kOperational) {
        if (!heartbeat_monitored_) emit(DriveEventKind::kStarted, now_ns);
        heartbeat_monitored_ = true;
        begin_enabling(now_ns);
      } else {
        start_owed_ = true;  // the start was lost, or the drive has not seen it yet
      }
      return;
    case LinkPhase::kLost:
      emit(DriveEventKind::kHeartbeatBack, now_ns, static_cast<std::uint32_t>(state));
      heartbeat_monitored_ = true;
      if (state == NmtState::kOperational) {
        begin_enabling(now_ns);
      } else {
        start_owed_ = true;
        enter(LinkPhase::kStarting, now_ns, master_.boot_timeout_ns);
      }
      return;
    case LinkPhase::kEnabling:
    case LinkPhase::kEnabled:
    case LinkPhase::kRecovering:
      if (state != NmtState::kOperational) {  // stopped or pre-operational by someone's NMT
        start_owed_ = true;
        forget_power_state();
        enter(LinkPhase::kStarting, now_ns, master_.boot_timeout_ns);
      }
      return;
    case LinkPhase::kFailed: return;
  }
}

void DriveLink::on_statusword(std::uint16_t statusword, std::int64_t now_ns) noexcept {
  const PowerState power = decode_statusword(statusword);
  if (power != feedback_.power) emit(DriveEventKind::kPowerState, now_ns, static_cast<std::uint32_t>(power));
  feedback_.power = power;
  feedback_.statusword = statusword;
}

void DriveLink::update(CanBus& bus, std::int64_t now_ns) noexcept {
  if (node_reset_owed_) {
    node_reset_owed_ = false;
    bus.send(canopen::nmt_frame(canopen::NmtCommand::kResetNode, drive_.node));
  }
  if (start_owed_) {
    start_owed_ = false;
    bus.send(canopen::nmt_frame(canopen::NmtCommand::kStart, drive_.node));
  }
  if (heartbeat_monitored_ && now_ns - last_heartbeat_ns_ > std::int64_t{drive_.heartbeat_timeout_ms} * 1'000'000) {
    emit(DriveEventKind::kHeartbeatLost, now_ns);
    heartbeat_monitored_ = false;  // it begins again with the next heartbeat
    forget_power_state();
    enter(LinkPhase::kLost, now_ns, 0);
    return;
  }
  const bool pdo_phase = phase_ == LinkPhase::kEnabling || phase_ == LinkPhase::kEnabled || phase_ == LinkPhase::kRecovering;
  const std::int64_t feedback_since_ns = std::max(feedback_.velocity_time_ns, phase_since_ns_);
  if (pdo_phase && now_ns - feedback_since_ns > std::int64_t{drive_.heartbeat_timeout_ms} * 1'000'000) {
    // Alive but silent where it matters: its PDO configuration is gone (or never took).
    ++boot_attempts_;
    emit(DriveEventKind::kFeedbackStale, now_ns, boot_attempts_);
    if (boot_attempts_ > master_.boot_attempts) {  // the boot and each reconfiguration count
      fail(now_ns);
      return;
    }
    zero_owed_ = true;  // the drive may still be enabled at its last setpoint
    begin_configuration(now_ns);
    heartbeat_monitored_ = true;
    return;
  }
  switch (phase_) {
    case LinkPhase::kAwaitingBoot:
    case LinkPhase::kStarting:
      if (now_ns >= deadline_ns_) {
        emit(DriveEventKind::kBootTimeout, now_ns);
        if (boot_attempts_ < master_.boot_attempts) {
          send_reset(bus, now_ns);
        } else {
          fail(now_ns);
        }
      }
      return;
    case LinkPhase::kConfiguring: advance_configuration(bus, now_ns); return;
    case LinkPhase::kEnabling:
      if (feedback_.power == PowerState::kOperationEnabled) {
        emit(DriveEventKind::kEnabled, now_ns);
        enter(LinkPhase::kEnabled, now_ns, master_.stable_enabled_ns);
      } else if (in_fault(feedback_.power)) {
        emit(DriveEventKind::kFault, now_ns);
        begin_fault_reset(now_ns);
      } else if (now_ns >= deadline_ns_) {
        emit(DriveEventKind::kEnableRefused, now_ns, enable_attempts_);
        if (enable_attempts_ >= master_.enable_attempts) {
          fail(now_ns);
          return;
        }
        ++enable_attempts_;
        power_cycle_owed_ = true;  // start the next attempt from switch on disabled
        deadline_ns_ = now_ns + master_.enable_timeout_ns;
      }
      return;
    case LinkPhase::kEnabled:
      if (feedback_.power != PowerState::kOperationEnabled) {
        if (in_fault(feedback_.power)) {
          emit(DriveEventKind::kFault, now_ns);
          begin_fault_reset(now_ns);
        } else {
          begin_enabling(now_ns);
        }
      } else if (now_ns >= deadline_ns_) {
        // Enabled long enough: the next incident gets every retry again.
        fault_resets_ = node_resets_ = boot_attempts_ = 0;
      }
      return;
    case LinkPhase::kRecovering:
      if (!in_fault(feedback_.power)) {
        begin_enabling(now_ns);
      } else if (now_ns >= deadline_ns_) {
        if (fault_resets_ < master_.fault_resets) {
          begin_fault_reset(now_ns);
        } else if (node_resets_ < master_.node_resets) {
          ++node_resets_;
          fault_resets_ = 0;
          emit(DriveEventKind::kNodeReset, now_ns, node_resets_);
          node_reset_owed_ = true;
          begin_boot(now_ns);
        } else {
          fail(now_ns);
        }
      }
      return;
    case LinkPhase::kLost:
    case LinkPhase::kFailed: return;
  }
}

void DriveLink::advance_configuration(CanBus& bus, std::int64_t now_ns) noexcept {
  sdo_.poll(bus, now_ns);
  switch (sdo_.outcome()) {
    case canopen::SdoOutcome::kPending: return;
    case canopen::SdoOutcome::kAborted:
      emit(DriveEventKind::kSdoAborted, now_ns, sdo_.abort_code(), sdo_.object());
      fail(now_ns);
      return;
    case canopen::SdoOutcome::kTimedOut:
      emit(DriveEventKind::kSdoTimedOut, now_ns, 0, sdo_.object());
      if (boot_attempts_ < master_.boot_attempts) {
        send_reset(bus, now_ns);
      } else {
        fail(now_ns);
      }
      return;
    case canopen::SdoOutcome::kDone: {
      const ConfigStep& done = steps_[next_step_];
      if (done.read && (sdo_.value() & done.mask) != done.value) {
        emit(done.on_mismatch, now_ns, sdo_.value());
        fail(now_ns);
        return;
      }
      sdo_.clear();
      ++next_step_;
      break;
    }
    case canopen::SdoOutcome::kIdle: break;
  }
  if (next_step_ == step_count_) {
    emit(DriveEventKind::kConfigured, now_ns);
    bus.send(canopen::nmt_frame(canopen::NmtCommand::kStart, drive_.node));
    enter(LinkPhase::kStarting, now_ns, master_.boot_timeout_ns);
    return;
  }
  const ConfigStep& step = steps_[next_step_];
  if (step.read) {
    sdo_.read(bus, step.object, now_ns);
  } else {
    sdo_.write(bus, step.object, step.value, step.size_bytes, now_ns);
  }
}

void DriveLink::send_rpdo(CanBus& bus, std::int32_t target) noexcept {
  std::uint16_t command = controlword_;
  switch (phase_) {
    case LinkPhase::kEnabling:
    case LinkPhase::kEnabled:
      command = power_cycle_owed_ ? controlword::kDisableVoltage : controlword_toward_enabled(feedback_.power, controlword_);
      power_cycle_owed_ = false;
      break;
    case LinkPhase::kRecovering:
      // One rising edge per recovery window: clear for a period, then set and held.
      command = fault_reset_armed_ ? controlword::kFaultReset : controlword::kDisableVoltage;
      fault_reset_armed_ = true;
      break;
    case LinkPhase::kLost: break;  // as before, at zero: the drive may still be listening
    case LinkPhase::kFailed: command = controlword::kDisableVoltage; break;
    case LinkPhase::kConfiguring:
      if (zero_owed_) {  // once, before its RPDO is remapped
        zero_owed_ = false;
        send_rpdo_frame(bus, controlword_, 0);
      }
      return;
    case LinkPhase::kAwaitingBoot:
    case LinkPhase::kStarting: return;  // pre-operational: its PDOs are being mapped
  }
  send_rpdo_frame(bus, command, phase_ == LinkPhase::kEnabled ? target : 0);
}

void DriveLink::send_shutdown(CanBus& bus) noexcept {
  if (phase_ == LinkPhase::kAwaitingBoot || phase_ == LinkPhase::kConfiguring) return;
  send_rpdo_frame(bus, controlword::kShutdown, 0);
}

void DriveLink::send_rpdo_frame(CanBus& bus, std::uint16_t command, std::int32_t target) noexcept {
  controlword_ = command;
  CanFrame frame;
  frame.id = canopen::kRpdo1Function + drive_.node;
  frame.dlc = 6;
  store_le16(payload(frame), command);
  store_le32(payload(frame) + 2, static_cast<std::uint32_t>(target));
  bus.send(frame);
}

}  // namespace talus::drivers::cia402
