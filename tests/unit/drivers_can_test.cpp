// CAN transports: the slcan codec line by line and byte by byte, the in-process virtual
// bus, slcan over a pseudo-terminal and over TCP (with Debian's python-can as an
// independent peer), SocketCAN's error frames and its failure on a kernel without CAN,
// and bus specs.
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can_bus_spec.hpp"
#include "drivers/can_restart_request.hpp"
#include "drivers/slcan_bus.hpp"
#include "drivers/slcan_codec.hpp"
#include "drivers/socketcan_bus.hpp"
#include "drivers/virtual_can_bus.hpp"

namespace talus::drivers {
namespace {

CanFrame data_frame(std::uint32_t id, std::vector<std::uint8_t> bytes, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

CanFrame remote_frame(std::uint32_t id, std::uint8_t dlc, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = true;
  f.dlc = dlc;
  return f;
}

std::string encoded(const CanFrame& frame) {
  std::array<char, kSlcanMaxLine> line{};
  return std::string(line.data(), encode_slcan(frame, line));
}

std::vector<SlcanEvent> decode(SlcanDecoder& decoder, std::string_view bytes) {
  std::vector<SlcanEvent> events;
  decoder.feed(std::span<const char>(bytes.data(), bytes.size()), [&](const SlcanEvent& e) { events.push_back(e); });
  return events;
}

using Kind = SlcanEvent::Kind;

TEST(SlcanCodec, EncodesEachKindOfFrameAsLawicelLines) {
  EXPECT_EQ(encoded(data_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})), "t1234DEADBEEF\r");
  EXPECT_EQ(encoded(data_frame(0x18FF50E5, {0, 1, 2, 3, 4, 5, 6, 7}, true)), "T18FF50E580001020304050607\r");
  EXPECT_EQ(encoded(data_frame(0x000, {})), "t0000\r");
  EXPECT_EQ(encoded(remote_frame(0x701, 1)), "r7011\r");
  EXPECT_EQ(encoded(remote_frame(0x1ABCDEF0, 8, true)), "R1ABCDEF08\r");
  // Out of range: nothing to send.
  EXPECT_EQ(encoded(data_frame(0x800, {1})), "");
  CanFrame nine = data_frame(0x10, {});
  nine.dlc = 9;
  EXPECT_EQ(encoded(nine), "");
}

TEST(SlcanCodec, ParsesFramesTimestampsAndReplies) {
  SlcanEvent e = parse_slcan_line("t1234deadBEEF");
  ASSERT_EQ(e.kind, Kind::kFrame);
  EXPECT_TRUE(same_on_the_wire(e.frame, data_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})));
  EXPECT_FALSE(e.has_timestamp);
  e = parse_slcan_line("t1232AABBEA5F");  // 59,999 ms: the last before the counter wraps
  ASSERT_EQ(e.kind, Kind::kFrame);
  EXPECT_TRUE(e.has_timestamp);
  EXPECT_EQ(e.frame.stamp_ns, 59'999'000'000);
  EXPECT_EQ(parse_slcan_line("t1232AABBEA60").kind, Kind::kMalformed);  // 60,000 ms does not exist
  e = parse_slcan_line("R1ABCDEF08");
  ASSERT_EQ(e.kind, Kind::kFrame);
  EXPECT_TRUE(same_on_the_wire(e.frame, remote_frame(0x1ABCDEF0, 8, true)));
  EXPECT_EQ(parse_slcan_line("").kind, Kind::kAck);
  EXPECT_EQ(parse_slcan_line("z").kind, Kind::kTransmitAck);
  EXPECT_EQ(parse_slcan_line("Z").kind, Kind::kTransmitAck);
  e = parse_slcan_line("F24");
  ASSERT_EQ(e.kind, Kind::kStatus);
  EXPECT_EQ(e.status_flags, kSlcanStatusErrorPassive | kSlcanStatusErrorWarning);
  // Commands and replies of other hosts or adapters: S6, O, C, V1013.
  for (const char* line : {"S6", "O", "C", "V1013", "N0042"}) EXPECT_EQ(parse_slcan_line(line).kind, Kind::kOtherLine) << line;
}

TEST(SlcanCodec, RefusesFramesThatAreNotWhole) {
  for (const char* line : {"t123", "t1239", "t1232AAB", "t1232AABBC", "t12G1AA", "T1234567", "T2000000000",
                           "t1232AABBCCDDEE", "r1239", "t1232AAXX"}) {
    EXPECT_EQ(parse_slcan_line(line).kind, Kind::kMalformed) << line;
  }
}

