// The legged controller's body velocity datagram byte for byte, and its UDP sink on the
// loopback interface: datagrams arrive in order through a UdpSource, and a closed port is
// reported as refused.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drivers/body_velocity_datagram.hpp"
#include "drivers/udp_sink.hpp"
#include "drivers/udp_source.hpp"

namespace talus::drivers {
namespace {

TEST(BodyVelocityDatagram, IsThe32BytesItsHeaderDocuments) {
  const auto bytes = encode_body_velocity({1.5, -0.25, 0.5}, 7);
  const std::vector<unsigned> expected = {
      0x44, 0x54, 0x43, 0x31,                           // "DTC1": 0x31435444 little-endian
      7, 0, 0, 0,                                       // sequence
      0, 0, 0, 0, 0, 0, 0xF8, 0x3F,                     // 1.5
      0, 0, 0, 0, 0, 0, 0xD0, 0xBF,                     // -0.25
      0, 0, 0, 0, 0, 0, 0xE0, 0x3F};                    // 0.5
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(std::to_integer<unsigned>(bytes[i]), expected[i]) << i;
  const auto back = decode_body_velocity(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence, 7u);
  EXPECT_EQ(back->velocity.speed_mps, 1.5);
  EXPECT_EQ(back->velocity.lateral_mps, -0.25);
  EXPECT_EQ(back->velocity.yaw_rate_radps, 0.5);
  EXPECT_FALSE(decode_body_velocity(std::span(bytes).first(31)));
  auto wrong = bytes;
  wrong[0] = std::byte{0};
  EXPECT_FALSE(decode_body_velocity(wrong));
  EXPECT_FALSE(decode_body_velocity(encode_body_velocity({std::nan(""), 0, 0}, 1)));
  EXPECT_FALSE(decode_body_velocity(encode_body_velocity({0, 0, INFINITY}, 1)));
}

UdpSourceConfig loopback_source() {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  config.port = 0;
  config.max_datagram_bytes = kBodyVelocityBytes;
  return config;
}

TEST(UdpSink, DeliversDatagramsInOrder) {
  UdpSource source(loopback_source());
  std::string error;
  ASSERT_TRUE(source.open(error)) << error;
  const auto sink = UdpSink::open("127.0.0.1:" + std::to_string(source.bound_port()), error);
  ASSERT_TRUE(sink) << error;
  for (std::uint32_t i = 0; i < 20; ++i) sink->send({}, encode_body_velocity({0.1 * i, 0, 0}, i));
  EXPECT_EQ(sink->counters().sent, 20u);
  while (source.wait_readable(200) && source.receive() > 0) {
  }
  std::vector<std::uint32_t> sequences;
  std::array<std::byte, kBodyVelocityBytes> datagram{};
  while (source.pop({}, datagram) == datagram.size()) sequences.push_back(decode_body_velocity(datagram)->sequence);
  ASSERT_EQ(sequences.size(), 20u);
  for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(sequences[i], i);
}

TEST(UdpSink, ReportsAPortNobodyListensOn) {
  std::uint16_t closed = 0;
  {
    UdpSource source(loopback_source());  // a port that was free a moment ago, now closed
    std::string error;
    ASSERT_TRUE(source.open(error)) << error;
    closed = source.bound_port();
  }
  std::string error;
  const auto sink = UdpSink::open("127.0.0.1:" + std::to_string(closed), error);
  ASSERT_TRUE(sink) << error;
  // The kernel's ICMP answer to one datagram fails a later send.
  for (int i = 0; i < 5; ++i) sink->send({}, encode_body_velocity({}, 0));
  EXPECT_GE(sink->counters().refused, 1u);
  EXPECT_EQ(UdpSink::open("127.0.0.1", error), nullptr);
  EXPECT_EQ(error, "'127.0.0.1': expected HOST:PORT");
}

}  // namespace
}  // namespace talus::drivers
