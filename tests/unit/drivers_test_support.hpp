#pragma once
// What the drivers tests share: the real-data directory, and builders for hand-made
// Velodyne packets and pcap captures whose every byte the test knows.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "../support/real_data.hpp"
#include "drivers/byte_order.hpp"

namespace talus::drivers::test {

using Bytes = std::vector<std::byte>;

inline Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Bytes out(chars.size());
  for (std::size_t i = 0; i < chars.size(); ++i) out[i] = static_cast<std::byte>(chars[i]);
  return out;
}

// A 1206-byte Velodyne data packet: blocks flagged 0xFFEE, every distance 0 until set.
class PacketBuilder {
 public:
  PacketBuilder() : bytes_(1206) {
    for (std::size_t block = 0; block < 12; ++block) {
      bytes_[block * 100] = std::byte{0xFF};
      bytes_[block * 100 + 1] = std::byte{0xEE};
    }
    factory(0x37, 0x22);
  }
  PacketBuilder& azimuth(std::size_t block, std::uint16_t cdeg) {
    store_le16(&bytes_[block * 100 + 2], cdeg);
    return *this;
  }
  // Block azimuths first, first + step, ... (mod 36000); in dual mode pairs share one.
  PacketBuilder& sweep(std::uint32_t first_cdeg, std::uint32_t step_cdeg, bool dual = false) {
    return sweep_groups(first_cdeg, step_cdeg, dual ? 2 : 1);
  }
  // The same with `per_group` consecutive blocks sharing each azimuth.
  PacketBuilder& sweep_groups(std::uint32_t first_cdeg, std::uint32_t step_cdeg, std::size_t per_group) {
    for (std::size_t block = 0; block < 12; ++block) {
      const std::size_t group = block / per_group;
      azimuth(block, static_cast<std::uint16_t>((first_cdeg + step_cdeg * group) % 36000));
    }
    return *this;
  }
  // Flags 0xFFEE, 0xFFDD, ... naming the bank of 32 lasers each block carries.
  PacketBuilder& bank_flags(std::size_t banks) {
    for (std::size_t block = 0; block < 12; ++block) {
      bytes_[block * 100 + 1] = static_cast<std::byte>(0xEE - 0x11 * (block % banks));
    }
    return *this;
  }
  PacketBuilder& point(std::size_t block, std::size_t index, std::uint16_t raw_distance,
                       std::uint8_t intensity) {
    std::byte* p = &bytes_[block * 100 + 4 + index * 3];
    store_le16(p, raw_distance);
    p[2] = static_cast<std::byte>(intensity);
    return *this;
  }
  PacketBuilder& all_points(std::uint16_t raw_distance, std::uint8_t intensity) {
    for (std::size_t block = 0; block < 12; ++block) {
      for (std::size_t i = 0; i < 32; ++i) point(block, i, raw_distance, intensity);
    }
    return *this;
  }
  PacketBuilder& timestamp(std::uint32_t microseconds_past_hour) {
    store_le32(&bytes_[1200], microseconds_past_hour);
    return *this;
  }
  PacketBuilder& factory(std::uint8_t return_mode, std::uint8_t product) {
    bytes_[1204] = static_cast<std::byte>(return_mode);
    bytes_[1205] = static_cast<std::byte>(product);
    return *this;
  }
  std::byte& at(std::size_t offset) { return bytes_[offset]; }
  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
};

inline void put_be16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::byte>(v >> 8));
  out.push_back(static_cast<std::byte>(v));
}

inline void put_be32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::byte>(v >> shift));
}

struct Ipv4Options {
  std::uint8_t protocol = 17;
  std::uint16_t fragment = 0;     // flags and offset field
  std::uint8_t version_ihl = 0x45;
  int total_length_delta = 0;     // added to the correct total length
  int udp_length_delta = 0;       // added to the correct UDP length
};

// IPv4 + UDP from 192.168.1.201 to 192.168.1.100, no options.
inline Bytes ipv4_udp(std::uint16_t source_port, std::uint16_t destination_port,
                      const Bytes& payload, const Ipv4Options& options = {}) {
  Bytes out;
  out.push_back(static_cast<std::byte>(options.version_ihl));
  out.push_back(std::byte{0});
  const int udp_length = static_cast<int>(8 + payload.size());
  put_be16(out, static_cast<std::uint16_t>(20 + udp_length + options.total_length_delta));
  put_be16(out, 0x1234);
  put_be16(out, options.fragment);
  out.push_back(std::byte{64});
  out.push_back(static_cast<std::byte>(options.protocol));
  put_be16(out, 0);
  put_be32(out, 0xC0A801C9);
  put_be32(out, 0xC0A80164);
  put_be16(out, source_port);
  put_be16(out, destination_port);
  put_be16(out, static_cast<std::uint16_t>(udp_length + options.udp_length_delta));
  put_be16(out, 0);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

inline Bytes ethernet(std::uint16_t ether_type, const Bytes& body,
                      const std::vector<std::uint16_t>& vlan_tags = {}) {
  Bytes out(12, std::byte{0x11});
  for (const std::uint16_t tag : vlan_tags) {
    put_be16(out, 0x8100);
    put_be16(out, tag);
  }
  put_be16(out, ether_type);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

inline Bytes linux_cooked(std::uint16_t protocol, const Bytes& body) {
  Bytes out;
  put_be16(out, 0);  // packet type: to us
  put_be16(out, 1);  // ARPHRD_ETHER
  put_be16(out, 6);
  for (int i = 0; i < 8; ++i) out.push_back(std::byte{0x22});
  put_be16(out, protocol);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

// A classic pcap file in either byte order and timestamp resolution.
class PcapBuilder {
 public:
  PcapBuilder(std::uint32_t link_type, bool big_endian = false, bool nanoseconds = false)
      : big_endian_(big_endian) {
    put32(nanoseconds ? 0xA1B23C4D : 0xA1B2C3D4);
    put16(2);
    put16(4);
    put32(0);
    put32(0);
    put32(65535);
    put32(link_type);
  }
  // `caplen` overrides the stored capture length (damaged files), `wire_length` the
  // length the frame had on the wire (a snap length cut it to `frame`).
  PcapBuilder& record(std::uint32_t seconds, std::uint32_t fraction, const Bytes& frame,
                      std::optional<std::uint32_t> caplen = std::nullopt,
                      std::optional<std::uint32_t> wire_length = std::nullopt) {
    put32(seconds);
    put32(fraction);
    put32(caplen.value_or(static_cast<std::uint32_t>(frame.size())));
    put32(wire_length.value_or(static_cast<std::uint32_t>(frame.size())));
    bytes_.insert(bytes_.end(), frame.begin(), frame.end());
    return *this;
  }
  const Bytes& bytes() const { return bytes_; }

 private:
  void put16(std::uint16_t v) {
    if (big_endian_) {
      put_be16(bytes_, v);
    } else {
      bytes_.push_back(static_cast<std::byte>(v));
      bytes_.push_back(static_cast<std::byte>(v >> 8));
    }
  }
  void put32(std::uint32_t v) {
    if (big_endian_) {
      put_be32(bytes_, v);
    } else {
      for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::byte>(v >> (8 * i)));
    }
  }

  bool big_endian_;
  Bytes bytes_;
};

}  // namespace talus::drivers::test