TEST(SlcanDecoder, FindsAFrameAfterGarbageAndCountsTheGarbage) {
  SlcanDecoder decoder;
  const auto events = decode(decoder, std::string("\x00\xff#!t1231AA\r", 12));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::kFrame);
  EXPECT_EQ(events[0].garbage_bytes, 4u);
  EXPECT_TRUE(same_on_the_wire(events[0].frame, data_frame(0x123, {0xAA})));
  // A line far longer than any frame, ending in one: the frame survives.
  const std::string noise(100, 'x');
  const auto after_noise = decode(decoder, noise + "t7FF0\r");
  ASSERT_EQ(after_noise.size(), 1u);
  EXPECT_EQ(after_noise[0].kind, Kind::kFrame);
  EXPECT_EQ(after_noise[0].garbage_bytes, 100u);
  // A line of hex digits too long to be a frame, its start letter shifted out: malformed.
  const auto overlong = decode(decoder, "t123" + std::string(60, 'A') + "\r");
  ASSERT_EQ(overlong.size(), 1u);
  EXPECT_EQ(overlong[0].kind, Kind::kMalformed);
}

TEST(SlcanDecoder, TheSameEventsWhateverTheChunksAndLineEnds) {
  const std::string stream = "\rt1234DEADBEEF\r\aF20\rT18FF50E580001020304050607\r\nz\rjunk\rr7011\r";
  SlcanDecoder whole;
  const auto expected = decode(whole, stream);
  ASSERT_EQ(expected.size(), 8u);
  const Kind kinds[] = {Kind::kAck, Kind::kFrame, Kind::kNack, Kind::kStatus, Kind::kFrame, Kind::kTransmitAck,
                        Kind::kOtherLine, Kind::kFrame};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(expected[i].kind, kinds[i]) << i;
  for (std::size_t chunk = 1; chunk <= 7; ++chunk) {
    SlcanDecoder decoder;
    std::vector<SlcanEvent> events;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      const auto part = decode(decoder, std::string_view(stream).substr(at, chunk));
      events.insert(events.end(), part.begin(), part.end());
    }
    ASSERT_EQ(events.size(), expected.size()) << "chunks of " << chunk;
    for (std::size_t i = 0; i < events.size(); ++i) {
      EXPECT_EQ(events[i].kind, expected[i].kind);
      EXPECT_TRUE(same_on_the_wire(events[i].frame, expected[i].frame));
    }
  }
}

TEST(VirtualCanBus, DeliversToEveryOtherEndpointInSendOrder) {
  VirtualCanNetwork network;
  auto master = network.attach("drives");
  auto left = network.attach("drives");
  auto right = network.attach("drives");
  auto elsewhere = network.attach("other");
  EXPECT_EQ(master->name(), "virtual:drives");
  network.set_time_ns(20'000'000);
  ASSERT_EQ(master->send(data_frame(0x201, {1, 2})), CanSendResult::kSent);
  ASSERT_EQ(left->send(data_frame(0x181, {3})), CanSendResult::kSent);
  CanFrame f;
  ASSERT_TRUE(right->receive(f));
  EXPECT_TRUE(same_on_the_wire(f, data_frame(0x201, {1, 2})));
  EXPECT_EQ(f.stamp_ns, 20'000'000);
  ASSERT_TRUE(right->receive(f));
  EXPECT_TRUE(same_on_the_wire(f, data_frame(0x181, {3})));
  EXPECT_FALSE(right->receive(f));
  ASSERT_TRUE(master->receive(f));  // left's, not its own
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_FALSE(master->receive(f));
  EXPECT_FALSE(elsewhere->receive(f));
  EXPECT_EQ(master->counters().sent, 1u);
  EXPECT_EQ(right->counters().received, 2u);
}

