#pragma once
// A CiA 402 velocity drive on a CAN bus, for the simulator, the tests and bench work
// without hardware: NMT (boot-up after a boot delay, start, stop, pre-operational, both
// resets), an expedited SDO server for the objects Talus uses, RPDO 1 and TPDO 1-2 with
// dynamic mapping and CiA 301's rules for changing it, SYNC, heartbeat producer and
// consumer with the abort-connection option (0x6007), EMCY, the power state machine, and
// a first-order motor. Faults are injected: a fault with its error code (optionally one
// only an NMT reset node clears), heartbeat silence, TPDO silence, refusal to enable, bus
// silence.
//
// It runs on the caller's clock: frames in through on_frame(), time through update().
// Allocation-free after construction. Its limits, stated where a real drive would do
// more: TPDOs are synchronous only (transmission types 1-240), profile velocity mode
// follows the target with the same first-order motor as cyclic synchronous velocity.
#include <array>
#include <cstdint>
#include <span>

#include "drivers/can_bus.hpp"
#include "drivers/canopen_services.hpp"
#include "drivers/cia402_config.hpp"
#include "drivers/cia402_power_state.hpp"
#include "drivers/drive_units.hpp"
#include "drivers/sdo_codec.hpp"

namespace talus::drivers::cia402 {

struct DriveEmulatorConfig {
  canopen::NodeId node = 1;
  DriveUnits units;               // how it counts: position counts per velocity unit
  double motor_time_constant_s = 0.05;
  std::int64_t boot_delay_ns = 20'000'000;  // power-on or reset to boot-up
  bool supports_csv = true;  // false: profile velocity only (writing mode 9 is refused)
};

class Cia402DriveEmulator {
 public:
  explicit Cia402DriveEmulator(const DriveEmulatorConfig& config) noexcept;

  // Power applied: the drive boots (boot-up after the boot delay).
  void power_on(std::int64_t now_ns) noexcept;
  // A frame on the bus (any node's: it keeps what is its own). Replies go to `bus`.
  void on_frame(const CanFrame& frame, CanBus& bus, std::int64_t now_ns) noexcept;
  // The passage of time: boot-up, heartbeats produced and consumed, fault reaction,
  // quick-stop ramp, the motor.
  void update(CanBus& bus, std::int64_t now_ns) noexcept;

  // Fault injection.
  // A drive fault with this EMCY error code (0x2310 overcurrent, 0x3210 overvoltage...);
  // `needs_node_reset`: fault reset edges do not clear it, an NMT reset node does.
  void inject_fault(std::uint16_t error_code, bool needs_node_reset = false) noexcept;
  void set_heartbeat_silent(bool silent) noexcept { heartbeat_silent_ = silent; }
  void set_refuse_enable(bool refuse) noexcept { refuse_enable_ = refuse; }
  // Keeps its heartbeat but sends no TPDO: a PDO configuration lost.
  void set_tpdo_silent(bool silent) noexcept { tpdo_silent_ = silent; }
  // Neither hears nor sends: a cut cable. Its own timers keep running.
  void set_bus_silent(bool silent) noexcept { bus_silent_ = silent; }

  canopen::NodeId node() const noexcept { return config_.node; }
  bool booted() const noexcept { return nmt_ != Nmt::kInitialising; }
  canopen::NmtState nmt_state() const noexcept;
  PowerState power_state() const noexcept { return power_; }
  std::uint16_t statusword() const noexcept;
  std::int8_t mode() const noexcept;
  std::int32_t target_velocity() const noexcept;  // as applied (after SYNC for synchronous RPDOs)
  double velocity() const noexcept { return velocity_; }  // drive units
  std::int32_t position() const noexcept;
  std::uint16_t error_code() const noexcept;
  // Master heartbeats it has judged lost (0x1016), SDO aborts it sent.
  std::uint32_t consumer_timeouts() const noexcept { return consumer_timeouts_; }
  std::uint32_t sdo_aborts() const noexcept { return sdo_aborts_; }

