#pragma once
// Where a CAN bus is, as the command line and the robot's YAML name it:
//   socketcan:IF           a SocketCAN interface (can0)
//   slcan:PATH             an slcan adapter on a serial port or pseudo-terminal
//   slcan-tcp:HOST:PORT    an slcan byte stream over TCP (ser2net, the drive emulator);
//                          an IPv6 host in brackets, [::1]
//   virtual:NAME           the in-process bus of the simulator and the tests
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/can_bus.hpp"
#include "drivers/slcan_bus.hpp"
#include "drivers/socketcan_bus.hpp"

namespace talus::drivers {

class VirtualCanNetwork;

struct CanBusSpec {
  enum class Kind : std::uint8_t { kSocketCan, kSlcanSerial, kSlcanTcp, kVirtual };
  Kind kind = Kind::kVirtual;
  std::string target;  // interface, path, host or bus name
  std::uint16_t port = 0;
};

// Null with `error` saying what is wrong and what forms there are.
std::optional<CanBusSpec> parse_can_bus_spec(std::string_view text, std::string& error);

struct CanBusOptions {
  SlcanConfig slcan;
  SocketCanConfig socketcan;
  VirtualCanNetwork* network = nullptr;  // where virtual: buses live
  std::size_t virtual_ring_frames = 256;
};

// At start-up: opens the bus. Null with `error` on failure.
std::unique_ptr<CanBus> open_can_bus(const CanBusSpec& spec, const CanBusOptions& options, std::string& error);

}  // namespace talus::drivers
