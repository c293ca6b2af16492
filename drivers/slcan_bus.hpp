#pragma once
// A CAN bus through a slcan adapter (slcan_codec.hpp) over any byte stream: a USB serial
// port (/dev/ttyACM0), a pseudo-terminal, or a TCP connection (an adapter behind ser2net,
// or Talus's drive emulator on a bench).
//
// Opening closes the channel, sets the bit rate and opens it again (C, Sn, O) without
// waiting for the answers: an adapter that was left open refuses the S and the O with
// '\a', which is counted and harmless; a peer that answers nothing (another host on a
// pseudo-terminal) is fine too. Neither send() nor receive() blocks: receive() reads what
// the stream holds into a preallocated ring; send() writes a whole line or, when the
// stream will not take it, drops the frame and counts it (back-pressure). A line the
// stream took only in part is finished before anything else is written.
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "drivers/can_bus.hpp"
#include "drivers/can_frame_ring.hpp"
#include "drivers/slcan_codec.hpp"

namespace talus::drivers {

struct SlcanConfig {
  std::uint32_t bitrate = 500'000;  // one of Lawicel's S0-S8 rates, 10 kbit/s to 1 Mbit/s
  std::size_t receive_ring_frames = 256;
  // The adapter's end of the line (the drive emulator on a bench): it sends no open or
  // close commands, answers the host's commands with '\r' and each frame the host sends
  // with z or Z, as an adapter does.
  bool adapter_end = false;
};

// The S command's digit for `bitrate`, or -1 if slcan has none for it.
int slcan_bitrate_code(std::uint32_t bitrate) noexcept;

struct SlcanCounters {
  std::uint64_t acks = 0, refusals = 0, transmit_acks = 0, other_lines = 0, garbage_bytes = 0;
  std::uint8_t last_status_flags = 0;
};

class SlcanBus final : public CanBus {
 public:
  // A serial device or pseudo-terminal (set to raw mode), or a TCP connection to
  // host:port. Null with `error` naming what failed.
  static std::unique_ptr<SlcanBus> open_serial(const std::string& path, const SlcanConfig& config, std::string& error);
  static std::unique_ptr<SlcanBus> open_tcp(const std::string& host, std::uint16_t port, const SlcanConfig& config,
                                            std::string& error);
  // An already connected stream (a pseudo-terminal's master in tests), which it closes.
  static std::unique_ptr<SlcanBus> adopt(int fd, std::string name, const SlcanConfig& config, std::string& error);
  ~SlcanBus() override;
  SlcanBus(const SlcanBus&) = delete;
  SlcanBus& operator=(const SlcanBus&) = delete;

  CanSendResult send(const CanFrame& frame) noexcept override;
  bool receive(CanFrame& frame) noexcept override;
  CanBusState state() const noexcept override;
  CanBusCounters counters() const noexcept override { return counters_; }
  std::string_view name() const noexcept override { return name_; }

  SlcanCounters slcan_counters() const noexcept { return slcan_; }
  int fd() const noexcept { return fd_; }  // for poll() in a receiving loop
  bool stream_ended() const noexcept { return stream_ended_; }

 private:
  SlcanBus(int fd, std::string name, const SlcanConfig& config);
  bool start(std::string& error);
  ssize_t write_some(const char* bytes, std::size_t n) noexcept;
  // Writes what is pending; false if some is still pending.
  bool flush() noexcept;
  void read_available() noexcept;
  void on_event(const SlcanEvent& event) noexcept;
  // The adapter end's answer to the host, dropped (counted) if the stream is full.
  void answer(std::string_view reply) noexcept;

  int fd_;
  bool is_socket_ = false;
  std::string name_;
  SlcanConfig config_;
  SlcanDecoder decoder_;
  CanFrameRing ring_;
  std::array<char, kSlcanMaxLine> pending_{};
  std::size_t pending_from_ = 0, pending_to_ = 0;
  bool stream_ended_ = false;  // the other end closed: nothing more will come
  CanBusCounters counters_;
  SlcanCounters slcan_;
};

}  // namespace talus::drivers
