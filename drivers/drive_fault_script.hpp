#pragma once
// Faults for emulated drives at given times, as a bench technician or a test scripts
// them: "5:2:fault=0x2310,8.5:1:heartbeat-silent,10:1:heartbeat-back" — seconds, node,
// what (fault[=CODE], sticky-fault[=CODE] which only an NMT reset node clears,
// heartbeat-silent, heartbeat-back, pdo-silent, pdo-back, refuse-enable, accept-enable,
// bus-silent, bus-back, power-cycle). Parsed at start-up; applied allocation-free as time passes.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/canopen_services.hpp"
#include "drivers/cia402_drive_emulator.hpp"

namespace talus::drivers::cia402 {

enum class DriveFaultAction : std::uint8_t {
  kFault, kStickyFault, kHeartbeatSilent, kHeartbeatBack, kPdoSilent, kPdoBack, kRefuseEnable, kAcceptEnable,
  kBusSilent, kBusBack, kPowerCycle,
};
std::string_view to_string(DriveFaultAction action) noexcept;

struct DriveFault {
  std::int64_t at_ns = 0;
  canopen::NodeId node = 1;
  DriveFaultAction action = DriveFaultAction::kFault;
  std::uint16_t error_code = 0x1000;  // generic error, unless the script gives one
};

// In time order; nullopt with `error` naming the item that is wrong, a node not among
// `nodes` (the drives there are) included.
std::optional<std::vector<DriveFault>> parse_drive_faults(std::string_view text, std::span<const canopen::NodeId> nodes,
                                                          std::string& error);

class DriveFaultScript {
 public:
  explicit DriveFaultScript(std::vector<DriveFault> faults) : faults_(std::move(faults)) {}
  // Applies every fault due by `now_ns` to the drive with its node (`drives` holds the
  // nodes the script was parsed for); returns how many.
  std::size_t apply_due(std::int64_t now_ns, std::span<Cia402DriveEmulator> drives) noexcept;

 private:
  std::vector<DriveFault> faults_;
  std::size_t next_ = 0;
};

}  // namespace talus::drivers::cia402
