#include "drivers/can_bus_spec.hpp"

#include <charconv>

#include "drivers/virtual_can_bus.hpp"

namespace talus::drivers {
namespace {

constexpr std::string_view kForms =
    "socketcan:IF, slcan:PATH, slcan-tcp:HOST:PORT or virtual:NAME (e.g. socketcan:can0, slcan:/dev/ttyACM0, "
    "slcan-tcp:127.0.0.1:5000, virtual:sim)";

}  // namespace

std::optional<CanBusSpec> parse_can_bus_spec(std::string_view text, std::string& error) {
  const std::size_t colon = text.find(':');
  const std::string_view scheme = text.substr(0, colon), rest = colon == std::string_view::npos ? "" : text.substr(colon + 1);
  CanBusSpec spec;
  if (scheme == "socketcan") spec.kind = CanBusSpec::Kind::kSocketCan;
  else if (scheme == "slcan") spec.kind = CanBusSpec::Kind::kSlcanSerial;
  else if (scheme == "slcan-tcp") spec.kind = CanBusSpec::Kind::kSlcanTcp;
  else if (scheme == "virtual") spec.kind = CanBusSpec::Kind::kVirtual;
  else {
    error = "bus '" + std::string(text) + "': expected " + std::string(kForms);
    return std::nullopt;
  }
  if (colon == std::string_view::npos || rest.empty()) {
    error = "bus '" + std::string(text) + "': nothing after '" + std::string(scheme) + ":'; expected " +
            std::string(kForms);
    return std::nullopt;
  }
  if (spec.kind == CanBusSpec::Kind::kSlcanTcp) {
    const std::size_t port_colon = rest.rfind(':');
    unsigned port = 0;
    const std::string_view port_text = port_colon == std::string_view::npos ? "" : rest.substr(port_colon + 1);
    const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
    if (port_colon == 0 || port_text.empty() || ec != std::errc{} || end != port_text.data() + port_text.size() ||
        port == 0 || port > 65535) {
      error = "bus '" + std::string(text) + "': slcan-tcp needs HOST:PORT with a port from 1 to 65535";
      return std::nullopt;
    }
    std::string_view host = rest.substr(0, port_colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);  // [::1]
    spec.target = std::string(host);
    spec.port = static_cast<std::uint16_t>(port);
    return spec;
  }
  spec.target = std::string(rest);
  return spec;
}

std::unique_ptr<CanBus> open_can_bus(const CanBusSpec& spec, const CanBusOptions& options, std::string& error) {
  switch (spec.kind) {
    case CanBusSpec::Kind::kSocketCan: return SocketCanBus::open(spec.target, options.socketcan, error);
    case CanBusSpec::Kind::kSlcanSerial: return SlcanBus::open_serial(spec.target, options.slcan, error);
    case CanBusSpec::Kind::kSlcanTcp: return SlcanBus::open_tcp(spec.target, spec.port, options.slcan, error);
    case CanBusSpec::Kind::kVirtual:
      if (!options.network) {
        error = "virtual:" + spec.target +
                ": a virtual bus lives inside one process (the simulator, the tests); use socketcan: or slcan: here";
        return nullptr;
      }
      return options.network->attach(spec.target, options.virtual_ring_frames);
  }
  error = "unknown bus kind";
  return nullptr;
}

}  // namespace talus::drivers
