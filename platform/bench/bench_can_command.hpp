#pragma once
// `talus bench-can --bus SPEC --config ROBOT [--profile steps]`: see can_bench.hpp. On a
// real bus it runs in real time; with --emulate the robot's drives are emulated on a
// virtual bus in virtual time (a rehearsal, and the test of this command).
namespace talus::platform::bench {

int bench_can_command(int argc, char** argv);

}  // namespace talus::platform::bench
