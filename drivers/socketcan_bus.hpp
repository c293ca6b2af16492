#pragma once
// A CAN bus through Linux SocketCAN (a raw CAN_RAW socket on can0, vcan0, ...): receive
// filters, the controller's error frames, kernel receive timestamps.
//
// Error frames (CAN_RAW_ERR_FILTER) say when the controller goes error-warning,
// error-passive or bus-off and when it was restarted; state() follows them and the health
// monitor reads it. A restart comes from the kernel as configured on the interface
// (`ip link set can0 type can restart-ms 100`), or sooner when the master asks for one
// (request_restart(): the rtnetlink request `ip link set can0 type can restart` makes,
// honoured for a process with CAP_NET_ADMIN).
//
// A full transmit queue (ENOBUFS, or EAGAIN on the non-blocking socket) is back-pressure:
// the frame is dropped and counted, never queued behind newer ones.
//
// On a kernel without CAN (socket(AF_CAN) fails with EAFNOSUPPORT) open() says so and
// suggests the slcan and virtual transports.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/can_bus.hpp"

namespace talus::drivers {

struct CanFilter {
  std::uint32_t id = 0, mask = 0;  // a frame passes when (frame id & mask) == (id & mask)
  bool extended = false;
};

struct SocketCanConfig {
  std::vector<CanFilter> filters;  // none: every frame
};

// What one error frame reports (linux/can/error.h), as far as Talus acts on it.
struct CanErrorReport {
  bool bus_off = false, restarted = false;
  bool error_passive = false, error_warning = false, back_to_active = false;
  bool controller_problem = false;  // any controller report, overflows included
};
CanErrorReport decode_can_error_frame(std::uint32_t can_id, std::span<const std::uint8_t, 8> data) noexcept;
// The state after `report`, from `state`.
CanBusState next_bus_state(CanBusState state, const CanErrorReport& report) noexcept;

class SocketCanBus final : public CanBus {
 public:
  static std::unique_ptr<SocketCanBus> open(const std::string& interface, const SocketCanConfig& config,
                                            std::string& error);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  CanSendResult send(const CanFrame& frame) noexcept override;
  bool receive(CanFrame& frame) noexcept override;
  CanBusState state() const noexcept override { return state_; }
  CanBusCounters counters() const noexcept override { return counters_; }
  std::string_view name() const noexcept override { return name_; }
  bool request_restart() noexcept override;
  int fd() const noexcept { return fd_; }

 private:
  SocketCanBus(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

  int fd_;
  int ifindex_ = 0;
  int netlink_fd_ = -1;  // opened with the bus: a restart request allocates nothing
  std::uint32_t netlink_sequence_ = 0;
  std::string name_;
  CanBusState state_ = CanBusState::kErrorActive;
  CanBusCounters counters_;
};

}  // namespace talus::drivers
