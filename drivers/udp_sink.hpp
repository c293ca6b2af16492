#pragma once
// Datagrams to one peer over UDP (the legged controller's body velocity port): a
// non-blocking, connected socket, so send() never waits and the kernel reports a peer that
// is not listening (ICMP port unreachable) on a later send. A datagram the socket will not
// take now is dropped and counted: the next period sends a fresh one.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "rt/output_port.hpp"

namespace talus::drivers {

struct UdpSinkCounters {
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;   // the socket buffer was full
  std::uint64_t refused = 0;   // the peer's port was closed (reported by the kernel)
  std::uint64_t errors = 0;    // any other failure
};

class UdpSink final : public rt::LiveSink {
 public:
  // "HOST:PORT" (IPv4 or a name). Null with `error` naming what failed.
  static std::unique_ptr<UdpSink> open(const std::string& destination, std::string& error);
  ~UdpSink() override;
  UdpSink(const UdpSink&) = delete;
  UdpSink& operator=(const UdpSink&) = delete;

  void send(const rt::TaskContext& context, std::span<const std::byte> bytes) override;
  const UdpSinkCounters& counters() const noexcept { return counters_; }

 private:
  explicit UdpSink(int fd) : fd_(fd) {}
  int fd_;
  UdpSinkCounters counters_;
};

}  // namespace talus::drivers
