// `talus bench-can` and `talus-drive-emulator` as a technician runs them: a rehearsal on
// emulated drives in virtual time (exact timings), a scripted fault that stops it, the
// failures that must exit 1 at start, and the real thing over slcan TCP in real time —
// with Talus as the host, and with Debian's python-can as an independent one. And
// `talus bench-legged`, whose datagrams a UDP socket here receives.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../support/run_command.hpp"
#include "drivers/body_velocity_datagram.hpp"

namespace {

using talus::testing::CommandResult;
using talus::testing::run_command;

const std::string kBin = TALUS_BINARY_DIR;

CommandResult talus(const std::string& args) { return run_command(kBin + "/talus " + args); }

std::string last_line(const std::string& output) {
  const std::size_t end = output.find_last_not_of('\n');
  const std::size_t start = output.rfind('\n', end);
  return output.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
}

// The emulator started in the background; its first line names where it serves:
// "... on slcan-tcp:127.0.0.1:PORT" or "... on slcan:/dev/pts/N".
struct EmulatorProcess {
  explicit EmulatorProcess(const std::string& args) {
    pipe = popen((kBin + "/talus-drive-emulator " + args + " 2>&1").c_str(), "r");
    char line[256] = {};
    if (pipe && std::fgets(line, sizeof line, pipe)) first_line = line;
    const std::size_t on = first_line.find(" on ");
    if (on != std::string::npos) bus = first_line.substr(on + 4, first_line.find('\n') - on - 4);
    const std::size_t colon = first_line.rfind(':');
    if (colon != std::string::npos) port = std::atoi(first_line.c_str() + colon + 1);
  }
  // Waits for it to end (it does when its host disconnects) and returns what it printed.
  std::string finish() {
    std::string rest;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) rest.append(buffer, n);
    pclose(pipe);
    return rest;
  }
  FILE* pipe = nullptr;
  std::string first_line, bus;
  int port = 0;
};

