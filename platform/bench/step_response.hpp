#pragma once
// How a drive answers one velocity step, from the setpoint sent and the feedback read
// each period: the latency until the feedback has moved a tenth of the way (dead time of
// the bus, the drive's loop and the motor), the time to nine tenths, and the RMS tracking
// error over the step's second half (the steady state).
#include <cstddef>
#include <cstdint>

namespace talus::platform::bench {

struct StepResult {
  double from_radps = 0, to_radps = 0;
  double latency_s = -1;  // -1: the feedback never moved a tenth of the way
  double rise_s = -1;     // to nine tenths; -1: never
  double rms_error_radps = 0;
};

class StepResponseMeter {
 public:
  void begin(double t_s, double from_radps, double to_radps, double duration_s) noexcept;
  void sample(double t_s, double feedback_radps) noexcept;
  StepResult result() const noexcept;

 private:
  StepResult result_;
  double start_s_ = 0, duration_s_ = 0;
  double squared_error_ = 0;
  std::size_t steady_samples_ = 0;
};

}  // namespace talus::platform::bench
