#pragma once
// What the CiA 402 master is told about its bus and each drive, from the robot's YAML
// (platform/config parses it; defaults here are what a YAML may leave out).
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/canopen_services.hpp"
#include "drivers/drive_units.hpp"
#include "drivers/sdo_client.hpp"

namespace talus::drivers::cia402 {

enum class OperationMode : std::int8_t { kProfileVelocity = 3, kCyclicSyncVelocity = 9 };

// 0x6007: what a drive does by itself when its heartbeat consumer loses the master.
enum class AbortConnectionOption : std::int16_t { kNoAction = 0, kFault = 1, kDisableVoltage = 2, kQuickStop = 3 };

struct DriveConfig {
  std::string name;  // "left", "front_right": for messages
  canopen::NodeId node = 1;
  OperationMode mode = OperationMode::kCyclicSyncVelocity;
  DriveUnits units;
  std::uint16_t heartbeat_period_ms = 50;    // the drive's producer (0x1017)
  std::uint16_t heartbeat_timeout_ms = 150;  // Talus calls the drive lost after this
  std::uint16_t master_timeout_ms = 300;     // the drive's consumer of Talus's heartbeat (0x1016)
  AbortConnectionOption on_master_lost = AbortConnectionOption::kQuickStop;  // 0x6007
};

struct MasterConfig {
  canopen::NodeId master_node = 127;  // Talus's own heartbeat: 0x700 + this
  std::uint16_t master_heartbeat_period_ms = 100;
  std::int64_t period_ns = 10'000'000;       // SYNC and RPDOs: the control rate
  std::int64_t boot_timeout_ns = 2'000'000'000;  // reset to boot-up, start to first heartbeat
  std::uint32_t boot_attempts = 3;            // NMT reset communication sent at most this often
  canopen::SdoClientConfig sdo;
  std::int64_t enable_timeout_ns = 500'000'000;  // per attempt to reach operation enabled
  std::uint32_t enable_attempts = 3;
  std::uint32_t fault_resets = 3;  // fault-reset edges, one per enable timeout, before an NMT reset
  std::uint32_t node_resets = 1;   // NMT reset node (some drives need it to leave a fault)
  std::int64_t stable_enabled_ns = 5'000'000'000;  // enabled this long: the retries count afresh
  // Bus-off: ask the transport to restart the controller after this long, then after
  // twice as long each time, at most bus_off_restarts times (0: leave it to the transport).
  std::int64_t bus_off_restart_ns = 100'000'000;
  std::uint32_t bus_off_restarts = 5;
  std::vector<DriveConfig> drives;
};

}  // namespace talus::drivers::cia402
