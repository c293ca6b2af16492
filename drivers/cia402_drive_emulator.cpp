#include "drivers/cia402_drive_emulator.hpp"

#include <cmath>

#include "drivers/byte_order.hpp"

namespace talus::drivers::cia402 {
namespace {

using Emulator = Cia402DriveEmulator;
using canopen::ObjectAddress;
namespace sdo_abort = canopen::sdo_abort;

struct ObjectEntry {
  std::uint16_t index;
  std::uint8_t subindex;
  std::uint8_t size_bytes;
  bool writable;
  bool mappable;
};

// The object dictionary, in Slot order.
constexpr ObjectEntry kObjects[Emulator::kSlotCount] = {
    {0x1000, 0, 4, false, false},  // device type
    {0x1001, 0, 1, false, false},  // error register
    {0x1017, 0, 2, true, false},   // producer heartbeat time, ms
    {0x1016, 0, 1, false, false},  // consumer heartbeat: entries
    {0x1016, 1, 4, true, false},   // consumer heartbeat: node << 16 | ms
    {0x1400, 1, 4, true, false}, {0x1400, 2, 1, true, false},  // RPDO 1 COB-ID, type
    {0x1600, 0, 1, true, false}, {0x1600, 1, 4, true, false}, {0x1600, 2, 4, true, false},
    {0x1600, 3, 4, true, false}, {0x1600, 4, 4, true, false},
    {0x1800, 1, 4, true, false}, {0x1800, 2, 1, true, false},  // TPDO 1
    {0x1A00, 0, 1, true, false}, {0x1A00, 1, 4, true, false}, {0x1A00, 2, 4, true, false},
    {0x1A00, 3, 4, true, false}, {0x1A00, 4, 4, true, false},
    {0x1801, 1, 4, true, false}, {0x1801, 2, 1, true, false},  // TPDO 2
    {0x1A01, 0, 1, true, false}, {0x1A01, 1, 4, true, false}, {0x1A01, 2, 4, true, false},
    {0x1A01, 3, 4, true, false}, {0x1A01, 4, 4, true, false},
    {0x6007, 0, 2, true, false},   // abort connection option code
    {0x603F, 0, 2, false, true},   // error code
    {0x6040, 0, 2, true, true},    // controlword
    {0x6041, 0, 2, false, true},   // statusword
    {0x6060, 0, 1, true, true},    // modes of operation
    {0x6061, 0, 1, false, true},   // modes of operation display
    {0x6064, 0, 4, false, true},   // position actual value
    {0x606C, 0, 4, false, true},   // velocity actual value
    {0x60C2, 1, 1, true, false},   // interpolation time period: mantissa
    {0x60C2, 2, 1, true, false},   // ... and power of ten, s
    {0x60FF, 0, 4, true, true},    // target velocity
    {0x6502, 0, 4, false, false},  // supported drive modes
};

constexpr std::uint32_t kPdoInvalid = 0x80000000, kPdoExtendedFrame = 0x20000000;
constexpr std::uint32_t kDeviceTypeVelocityDrive = 0x00020192;  // CiA 402, servo drive
constexpr std::uint32_t kSupportsPv = 1u << 2, kSupportsPvAndCsv = kSupportsPv | 1u << 8;  // 0x6502
constexpr std::uint16_t kEmcyPdoLength = 0x8210, kEmcyHeartbeat = 0x8130;
constexpr std::uint8_t kRegisterGeneric = 0x01, kRegisterCommunication = 0x10;

constexpr Emulator::Slot kCommunicationSlots[] = {
    Emulator::kProducerHeartbeat, Emulator::kConsumerCount, Emulator::kConsumerEntry};

int find_slot(ObjectAddress object) noexcept {
  for (int slot = 0; slot < Emulator::kSlotCount; ++slot) {
    if (kObjects[slot].index == object.index && kObjects[slot].subindex == object.subindex) return slot;
  }
  return -1;
}

std::uint32_t missing_object_abort(ObjectAddress object) noexcept {
  for (const ObjectEntry& entry : kObjects) {
    if (entry.index == object.index) return sdo_abort::kNoSubindex;
  }
  return sdo_abort::kNoObject;
}

std::uint32_t size_mask(std::uint8_t size_bytes) noexcept {
  return size_bytes >= 4 ? 0xFFFFFFFFu : (1u << (8 * size_bytes)) - 1;
}

// A mapping entry: index << 16 | subindex << 8 | length in bits.
int mapped_slot(std::uint32_t entry) noexcept {
  const int slot = find_slot({static_cast<std::uint16_t>(entry >> 16), static_cast<std::uint8_t>(entry >> 8)});
  if (slot < 0 || !kObjects[slot].mappable || kObjects[slot].size_bytes * 8u != (entry & 0xFFu)) return -1;
  return slot;
}

}  // namespace

Cia402DriveEmulator::Cia402DriveEmulator(const DriveEmulatorConfig& config) noexcept : config_(config) {
  reset(true, 0);
}

void Cia402DriveEmulator::power_on(std::int64_t now_ns) noexcept {
  reset(true, now_ns);
  last_update_ns_ = now_ns;
}

// Reset communication: the objects 0x1000-0x1FFF to their defaults. Reset node (and
// power-on): the application's too, the power stage off, the position count from zero.
void Cia402DriveEmulator::reset(bool application, std::int64_t now_ns) noexcept {
  const canopen::NodeId node = config_.node;
  values_[kDeviceType] = kDeviceTypeVelocityDrive;
  values_[kErrorRegister] = application ? 0 : values_[kErrorRegister];
  for (const Slot slot : kCommunicationSlots) values_[slot] = 0;
  values_[kConsumerCount] = 1;
  // Vendor-style defaults: RPDO 1 carries the controlword, TPDO 1 the statusword on
  // every SYNC, TPDO 2 is off.
  values_[kRpdoCobId] = canopen::kRpdo1Function + node;
  values_[kRpdoType] = 255;
  values_[kRpdoCount] = 1;
  values_[kRpdoMap1] = 0x60400010;
  values_[kRpdoMap2] = values_[kRpdoMap3] = values_[kRpdoMap4] = 0;
  values_[kTpdo1CobId] = canopen::kTpdo1Function + node;
  values_[kTpdo1Type] = 1;
  values_[kTpdo1Count] = 1;
  values_[kTpdo1Map1] = 0x60410010;
  values_[kTpdo1Map2] = values_[kTpdo1Map3] = values_[kTpdo1Map4] = 0;
  values_[kTpdo2CobId] = kPdoInvalid | (canopen::kTpdo2Function + node);
  values_[kTpdo2Type] = 1;
  values_[kTpdo2Count] = 0;
  values_[kTpdo2Map1] = values_[kTpdo2Map2] = values_[kTpdo2Map3] = values_[kTpdo2Map4] = 0;
  if (application) {
    values_[kAbortConnection] = static_cast<std::uint32_t>(AbortConnectionOption::kFault);
    values_[kErrorCode] = 0;
    values_[kControlword] = 0;
    values_[kModes] = values_[kModesDisplay] = 0;
    values_[kInterpolationMantissa] = 1;
    values_[kInterpolationExponent] = static_cast<std::uint8_t>(-3);
    values_[kTargetVelocity] = 0;
    values_[kSupportedModes] = config_.supports_csv ? kSupportsPvAndCsv : kSupportsPv;
    power_ = PowerState::kSwitchOnDisabled;
    fault_needs_node_reset_ = false;
    last_controlword_ = 0;
    position_ = 0;
  }
  nmt_ = Nmt::kInitialising;
  boot_at_ns_ = now_ns + config_.boot_delay_ns;
  consumer_watching_ = false;
  rpdo_pending_ = false;
  syncs_ = 0;
  refresh_statusword();
}

canopen::NmtState Cia402DriveEmulator::nmt_state() const noexcept {
  switch (nmt_) {
    case Nmt::kInitialising: return canopen::NmtState::kBootUp;
    case Nmt::kPreOperational: return canopen::NmtState::kPreOperational;
    case Nmt::kOperational: return canopen::NmtState::kOperational;
    case Nmt::kStopped: return canopen::NmtState::kStopped;
  }
  return canopen::NmtState::kBootUp;
}

std::uint16_t Cia402DriveEmulator::statusword() const noexcept { return static_cast<std::uint16_t>(values_[kStatusword]); }
std::int8_t Cia402DriveEmulator::mode() const noexcept { return static_cast<std::int8_t>(values_[kModesDisplay]); }
std::int32_t Cia402DriveEmulator::target_velocity() const noexcept { return static_cast<std::int32_t>(values_[kTargetVelocity]); }
std::int32_t Cia402DriveEmulator::position() const noexcept { return static_cast<std::int32_t>(values_[kPositionActual]); }
std::uint16_t Cia402DriveEmulator::error_code() const noexcept { return static_cast<std::uint16_t>(values_[kErrorCode]); }

void Cia402DriveEmulator::refresh_statusword() noexcept {
  std::uint16_t word = statusword_bits(power_) | statusword::kRemote;
  const bool powered = power_ == PowerState::kReadyToSwitchOn || power_ == PowerState::kSwitchedOn ||
                       power_ == PowerState::kOperationEnabled || power_ == PowerState::kQuickStopActive;
  if (powered) word |= statusword::kVoltageEnabled;
  values_[kStatusword] = word;
}

void Cia402DriveEmulator::send(CanBus& bus, const CanFrame& frame) noexcept {
  if (!bus_silent_) bus.send(frame);
}

void Cia402DriveEmulator::emergency(std::uint16_t error_code) noexcept {
  if (emergency_count_ < pending_emergencies_.size()) pending_emergencies_[emergency_count_++] = error_code;
}

void Cia402DriveEmulator::enter_fault(std::uint16_t error_code, std::uint8_t error_register) noexcept {
  values_[kErrorCode] = error_code;
  values_[kErrorRegister] |= error_register;
  if (power_ != PowerState::kFault) power_ = PowerState::kFaultReactionActive;
  refresh_statusword();
  emergency(error_code);
}

void Cia402DriveEmulator::inject_fault(std::uint16_t error_code, bool needs_node_reset) noexcept {
  fault_needs_node_reset_ = needs_node_reset;
  enter_fault(error_code, kRegisterGeneric);
}

void Cia402DriveEmulator::obey_controlword(std::uint16_t command) noexcept {
  PowerState next = apply_controlword(power_, command, last_controlword_);
  if (power_ == PowerState::kFault && next != PowerState::kFault) {
    if (fault_needs_node_reset_) {
      next = PowerState::kFault;
    } else {
      values_[kErrorCode] = 0;
      values_[kErrorRegister] = 0;
      emergency(0x0000);  // error reset
    }
  }
  if (next == PowerState::kOperationEnabled && power_ != PowerState::kOperationEnabled && refuse_enable_) next = power_;
  power_ = next;
  last_controlword_ = command;
  values_[kControlword] = command;
  refresh_statusword();
}

void Cia402DriveEmulator::on_frame(const CanFrame& frame, CanBus& bus, std::int64_t now_ns) noexcept {
  if (bus_silent_ || nmt_ == Nmt::kInitialising) return;
  const auto cob = canopen::split_cob_id(frame);
  if (!cob) return;
  if (frame.id == canopen::kNmtFunction) {
    const auto request = canopen::decode_nmt(frame);
    if (!request || (request->node != canopen::kAllNodes && request->node != config_.node)) return;
    switch (request->command) {
      case canopen::NmtCommand::kStart: nmt_ = Nmt::kOperational; break;
      case canopen::NmtCommand::kStop: nmt_ = Nmt::kStopped; break;
      case canopen::NmtCommand::kEnterPreOperational: nmt_ = Nmt::kPreOperational; break;
      case canopen::NmtCommand::kResetNode: reset(true, now_ns); break;
      case canopen::NmtCommand::kResetCommunication: reset(false, now_ns); break;
    }
    return;
  }
  if (frame.id == canopen::kSyncFunction) {
    on_sync(bus);
    return;
  }
  const std::uint32_t consumer = values_[kConsumerEntry];
  const auto watched_node = static_cast<canopen::NodeId>(consumer >> 16 & 0x7Fu);
  if ((consumer & 0xFFFFu) != 0 && frame.id == canopen::kHeartbeatFunction + watched_node) {
    consumer_watching_ = true;  // monitoring begins with the first heartbeat
    master_heartbeat_ns_ = now_ns;
    return;
  }
  if (frame.id == canopen::kSdoRequestFunction + config_.node) {
    if (nmt_ != Nmt::kStopped) serve_sdo(frame, bus);
    return;
  }
  if ((values_[kRpdoCobId] & kPdoInvalid) == 0 && frame.id == (values_[kRpdoCobId] & kCanStandardIdMax)) receive_rpdo(frame);
}

void Cia402DriveEmulator::serve_sdo(const CanFrame& frame, CanBus& bus) noexcept {
  const canopen::SdoMessage request = canopen::decode_sdo(frame);
  canopen::SdoMessage reply{canopen::SdoKind::kAbort, request.object, 0, 4};
  switch (request.kind) {
    case canopen::SdoKind::kUploadRequest:
      if (const int slot = find_slot(request.object); slot >= 0) {
        reply = {canopen::SdoKind::kUploadResponse, request.object, values_[static_cast<std::size_t>(slot)], kObjects[slot].size_bytes};
      } else {
        reply.value = missing_object_abort(request.object);
      }
      break;
    case canopen::SdoKind::kDownloadRequest:
      reply.value = write_object(request.object, request.value, request.size_bytes);
      if (reply.value == 0) reply = {canopen::SdoKind::kDownloadResponse, request.object, 0, 0};
      break;
    case canopen::SdoKind::kAbort: return;  // the client gave up
    default: reply.value = sdo_abort::kUnknownCommand; break;
  }
  if (reply.kind == canopen::SdoKind::kAbort) ++sdo_aborts_;
  send(bus, canopen::encode_sdo(config_.node, false, reply));
}

std::uint32_t Cia402DriveEmulator::write_object(ObjectAddress object, std::uint32_t value, std::uint8_t size_bytes) noexcept {
  const int found = find_slot(object);
  if (found < 0) return missing_object_abort(object);
  const auto slot = static_cast<Slot>(found);
  const ObjectEntry& entry = kObjects[slot];
  if (!entry.writable) return sdo_abort::kReadOnly;
  if (size_bytes != 0 && size_bytes != entry.size_bytes) return sdo_abort::kLengthMismatch;
  value &= size_mask(entry.size_bytes);
  if (slot >= kRpdoCobId && slot <= kTpdo2Map4) return write_pdo_parameter(slot, value);
  switch (slot) {
    case kAbortConnection:
      if (value > static_cast<std::uint32_t>(AbortConnectionOption::kQuickStop)) return sdo_abort::kInvalidValue;
      break;
    case kModes: {
      const auto mode = static_cast<std::int8_t>(value);
      const bool csv = mode == static_cast<std::int8_t>(OperationMode::kCyclicSyncVelocity);
      if (mode != static_cast<std::int8_t>(OperationMode::kProfileVelocity) && !(csv && config_.supports_csv)) {
        return sdo_abort::kInvalidValue;
      }
      values_[kModesDisplay] = value;
      break;
    }
    case kControlword: obey_controlword(static_cast<std::uint16_t>(value)); return 0;
    case kConsumerEntry: consumer_watching_ = false; break;
    case kProducerHeartbeat: next_heartbeat_ns_ = now_ns_ + std::int64_t{value} * 1'000'000; break;
    default: break;
  }
  values_[slot] = value;
  return 0;
}

// CiA 301 §7.5.2.35-38: a PDO's mapping changes only while the PDO is invalid and its
// entry count is zero; a valid PDO's identifier does not change.
std::uint32_t Cia402DriveEmulator::write_pdo_parameter(Slot slot, std::uint32_t value) noexcept {
  const bool receive = slot <= kRpdoMap4;
  const Slot base = receive ? kRpdoCobId : (slot <= kTpdo1Map4 ? kTpdo1CobId : kTpdo2CobId);
  const auto cob_id = base, type = static_cast<Slot>(base + 1), count = static_cast<Slot>(base + 2);
  const auto first_map = static_cast<Slot>(base + 3);
  const bool valid = (values_[cob_id] & kPdoInvalid) == 0;
  if (slot == cob_id) {
    if (value & kPdoExtendedFrame) return sdo_abort::kInvalidValue;
    if (valid && (value & kPdoInvalid) == 0 && (value & kCanStandardIdMax) != (values_[cob_id] & kCanStandardIdMax)) {
      return sdo_abort::kInvalidValue;
    }
  } else if (slot == type) {
    const bool accepted = receive ? (value <= 240 || value >= 254) : (value >= 1 && value <= 240);
    if (!accepted) return sdo_abort::kInvalidValue;
  } else if (slot == count) {
    if (valid) return sdo_abort::kDeviceState;
    if (value > 4) return sdo_abort::kPdoTooLong;
    std::uint32_t bits = 0;
    for (std::uint32_t i = 0; i < value; ++i) {
      if (mapped_slot(values_[first_map + i]) < 0) return sdo_abort::kNotMappable;
      bits += values_[first_map + i] & 0xFFu;
    }
    if (bits > 64) return sdo_abort::kPdoTooLong;
  } else {
    if (valid || values_[count] != 0) return sdo_abort::kDeviceState;
    const int mapped = mapped_slot(value);
    if (mapped < 0 || (receive && !kObjects[mapped].writable)) return sdo_abort::kNotMappable;
  }
  values_[slot] = value;
  return 0;
}

void Cia402DriveEmulator::receive_rpdo(const CanFrame& frame) noexcept {
  if (nmt_ != Nmt::kOperational) return;
  std::size_t bytes = 0;
  for (std::uint32_t i = 0; i < values_[kRpdoCount]; ++i) bytes += (values_[kRpdoMap1 + i] & 0xFFu) / 8;
  if (frame.dlc < bytes) {
    emergency(kEmcyPdoLength);
    return;
  }
  latched_controlword_ = static_cast<std::uint16_t>(values_[kControlword]);
  latched_target_ = static_cast<std::int32_t>(values_[kTargetVelocity]);
  std::size_t offset = 0;
  for (std::uint32_t i = 0; i < values_[kRpdoCount]; ++i) {
    const int slot = mapped_slot(values_[kRpdoMap1 + i]);
    const std::uint8_t size = slot >= 0 ? kObjects[slot].size_bytes : 0;
    std::uint32_t value = 0;
    for (std::uint8_t b = 0; b < size; ++b) value |= std::uint32_t{frame.data[offset + b]} << (8 * b);
    if (slot == kControlword) latched_controlword_ = static_cast<std::uint16_t>(value);
    if (slot == kTargetVelocity) latched_target_ = static_cast<std::int32_t>(value);
    offset += size;
  }
  const std::uint32_t type = values_[kRpdoType];
  if (type >= 254) {
    apply_outputs();
  } else {
    rpdo_pending_ = true;
  }
}

void Cia402DriveEmulator::apply_outputs() noexcept {
  values_[kTargetVelocity] = static_cast<std::uint32_t>(latched_target_);
  obey_controlword(latched_controlword_);
}

void Cia402DriveEmulator::on_sync(CanBus& bus) noexcept {
  if (nmt_ != Nmt::kOperational) return;
  if (rpdo_pending_) {
    rpdo_pending_ = false;
    apply_outputs();
  }
  ++syncs_;
  for (const Slot cob_id : {kTpdo1CobId, kTpdo2CobId}) {
    const std::uint32_t type = values_[cob_id + 1];
    if ((values_[cob_id] & kPdoInvalid) == 0 && type >= 1 && type <= 240 && syncs_ % type == 0) send_tpdo(bus, cob_id);
  }
}

void Cia402DriveEmulator::send_tpdo(CanBus& bus, Slot cob_id) noexcept {
  if (tpdo_silent_) return;
  CanFrame frame;
  frame.id = values_[cob_id] & kCanStandardIdMax;
  std::size_t offset = 0;
  for (std::uint32_t i = 0; i < values_[cob_id + 2]; ++i) {
    const int slot = mapped_slot(values_[cob_id + 3 + i]);
    if (slot < 0) continue;
    const std::uint32_t value = values_[static_cast<std::size_t>(slot)];
    for (std::uint8_t b = 0; b < kObjects[slot].size_bytes && offset < kCanMaxDataBytes; ++b) {
      frame.data[offset++] = static_cast<std::uint8_t>(value >> (8 * b));
    }
  }
  frame.dlc = static_cast<std::uint8_t>(offset);
  send(bus, frame);
}

void Cia402DriveEmulator::update(CanBus& bus, std::int64_t now_ns) noexcept {
  const double dt_s = static_cast<double>(now_ns - last_update_ns_) * 1e-9;
  last_update_ns_ = now_ns_ = now_ns;

  if (nmt_ == Nmt::kInitialising && now_ns >= boot_at_ns_) {
    nmt_ = Nmt::kPreOperational;
    send(bus, canopen::heartbeat_frame(config_.node, canopen::NmtState::kBootUp));
    next_heartbeat_ns_ = now_ns + std::int64_t{values_[kProducerHeartbeat]} * 1'000'000;
  }
  if (nmt_ != Nmt::kInitialising) {
    for (std::size_t i = 0; i < emergency_count_; ++i) {
      send(bus, canopen::emergency_frame(config_.node, {pending_emergencies_[i], static_cast<std::uint8_t>(values_[kErrorRegister]), {}}));
    }
    emergency_count_ = 0;
    const std::uint32_t period_ms = values_[kProducerHeartbeat];
    if (period_ms != 0 && now_ns >= next_heartbeat_ns_) {
      if (!heartbeat_silent_) send(bus, canopen::heartbeat_frame(config_.node, nmt_state()));
      next_heartbeat_ns_ = now_ns + std::int64_t{period_ms} * 1'000'000;
    }
    const std::uint32_t consumer_ms = values_[kConsumerEntry] & 0xFFFFu;
    if (consumer_watching_ && consumer_ms != 0 && now_ns - master_heartbeat_ns_ > std::int64_t{consumer_ms} * 1'000'000) {
      consumer_watching_ = false;
      ++consumer_timeouts_;
      react_to_lost_master();
    }
  }

  if (power_ == PowerState::kFaultReactionActive) power_ = PowerState::kFault;
  const bool driving = power_ == PowerState::kOperationEnabled;
  const double target = driving ? static_cast<std::int32_t>(values_[kTargetVelocity]) : 0.0;
  if (dt_s > 0) {
    velocity_ += (target - velocity_) * (1 - std::exp(-dt_s / config_.motor_time_constant_s));
    position_ += velocity_ * counts_per_second_per_velocity_unit(config_.units) * dt_s;
  }
  // The quick-stop ramp ends in switch on disabled (quick stop option code 2).
  if (power_ == PowerState::kQuickStopActive && std::abs(velocity_) < 0.5) power_ = PowerState::kSwitchOnDisabled;
  values_[kVelocityActual] = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(velocity_)));
  values_[kPositionActual] = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(position_)));
  refresh_statusword();
}

