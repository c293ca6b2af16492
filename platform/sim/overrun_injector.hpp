#pragma once
// A task made to overrun its budget (a fault script's task_overrun): the task itself, but
// each instance released while one of its faults lasts first sleeps that fault's `us`, so
// the executive measures a real overrun and the task health (rt/health_task.hpp) judges it
// as it would any. The outputs are the task's own: a replay needs no injector.
#include <chrono>
#include <thread>
#include <vector>

#include "platform/sim/fault_script.hpp"
#include "rt/task.hpp"

namespace talus::platform::sim {

class OverrunInjector final : public rt::Task {
 public:
  OverrunInjector(rt::Task& task, std::vector<Fault> overruns) : task_(task), overruns_(std::move(overruns)) {}
  void step(const rt::TaskContext& context) override {
    const double t_s = static_cast<double>(context.time_ns) * 1e-9;
    for (const Fault& f : overruns_) {
      if (f.active_at(t_s)) {
        std::this_thread::sleep_for(std::chrono::microseconds(f.us));
        break;
      }
    }
    task_.step(context);
  }

 private:
  rt::Task& task_;
  std::vector<Fault> overruns_;
};

}  // namespace talus::platform::sim
