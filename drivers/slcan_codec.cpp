#include "drivers/slcan_codec.hpp"

namespace talus::drivers {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// `digits` hex digits of `text` from `at`; false if any is not hex.
bool read_hex(std::string_view text, std::size_t at, std::size_t digits, std::uint32_t& value) noexcept {
  if (at + digits > text.size()) return false;
  value = 0;
  for (std::size_t i = 0; i < digits; ++i) {
    const int v = hex_value(text[at + i]);
    if (v < 0) return false;
    value = value << 4 | static_cast<std::uint32_t>(v);
  }
  return true;
}

// A frame line from its start letter, or false.
bool parse_frame(std::string_view line, SlcanEvent& event) noexcept {
  CanFrame& f = event.frame;
  f = {};
  f.extended = line[0] == 'T' || line[0] == 'R';
  f.remote = line[0] == 'r' || line[0] == 'R';
  const std::size_t id_digits = f.extended ? 8 : 3;
  std::uint32_t value = 0;
  if (!read_hex(line, 1, id_digits, f.id)) return false;
  if (!read_hex(line, 1 + id_digits, 1, value) || value > kCanMaxDataBytes) return false;
  f.dlc = static_cast<std::uint8_t>(value);
  std::size_t at = 2 + id_digits;
  if (!f.remote) {
    for (std::uint8_t i = 0; i < f.dlc; ++i, at += 2) {
      if (!read_hex(line, at, 2, value)) return false;
      f.data[i] = static_cast<std::uint8_t>(value);
    }
  }
  if (line.size() == at + 4) {
    if (!read_hex(line, at, 4, value) || value >= kSlcanTimestampWrapMs) return false;
    event.has_timestamp = true;
    f.stamp_ns = static_cast<std::int64_t>(value) * 1'000'000;
  } else if (line.size() != at) {
    return false;
  }
  return f.valid();
}

}  // namespace

std::size_t encode_slcan(const CanFrame& frame, std::span<char, kSlcanMaxLine> out) noexcept {
  if (!frame.valid()) return 0;
  std::size_t n = 0;
  out[n++] = frame.remote ? (frame.extended ? 'R' : 'r') : (frame.extended ? 'T' : 't');
  const int id_digits = frame.extended ? 8 : 3;
  for (int i = id_digits - 1; i >= 0; --i) out[n++] = kHex[(frame.id >> (4 * i)) & 0xF];
  out[n++] = static_cast<char>('0' + frame.dlc);
  if (!frame.remote) {
    for (std::uint8_t i = 0; i < frame.dlc; ++i) {
      out[n++] = kHex[frame.data[i] >> 4];
      out[n++] = kHex[frame.data[i] & 0xF];
    }
  }
  out[n++] = '\r';
  return n;
}

SlcanEvent parse_slcan_line(std::string_view line) noexcept {
  using Kind = SlcanEvent::Kind;
  SlcanEvent event;
  if (line.empty()) {
    event.kind = Kind::kAck;
    return event;
  }
  if (line == "z" || line == "Z") {
    event.kind = Kind::kTransmitAck;
    return event;
  }
  std::uint32_t flags = 0;
  if (line[0] == 'F' && line.size() == 3 && read_hex(line, 1, 2, flags)) {
    event.kind = Kind::kStatus;
    event.status_flags = static_cast<std::uint8_t>(flags);
    return event;
  }
  const std::size_t start = line.find_last_of("tTrR");
  if (start == std::string_view::npos) {
    event.kind = Kind::kOtherLine;
    return event;
  }
  event.garbage_bytes = static_cast<std::uint32_t>(start);
  event.kind = parse_frame(line.substr(start), event) ? Kind::kFrame : Kind::kMalformed;
  return event;
}

SlcanEvent SlcanDecoder::finish_line(bool bell) noexcept {
  SlcanEvent event;
  if (bell) {
    event.kind = SlcanEvent::Kind::kNack;
    event.garbage_bytes = dropped_ + static_cast<std::uint32_t>(length_);  // a partial line cut short
  } else {
    event = parse_slcan_line(std::string_view(line_.data(), length_));
    if (dropped_ > 0) {
      // Overlong: a frame at its end after garbage, or nothing that can be trusted.
      event.garbage_bytes += dropped_;
      if (event.kind != SlcanEvent::Kind::kFrame) event.kind = SlcanEvent::Kind::kMalformed;
    }
  }
  length_ = 0;
  dropped_ = 0;
  return event;
}

}  // namespace talus::drivers
