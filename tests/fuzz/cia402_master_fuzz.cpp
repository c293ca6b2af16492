// Any frames on the bus, from any node, at any moment: a CiA 402 master driving an
// emulated drive decodes them (heartbeats, SDO replies, TPDOs, EMCY, NMT, SYNC) without
// a crash, and whenever it holds the drives for safety, the RPDO it sends carries zero.
// Input: records of 11 bytes — function, node, dlc, eight data bytes — one per period,
// injected after a normal boot of 600 ms.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/cia402_master.hpp"
#include "drivers/virtual_can_bus.hpp"

namespace {

using namespace talus::drivers;

constexpr std::uint32_t kFunctions[] = {0x000, 0x080, 0x180, 0x200, 0x280, 0x580, 0x600, 0x700};

cia402::MasterConfig one_drive() {
  cia402::MasterConfig config;
  cia402::DriveConfig drive;
  drive.name = "wheel";
  drive.node = 1;
  config.drives.push_back(drive);
  return config;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  VirtualCanNetwork network;
  auto master_bus = network.attach("can"), rack = network.attach("can"), intruder = network.attach("can"),
       sniffer = network.attach("can", 1024);
  cia402::Cia402Master master(*master_bus, one_drive());
  cia402::Cia402DriveEmulator drive(cia402::DriveEmulatorConfig{});
  drive.power_on(0);
  master.start(0);
  const std::vector<double> wheel = {2.0};
  std::size_t offset = 0;
  for (std::int64_t now_ns = 0; now_ns < 1'000'000'000; now_ns += 10'000'000) {
    if (now_ns >= 600'000'000 && offset + 11 <= size) {
      CanFrame frame;
      frame.id = kFunctions[data[offset] % 8] + (kFunctions[data[offset] % 8] == 0 ? 0 : data[offset + 1] % 128u);
      frame.dlc = static_cast<std::uint8_t>(data[offset + 2] % 9);
      for (std::size_t i = 0; i < 8; ++i) frame.data[i] = data[offset + 3 + i];
      intruder->send(frame);
      offset += 11;
    }
    network.set_time_ns(now_ns);
    cia402::serve_drives(*rack, {&drive, 1}, now_ns);
    CanFrame seen;
    while (sniffer->receive(seen)) {
    }
    master.step(now_ns, wheel, false);
    while (sniffer->receive(seen)) {
      if (seen.id != 0x201 || master.stop_reasons() == 0) continue;
      if (seen.data[2] | seen.data[3] | seen.data[4] | seen.data[5]) std::abort();
    }
    cia402::DriveEvent event;
    while (master.pop_event(event)) {
    }
  }
  return 0;
}
