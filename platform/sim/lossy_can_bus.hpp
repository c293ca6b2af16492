#pragma once
// The drives' end of the simulated CAN bus as a `can_drop` fault leaves it
// (platform/sim/fault_script.hpp): each frame the drives send or would receive is lost with
// the set probability, for every receiver at once, as if noise had destroyed it past every
// retransmission. The sender is not told (its controller saw the frame leave); the master
// learns of it only by what stops arriving: feedback, heartbeats, SDO answers. Losses are
// drawn from the run's seed, so a run loses the same frames each time. Single-threaded:
// the simulator's physics step is its only user.
#include <cstdint>

#include "drivers/can_bus.hpp"
#include "platform/sim/world/seeded_random.hpp"

namespace talus::platform::sim {

class LossyCanBus final : public drivers::CanBus {
 public:
  static constexpr std::uint64_t kStream = 104;  // the losses' random stream

  LossyCanBus(drivers::CanBus& bus, std::uint64_t seed) noexcept : bus_(bus), random_(seed, kStream) {}

  // The probability a frame is lost, from now on; 0 ends the fault.
  void set_loss(double probability) noexcept { loss_ = probability; }
  std::uint64_t lost() const noexcept { return lost_; }

  drivers::CanSendResult send(const drivers::CanFrame& frame) noexcept override {
    return lose() ? drivers::CanSendResult::kSent : bus_.send(frame);
  }
  bool receive(drivers::CanFrame& frame) noexcept override {
    while (bus_.receive(frame)) {
      if (!lose()) return true;
    }
    return false;
  }
  drivers::CanBusState state() const noexcept override { return bus_.state(); }
  drivers::CanBusCounters counters() const noexcept override { return bus_.counters(); }
  std::string_view name() const noexcept override { return bus_.name(); }
  bool request_restart() noexcept override { return bus_.request_restart(); }

 private:
  // Draws only while the fault lasts, so a run without it keeps its random stream untouched.
  bool lose() noexcept {
    if (loss_ <= 0 || random_.unit() >= loss_) return false;
    ++lost_;
    return true;
  }

  drivers::CanBus& bus_;
  SeededRandom random_;
  double loss_ = 0;
  std::uint64_t lost_ = 0;
};

}  // namespace talus::platform::sim
