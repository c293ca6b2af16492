#include "platform/bench/bench_can_command.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/can_bus_spec.hpp"
#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/drive_fault_script.hpp"
#include "drivers/virtual_can_bus.hpp"
#include "platform/bench/can_bench.hpp"
#include "platform/bench/profile_options.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/config/named_config.hpp"
#include "rt/monotonic_clock.hpp"

namespace talus::platform::bench {
namespace {

using cli::UsageError;

std::atomic<bool> g_interrupted{false};
void on_interrupt(int) { g_interrupted = true; }

// Emulated drives on their own endpoint of the virtual bus, stepped with the bench.
struct EmulatedDrives {
  std::unique_ptr<drivers::CanBus> endpoint;
  std::vector<drivers::cia402::Cia402DriveEmulator> drives;
  drivers::cia402::DriveFaultScript faults{{}};
};

constexpr double kDefaultRateHz = 100;

std::vector<cli::OptionSpec> options_for_bench_can() {
  std::vector<cli::OptionSpec> specs = {
      {"--config", "ROBOT", "built-in robot (config/robots/) or a robot YAML (required)"},
      {"--bus", "SPEC", "socketcan:IF, slcan:PATH, slcan-tcp:HOST:PORT (default: the YAML's can.bus)"}};
  for (auto& spec : profile_option_specs("control rate: SYNC and RPDOs", kDefaultRateHz)) specs.push_back(std::move(spec));
  specs.push_back({"--emulate", "", "emulated drives on a virtual bus, in virtual time"});
  specs.push_back({"--faults", "LIST", "with --emulate: scripted drive faults, e.g. 3:2:fault=0x2310"});
  return specs;
}

}  // namespace

int bench_can_command(int argc, char** argv) {
  cli::CommandLine cl("bench-can",
                      "Brings every CiA 402 drive of a robot up (NMT reset, boot-up, SDO configuration,\n"
                      "start, the power state machine) printing each transition with its time, runs a\n"
                      "velocity step profile at every wheel with --profile steps and prints each drive's\n"
                      "response, and stops safely (zero, then shutdown) at the end, on Ctrl-C or at the\n"
                      "first fault. The wheels turn: put the robot on blocks. Exit 1 if the bus cannot be\n"
                      "opened or a drive fails; the last line is a JSON summary.",
                      options_for_bench_can());
  if (!cl.parse(argc, argv)) return 0;
  const auto config = cl.value("--config");
  if (!config) throw UsageError("talus bench-can: --config ROBOT is required");
  const RobotConfig robot = load_robot_config(resolve_named_config("robots", *config, "--config"));
  if (!robot.can) throw UsageError("talus bench-can: robot '" + robot.name + "' has no can section: no CAN drives");
  BenchOptions options;
  options.steps = read_profile_options(cl, "bench-can", kDefaultRateHz);
  const auto period_ns = static_cast<std::int64_t>(1e9 / options.steps.rate_hz);
  const bool emulate = cl.flag("--emulate");
  if (cl.value("--faults") && !emulate) throw UsageError("talus bench-can: --faults needs --emulate");

  std::string error;
  const std::string spec_text = emulate ? "virtual:bench" : cl.value_or("--bus", robot.can->bus);
  const auto spec = drivers::parse_can_bus_spec(spec_text, error);
  if (!spec) throw UsageError("talus bench-can: --bus: " + error);
  if (!emulate && spec->kind == drivers::CanBusSpec::Kind::kVirtual) {
    throw UsageError("talus bench-can: " + spec_text + " is an in-process bus with no drives on it: give --bus for the "
                     "real one, or --emulate");
  }
  drivers::VirtualCanNetwork network;
  drivers::CanBusOptions bus_options;
  bus_options.network = &network;
  const auto bus = drivers::open_can_bus(*spec, bus_options, error);
  if (!bus) throw std::runtime_error("bench-can: " + error);

  EmulatedDrives emulated;
  if (emulate) {
    emulated.endpoint = network.attach("bench");
    for (const auto& d : robot.can->master.drives) {
      emulated.drives.emplace_back(drivers::cia402::DriveEmulatorConfig{d.node, d.units, 0.05, 20'000'000, true});
    }
    std::vector<drivers::canopen::NodeId> nodes;
    for (const auto& drive : emulated.drives) nodes.push_back(drive.node());
    const auto faults = drivers::cia402::parse_drive_faults(cl.value_or("--faults", ""), nodes, error);
    if (!faults) throw UsageError("talus bench-can: --faults: " + error);
    emulated.faults = drivers::cia402::DriveFaultScript(*faults);
  }

  CanBench bench(*bus, robot, period_ns, options, stdout);
  if (emulate) {
    for (auto& drive : emulated.drives) drive.power_on(0);
    for (std::int64_t now_ns = 0;; now_ns += period_ns) {
      network.set_time_ns(now_ns);
      emulated.faults.apply_due(now_ns, emulated.drives);
      drivers::cia402::serve_drives(*emulated.endpoint, emulated.drives, now_ns);
      if (!bench.step(now_ns)) break;
    }
  } else {
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    rt::PeriodicTimer timer(rt::MonotonicClock::now_ns(), period_ns);
    for (;;) {
      const std::int64_t now_ns = timer.release_time_ns(timer.wait_next());
      if (g_interrupted.exchange(false)) bench.interrupt();
      if (!bench.step(now_ns)) break;
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  std::printf("%s\n", bench.summary_json().c_str());
  return bench.exit_code();
}

}  // namespace talus::platform::bench
