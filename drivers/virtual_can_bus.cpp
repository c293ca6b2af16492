#include "drivers/virtual_can_bus.hpp"

namespace talus::drivers {

VirtualCanNetwork::~VirtualCanNetwork() = default;

VirtualCanNetwork::Bus* VirtualCanNetwork::find(std::string_view name) noexcept {
  for (const auto& bus : buses_) {
    if (bus->name == name) return bus.get();
  }
  return nullptr;
}

std::unique_ptr<VirtualCanBus> VirtualCanNetwork::attach(std::string_view bus_name, std::size_t ring_frames) {
  const std::lock_guard guard(buses_lock_);
  Bus* bus = find(bus_name);
  if (!bus) {
    buses_.push_back(std::make_unique<Bus>());
    bus = buses_.back().get();
    bus->name = std::string(bus_name);
  }
  std::unique_ptr<VirtualCanBus> endpoint(new VirtualCanBus(*this, *bus, ring_frames));
  const std::lock_guard bus_guard(bus->lock);
  bus->endpoints.push_back(endpoint.get());
  return endpoint;
}

void VirtualCanNetwork::set_time_ns(std::int64_t now_ns) noexcept { now_ns_.store(now_ns, std::memory_order_relaxed); }

void VirtualCanNetwork::set_state(std::string_view bus_name, CanBusState state) noexcept {
  const std::lock_guard guard(buses_lock_);
  Bus* bus = find(bus_name);
  if (!bus) return;
  const std::lock_guard bus_guard(bus->lock);
  if (state == CanBusState::kBusOff && bus->state != CanBusState::kBusOff) {
    for (VirtualCanBus* endpoint : bus->endpoints) ++endpoint->counters_.bus_off_events;
  }
  bus->state = state;
}

VirtualCanBus::VirtualCanBus(VirtualCanNetwork& network, VirtualCanNetwork::Bus& bus, std::size_t ring_frames)
    : network_(network), bus_(bus), name_("virtual:" + bus.name), ring_(ring_frames) {}

VirtualCanBus::~VirtualCanBus() {
  const std::lock_guard guard(bus_.lock);
  std::erase(bus_.endpoints, this);
}

void VirtualCanBus::deliver(const CanFrame& frame) noexcept {
  if (!ring_.push(frame)) ++counters_.receive_overflows;
}

CanSendResult VirtualCanBus::send(const CanFrame& frame) noexcept {
  const std::lock_guard guard(bus_.lock);
  if (!frame.valid()) {
    ++counters_.invalid_frames;
    return CanSendResult::kInvalid;
  }
  if (bus_.state == CanBusState::kBusOff) {
    ++counters_.transport_errors;
    return CanSendResult::kError;
  }
  CanFrame stamped = frame;
  stamped.stamp_ns = network_.now_ns_.load(std::memory_order_relaxed);
  if (stamped.remote) stamped.data = {};
  for (VirtualCanBus* endpoint : bus_.endpoints) {
    if (endpoint != this) endpoint->deliver(stamped);
  }
  ++counters_.sent;
  return CanSendResult::kSent;
}

bool VirtualCanBus::receive(CanFrame& frame) noexcept {
  const std::lock_guard guard(bus_.lock);
  if (!ring_.pop(frame)) return false;
  ++counters_.received;
  return true;
}

CanBusState VirtualCanBus::state() const noexcept {
  const std::lock_guard guard(bus_.lock);
  return bus_.state;
}

bool VirtualCanBus::request_restart() noexcept {
  const std::lock_guard guard(bus_.lock);
  if (bus_.state != CanBusState::kBusOff) return false;
  bus_.state = CanBusState::kErrorActive;
  ++counters_.restarts;
  return true;
}

CanBusCounters VirtualCanBus::counters() const noexcept {
  const std::lock_guard guard(bus_.lock);
  return counters_;
}

}  // namespace talus::drivers
