#pragma once
// The in-process CAN bus of the simulator and the tests: named buses, each a broadcast
// medium shared by the endpoints attached to it. A frame sent by one endpoint is copied
// into the receive ring of every other endpoint on its bus, in the order the sends were
// made, so a single-threaded run delivers the same frames in the same order every time.
// Endpoints may live on different threads: each bus has one lock, held for a copy.
//
// Receive time is the network's, set by its owner (the simulated platform sets it each
// tick); nothing here reads a clock. A bus can be put in bus-off (fault injection):
// nothing is delivered, and send() fails, until an endpoint's request_restart() takes it
// back to error-active (a transient fault; a persistent one is injected again).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/can_bus.hpp"
#include "drivers/can_frame_ring.hpp"

namespace talus::drivers {

class VirtualCanBus;

class VirtualCanNetwork {
 public:
  VirtualCanNetwork() = default;
  VirtualCanNetwork(const VirtualCanNetwork&) = delete;
  VirtualCanNetwork& operator=(const VirtualCanNetwork&) = delete;
  ~VirtualCanNetwork();

  // A new endpoint on bus `bus` (created on first use) with room for `ring_frames`
  // received frames. At start-up: it allocates. The network must outlive it.
  std::unique_ptr<VirtualCanBus> attach(std::string_view bus, std::size_t ring_frames = 256);

  void set_time_ns(std::int64_t now_ns) noexcept;
  // Fault injection: kBusOff silences the bus; any other state restores it.
  void set_state(std::string_view bus, CanBusState state) noexcept;

 private:
  friend class VirtualCanBus;
  struct Bus {
    std::string name;
    std::mutex lock;
    std::vector<VirtualCanBus*> endpoints;
    CanBusState state = CanBusState::kErrorActive;
  };
  Bus* find(std::string_view name) noexcept;
  std::vector<std::unique_ptr<Bus>> buses_;
  std::mutex buses_lock_;  // start-up only: attach and detach
  std::atomic<std::int64_t> now_ns_{0};
};

class VirtualCanBus final : public CanBus {
 public:
  ~VirtualCanBus() override;
  VirtualCanBus(const VirtualCanBus&) = delete;
  VirtualCanBus& operator=(const VirtualCanBus&) = delete;

  CanSendResult send(const CanFrame& frame) noexcept override;
  bool receive(CanFrame& frame) noexcept override;
  CanBusState state() const noexcept override;
  CanBusCounters counters() const noexcept override;
  std::string_view name() const noexcept override { return name_; }
  bool request_restart() noexcept override;

 private:
  friend class VirtualCanNetwork;
  VirtualCanBus(VirtualCanNetwork& network, VirtualCanNetwork::Bus& bus, std::size_t ring_frames);
  // With the bus locked: into this endpoint's ring, or counted as lost.
  void deliver(const CanFrame& frame) noexcept;

  VirtualCanNetwork& network_;
  VirtualCanNetwork::Bus& bus_;
  std::string name_;
  CanFrameRing ring_;       // guarded by bus_.lock
  CanBusCounters counters_;           // guarded by bus_.lock
};

}  // namespace talus::drivers