void Cia402DriveEmulator::react_to_lost_master() noexcept {
  values_[kErrorRegister] |= kRegisterCommunication;
  switch (static_cast<AbortConnectionOption>(values_[kAbortConnection])) {
    case AbortConnectionOption::kNoAction: emergency(kEmcyHeartbeat); break;
    case AbortConnectionOption::kFault: enter_fault(kEmcyHeartbeat, kRegisterCommunication); break;
    case AbortConnectionOption::kDisableVoltage:
      emergency(kEmcyHeartbeat);
      if (power_ != PowerState::kFault && power_ != PowerState::kFaultReactionActive) power_ = PowerState::kSwitchOnDisabled;
      break;
    case AbortConnectionOption::kQuickStop:
      emergency(kEmcyHeartbeat);
      if (power_ == PowerState::kOperationEnabled) {
        power_ = PowerState::kQuickStopActive;
      } else if (power_ == PowerState::kReadyToSwitchOn || power_ == PowerState::kSwitchedOn) {
        power_ = PowerState::kSwitchOnDisabled;
      }
      break;
  }
  refresh_statusword();
}

void serve_drives(CanBus& bus, std::span<Cia402DriveEmulator> drives, std::int64_t now_ns) noexcept {
  CanFrame frame;
  while (bus.receive(frame)) {
    for (Cia402DriveEmulator& drive : drives) drive.on_frame(frame, bus, now_ns);
  }
  for (Cia402DriveEmulator& drive : drives) drive.update(bus, now_ns);
}

}  // namespace talus::drivers::cia402
