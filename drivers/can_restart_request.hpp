#pragma once
// The rtnetlink request `ip link set IF type can restart` sends: RTM_NEWLINK for the
// interface with IFLA_LINKINFO { IFLA_INFO_KIND "can", IFLA_INFO_DATA { IFLA_CAN_RESTART
// = 1 } }, asking the kernel to take a bus-off controller back to error-active now rather
// than after its restart-ms. The kernel honours it only for a process with CAP_NET_ADMIN.
#include <cstddef>
#include <cstdint>
#include <span>

namespace talus::drivers {

inline constexpr std::size_t kCanRestartRequestBytes = 56;

// The request's bytes into `out` (at least kCanRestartRequestBytes); its length.
std::size_t build_can_restart_request(int ifindex, std::uint32_t sequence, std::span<std::byte> out) noexcept;
// The kernel's answer to it: 0 when done, else the negative errno it carries; 1 when
// `bytes` is not a netlink acknowledgement (or carries a positive error, which none does).
int parse_netlink_ack(std::span<const std::byte> bytes) noexcept;

}  // namespace talus::drivers
