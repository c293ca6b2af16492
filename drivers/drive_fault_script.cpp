#include "drivers/drive_fault_script.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <utility>

namespace talus::drivers::cia402 {
namespace {

constexpr std::array<std::pair<std::string_view, DriveFaultAction>, 11> kActions{{
    {"fault", DriveFaultAction::kFault},
    {"sticky-fault", DriveFaultAction::kStickyFault},
    {"heartbeat-silent", DriveFaultAction::kHeartbeatSilent},
    {"heartbeat-back", DriveFaultAction::kHeartbeatBack},
    {"pdo-silent", DriveFaultAction::kPdoSilent},
    {"pdo-back", DriveFaultAction::kPdoBack},
    {"refuse-enable", DriveFaultAction::kRefuseEnable},
    {"accept-enable", DriveFaultAction::kAcceptEnable},
    {"bus-silent", DriveFaultAction::kBusSilent},
    {"bus-back", DriveFaultAction::kBusBack},
    {"power-cycle", DriveFaultAction::kPowerCycle},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::optional<std::uint64_t> parse_unsigned(std::string_view s, int base) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value, base);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return value;
}

// Seconds as written ("8.5"): digits, at most one point.
std::optional<double> parse_seconds(std::string_view s) {
  double value = 0, scale = 0;
  if (s.empty()) return std::nullopt;
  for (const char c : s) {
    if (c == '.' && scale == 0) {
      scale = 1;
    } else if (c >= '0' && c <= '9') {
      if (scale == 0) {
        value = value * 10 + (c - '0');
      } else {
        scale /= 10;
        value += (c - '0') * scale;
      }
    } else {
      return std::nullopt;
    }
  }
  return value;
}

std::optional<DriveFault> parse_one(std::string_view item, std::string& error) {
  const std::size_t first = item.find(':'), second = item.find(':', first + 1);
  if (first == std::string_view::npos || second == std::string_view::npos) {
    error = "'" + std::string(item) + "': expected SECONDS:NODE:WHAT";
    return std::nullopt;
  }
  DriveFault fault;
  const auto seconds = parse_seconds(item.substr(0, first));
  const auto node = parse_unsigned(item.substr(first + 1, second - first - 1), 10);
  if (!seconds) {
    error = "'" + std::string(item) + "': the time is not seconds";
    return std::nullopt;
  }
  if (!node || *node < 1 || *node > canopen::kMaxNodeId) {
    error = "'" + std::string(item) + "': the node is not 1-127";
    return std::nullopt;
  }
  fault.at_ns = static_cast<std::int64_t>(std::llround(*seconds * 1e9));
  fault.node = static_cast<canopen::NodeId>(*node);
  std::string_view what = item.substr(second + 1);
  std::string_view code;
  if (const std::size_t equals = what.find('='); equals != std::string_view::npos) {
    code = what.substr(equals + 1);
    what = what.substr(0, equals);
  }
  const auto known = std::find_if(kActions.begin(), kActions.end(), [&](const auto& a) { return a.first == what; });
  if (known == kActions.end()) {
    error = "'" + std::string(item) + "': '" + std::string(what) +
            "' is not fault, sticky-fault, heartbeat-silent, heartbeat-back, pdo-silent, pdo-back, "
            "refuse-enable, accept-enable, bus-silent, bus-back or power-cycle";
    return std::nullopt;
  }
  fault.action = known->second;
  if (!code.empty()) {
    const bool hex = code.size() > 2 && code[0] == '0' && (code[1] == 'x' || code[1] == 'X');
    const auto value = parse_unsigned(hex ? code.substr(2) : code, hex ? 16 : 10);
    const bool takes_code = fault.action == DriveFaultAction::kFault || fault.action == DriveFaultAction::kStickyFault;
    if (!takes_code || !value || *value > 0xFFFF || *value == 0) {
      error = "'" + std::string(item) + "': " + (takes_code ? "the error code is not 0x0001-0xFFFF" : "only a fault takes an error code");
      return std::nullopt;
    }
    fault.error_code = static_cast<std::uint16_t>(*value);
  }
  return fault;
}

}  // namespace

std::string_view to_string(DriveFaultAction action) noexcept {
  for (const auto& [name, value] : kActions) {
    if (value == action) return name;
  }
  return "?";
}

std::optional<std::vector<DriveFault>> parse_drive_faults(std::string_view text, std::span<const canopen::NodeId> nodes,
                                                          std::string& error) {
  std::vector<DriveFault> faults;
  while (!trim(text).empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = trim(text.substr(0, comma));
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const auto fault = parse_one(item, error);
    if (!fault) return std::nullopt;
    if (std::find(nodes.begin(), nodes.end(), fault->node) == nodes.end()) {
      error = "'" + std::string(item) + "': no drive has node " + std::to_string(fault->node);
      return std::nullopt;
    }
    faults.push_back(*fault);
  }
  std::stable_sort(faults.begin(), faults.end(), [](const DriveFault& a, const DriveFault& b) { return a.at_ns < b.at_ns; });
  return faults;
}

std::size_t DriveFaultScript::apply_due(std::int64_t now_ns, std::span<Cia402DriveEmulator> drives) noexcept {
  std::size_t applied = 0;
  for (; next_ < faults_.size() && faults_[next_].at_ns <= now_ns; ++next_) {
    const DriveFault& fault = faults_[next_];
    const auto drive = std::find_if(drives.begin(), drives.end(), [&](const auto& d) { return d.node() == fault.node; });
    if (drive == drives.end()) continue;
    ++applied;
    switch (fault.action) {
      case DriveFaultAction::kFault: drive->inject_fault(fault.error_code); break;
      case DriveFaultAction::kStickyFault: drive->inject_fault(fault.error_code, true); break;
      case DriveFaultAction::kHeartbeatSilent: drive->set_heartbeat_silent(true); break;
      case DriveFaultAction::kHeartbeatBack: drive->set_heartbeat_silent(false); break;
      case DriveFaultAction::kPdoSilent: drive->set_tpdo_silent(true); break;
      case DriveFaultAction::kPdoBack: drive->set_tpdo_silent(false); break;
      case DriveFaultAction::kRefuseEnable: drive->set_refuse_enable(true); break;
      case DriveFaultAction::kAcceptEnable: drive->set_refuse_enable(false); break;
      case DriveFaultAction::kBusSilent: drive->set_bus_silent(true); break;
      case DriveFaultAction::kBusBack: drive->set_bus_silent(false); break;
      case DriveFaultAction::kPowerCycle: drive->power_on(now_ns); break;
    }
  }
  return applied;
}

}  // namespace talus::drivers::cia402