TEST(VirtualCanBus, CountsAFullRingAndRefusesBadFramesAndBusOff) {
  VirtualCanNetwork network;
  auto sender = network.attach("b");
  auto slow = network.attach("b", 4);
  for (std::uint32_t i = 0; i < 6; ++i) ASSERT_EQ(sender->send(data_frame(i, {})), CanSendResult::kSent);
  EXPECT_EQ(slow->counters().receive_overflows, 2u);
  CanFrame f;
  for (std::uint32_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(slow->receive(f));
    EXPECT_EQ(f.id, i);  // the oldest kept, the newest lost: what a controller's FIFO does
  }
  EXPECT_EQ(sender->send(data_frame(0x800, {})), CanSendResult::kInvalid);
  EXPECT_EQ(sender->counters().invalid_frames, 1u);
  network.set_state("b", CanBusState::kBusOff);
  EXPECT_EQ(sender->state(), CanBusState::kBusOff);
  EXPECT_EQ(sender->send(data_frame(1, {})), CanSendResult::kError);
  EXPECT_FALSE(slow->receive(f));
  EXPECT_EQ(slow->counters().bus_off_events, 1u);
  network.set_state("b", CanBusState::kErrorActive);
  EXPECT_EQ(sender->send(data_frame(1, {})), CanSendResult::kSent);
  EXPECT_TRUE(slow->receive(f));
}

TEST(VirtualCanBus, EndpointsOnTwoThreadsLoseNothingUncounted) {
  VirtualCanNetwork network;
  auto sender = network.attach("b");
  auto receiver = network.attach("b", 64);
  constexpr std::uint32_t kFrames = 20'000;
  std::thread producer([&] {
    for (std::uint32_t i = 0; i < kFrames; ++i) sender->send(data_frame(i % 0x800, {static_cast<std::uint8_t>(i >> 11)}));
  });
  std::uint32_t received = 0, last = 0;
  bool in_order = true;
  CanFrame f;
  while (received + receiver->counters().receive_overflows < kFrames) {
    if (!receiver->receive(f)) continue;
    const std::uint32_t sequence = f.id + (std::uint32_t{f.data[0]} << 11);
    in_order = in_order && (received == 0 || sequence > last);
    last = sequence;
    ++received;
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(received + receiver->counters().receive_overflows, kFrames);
  EXPECT_EQ(sender->counters().sent, kFrames);
}

// A pseudo-terminal: the test holds the master; the slave's path is what a user would
// give as slcan:PATH.
struct Pty {
  int master = -1;
  std::string slave_path;
  Pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) return;
    slave_path = ptsname(master);
  }
  ~Pty() {
    if (master >= 0) close(master);
  }
  // Everything that arrives within `ms` milliseconds of quiet.
  std::string read_for(int ms) const {
    std::string out;
    char buffer[4096];
    pollfd p{master, POLLIN, 0};
    while (poll(&p, 1, ms) > 0) {
      const ssize_t n = read(master, buffer, sizeof buffer);
      if (n <= 0) break;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    return out;
  }
  void write_all(std::string_view s) const { ASSERT_EQ(write(master, s.data(), s.size()), static_cast<ssize_t>(s.size())); }
};

