#include "platform/bench/bench_legged_command.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/body_velocity_datagram.hpp"
#include "drivers/udp_sink.hpp"
#include "platform/bench/profile_options.hpp"
#include "platform/bench/step_profile.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/config/named_config.hpp"
#include "platform/robot/robot_config.hpp"
#include "rt/monotonic_clock.hpp"

namespace talus::platform::bench {
namespace {

using cli::UsageError;

std::atomic<bool> g_interrupted{false};
void on_interrupt(int) { g_interrupted = true; }

constexpr double kHoldS = 0.5;  // at zero before the profile and after it
constexpr double kDefaultRateHz = 50;

std::vector<cli::OptionSpec> options_for_bench_legged() {
  std::vector<cli::OptionSpec> specs = {
      {"--config", "ROBOT", "built-in robot (config/robots/) or a robot YAML (required)"},
      {"--udp", "HOST:PORT", "the legged controller's body velocity port (required)"}};
  for (auto& spec : profile_option_specs("datagrams per second", kDefaultRateHz)) specs.push_back(std::move(spec));
  return specs;
}

}  // namespace

int bench_legged_command(int argc, char** argv) {
  cli::CommandLine cl("bench-legged",
                      "Sends a legged robot's controller the body velocity datagram (32 bytes, \"TDC1\";\n"
                      "drivers/body_velocity_datagram.hpp) over UDP at the control rate: zero, then +v,\n"
                      "0, -v, 0 on forward speed with --profile steps, then zero. Ctrl-C ends it at zero.\n"
                      "Exit 1 when no controller listens at the address; the last line is a JSON summary.",
                      options_for_bench_legged());
  if (!cl.parse(argc, argv)) return 0;
  const auto config = cl.value("--config");
  const auto destination = cl.value("--udp");
  if (!config || !destination) throw UsageError("talus bench-legged: --config ROBOT and --udp HOST:PORT are required");
  const RobotConfig robot = load_robot_config(resolve_named_config("robots", *config, "--config"));
  if (robot.kind != PlatformKind::kLegged) {
    throw UsageError("talus bench-legged: robot '" + robot.name + "' is " + to_string(robot.kind) + ": its drives are on CAN (bench-can)");
  }
  const ProfileOptions options = read_profile_options(cl, "bench-legged", kDefaultRateHz);
  const double rate_hz = options.rate_hz;
  std::string error;
  const auto sink = drivers::UdpSink::open(*destination, error);
  if (!sink) throw std::runtime_error("bench-legged: --udp " + error);

  const StepProfile profile(options.speed_fraction * robot.max_speed_mps, options.step_s);
  const double profile_s = options.profile ? options.step_s * StepProfile::kLevels : 0;
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  std::printf("bench-legged: %s, body velocity to %s at %.0f Hz\n", robot.name.c_str(), destination->c_str(), rate_hz);
  std::signal(SIGINT, on_interrupt);
  const std::int64_t start_ns = rt::MonotonicClock::now_ns();
  rt::PeriodicTimer timer(start_ns, period_ns);
  std::uint32_t sequence = 0;
  std::size_t level = ~std::size_t{0};
  bool interrupted = false;
  for (;;) {
    const std::int64_t now_ns = timer.release_time_ns(timer.wait_next()) - start_ns;
    const double t_s = static_cast<double>(now_ns) * 1e-9;
    interrupted = interrupted || g_interrupted.exchange(false);
    if (t_s >= 2 * kHoldS + profile_s || (interrupted && level == StepProfile::kLevels)) break;
    const bool profiling = !interrupted && t_s >= kHoldS && t_s < kHoldS + profile_s;
    const double speed_mps = profiling ? profile.at(t_s - kHoldS) : 0.0;
    const std::size_t now_level = profiling ? profile.level(t_s - kHoldS) : StepProfile::kLevels;
    if (now_level != level) {
      std::printf("%9.3f s  speed %+.2f m/s\n", t_s, speed_mps);
      std::fflush(stdout);
      level = now_level;
    }
    sink->send({}, drivers::encode_body_velocity({speed_mps, 0, 0}, sequence++));
  }
  std::signal(SIGINT, SIG_DFL);
  const drivers::UdpSinkCounters& c = sink->counters();
  const bool heard = c.refused == 0 && c.errors == 0;
  std::printf("{\"bench\": \"legged\", \"robot\": \"%s\", \"result\": \"%s\", \"datagrams\": %u, \"sent\": %llu, "
              "\"dropped\": %llu, \"refused\": %llu}\n",
              robot.name.c_str(), heard ? (interrupted ? "interrupted" : "ok") : "no listener", sequence,
              static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.dropped),
              static_cast<unsigned long long>(c.refused));
  if (!heard) std::fprintf(stderr, "talus bench-legged: nothing listens at %s (the kernel refused the datagrams)\n", destination->c_str());
  return heard ? 0 : 1;
}

}  // namespace talus::platform::bench
