// Google Benchmark for the lidar ingest path on the real VLP-16 capture: packet decode,
// decode plus scan assembly (with and without de-skew), and pcap reading; and one period
// of the CiA 402 master over the virtual bus.
// Data: $TALUS_DATA_DIR/lidar/vlp16.pcap (default ../shared/data).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/cia402_master.hpp"
#include "drivers/mapped_file.hpp"
#include "drivers/pcap_reader.hpp"
#include "drivers/scan_assembler.hpp"
#include "drivers/velodyne_decoder.hpp"
#include "drivers/virtual_can_bus.hpp"

namespace {

using namespace talus::drivers;

struct Capture {
  MappedFile file;
  std::vector<std::vector<std::byte>> data_packets;
  std::string error;

  Capture() {
    const char* dir = std::getenv("TALUS_DATA_DIR");
    const std::string path = std::string(dir != nullptr && *dir != '\0' ? dir : TALUS_DEFAULT_DATA_DIR) +
                             "/lidar/vlp16.pcap";
    if (!file.open(path, error)) return;
    PcapReader reader;
    reader.open(file.bytes());
    while (const auto d = reader.next()) {
      if (d->udp.payload.size() == kVelodyneDataBytes) {
        data_packets.emplace_back(d->udp.payload.begin(), d->udp.payload.end());
      }
    }
  }
};

const Capture& capture() {
  static const Capture c;
  return c;
}

bool have_capture(benchmark::State& state) {
  if (capture().data_packets.empty()) {
    state.SkipWithError(("real capture absent: " + capture().error).c_str());
    return false;
  }
  return true;
}

void BM_DecodeVlp16Packet(benchmark::State& state) {
  if (!have_capture(state)) return;
  const auto& packets = capture().data_packets;
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket out;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(decoder.decode(packets[i], out));
    benchmark::DoNotOptimize(out.returns[383].x_m);
    i = (i + 1) % packets.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("items = packets");
}
BENCHMARK(BM_DecodeVlp16Packet);

class Turning final : public SensorMotion {
 public:
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    pose = {};
    pose.yaw_rad = 0.5 * static_cast<double>(sensor_time_ns) * 1e-9;
    return true;
  }
};

// Decode + assembly; the capture is replayed with its timestamps shifted so the stream is
// continuous and cuts a scan every revolution.
void BM_AssemblePacket(benchmark::State& state) {
  if (!have_capture(state)) return;
  const auto& packets = capture().data_packets;
  Turning motion;
  ScanAssembler assembler(kVlp16, {}, state.range(0) != 0 ? &motion : nullptr);
  std::vector<std::byte> packet;
  std::uint32_t timestamp_us = 0;
  std::int64_t now_ns = 0;
  std::size_t i = 0;
  std::size_t scans = 0;
  for (auto _ : state) {
    packet = packets[i];
    timestamp_us += 1327;
    for (int b = 0; b < 4; ++b) packet[1200 + b] = static_cast<std::byte>(timestamp_us >> (8 * b));
    assembler.add_packet(packet, now_ns);
    now_ns += 1'327'104;
    while (assembler.take_scan() != nullptr) ++scans;
    i = (i + 1) % packets.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["scans"] = static_cast<double>(scans);
  state.SetLabel(state.range(0) != 0 ? "packets, de-skewed" : "packets");
}
BENCHMARK(BM_AssemblePacket)->Arg(0)->Arg(1);

void BM_ReadPcap(benchmark::State& state) {
  if (!have_capture(state)) return;
  PcapReader reader;
  std::size_t records = 0;
  for (auto _ : state) {
    reader.open(capture().file.bytes());
    while (const auto d = reader.next()) benchmark::DoNotOptimize(d->udp.payload.data());
    records += reader.counters().records;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(records));
  state.SetLabel("items = records");
}
BENCHMARK(BM_ReadPcap);

// One 10 ms control period with N drives enabled and driving: the master's step (every
// received TPDO and heartbeat, the safety rule, N RPDOs, SYNC) — what the can_control
// task's budget pays for — together with the emulated drives' answer, so an upper bound
// on the master's share (pausing the timer around the emulators costs more than they do).
void BM_Cia402MasterPeriod(benchmark::State& state) {
  const auto drives = static_cast<std::size_t>(state.range(0));
  VirtualCanNetwork network;
  auto master_bus = network.attach("can"), rack = network.attach("can");
  cia402::MasterConfig config;
  std::vector<cia402::Cia402DriveEmulator> emulated;
  for (std::size_t i = 0; i < drives; ++i) {
    cia402::DriveConfig drive;
    drive.name = "drive";
    drive.node = static_cast<canopen::NodeId>(i + 1);
    config.drives.push_back(drive);
    cia402::DriveEmulatorConfig e;
    e.node = drive.node;
    emulated.emplace_back(e);
  }
  cia402::Cia402Master master(*master_bus, config);
  const std::vector<double> wheels(drives, 2.0);
  std::int64_t now_ns = 0;
  const auto period = [&] {
    network.set_time_ns(now_ns);
    cia402::serve_drives(*rack, emulated, now_ns);
    master.step(now_ns, wheels, false);
    cia402::DriveEvent event;
    while (master.pop_event(event)) {
    }
    now_ns += 10'000'000;
  };
  for (auto& drive : emulated) drive.power_on(0);
  master.start(0);
  for (int i = 0; i < 100; ++i) period();  // booted, configured, enabled
  if (!master.all_enabled()) state.SkipWithError("the drives did not come up");
  for (auto _ : state) period();
  state.SetLabel("per period, master and drives");
}
BENCHMARK(BM_Cia402MasterPeriod)->Arg(1)->Arg(2)->Arg(4)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