// Polls until `bus` has `count` frames or `ms` pass.
std::vector<CanFrame> receive_frames(CanBus& bus, int fd, std::size_t count, int ms = 2000) {
  std::vector<CanFrame> frames;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (frames.size() < count && std::chrono::steady_clock::now() < deadline) {
    CanFrame f;
    if (bus.receive(f)) {
      frames.push_back(f);
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    poll(&p, 1, 20);
  }
  return frames;
}

TEST(SlcanBus, OpensAnAdapterOnAPseudoTerminalAndExchangesFrames) {
  Pty pty;
  ASSERT_FALSE(pty.slave_path.empty());
  std::string error;
  auto bus = SlcanBus::open_serial(pty.slave_path, SlcanConfig{250'000, 64}, error);
  ASSERT_TRUE(bus) << error;
  EXPECT_EQ(bus->name(), "slcan:" + pty.slave_path);
  // Close, 250 kbit/s, open; the raw line keeps each '\r'.
  EXPECT_EQ(pty.read_for(50), "C\rS5\rO\r");
  // The adapter answers: done, refused (already open), then frames among garbage.
  pty.write_all("\r\a\r");
  pty.write_all("t1232ABCD\r#garbage#T0000000A0\rF20\rt12\rr7FF2\r");
  const auto frames = receive_frames(*bus, bus->fd(), 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(same_on_the_wire(frames[0], data_frame(0x123, {0xAB, 0xCD})));
  EXPECT_TRUE(same_on_the_wire(frames[1], data_frame(0xA, {}, true)));
  EXPECT_TRUE(same_on_the_wire(frames[2], remote_frame(0x7FF, 2)));
  EXPECT_EQ(bus->state(), CanBusState::kErrorPassive);
  const SlcanCounters s = bus->slcan_counters();
  EXPECT_EQ(s.acks, 2u);
  EXPECT_EQ(s.refusals, 1u);
  EXPECT_EQ(s.garbage_bytes, 9u);
  EXPECT_EQ(bus->counters().malformed, 2u);  // the garbage, and the cut frame "t12"
  ASSERT_EQ(bus->send(data_frame(0x601, {0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0})), CanSendResult::kSent);
  EXPECT_EQ(pty.read_for(50), "t60184041600000000000\r");
}

TEST(SlcanBus, AStreamThatWillNotTakeMoreDropsWholeFramesNeverPartOfOne) {
  Pty pty;
  std::string error;
  auto bus = SlcanBus::open_serial(pty.slave_path, SlcanConfig{}, error);
  ASSERT_TRUE(bus) << error;
  pty.read_for(20);
  // Nobody reads the master: the terminal's buffer fills.
  std::size_t sent = 0, dropped = 0;
  for (int i = 0; i < 20'000 && dropped < 100; ++i) {
    const CanSendResult r = bus->send(data_frame(0x200, {1, 2, 3, 4, 5, 6, 7, static_cast<std::uint8_t>(i)}));
    (r == CanSendResult::kSent ? sent : dropped) += 1;
    ASSERT_NE(r, CanSendResult::kError);
  }
  ASSERT_EQ(dropped, 100u);
  EXPECT_EQ(bus->counters().back_pressure_drops, 100u);
  // Drained, the stream holds only whole lines, one per frame sent.
  const std::string out = pty.read_for(100);
  ASSERT_TRUE(bus->send(data_frame(0x201, {})) == CanSendResult::kSent);
  const std::string rest = out + pty.read_for(100);
  SlcanDecoder decoder;
  std::size_t frames = 0;
  decoder.feed(std::span<const char>(rest.data(), rest.size()), [&](const SlcanEvent& e) {
    EXPECT_EQ(e.kind, Kind::kFrame);
    frames += e.kind == Kind::kFrame;
  });
  EXPECT_EQ(frames, sent + 1);
}

TEST(SlcanBus, OverTcp) {
  const int listener = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(listen(listener, 1), 0);
  socklen_t length = sizeof address;
  getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const std::uint16_t port = ntohs(address.sin_port);
  std::string error;
  auto bus = SlcanBus::open_tcp("127.0.0.1", port, SlcanConfig{}, error);
  ASSERT_TRUE(bus) << error;
  EXPECT_EQ(bus->name(), "slcan-tcp:127.0.0.1:" + std::to_string(port));
  const int peer = accept(listener, nullptr, nullptr);
  ASSERT_GE(peer, 0);
  ASSERT_EQ(write(peer, "t0810\rT000001811F1\r", 20), 20);
  const auto frames = receive_frames(*bus, bus->fd(), 2);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(same_on_the_wire(frames[1], data_frame(0x181, {0xF1}, true)));
  ASSERT_EQ(bus->send(remote_frame(0x77F, 0)), CanSendResult::kSent);
  char buffer[64] = {};
  std::string got;
  while (got.find("r77F0\r") == std::string::npos) {
    const ssize_t n = read(peer, buffer, sizeof buffer);
    ASSERT_GT(n, 0);
    got.append(buffer, static_cast<std::size_t>(n));
  }
  EXPECT_EQ(got, "C\rS6\rO\rr77F0\r");
  close(peer);  // the other end goes away: receive says so once, send fails
  CanFrame f;
  for (int i = 0; i < 50 && !bus->stream_ended(); ++i) {
    bus->receive(f);
    poll(nullptr, 0, 10);
  }
  EXPECT_TRUE(bus->stream_ended());
  EXPECT_EQ(bus->counters().transport_errors, 1u);
  EXPECT_EQ(bus->send(data_frame(1, {})), CanSendResult::kError);
  close(listener);
  EXPECT_FALSE(SlcanBus::open_tcp("127.0.0.1", port, SlcanConfig{}, error));
  EXPECT_NE(error.find("cannot connect"), std::string::npos) << error;
}

TEST(SlcanBus, ExchangesFramesWithPythonCanAsAnIndependentPeer) {
  if (std::system("/usr/bin/python3 -c 'import can' 2>/dev/null") != 0) {
    GTEST_SKIP() << "Debian's python3-can is not installed (tools/install-deps installs it)";
  }
  Pty pty;
  // The peer's side raw before it opens it, so nothing written first is cooked.
  const int slave = open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave, 0);
  termios tio{};
  tcgetattr(slave, &tio);
  cfmakeraw(&tio);
  tcsetattr(slave, TCSANOW, &tio);
  const std::string command = "/usr/bin/python3 " + std::string(TALUS_SOURCE_DIR) + "/tests/support/slcan_python_peer.py " +
                              pty.slave_path + " 3";
  FILE* peer = popen(command.c_str(), "r");
  ASSERT_NE(peer, nullptr);
  std::string error;
  auto bus = SlcanBus::adopt(dup(pty.master), "slcan:pty", SlcanConfig{}, error);
  ASSERT_TRUE(bus) << error;
  const auto frames = receive_frames(*bus, bus->fd(), 3, 10'000);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(same_on_the_wire(frames[0], data_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})));
  EXPECT_TRUE(same_on_the_wire(frames[1], data_frame(0x18FF50E5, {0, 1, 2, 3, 4, 5, 6, 7}, true)));
  EXPECT_TRUE(same_on_the_wire(frames[2], remote_frame(0x701, 1)));
  // python-can's own open commands reached this end as lines it does not act on: C, S6,
  // and O twice (python-can 4.1 opens the channel in set_bitrate and again after it).
  EXPECT_EQ(bus->slcan_counters().other_lines, 4u);
  EXPECT_EQ(bus->counters().malformed, 0u);
  ASSERT_EQ(bus->send(data_frame(0x7E5, {0x11})), CanSendResult::kSent);
  ASSERT_EQ(bus->send(data_frame(0x1ABCDE, {0xCA, 0xFE}, true)), CanSendResult::kSent);
  ASSERT_EQ(bus->send(remote_frame(0x10, 4)), CanSendResult::kSent);
  std::string printed;
  char line[256];
  while (std::fgets(line, sizeof line, peer)) printed += line;
  EXPECT_EQ(pclose(peer), 0);
  close(slave);
  EXPECT_EQ(printed, "7E5 0 0 1 11\n1ABCDE 1 0 2 cafe\n10 0 1 4 \n");
}

TEST(SocketCan, ErrorFramesMoveTheBusState) {
  std::array<std::uint8_t, 8> data{};
  CanErrorReport r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, data);
  EXPECT_TRUE(r.bus_off);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorPassive, r), CanBusState::kBusOff);
  r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_RESTARTED, data);
  EXPECT_TRUE(r.restarted);
  EXPECT_EQ(next_bus_state(CanBusState::kBusOff, r), CanBusState::kErrorActive);
  data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data);
  EXPECT_TRUE(r.error_passive);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorActive, r), CanBusState::kErrorPassive);
  data[1] = CAN_ERR_CRTL_RX_WARNING;
  r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorActive, r), CanBusState::kErrorWarning);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorPassive, r), CanBusState::kErrorPassive);  // warning is less
  data[1] = CAN_ERR_CRTL_ACTIVE;
  r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorPassive, r), CanBusState::kErrorActive);
  data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
  r = decode_can_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data);
  EXPECT_TRUE(r.controller_problem);
  EXPECT_EQ(next_bus_state(CanBusState::kErrorWarning, r), CanBusState::kErrorWarning);
}

