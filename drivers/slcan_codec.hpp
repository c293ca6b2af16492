#pragma once
// Lawicel's serial CAN protocol ("slcan"), as CANable, CANtact, USBtin and other USB
// adapters speak it over a serial line, and as the Linux slcand and python-can do:
// commands and frames are ASCII lines ended by '\r'; the adapter answers '\r' (done) or
// '\a' (refused).
//
//   t iii l dd..    standard data frame: 3 hex id, 1 digit length, 2 hex per byte
//   T iiiiiiii l dd..  extended data frame: 8 hex id
//   r iii l / R iiiiiiii l   remote frames: no data
//   an optional 4 hex digit timestamp after the data: milliseconds, wrapping at 60,000
//   z / Z           the adapter's acknowledgement of a sent t / T
//   Fxx             status flags (bit 2 error warning, bit 5 error passive, ...)
//
// The decoder takes bytes as they come, in any chunks, and never loses sync for long:
// a line that is not a frame, a command or a reply is counted and skipped. Since a frame
// is a start letter followed only by hex digits, and no start letter is a hex digit, a
// frame preceded by garbage on its line is still found (its last start letter, within
// the line's last kSlcanMaxLine characters); the garbage is counted.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/can_frame.hpp"

namespace talus::drivers {

// 'T', 8 id, 1 length, 16 data, 4 timestamp, '\r'.
inline constexpr std::size_t kSlcanMaxLine = 30;
inline constexpr std::uint32_t kSlcanTimestampWrapMs = 60'000;

// The line for `frame` (no timestamp) into `out`; its length, 0 for an invalid frame.
std::size_t encode_slcan(const CanFrame& frame, std::span<char, kSlcanMaxLine> out) noexcept;

struct SlcanEvent {
  enum class Kind : std::uint8_t {
    kFrame,         // `frame`
    kAck,           // an empty line: the last command was done
    kNack,          // '\a': it was refused
    kTransmitAck,   // z or Z
    kStatus,        // F and two hex digits: `status_flags`
    kOtherLine,     // a command or reply this decoder does not act on (V, N, S6, O, C...)
    kMalformed,     // a frame line that makes no frame, or an overlong line
  };
  Kind kind = Kind::kOtherLine;
  CanFrame frame;
  bool has_timestamp = false;  // frame.stamp_ns then holds the adapter's ms counter in ns
  std::uint8_t status_flags = 0;
  std::uint32_t garbage_bytes = 0;  // skipped before a frame (or a refusal) on its line
};

inline constexpr std::uint8_t kSlcanStatusErrorWarning = 1u << 2;
inline constexpr std::uint8_t kSlcanStatusDataOverrun = 1u << 3;
inline constexpr std::uint8_t kSlcanStatusErrorPassive = 1u << 5;
inline constexpr std::uint8_t kSlcanStatusBusError = 1u << 7;

class SlcanDecoder {
 public:
  // Calls sink(const SlcanEvent&) for every complete line or reply in `bytes`.
  template <class Sink>
  void feed(std::span<const char> bytes, Sink&& sink) {
    for (const char c : bytes) {
      if (c == '\r' || c == '\n' || c == '\a') {
        // '\n' ends a line too (some adapters send "\r\n"); the empty line after a '\r' is
        // then not an acknowledgement.
        const bool after_cr = previous_ == '\r' && c == '\n';
        previous_ = c;
        if (after_cr) continue;
        sink(finish_line(c == '\a'));
        continue;
      }
      previous_ = c;
      if (length_ == line_.size()) {
        // Longer than any frame: keep its end, where a frame after garbage would be.
        std::copy(line_.begin() + 1, line_.end(), line_.begin());
        --length_;
        ++dropped_;
      }
      line_[length_++] = c;
    }
  }

 private:
  SlcanEvent finish_line(bool bell) noexcept;
  std::array<char, kSlcanMaxLine> line_{};
  std::size_t length_ = 0;
  std::uint32_t dropped_ = 0;  // characters of this line shifted out of line_
  char previous_ = 0;
};

// One line without its terminator, parsed on its own (the decoder's core; also for tests).
SlcanEvent parse_slcan_line(std::string_view line) noexcept;

}  // namespace talus::drivers
