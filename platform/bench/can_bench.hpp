#pragma once
// `talus bench-can`: a technician's first hour with a robot's drives. Brings every drive
// of the robot's `can:` section up through the CiA 402 master, prints each transition
// with its time, optionally runs a velocity step profile (+v, 0, -v, 0 at every wheel)
// and reports each drive's response, and stops safely — zero, then shutdown — on the
// profile's end, on Ctrl-C, or at the first fault, lost heartbeat, failed drive or
// bus-off. The caller owns time: step() once per control period, on a real clock with a
// bench, or on a virtual one with emulated drives.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "drivers/can_bus.hpp"
#include "drivers/cia402_master.hpp"
#include "platform/bench/profile_options.hpp"
#include "platform/bench/step_profile.hpp"
#include "platform/bench/step_response.hpp"
#include "platform/robot/robot_config.hpp"

namespace talus::platform::bench {

struct BenchOptions {
  ProfileOptions steps;  // speed_fraction: of the top wheel speed (max_speed_mps / wheel radius)
  double bring_up_timeout_s = 10;
  double stop_s = 0.5;            // at zero before the drives are shut down
};

class CanBench {
 public:
  // `robot` must have a can section; `period_ns` is the control period. Prints to `out`.
  CanBench(drivers::CanBus& bus, const RobotConfig& robot, std::int64_t period_ns, BenchOptions options, std::FILE* out);

  // One control period; false once the bench has finished.
  bool step(std::int64_t now_ns);
  // Ctrl-C: stop safely from wherever it is.
  void interrupt() noexcept;

  // 0: every drive came up (and the profile ran); 1: a failure stopped it.
  int exit_code() const noexcept { return failed_ ? 1 : 0; }
  // One JSON object: the result, the bring-up time and every step's response per drive.
  std::string summary_json() const;
  const drivers::cia402::Cia402Master& master() const noexcept { return master_; }

 private:
  enum class Phase { kBringUp, kHolding, kProfile, kStopping, kDone };
  void report_events(std::int64_t now_ns);
  void stop(std::int64_t now_ns, const std::string& reason, bool failure);
  void finish_step(std::int64_t now_ns, double profile_t_s);  // report the step that ends
  std::string drive_name(std::uint8_t drive) const;

  drivers::cia402::Cia402Master master_;
  const RobotConfig& robot_;
  BenchOptions options_;
  std::FILE* out_;
  std::string bus_name_;
  Phase phase_ = Phase::kBringUp;
  bool started_ = false, failed_ = false, interrupted_ = false;
  std::string result_ = "ok", reason_;
  std::int64_t start_ns_ = 0, phase_ns_ = 0;
  double enabled_after_s_ = -1;
  StepProfile profile_;
  std::size_t segment_ = 0;
  std::vector<double> wheels_;
  std::vector<StepResponseMeter> meters_;
  std::vector<std::vector<StepResult>> responses_;  // [drive][step]
};

}  // namespace talus::platform::bench