TEST(SocketCan, FailsAtOpenWithAMessageThatSaysWhy) {
  std::string error;
  const int probe = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  const int probe_errno = errno;
  if (probe >= 0) close(probe);
  auto bus = SocketCanBus::open("talus-no-such0", SocketCanConfig{}, error);
  EXPECT_FALSE(bus);
  if (probe < 0 && probe_errno == EAFNOSUPPORT) {
    EXPECT_EQ(error.rfind("socketcan:talus-no-such0: this kernel has no CAN support", 0), 0u) << error;
    EXPECT_NE(error.find("slcan:"), std::string::npos);
  } else {
    EXPECT_NE(error.find("no such CAN interface"), std::string::npos) << error;
  }
}

TEST(CanBusSpec, ParsesEachFormAndSaysWhatIsWrong) {
  std::string error;
  auto s = parse_can_bus_spec("socketcan:can0", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, CanBusSpec::Kind::kSocketCan);
  EXPECT_EQ(s->target, "can0");
  s = parse_can_bus_spec("slcan:/dev/ttyACM0", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, CanBusSpec::Kind::kSlcanSerial);
  EXPECT_EQ(s->target, "/dev/ttyACM0");
  s = parse_can_bus_spec("slcan-tcp:127.0.0.1:5000", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, CanBusSpec::Kind::kSlcanTcp);
  EXPECT_EQ(s->target, "127.0.0.1");
  EXPECT_EQ(s->port, 5000);
  s = parse_can_bus_spec("slcan-tcp:[::1]:5000", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->target, "::1");
  s = parse_can_bus_spec("virtual:sim", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, CanBusSpec::Kind::kVirtual);
  for (const char* bad : {"can0", "socketcan:", "usb:x", "slcan-tcp:host", "slcan-tcp:host:0", "slcan-tcp:host:70000",
                          "slcan-tcp::5000", "slcan-tcp:h:50x"}) {
    EXPECT_FALSE(parse_can_bus_spec(bad, error)) << bad;
    EXPECT_FALSE(error.empty());
  }
  parse_can_bus_spec("usb:x", error);
  EXPECT_EQ(error, "bus 'usb:x': expected socketcan:IF, slcan:PATH, slcan-tcp:HOST:PORT or virtual:NAME (e.g. "
                   "socketcan:can0, slcan:/dev/ttyACM0, slcan-tcp:127.0.0.1:5000, virtual:sim)");
  EXPECT_FALSE(open_can_bus(*parse_can_bus_spec("virtual:x", error), CanBusOptions{}, error));
  EXPECT_NE(error.find("inside one process"), std::string::npos);
  VirtualCanNetwork network;
  CanBusOptions options;
  options.network = &network;
  auto bus = open_can_bus(*parse_can_bus_spec("virtual:x", error), options, error);
  ASSERT_TRUE(bus);
  EXPECT_EQ(bus->name(), "virtual:x");
  SlcanConfig odd;
  odd.bitrate = 300'000;
  options.slcan = odd;
  Pty pty;
  EXPECT_FALSE(open_can_bus(*parse_can_bus_spec("slcan:" + pty.slave_path, error), options, error));
  EXPECT_NE(error.find("no bit rate 300000"), std::string::npos) << error;
}

