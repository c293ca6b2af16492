// DESIGN.md §5 for the drivers: once constructed, the per-packet and per-scan paths —
// decoding, scan assembly with de-skew, the pcap reader, the UDP source, the CAN buses,
// the CiA 402 master and drive emulator — allocate nothing.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/cia402_master.hpp"
#include "drivers/pcap_reader.hpp"
#include "drivers/slcan_bus.hpp"
#include "drivers/virtual_can_bus.hpp"
#include "drivers/scan_assembler.hpp"
#include "drivers/udp_source.hpp"
#include "drivers_test_support.hpp"
#include "rt/allocation_counter.hpp"

namespace talus::drivers {
namespace {

namespace counter = rt::allocation_counter;

class Turning final : public SensorMotion {
 public:
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    pose = {};
    pose.yaw_rad = 0.3 * static_cast<double>(sensor_time_ns) * 1e-9;
    return true;
  }
};

std::vector<test::Bytes> packet_stream(std::size_t packets) {
  std::vector<test::Bytes> out;
  for (std::uint32_t k = 0; k < packets; ++k) {
    test::PacketBuilder b;
    b.sweep((1000 + 480 * k) % 36000, 40).all_points(3000, 50).timestamp(2'000'000 + k * 1327);
    out.push_back(b.bytes());
  }
  return out;
}

TEST(DriversAllocation, DecodingAndAssemblingScansAllocateNothing) {
  const auto packets = packet_stream(600);  // 8 revolutions of 75 packets
  Turning motion;
  ScanAssembler assembler(kVlp16, {}, &motion);
  const test::Bytes position(512);
  const test::Bytes garbage(1206);
  std::size_t scans = 0;
  const std::uint64_t before = counter::count();
  counter::arm();
  std::int64_t now_ns = 0;
  for (const auto& p : packets) {
    assembler.add_packet(p, now_ns);
    assembler.add_packet(position, now_ns);
    assembler.add_packet(garbage, now_ns);
    assembler.update(now_ns);
    while (assembler.take_scan() != nullptr) ++scans;
    now_ns += 1'327'104;
  }
  assembler.update(now_ns + 1'000'000'000);
  while (assembler.take_scan() != nullptr) ++scans;
  const LidarHealth health = assembler.health();
  counter::disarm();
  EXPECT_EQ(counter::count(), before);
  EXPECT_EQ(scans, 9u);  // a partial first, 7 whole, the partial last (timeout)
  EXPECT_EQ(health.decoder.malformed(), 600u);
}

TEST(DriversAllocation, ReadingACaptureAllocatesNothing) {
  test::PcapBuilder pcap(kLinkTypeEthernet);
  for (const auto& p : packet_stream(20)) {
    pcap.record(1, 0, test::ethernet(0x0800, test::ipv4_udp(2368, 2368, p)));
  }
  PcapReader reader;
  std::size_t datagrams = 0;
  const std::uint64_t before = counter::count();
  counter::arm();
  reader.open(pcap.bytes());
  reader.set_port_filter(2368);
  while (reader.next()) ++datagrams;
  counter::disarm();
  EXPECT_EQ(counter::count(), before);
  EXPECT_EQ(datagrams, 20u);
}

TEST(DriversAllocation, ReceivingAndPoppingDatagramsAllocatesNothing) {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  config.port = 0;
  config.ring_packets = 64;
  UdpSource source(config);
  std::string error;
  ASSERT_TRUE(source.open(error)) << error;
  const int sender = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(source.bound_port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const test::Bytes datagram(1206, std::byte{7});
  std::vector<std::byte> into(1206);
  const rt::TaskContext context{};
  std::size_t popped = 0;
  const std::uint64_t before = counter::count();
  counter::arm();
  for (int i = 0; i < 30; ++i) {
    ::sendto(sender, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&to),
             sizeof to);
  }
  while (popped < 30 && source.wait_readable(1000)) {
    source.receive();
    while (source.pop(context, into) > 0) ++popped;
  }
  counter::disarm();
  ::close(sender);
  EXPECT_EQ(counter::count(), before);
  EXPECT_EQ(popped, 30u);
}

TEST(DriversAllocation, SendingAndReceivingCanFramesAllocatesNothing) {
  VirtualCanNetwork network;
  auto a = network.attach("bus", 64);
  auto b = network.attach("bus", 64);
  // slcan over a socket pair: one end the bus, the other an adapter echoing nothing.
  int ends[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM, 0, ends), 0);
  std::string error;
  auto slcan = SlcanBus::adopt(ends[0], "slcan:pair", SlcanConfig{}, error);
  ASSERT_TRUE(slcan) << error;
  const char incoming[] = "t1232AABB\rT000001810\r#\r";
  CanFrame frame;
  frame.id = 0x201;
  frame.dlc = 8;
  std::size_t received = 0;
  const std::uint64_t before = counter::count();
  counter::arm();
  for (int i = 0; i < 1000; ++i) {
    a->send(frame);
    received += b->receive(frame);
    slcan->send(frame);
    if (write(ends[1], incoming, sizeof incoming - 1) < 0) std::abort();
    while (slcan->receive(frame)) ++received;
    char drain[256];
    if (read(ends[1], drain, sizeof drain) < 0) std::abort();
  }
  counter::disarm();
  EXPECT_EQ(counter::count(), before);
  EXPECT_EQ(received, 3000u);
  close(ends[1]);
}

TEST(DriversAllocation, MasteringDrivesThroughBootFaultsAndLostHeartbeatsAllocatesNothing) {
  VirtualCanNetwork network;
  auto master_bus = network.attach("can", 64);
  auto rack = network.attach("can", 64);
  cia402::MasterConfig config;
  for (const int node : {1, 2}) {
    cia402::DriveConfig drive;
    drive.name = "drive";
    drive.node = static_cast<canopen::NodeId>(node);
    config.drives.push_back(drive);
  }
  cia402::Cia402Master master(*master_bus, config);
  cia402::DriveEmulatorConfig left, right;
  left.node = 1;
  right.node = 2;
  std::vector<cia402::Cia402DriveEmulator> drives = {cia402::Cia402DriveEmulator(left), cia402::Cia402DriveEmulator(right)};
  const double wheels[2] = {2.0, -2.0};
  std::size_t events = 0;
  const std::uint64_t before = counter::count();
  counter::arm();
  for (auto& drive : drives) drive.power_on(0);
  master.start(0);
  for (std::int64_t now_ns = 0; now_ns < 4'000'000'000; now_ns += 10'000'000) {
    if (now_ns == 1'000'000'000) drives[1].inject_fault(0x2310);
    if (now_ns == 2'000'000'000) drives[0].set_heartbeat_silent(true);
    if (now_ns == 2'500'000'000) drives[0].set_heartbeat_silent(false);
    network.set_time_ns(now_ns);
    cia402::serve_drives(*rack, drives, now_ns);
    master.step(now_ns, wheels, false);
    cia402::DriveEvent event;
    while (master.pop_event(event)) ++events;
  }
  counter::disarm();
  EXPECT_EQ(counter::count(), before);
  EXPECT_TRUE(master.all_enabled());
  EXPECT_GT(events, 30u);
}

}  // namespace
}  // namespace talus::drivers
