#include "drivers/cia402_master.hpp"

#include <stdexcept>
#include <string>

#include "drivers/drive_units.hpp"

namespace talus::drivers::cia402 {

Cia402Master::Cia402Master(CanBus& bus, MasterConfig config) : bus_(bus), config_(std::move(config)) {
  drive_of_node_.fill(kNoDrive);
  if (config_.drives.size() >= kWholeBus) throw std::invalid_argument("cia402 master: too many drives");
  links_.reserve(config_.drives.size());
  for (const DriveConfig& drive : config_.drives) {
    if (drive.node < 1 || drive.node > canopen::kMaxNodeId || drive.node == config_.master_node) {
      throw std::invalid_argument("cia402 master: drive '" + drive.name + "' has node id " + std::to_string(drive.node) +
                                  " (1-127, not the master's " + std::to_string(config_.master_node) + ")");
    }
    if (drive_of_node_[drive.node] != kNoDrive) {
      throw std::invalid_argument("cia402 master: node id " + std::to_string(drive.node) + " given to two drives");
    }
    drive_of_node_[drive.node] = static_cast<std::uint8_t>(links_.size());
    links_.emplace_back(drive, config_, static_cast<std::uint8_t>(links_.size()), events_);
  }
}

void Cia402Master::start(std::int64_t now_ns) noexcept {
  for (DriveLink& link : links_) link.restart(bus_, now_ns);
  next_heartbeat_ns_ = now_ns;
}

bool Cia402Master::all_enabled() const noexcept {
  for (const DriveLink& link : links_) {
    if (!link.enabled()) return false;
  }
  return !links_.empty();
}

void Cia402Master::receive_all(std::int64_t now_ns) noexcept {
  CanFrame frame;
  while (bus_.receive(frame)) {
    const auto cob = canopen::split_cob_id(frame);
    if (!cob || cob->node == 0 || drive_of_node_[cob->node] == kNoDrive) {
      ++counters_.foreign_frames;
      continue;
    }
    switch (cob->function) {
      case canopen::kHeartbeatFunction:
      case canopen::kSdoResponseFunction:
      case canopen::kTpdo1Function:
      case canopen::kTpdo2Function:
      case canopen::kSyncFunction:  // EMCY
        links_[drive_of_node_[cob->node]].on_frame(frame, cob->function, now_ns);
        break;
      default: ++counters_.foreign_frames; break;
    }
  }
}

void Cia402Master::watch_bus(std::int64_t now_ns) noexcept {
  const CanBusState state = bus_.state();
  if (state != bus_state_) {
    if (state == CanBusState::kBusOff) {
      events_.push(DriveEvent{now_ns, kWholeBus, DriveEventKind::kBusOff, {}, 0});
      next_restart_ns_ = now_ns + config_.bus_off_restart_ns;
      restarts_asked_ = 0;
    }
    if (bus_state_ == CanBusState::kBusOff) events_.push(DriveEvent{now_ns, kWholeBus, DriveEventKind::kBusRecovered, {}, 0});
    bus_state_ = state;
  }
  if (bus_state_ != CanBusState::kBusOff || restarts_asked_ >= config_.bus_off_restarts || now_ns < next_restart_ns_) return;
  ++restarts_asked_;
  const bool asked = bus_.request_restart();
  events_.push(DriveEvent{now_ns, kWholeBus, asked ? DriveEventKind::kBusRestart : DriveEventKind::kBusRestartRefused, {}, restarts_asked_});
  next_restart_ns_ = now_ns + (config_.bus_off_restart_ns << restarts_asked_);
}

std::uint32_t Cia402Master::judge_safety(std::int64_t now_ns, bool deadline_missed) noexcept {
  std::uint32_t reasons = 0;
  if (!all_enabled()) reasons |= safety_reason::kDriveNotEnabled;
  if (bus_state_ == CanBusState::kBusOff) reasons |= safety_reason::kBusOff;
  if (deadline_missed) {
    reasons |= safety_reason::kDeadlineMiss;
    events_.push(DriveEvent{now_ns, kWholeBus, DriveEventKind::kDeadlineMiss, {}, 0});
  }
  if (ever_all_enabled_) {
    if ((reasons & ~stop_reasons_) != 0) {
      events_.push(DriveEvent{now_ns, kWholeBus, DriveEventKind::kSafetyStop, {}, reasons});
    } else if (reasons == 0 && stop_reasons_ != 0) {
      events_.push(DriveEvent{now_ns, kWholeBus, DriveEventKind::kSafetyStopCleared, {}, 0});
    }
  }
  if (reasons == 0) ever_all_enabled_ = true;
  return reasons;
}

void Cia402Master::step(std::int64_t now_ns, std::span<const double> wheel_radps, bool deadline_missed) noexcept {
  receive_all(now_ns);
  watch_bus(now_ns);
  for (DriveLink& link : links_) link.update(bus_, now_ns);
  stop_reasons_ = judge_safety(now_ns, deadline_missed);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const double wheel = i < wheel_radps.size() && stop_reasons_ == 0 ? wheel_radps[i] : 0.0;
    links_[i].send_rpdo(bus_, drive_velocity_from_wheel(links_[i].config().units, wheel));
  }
  bus_.send(canopen::sync_frame());
  if (now_ns >= next_heartbeat_ns_) {
    bus_.send(canopen::heartbeat_frame(config_.master_node, canopen::NmtState::kOperational));
    next_heartbeat_ns_ = now_ns + std::int64_t{config_.master_heartbeat_period_ms} * 1'000'000;
  }
}

void Cia402Master::shut_down() noexcept {
  for (DriveLink& link : links_) link.send_shutdown(bus_);
  bus_.send(canopen::sync_frame());  // synchronous drives act on an RPDO at the next SYNC
}

}  // namespace talus::drivers::cia402