// The request `ip link set IF type can restart` sends (iproute2's attribute order), byte
// for byte: nlmsghdr (56 bytes, RTM_NEWLINK, request + ack, sequence 42), ifinfomsg for
// interface 7, IFLA_LINKINFO { IFLA_INFO_KIND "can", IFLA_INFO_DATA { IFLA_CAN_RESTART 1 } }.
TEST(SocketCanRestart, TheRtnetlinkRequestIsWhatIproute2Sends) {
  std::array<std::byte, kCanRestartRequestBytes> request{};
  ASSERT_EQ(build_can_restart_request(7, 42, request), 56u);
  const std::array<unsigned, 56> expected = {
      0x38, 0, 0, 0, 0x10, 0, 0x05, 0, 0x2a, 0, 0, 0, 0, 0, 0, 0,  // nlmsghdr
      0, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,              // ifinfomsg
      0x18, 0, 0x12, 0,                                            // IFLA_LINKINFO
      0x08, 0, 0x01, 0, 'c', 'a', 'n', 0,                          // IFLA_INFO_KIND
      0x0c, 0, 0x02, 0,                                            // IFLA_INFO_DATA
      0x08, 0, 0x07, 0, 1, 0, 0, 0};                               // IFLA_CAN_RESTART
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(std::to_integer<unsigned>(request[i]), expected[i]) << i;
  // The kernel's answer: NLMSG_ERROR carrying 0 (done) or -errno (-EPERM without CAP_NET_ADMIN).
  std::array<std::byte, 36> answer{};
  answer[0] = std::byte{36};
  answer[4] = std::byte{2};  // NLMSG_ERROR
  const int eperm = -1;
  std::memcpy(answer.data() + 16, &eperm, sizeof eperm);
  EXPECT_EQ(parse_netlink_ack(answer), -1);
  answer[4] = std::byte{3};  // NLMSG_DONE: not an acknowledgement
  EXPECT_EQ(parse_netlink_ack(answer), 1);
}

}  // namespace
}  // namespace talus::drivers
