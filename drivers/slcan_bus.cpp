#include "drivers/slcan_bus.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>

namespace talus::drivers {
namespace {

constexpr std::uint32_t kBitrates[] = {10'000, 20'000, 50'000, 100'000, 125'000, 250'000, 500'000, 800'000, 1'000'000};

std::string describe_errno(const std::string& what) { return what + ": " + std::strerror(errno); }

bool set_non_blocking(int fd) {
  const int flags = fcntl(fd, F_GETFL);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

}  // namespace

int slcan_bitrate_code(std::uint32_t bitrate) noexcept {
  for (int i = 0; i < static_cast<int>(std::size(kBitrates)); ++i) {
    if (kBitrates[i] == bitrate) return i;
  }
  return -1;
}

SlcanBus::SlcanBus(int fd, std::string name, const SlcanConfig& config)
    : fd_(fd), name_(std::move(name)), config_(config), ring_(config.receive_ring_frames) {
  struct stat status{};
  is_socket_ = fstat(fd, &status) == 0 && S_ISSOCK(status.st_mode);
}

ssize_t SlcanBus::write_some(const char* bytes, std::size_t n) noexcept {
  // A socket whose other end has gone must fail the write, not raise SIGPIPE.
  return is_socket_ ? ::send(fd_, bytes, n, MSG_NOSIGNAL) : ::write(fd_, bytes, n);
}

SlcanBus::~SlcanBus() {
  if (fd_ >= 0 && !config_.adapter_end) {
    // Leave the adapter closed, as found by the next user.
    const char close_channel[] = "C\r";
    [[maybe_unused]] const ssize_t n = write_some(close_channel, 2);
  }
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<SlcanBus> SlcanBus::adopt(int fd, std::string name, const SlcanConfig& config, std::string& error) {
  if (slcan_bitrate_code(config.bitrate) < 0) {
    error = name + ": slcan has no bit rate " + std::to_string(config.bitrate) +
            " (10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000)";
    ::close(fd);
    return nullptr;
  }
  if (!set_non_blocking(fd)) {
    error = describe_errno(name);
    ::close(fd);
    return nullptr;
  }
  std::unique_ptr<SlcanBus> bus(new SlcanBus(fd, std::move(name), config));
  if (!bus->start(error)) return nullptr;
  return bus;
}

std::unique_ptr<SlcanBus> SlcanBus::open_serial(const std::string& path, const SlcanConfig& config,
                                                std::string& error) {
  const std::string name = "slcan:" + path;
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = describe_errno(name + ": cannot open " + path);
    return nullptr;
  }
  // Raw bytes both ways: a terminal's line discipline would turn each '\r' into '\n'.
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    error = describe_errno(name + ": not a serial port or terminal");
    ::close(fd);
    return nullptr;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  cfsetspeed(&tio, B115200);  // USB adapters ignore it; a real UART adapter needs some rate
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    error = describe_errno(name + ": cannot set raw mode");
    ::close(fd);
    return nullptr;
  }
  return adopt(fd, name, config, error);
}

std::unique_ptr<SlcanBus> SlcanBus::open_tcp(const std::string& host, std::uint16_t port, const SlcanConfig& config,
                                             std::string& error) {
  const std::string name = "slcan-tcp:" + host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0) {
    error = name + ": cannot resolve " + host + ": " + gai_strerror(rc);
    return nullptr;
  }
  int fd = -1;
  std::string last_error = name + ": no address for " + host;
  for (const addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    if (connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      last_error = describe_errno(name + ": cannot connect");
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) {
    error = last_error;
    return nullptr;
  }
  // Each frame is its own small write, due now: no Nagle batching behind an ACK.
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return adopt(fd, name, config, error);
}

bool SlcanBus::start(std::string& error) {
  if (config_.adapter_end) return true;
  char commands[] = "C\rS6\rO\r";
  commands[3] = static_cast<char>('0' + slcan_bitrate_code(config_.bitrate));
  std::size_t written = 0;
  while (written < sizeof commands - 1) {
    const ssize_t n = write_some(commands + written, sizeof commands - 1 - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = describe_errno(name_ + ": cannot write the open commands");
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

bool SlcanBus::flush() noexcept {
  while (pending_from_ < pending_to_) {
    const ssize_t n = write_some(pending_.data() + pending_from_, pending_to_ - pending_from_);
    if (n > 0) {
      pending_from_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) ++counters_.transport_errors;
    return false;
  }
  pending_from_ = pending_to_ = 0;
  return true;
}

CanSendResult SlcanBus::send(const CanFrame& frame) noexcept {
  if (stream_ended_) return CanSendResult::kError;
  if (!flush()) {
    ++counters_.back_pressure_drops;
    return CanSendResult::kBackPressure;
  }
  const std::size_t n = encode_slcan(frame, pending_);
  if (n == 0) {
    ++counters_.invalid_frames;
    return CanSendResult::kInvalid;
  }
  pending_to_ = n;
  const std::uint64_t errors_before = counters_.transport_errors;
  flush();  // what the stream did not take now goes out before the next frame
  if (counters_.transport_errors != errors_before) {
    pending_from_ = pending_to_ = 0;
    return CanSendResult::kError;
  }
  ++counters_.sent;
  return CanSendResult::kSent;
}

CanBusState SlcanBus::state() const noexcept {
  // As the adapter's last status flags say (Lawicel's flags have no bus-off).
  const std::uint8_t flags = slcan_.last_status_flags;
  return flags & kSlcanStatusErrorPassive   ? CanBusState::kErrorPassive
         : flags & kSlcanStatusErrorWarning ? CanBusState::kErrorWarning
                                            : CanBusState::kErrorActive;
}

void SlcanBus::on_event(const SlcanEvent& event) noexcept {
  using Kind = SlcanEvent::Kind;
  slcan_.garbage_bytes += event.garbage_bytes;
  // Garbage before a frame or a refusal is one malformed item; a malformed line is one too.
  if (event.garbage_bytes > 0 && event.kind != Kind::kMalformed) ++counters_.malformed;
  switch (event.kind) {
    case Kind::kFrame:
      if (!ring_.push(event.frame)) ++counters_.receive_overflows;
      if (config_.adapter_end) answer(event.frame.extended ? "Z\r" : "z\r");
      return;
    case Kind::kAck: ++slcan_.acks; return;
    case Kind::kNack: ++slcan_.refusals; return;
    case Kind::kTransmitAck: ++slcan_.transmit_acks; return;
    case Kind::kStatus:
      slcan_.last_status_flags = event.status_flags;
      return;
    case Kind::kOtherLine:
      ++slcan_.other_lines;
      if (config_.adapter_end) answer("\r");  // C, Sn, O, V...: done
      return;
    case Kind::kMalformed:
      ++counters_.malformed;
      if (config_.adapter_end) answer("\a");
      return;
  }
}

void SlcanBus::answer(std::string_view reply) noexcept {
  if (!flush() || reply.size() > pending_.size()) {
    ++counters_.back_pressure_drops;
    return;
  }
  std::copy(reply.begin(), reply.end(), pending_.begin());
  pending_to_ = reply.size();
  flush();
}

void SlcanBus::read_available() noexcept {
  // The shortest frame line, "t1230\r": a read of k * 6 bytes makes at most k frames, plus
  // one the decoder held the start of. Reading no more than the ring has room for loses
  // nothing to it; the rest waits in the stream.
  constexpr std::size_t kShortestFrameLine = 6;
  char buffer[512];
  while (!stream_ended_ && ring_.room() > 1) {
    const std::size_t room = std::min(sizeof buffer, (ring_.room() - 1) * kShortestFrameLine);
    const ssize_t n = read(fd_, buffer, room);
    if (n > 0) {
      decoder_.feed(std::span<const char>(buffer, static_cast<std::size_t>(n)),
                    [this](const SlcanEvent& event) { on_event(event); });
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    // The other end closed (0 on a socket, EIO on a terminal whose other side went away).
    stream_ended_ = true;
    ++counters_.transport_errors;
  }
}

bool SlcanBus::receive(CanFrame& frame) noexcept {
  if (ring_.size() == 0) read_available();
  if (!ring_.pop(frame)) return false;
  ++counters_.received;
  return true;
}

}  // namespace talus::drivers
