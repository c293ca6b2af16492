#pragma once
// `talus bench-legged --config ROBOT --udp HOST:PORT`: the legged robot's counterpart of
// bench-can. A legged robot's own controller takes body velocity from Talus over UDP
// (drivers/body_velocity_datagram.hpp); this sends it the bench's step profile on forward
// speed — zero, +v, 0, −v, 0, zero — one datagram per period, in real time, and says how
// many left, how many the socket dropped, and whether anyone was listening.
namespace talus::platform::bench {

int bench_legged_command(int argc, char** argv);

}  // namespace talus::platform::bench