  // The object dictionary's entries, by slot; public for the table in the .cpp.
  enum Slot : std::uint8_t {
    kDeviceType, kErrorRegister, kProducerHeartbeat, kConsumerCount, kConsumerEntry,
    kRpdoCobId, kRpdoType, kRpdoCount, kRpdoMap1, kRpdoMap2, kRpdoMap3, kRpdoMap4,
    kTpdo1CobId, kTpdo1Type, kTpdo1Count, kTpdo1Map1, kTpdo1Map2, kTpdo1Map3, kTpdo1Map4,
    kTpdo2CobId, kTpdo2Type, kTpdo2Count, kTpdo2Map1, kTpdo2Map2, kTpdo2Map3, kTpdo2Map4,
    kAbortConnection, kErrorCode, kControlword, kStatusword, kModes, kModesDisplay,
    kPositionActual, kVelocityActual, kInterpolationMantissa, kInterpolationExponent,
    kTargetVelocity, kSupportedModes, kSlotCount
  };

 private:
  enum class Nmt : std::uint8_t { kInitialising, kPreOperational, kOperational, kStopped };

  void reset(bool application, std::int64_t now_ns) noexcept;
  void send(CanBus& bus, const CanFrame& frame) noexcept;
  void serve_sdo(const CanFrame& frame, CanBus& bus) noexcept;
  std::uint32_t write_object(canopen::ObjectAddress object, std::uint32_t value, std::uint8_t size_bytes) noexcept;
  std::uint32_t write_pdo_parameter(Slot slot, std::uint32_t value) noexcept;
  void receive_rpdo(const CanFrame& frame) noexcept;
  void on_sync(CanBus& bus) noexcept;
  // A TPDO's parameters are the four slots from its COB-ID: type, count, mapping.
  void send_tpdo(CanBus& bus, Slot cob_id) noexcept;
  void obey_controlword(std::uint16_t command) noexcept;
  void react_to_lost_master() noexcept;  // 0x6007
  void apply_outputs() noexcept;  // the latched RPDO values take effect
  void enter_fault(std::uint16_t error_code, std::uint8_t error_register) noexcept;
  void emergency(std::uint16_t error_code) noexcept;
  void refresh_statusword() noexcept;

  DriveEmulatorConfig config_;
  std::array<std::uint32_t, kSlotCount> values_{};
  Nmt nmt_ = Nmt::kInitialising;
  PowerState power_ = PowerState::kSwitchOnDisabled;
  std::uint16_t last_controlword_ = 0;
  std::uint16_t latched_controlword_ = 0;
  std::int32_t latched_target_ = 0;
  bool rpdo_pending_ = false;  // a synchronous RPDO waiting for SYNC
  std::uint32_t syncs_ = 0;

  std::int64_t now_ns_ = 0, last_update_ns_ = 0, boot_at_ns_ = 0, next_heartbeat_ns_ = 0;
  bool consumer_watching_ = false;
  std::int64_t master_heartbeat_ns_ = 0;
  double velocity_ = 0, position_ = 0;

  bool heartbeat_silent_ = false, refuse_enable_ = false, bus_silent_ = false, tpdo_silent_ = false;
  bool fault_needs_node_reset_ = false;
  std::array<std::uint16_t, 4> pending_emergencies_{};  // EMCYs the next update() sends
  std::size_t emergency_count_ = 0;
  std::uint32_t consumer_timeouts_ = 0, sdo_aborts_ = 0;
};

// A rack of emulated drives behind one bus endpoint (the simulator's, or a tools/
// program's slcan adapter): every received frame to every drive, then time to each.
void serve_drives(CanBus& bus, std::span<Cia402DriveEmulator> drives, std::int64_t now_ns) noexcept;

}  // namespace talus::drivers::cia402
