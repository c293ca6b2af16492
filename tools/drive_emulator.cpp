// talus-drive-emulator: a robot's CiA 402 drives, emulated, behind an slcan adapter that
// exists only in software — a pseudo-terminal or a TCP port — so that `talus bench-can`
// (or any slcan host: slcand, python-can) can bring them up on a desk. Faults can be
// scripted. Runs in real time at 1 kHz until Ctrl-C.
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <arpa/inet.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "drivers/cia402_drive_emulator.hpp"
#include "drivers/drive_fault_script.hpp"
#include "drivers/slcan_bus.hpp"
#include "drivers/virtual_can_bus.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/config/named_config.hpp"
#include "platform/robot/robot_config.hpp"
#include "rt/monotonic_clock.hpp"

namespace {

using namespace talus::drivers;
using talus::platform::cli::UsageError;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

constexpr std::int64_t kPeriodNs = 1'000'000;

// A pseudo-terminal whose far end a host opens as a serial port. Its near end is kept
// open, and set raw, so that nothing the drives send is echoed back to them before the
// host has opened it.
std::unique_ptr<SlcanBus> open_pty(std::string& far_end, std::string& error) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    error = std::string("cannot create a pseudo-terminal: ") + std::strerror(errno);
    return nullptr;
  }
  far_end = ptsname(master);
  const int slave = open(far_end.c_str(), O_RDWR | O_NOCTTY);
  termios tio{};
  if (slave < 0 || tcgetattr(slave, &tio) != 0) {
    error = "cannot open " + far_end + ": " + std::strerror(errno);
    return nullptr;
  }
  cfmakeraw(&tio);
  tcsetattr(slave, TCSANOW, &tio);  // held open (never read) for the process's life
  SlcanConfig config;
  config.adapter_end = true;
  return SlcanBus::adopt(master, "pty:" + far_end, config, error);
}

int listen_tcp(const std::string& host, std::uint16_t port, std::uint16_t& bound, std::string& error) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    error = "--host " + host + ": not an IPv4 address";
    return -1;
  }
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(fd, 1) != 0) {
    error = "cannot listen on " + host + ":" + std::to_string(port) + ": " + std::strerror(errno);
    close(fd);
    return -1;
  }
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  bound = ntohs(address.sin_port);
  return fd;
}

// A host that has connected since the last look, or null.
std::unique_ptr<SlcanBus> accept_host(int listener, std::string& error) {
  pollfd p{listener, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return nullptr;
  const int fd = accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return nullptr;
  // Every reply and frame is due now: no Nagle batching behind the host's ACKs.
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  SlcanConfig config;
  config.adapter_end = true;
  return SlcanBus::adopt(fd, "tcp host", config, error);
}

struct Reported {
  bool booted = false;
  canopen::NmtState nmt = canopen::NmtState::kBootUp;
  cia402::PowerState power = cia402::PowerState::kNotReadyToSwitchOn;
};

void report_changes(double t_s, const std::vector<cia402::Cia402DriveEmulator>& drives, std::vector<Reported>& seen) {
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const auto& d = drives[i];
    Reported now{d.booted(), d.nmt_state(), d.power_state()};
    if (now.booted == seen[i].booted && now.nmt == seen[i].nmt && now.power == seen[i].power) continue;
    std::printf("%9.3f s  node %3u  %s, %s\n", t_s, unsigned{d.node()},
                std::string(d.booted() ? canopen::to_string(now.nmt) : "booting").c_str(),
                std::string(cia402::to_string(now.power)).c_str());
    std::fflush(stdout);
    seen[i] = now;
  }
}

