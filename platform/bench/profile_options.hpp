#pragma once
// The options both benches take for their step profile, read and checked alike:
// --profile steps, --step-s S, --speed-fraction F, --rate-hz HZ.
#include <string>
#include <vector>

#include "platform/cli/command_line.hpp"

namespace talus::platform::bench {

struct ProfileOptions {
  bool profile = false;
  double step_s = 2.0;
  double speed_fraction = 0.3;  // of the robot's top speed
  double rate_hz = 100;
};

// The four options' specs for a CommandLine; `rate_help` says what the rate paces.
std::vector<cli::OptionSpec> profile_option_specs(const std::string& rate_help, double default_rate_hz);
// Throws cli::UsageError naming `command` for a value out of range.
ProfileOptions read_profile_options(const cli::CommandLine& cl, const std::string& command, double default_rate_hz);

}  // namespace talus::platform::bench
