#pragma once
// The benches' velocity profile: +v, 0, −v, 0, each level held `step_s`.
#include <cstddef>

namespace talus::platform::bench {

class StepProfile {
 public:
  static constexpr std::size_t kLevels = 4;
  StepProfile(double peak, double step_s) noexcept : peak_(peak), step_s_(step_s) {}
  // The level `t_s` into the profile falls in (kLevels once it is over).
  std::size_t level(double t_s) const noexcept {
    const auto k = static_cast<std::size_t>(t_s / step_s_);
    return k < kLevels ? k : kLevels;
  }
  double at(double t_s) const noexcept {
    switch (level(t_s)) {
      case 0: return peak_;
      case 2: return -peak_;
      default: return 0;
    }
  }
  double peak() const noexcept { return peak_; }
  double step_s() const noexcept { return step_s_; }

 private:
  double peak_, step_s_;
};

}  // namespace talus::platform::bench
