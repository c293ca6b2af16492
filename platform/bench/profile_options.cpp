#include "platform/bench/profile_options.hpp"

namespace talus::platform::bench {

std::vector<cli::OptionSpec> profile_option_specs(const std::string& rate_help, double default_rate_hz) {
  return {{"--profile", "steps", "run the step profile: +v, 0, -v, 0"},
          {"--step-s", "S", "seconds at each level of the profile (default 2)"},
          {"--speed-fraction", "F", "the profile's speed, of the robot's top speed (default 0.3)"},
          {"--rate-hz", "HZ", rate_help + " (default " + std::to_string(static_cast<int>(default_rate_hz)) + ")"}};
}

ProfileOptions read_profile_options(const cli::CommandLine& cl, const std::string& command, double default_rate_hz) {
  ProfileOptions o;
  if (const auto profile = cl.value("--profile")) {
    if (*profile != "steps") throw cli::UsageError("talus " + command + ": --profile takes 'steps'");
    o.profile = true;
  }
  o.step_s = cl.number("--step-s").value_or(o.step_s);
  o.speed_fraction = cl.number("--speed-fraction").value_or(o.speed_fraction);
  o.rate_hz = cl.number("--rate-hz").value_or(default_rate_hz);
  if (o.step_s <= 0 || o.speed_fraction <= 0 || o.speed_fraction > 1 || o.rate_hz < 1 || o.rate_hz > 1000) {
    throw cli::UsageError("talus " + command + ": --step-s > 0, --speed-fraction in (0, 1], --rate-hz in [1, 1000]");
  }
  return o;
}

}  // namespace talus::platform::bench