TEST(BenchCan, RehearsesOnEmulatedDrivesWithExactTimings) {
  const CommandResult r = talus("bench-can --config husky --emulate --profile steps --step-s 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Boot-up 20 ms, 28 configuration SDOs, start, the first heartbeat at 330 ms, three
  // controlwords; the bench sees "all enabled" on the next period.
  EXPECT_NE(r.output.find("    0.360 s  right        enabled\n    0.370 s  all 2 drives enabled"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("profile: +1.82, 0, -1.82, 0 rad/s at every wheel, 1.0 s each"), std::string::npos);
  // The RPDO leaves at period k, the drive applies it at that SYNC, and the TPDO that
  // shows it moving answers the SYNC of k + 1: read at k + 2. The emulated motor's time
  // constant is 50 ms.
  EXPECT_NE(r.output.find("step 1 to +1.82 rad/s:  left latency 20 ms, 90% 130 ms"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopping: profile done"), std::string::npos);
  const std::string json = last_line(r.output);
  EXPECT_EQ(json.rfind("{\"bench\": \"can\", \"robot\": \"husky\", \"result\": \"ok\", \"enabled_after_s\": 0.370", 0), 0u) << json;
  EXPECT_NE(json.find("{\"drive\": \"right\", \"step\": 3, \"to_radps\": -1.818, \"latency_ms\": 20.0, \"rise_90_ms\": 130.0"),
            std::string::npos) << json;
}

TEST(BenchCan, AFaultStopsTheProfileAndExitsOne) {
  const CommandResult r = talus("bench-can --config husky --emulate --profile steps --faults 3:2:fault=0x2310");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("    3.000 s  right        emergency 0x2310 (register 0x01) current"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    3.000 s  stopping: right: fault"), std::string::npos) << r.output;
  EXPECT_NE(last_line(r.output).find("\"result\": \"failed\", \"reason\": \"right: fault\""), std::string::npos);
}

TEST(BenchCan, ADriveThatNeverAnswersFailsTheBringUp) {
  const CommandResult r = talus("bench-can --config husky --emulate --faults 0:1:bus-silent");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("    6.000 s  left         failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopping: left: failed"), std::string::npos) << r.output;
}

TEST(BenchCan, ABusThatCannotBeOpenedExitsOneSayingWhy) {
  const CommandResult socketcan = talus("bench-can --config husky --bus socketcan:can0");
  EXPECT_EQ(socketcan.exit_code, 1) << socketcan.output;
  EXPECT_NE(socketcan.output.find("socketcan:can0: "), std::string::npos) << socketcan.output;
  const CommandResult refused = talus("bench-can --config husky --bus slcan-tcp:127.0.0.1:1");
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("slcan-tcp:127.0.0.1:1: cannot connect: Connection refused"), std::string::npos);
  EXPECT_EQ(talus("bench-can --config spot").exit_code, 2);  // legged: no CAN drives
  EXPECT_EQ(talus("bench-can --config husky --profile ramps").exit_code, 2);
  EXPECT_EQ(talus("bench-can --config husky --faults 1:1:fault").exit_code, 2);  // needs --emulate
  const CommandResult nobody = talus("bench-can --config husky --emulate --faults 1:9:fault");
  EXPECT_EQ(nobody.exit_code, 2);
  EXPECT_NE(nobody.output.find("'1:9:fault': no drive has node 9"), std::string::npos) << nobody.output;
}

TEST(BenchCan, BringsUpTheEmulatorOverSlcanTcpInRealTime) {
  EmulatorProcess emulator("--tcp 0 --once --duration-s 20 --robot husky");
  ASSERT_GT(emulator.port, 0) << emulator.first_line;
  const CommandResult r = talus("bench-can --config husky --bus slcan-tcp:127.0.0.1:" + std::to_string(emulator.port) +
                                " --profile steps --step-s 0.3");
  const std::string emulated = emulator.finish();
  ASSERT_EQ(r.exit_code, 0) << r.output << emulated;
  EXPECT_NE(r.output.find("all 2 drives enabled"), std::string::npos);
  EXPECT_NE(last_line(r.output).find("\"result\": \"ok\""), std::string::npos) << r.output;
  // Both ends saw the same session: the emulator's drives went operational and enabled,
  // then were shut down when the bench ended.
  EXPECT_NE(emulated.find("node   2  operational, operation enabled"), std::string::npos) << emulated;
  EXPECT_NE(emulated.find("node   1  operational, ready to switch on"), std::string::npos) << emulated;
  EXPECT_NE(emulated.find("the host disconnected"), std::string::npos) << emulated;
}

TEST(BenchCan, CtrlCStopsSafelyAndExitsZero) {
  EmulatorProcess emulator("--tcp 0 --once --duration-s 20 --robot husky");
  ASSERT_GT(emulator.port, 0) << emulator.first_line;
  // SIGINT 1.5 s in: the drives are up (0.38 s) and the profile's first step is running.
  const CommandResult r = run_command("timeout --preserve-status -s INT 1.5 " + kBin + "/talus bench-can --config husky "
                                      "--bus slcan-tcp:127.0.0.1:" + std::to_string(emulator.port) + " --profile steps");
  const std::string emulated = emulator.finish();
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopping: interrupted"), std::string::npos) << r.output;
  EXPECT_NE(last_line(r.output).find("\"result\": \"interrupted\""), std::string::npos) << r.output;
  // Zero, then shutdown: the drives end ready to switch on, not enabled.
  EXPECT_NE(emulated.find("node   1  operational, ready to switch on"), std::string::npos) << emulated;
}

TEST(BenchCan, BringsUpTheTrackedRobotsEmulatorOverAPseudoTerminal) {
  EmulatorProcess emulator("--pty --duration-s 3 --robot telemax");
  ASSERT_EQ(emulator.bus.rfind("slcan:/dev/pts/", 0), 0u) << emulator.first_line;
  const CommandResult r = talus("bench-can --config telemax --bus " + emulator.bus);
  emulator.finish();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("right_track  enabled"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("all 2 drives enabled"), std::string::npos) << r.output;
}

TEST(BenchCan, DebiansPythonCanTalksCanopenToTheEmulator) {
  if (std::system("/usr/bin/python3 -c 'import can' 2>/dev/null") != 0) {
    GTEST_SKIP() << "Debian's python3-can is not installed (tools/install-deps installs it)";
  }
  EmulatorProcess emulator("--tcp 0 --once --duration-s 20 --robot husky");
  ASSERT_GT(emulator.port, 0) << emulator.first_line;
  const CommandResult host = run_command("/usr/bin/python3 " + std::string(TALUS_SOURCE_DIR) +
                                         "/tests/support/canopen_python_host.py socket://127.0.0.1:" +
                                         std::to_string(emulator.port) + " 2");
  const std::string emulated = emulator.finish();
  ASSERT_EQ(host.exit_code, 0) << host.output << emulated;
  EXPECT_EQ(host.output, "boot-up\ndevice type 0x00020192\n");
}

// A legged controller's port on the loopback interface: what bench-legged sent, read
// after it has finished (a couple of seconds of 32-byte datagrams fit the socket buffer).
TEST(BenchLegged, SendsTheStepProfileAsBodyVelocityDatagrams) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string port = std::to_string(ntohs(address.sin_port));
  const CommandResult r = talus("bench-legged --config spot --udp 127.0.0.1:" + port + " --profile steps --step-s 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<talus::drivers::BodyVelocityDatagram> received;
  std::array<std::byte, 64> buffer{};
  for (ssize_t n; (n = recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT)) > 0;) {
    const auto datagram = talus::drivers::decode_body_velocity({buffer.data(), static_cast<std::size_t>(n)});
    ASSERT_TRUE(datagram);
    received.push_back(*datagram);
  }
  close(fd);
  // 0.5 s at zero, 4 x 0.2 s of profile, 0.5 s at zero, at 50 Hz: 90 datagrams.
  ASSERT_EQ(received.size(), 90u) << r.output;
  for (std::size_t i = 0; i < received.size(); ++i) EXPECT_EQ(received[i].sequence, i);
  double top = 0, bottom = 0;
  for (const auto& d : received) {
    top = std::max(top, d.velocity.speed_mps);
    bottom = std::min(bottom, d.velocity.speed_mps);
    EXPECT_EQ(d.velocity.lateral_mps, 0.0);
  }
  EXPECT_DOUBLE_EQ(top, 0.3 * 1.6);  // 30 % of Spot's 1.6 m/s
  EXPECT_DOUBLE_EQ(bottom, -0.3 * 1.6);
  EXPECT_EQ(received.front().velocity.speed_mps, 0.0);
  EXPECT_EQ(received.back().velocity.speed_mps, 0.0);
  EXPECT_NE(last_line(r.output).find("\"result\": \"ok\", \"datagrams\": 90"), std::string::npos) << r.output;
}

TEST(BenchLegged, ExitsOneWhenNoControllerListensAndRefusesAWheeledRobot) {
  const CommandResult r = talus("bench-legged --config spot --udp 127.0.0.1:9 --rate-hz 100");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("nothing listens at 127.0.0.1:9"), std::string::npos) << r.output;
  EXPECT_EQ(talus("bench-legged --config husky --udp 127.0.0.1:9").exit_code, 2);
}

}  // namespace
