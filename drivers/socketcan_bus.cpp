#include "drivers/socketcan_bus.hpp"

#include "drivers/can_restart_request.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/netlink.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace talus::drivers {

CanErrorReport decode_can_error_frame(std::uint32_t can_id, std::span<const std::uint8_t, 8> data) noexcept {
  CanErrorReport r;
  r.bus_off = (can_id & CAN_ERR_BUSOFF) != 0;
  r.restarted = (can_id & CAN_ERR_RESTARTED) != 0;
  if (can_id & CAN_ERR_CRTL) {
    r.controller_problem = true;
    const std::uint8_t c = data[1];
    r.error_passive = (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    r.error_warning = (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
    r.back_to_active = (c & CAN_ERR_CRTL_ACTIVE) != 0;
  }
  return r;
}

CanBusState next_bus_state(CanBusState state, const CanErrorReport& r) noexcept {
  if (r.bus_off) return CanBusState::kBusOff;
  if (r.restarted || r.back_to_active) return CanBusState::kErrorActive;
  if (r.error_passive) return CanBusState::kErrorPassive;
  if (r.error_warning && state != CanBusState::kErrorPassive) return CanBusState::kErrorWarning;
  return state;
}

std::unique_ptr<SocketCanBus> SocketCanBus::open(const std::string& interface, const SocketCanConfig& config,
                                                 std::string& error) {
  const std::string name = "socketcan:" + interface;
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    error = name + ": an interface name is 1 to " + std::to_string(IFNAMSIZ - 1) + " characters";
    return nullptr;
  }
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    if (errno == EAFNOSUPPORT) {
      error = name + ": this kernel has no CAN support (socket(AF_CAN) failed: " + std::strerror(errno) +
              "); load the can and can_raw modules, or use an slcan adapter (slcan:/dev/ttyACM0, "
              "slcan-tcp:HOST:PORT) or the in-process bus (virtual:NAME)";
    } else {
      error = name + ": cannot create a CAN socket: " + std::strerror(errno);
    }
    return nullptr;
  }
  std::unique_ptr<SocketCanBus> bus(new SocketCanBus(fd, name));
  ifreq request{};
  std::memcpy(request.ifr_name, interface.c_str(), interface.size() + 1);
  if (ioctl(fd, SIOCGIFINDEX, &request) != 0) {
    error = name + ": no such CAN interface (" + std::strerror(errno) + "); `ip link` lists them";
    return nullptr;
  }
  std::vector<can_filter> filters;
  for (const CanFilter& f : config.filters) {
    // The format flag is in the mask too: a standard filter passes no extended frame.
    filters.push_back({f.id | (f.extended ? CAN_EFF_FLAG : 0), f.mask | CAN_EFF_FLAG});
  }
  if (!filters.empty() && setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                                     static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
    error = name + ": cannot set the receive filters: " + std::strerror(errno);
    return nullptr;
  }
  const can_err_mask_t errors = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  const int on = 1;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0 ||
      setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0) {
    error = name + ": cannot ask for error frames and receive times: " + std::strerror(errno);
    return nullptr;
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = request.ifr_ifindex;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    error = name + ": cannot bind: " + std::strerror(errno);
    return nullptr;
  }
  bus->ifindex_ = request.ifr_ifindex;
  bus->netlink_fd_ = socket(AF_NETLINK, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, NETLINK_ROUTE);
  return bus;
}

SocketCanBus::~SocketCanBus() {
  ::close(fd_);
  if (netlink_fd_ >= 0) ::close(netlink_fd_);
}

// The kernel handles a route request within send(), so its acknowledgement is waiting
// when send() returns.
bool SocketCanBus::request_restart() noexcept {
  std::array<std::byte, kCanRestartRequestBytes> request{};
  const std::size_t n = build_can_restart_request(ifindex_, ++netlink_sequence_, request);
  if (netlink_fd_ < 0 || ::send(netlink_fd_, request.data(), n, 0) != static_cast<ssize_t>(n)) {
    ++counters_.transport_errors;
    return false;
  }
  std::array<std::byte, 256> answer{};
  const ssize_t got = recv(netlink_fd_, answer.data(), answer.size(), MSG_DONTWAIT);
  if (got <= 0 || parse_netlink_ack({answer.data(), static_cast<std::size_t>(got)}) != 0) {
    ++counters_.transport_errors;
    return false;
  }
  return true;
}

CanSendResult SocketCanBus::send(const CanFrame& frame) noexcept {
  if (!frame.valid()) {
    ++counters_.invalid_frames;
    return CanSendResult::kInvalid;
  }
  can_frame out{};
  out.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0) | (frame.remote ? CAN_RTR_FLAG : 0);
  out.len = frame.dlc;
  if (!frame.remote) std::memcpy(out.data, frame.data.data(), frame.dlc);
  const ssize_t n = write(fd_, &out, sizeof out);
  if (n == static_cast<ssize_t>(sizeof out)) {
    ++counters_.sent;
    return CanSendResult::kSent;
  }
  if (n < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++counters_.back_pressure_drops;
    return CanSendResult::kBackPressure;
  }
  ++counters_.transport_errors;
  return CanSendResult::kError;
}

bool SocketCanBus::receive(CanFrame& frame) noexcept {
  for (;;) {
    can_frame in{};
    iovec vector{&in, sizeof in};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr message{};
    message.msg_iov = &vector;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const ssize_t n = recvmsg(fd_, &message, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) ++counters_.transport_errors;
      return false;
    }
    if (n != static_cast<ssize_t>(sizeof in) || in.len > kCanMaxDataBytes) {
      ++counters_.malformed;
      continue;
    }
    if (in.can_id & CAN_ERR_FLAG) {
      ++counters_.error_frames;
      const CanErrorReport report = decode_can_error_frame(in.can_id, std::span<const std::uint8_t, 8>(in.data));
      if (report.bus_off && state_ != CanBusState::kBusOff) ++counters_.bus_off_events;
      if (report.restarted) ++counters_.restarts;
      state_ = next_bus_state(state_, report);
      continue;
    }
    frame = {};
    frame.extended = (in.can_id & CAN_EFF_FLAG) != 0;
    frame.remote = (in.can_id & CAN_RTR_FLAG) != 0;
    frame.id = in.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.dlc = in.len;
    if (!frame.remote) std::memcpy(frame.data.data(), in.data, in.len);
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
        timespec t{};
        std::memcpy(&t, CMSG_DATA(c), sizeof t);
        frame.stamp_ns = static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
      }
    }
    ++counters_.received;
    return true;
  }
}

}  // namespace talus::drivers