int run(int argc, char** argv) {
  talus::platform::cli::CommandLine cl(
      "talus-drive-emulator",
      "Emulates a robot's CiA 402 drives (NMT, SDO, PDOs, heartbeat, EMCY, the power state\n"
      "machine, a first-order motor) behind a software slcan adapter: a pseudo-terminal\n"
      "(--pty; the host opens slcan:PATH) or a TCP port (--tcp; the host opens\n"
      "slcan-tcp:HOST:PORT). Prints every drive's state changes; stops on Ctrl-C.",
      {{"--robot", "ROBOT", "the drives of this robot's can section (default husky)"},
       {"--pty", "", "serve on a new pseudo-terminal"},
       {"--tcp", "PORT", "serve on this TCP port (0: any free port)"},
       {"--host", "ADDR", "the address to listen on (default 127.0.0.1)"},
       {"--faults", "LIST", "scripted faults, e.g. 5:2:fault=0x2310,8:1:heartbeat-silent"},
       {"--once", "", "with --tcp: stop when the first host disconnects"},
       {"--duration-s", "S", "stop after S seconds"}});
  if (!cl.parse(argc - 1, argv + 1)) return 0;
  if (cl.flag("--pty") == cl.value("--tcp").has_value()) throw UsageError("talus-drive-emulator: give --pty or --tcp PORT");
  const auto robot = talus::platform::load_robot_config(
      talus::platform::resolve_named_config("robots", cl.value_or("--robot", "husky"), "--robot"));
  if (!robot.can) throw UsageError("talus-drive-emulator: robot '" + robot.name + "' has no CAN drives");
  std::vector<cia402::Cia402DriveEmulator> drives;
  std::vector<canopen::NodeId> nodes;
  for (const auto& d : robot.can->master.drives) {
    drives.emplace_back(cia402::DriveEmulatorConfig{d.node, d.units, 0.05, 20'000'000, true});
    nodes.push_back(d.node);
  }
  std::string error;
  const auto faults = cia402::parse_drive_faults(cl.value_or("--faults", ""), nodes, error);
  if (!faults) throw UsageError("talus-drive-emulator: --faults: " + error);
  cia402::DriveFaultScript script(*faults);
  const auto duration_s = cl.number("--duration-s");
  std::vector<Reported> seen(drives.size());

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::unique_ptr<SlcanBus> bus;
  int listener = -1;
  if (cl.flag("--pty")) {
    std::string far_end;
    bus = open_pty(far_end, error);
    if (!bus) throw std::runtime_error("talus-drive-emulator: " + error);
    std::printf("talus-drive-emulator: %zu drives of %s on slcan:%s\n", drives.size(), robot.name.c_str(), far_end.c_str());
  } else {
    const auto port = cl.unsigned_value("--tcp");
    if (!port || *port > 65535) throw UsageError("talus-drive-emulator: --tcp takes a port 0-65535");
    std::uint16_t bound = 0;
    const std::string host = cl.value_or("--host", "127.0.0.1");
    listener = listen_tcp(host, static_cast<std::uint16_t>(*port), bound, error);
    if (listener < 0) throw std::runtime_error("talus-drive-emulator: " + error);
    std::printf("talus-drive-emulator: %zu drives of %s on slcan-tcp:%s:%u\n", drives.size(), robot.name.c_str(),
                host.c_str(), unsigned{bound});
  }
  std::fflush(stdout);

  // The drives are powered from the start and keep running without a host, their
  // frames going nowhere (a bus with no one else on it).
  VirtualCanNetwork nowhere;
  const auto unplugged = nowhere.attach("unplugged");
  const std::int64_t start_ns = talus::rt::MonotonicClock::now_ns();
  for (auto& drive : drives) drive.power_on(0);
  talus::rt::PeriodicTimer timer(start_ns, kPeriodNs);
  while (!g_stop) {
    const std::int64_t now_ns = timer.release_time_ns(timer.wait_next()) - start_ns;
    if (duration_s && static_cast<double>(now_ns) * 1e-9 >= *duration_s) break;
    if (!bus && listener >= 0 && (bus = accept_host(listener, error))) {
      std::printf("%9.3f s  a host connected\n", static_cast<double>(now_ns) * 1e-9);
    }
    script.apply_due(now_ns, drives);
    serve_drives(bus ? static_cast<CanBus&>(*bus) : *unplugged, drives, now_ns);
    report_changes(static_cast<double>(now_ns) * 1e-9, drives, seen);
    if (bus && bus->stream_ended()) {
      std::printf("%9.3f s  the host disconnected\n", static_cast<double>(now_ns) * 1e-9);
      bus.reset();
      if (listener < 0 || cl.flag("--once")) break;
    }
    std::fflush(stdout);
  }
  if (listener >= 0) close(listener);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const talus::platform::ConfigException& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
