#include "drivers/can_bus.hpp"

namespace talus::drivers {

std::string_view to_string(CanBusState state) noexcept {
  switch (state) {
    case CanBusState::kErrorActive: return "error-active";
    case CanBusState::kErrorWarning: return "error-warning";
    case CanBusState::kErrorPassive: return "error-passive";
    case CanBusState::kBusOff: return "bus-off";
  }
  return "unknown";
}

}  // namespace talus::drivers
