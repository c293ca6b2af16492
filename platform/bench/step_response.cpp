#include "platform/bench/step_response.hpp"

#include <cmath>

namespace talus::platform::bench {

void StepResponseMeter::begin(double t_s, double from_radps, double to_radps, double duration_s) noexcept {
  result_ = StepResult{from_radps, to_radps, -1, -1, 0};
  start_s_ = t_s;
  duration_s_ = duration_s;
  squared_error_ = 0;
  steady_samples_ = 0;
}

void StepResponseMeter::sample(double t_s, double feedback_radps) noexcept {
  const double step = result_.to_radps - result_.from_radps;
  const double done = step == 0 ? 1 : (feedback_radps - result_.from_radps) / step;
  const double elapsed_s = t_s - start_s_;
  if (result_.latency_s < 0 && done >= 0.1) result_.latency_s = elapsed_s;
  if (result_.rise_s < 0 && done >= 0.9) result_.rise_s = elapsed_s;
  if (elapsed_s >= duration_s_ / 2) {
    const double error = result_.to_radps - feedback_radps;
    squared_error_ += error * error;
    ++steady_samples_;
  }
}

StepResult StepResponseMeter::result() const noexcept {
  StepResult r = result_;
  r.rms_error_radps = steady_samples_ ? std::sqrt(squared_error_ / static_cast<double>(steady_samples_)) : 0;
  return r;
}

}  // namespace talus::platform::bench
