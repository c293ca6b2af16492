#include "drivers/can_restart_request.hpp"

#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <sys/socket.h>

#include <cstring>

namespace talus::drivers {
namespace {

// Appends an attribute header (its payload follows) and returns where it starts.
std::size_t begin_attribute(std::span<std::byte> out, std::size_t& used, unsigned short type) noexcept {
  const std::size_t at = used;
  rtattr header{};
  header.rta_type = type;
  std::memcpy(out.data() + at, &header, sizeof header);
  used += RTA_LENGTH(0);
  return at;
}

void end_attribute(std::span<std::byte> out, std::size_t used, std::size_t at) noexcept {
  const auto length = static_cast<unsigned short>(used - at);
  std::memcpy(out.data() + at + offsetof(rtattr, rta_len), &length, sizeof length);
}

}  // namespace

std::size_t build_can_restart_request(int ifindex, std::uint32_t sequence, std::span<std::byte> out) noexcept {
  if (out.size() < kCanRestartRequestBytes) return 0;
  std::memset(out.data(), 0, kCanRestartRequestBytes);
  std::size_t used = NLMSG_LENGTH(sizeof(ifinfomsg));
  ifinfomsg link{};
  link.ifi_family = AF_UNSPEC;
  link.ifi_index = ifindex;
  std::memcpy(out.data() + NLMSG_HDRLEN, &link, sizeof link);

  const std::size_t info = begin_attribute(out, used, IFLA_LINKINFO);
  const std::size_t kind = begin_attribute(out, used, IFLA_INFO_KIND);
  std::memcpy(out.data() + used, "can", 4);
  used += 4;
  end_attribute(out, used, kind);
  const std::size_t data = begin_attribute(out, used, IFLA_INFO_DATA);
  const std::size_t restart = begin_attribute(out, used, IFLA_CAN_RESTART);
  const std::uint32_t one = 1;
  std::memcpy(out.data() + used, &one, sizeof one);
  used += sizeof one;
  end_attribute(out, used, restart);
  end_attribute(out, used, data);
  end_attribute(out, used, info);

  nlmsghdr header{};
  header.nlmsg_len = static_cast<std::uint32_t>(used);
  header.nlmsg_type = RTM_NEWLINK;
  header.nlmsg_flags = NLM_F_REQUEST | NLM_F_ACK;
  header.nlmsg_seq = sequence;
  std::memcpy(out.data(), &header, sizeof header);
  return used;
}

int parse_netlink_ack(std::span<const std::byte> bytes) noexcept {
  nlmsghdr header{};
  if (bytes.size() < NLMSG_LENGTH(sizeof(nlmsgerr))) return 1;
  std::memcpy(&header, bytes.data(), sizeof header);
  if (header.nlmsg_type != NLMSG_ERROR) return 1;
  nlmsgerr answer{};
  std::memcpy(&answer, bytes.data() + NLMSG_HDRLEN, sizeof answer);
  return answer.error <= 0 ? answer.error : 1;  // the kernel sends 0 or -errno
}

}  // namespace talus::drivers
