#include "drivers/udp_sink.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace talus::drivers {

std::unique_ptr<UdpSink> UdpSink::open(const std::string& destination, std::string& error) {
  const std::size_t colon = destination.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == destination.size()) {
    error = "'" + destination + "': expected HOST:PORT";
    return nullptr;
  }
  const std::string host = destination.substr(0, colon), port = destination.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    error = "'" + destination + "': " + gai_strerror(rc);
    return nullptr;
  }
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const bool connected = fd >= 0 && connect(fd, found->ai_addr, found->ai_addrlen) == 0;
  freeaddrinfo(found);
  if (!connected) {
    error = "'" + destination + "': " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return nullptr;
  }
  return std::unique_ptr<UdpSink>(new UdpSink(fd));
}

UdpSink::~UdpSink() { close(fd_); }

void UdpSink::send(const rt::TaskContext&, std::span<const std::byte> bytes) {
  if (::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size())) {
    ++counters_.sent;
  } else if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) {
    ++counters_.dropped;
  } else if (errno == ECONNREFUSED) {
    ++counters_.refused;  // the datagram before this one found no listener
  } else {
    ++counters_.errors;
  }
}

}  // namespace talus::drivers
