#pragma once
// The CiA 402 drive master: every drive on one bus brought up and kept up (DriveLink
// each), SYNC at the control rate, Talus's own heartbeat for the drives' consumers, and
// the safety rule of issue 5: a drive not enabled (heartbeat lost, fault, booting,
// failed), the bus off, or a missed control deadline puts zero velocity on every drive
// in the same period it is seen, and raises an event. A bus that stays off is asked to
// restart, with a doubling back-off and a bounded number of tries.
//
// Each step(), on the caller's clock: take every received frame, advance each drive,
// decide the safety stop, send RPDO 1 to every drive (controlword, target velocity),
// then SYNC (synchronous drives apply the RPDO and sample their TPDOs on it), then the
// master heartbeat when due. Nothing blocks, nothing allocates after construction.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/can_bus.hpp"
#include "drivers/cia402_config.hpp"
#include "drivers/cia402_drive_link.hpp"
#include "drivers/drive_event.hpp"

namespace talus::drivers::cia402 {

struct MasterCounters {
  std::uint64_t foreign_frames = 0;  // not from a configured drive, or not CANopen: dropped
};

class Cia402Master {
 public:
  // At start-up (allocates). `bus` must outlive it.
  Cia402Master(CanBus& bus, MasterConfig config);

  // Resets and boots every drive.
  void start(std::int64_t now_ns) noexcept;
  // One control period. `wheel_radps[i]` is drive i's wheel speed; missing entries are 0.
  void step(std::int64_t now_ns, std::span<const double> wheel_radps, bool deadline_missed) noexcept;
  // An orderly end: every operational drive told to shut down, at zero.
  void shut_down() noexcept;

  std::size_t drive_count() const noexcept { return links_.size(); }
  const DriveLink& drive(std::size_t i) const noexcept { return links_[i]; }
  bool all_enabled() const noexcept;
  // safety_reason bits holding every drive at zero now; 0 while driving.
  std::uint32_t stop_reasons() const noexcept { return stop_reasons_; }
  CanBusState bus_state() const noexcept { return bus_state_; }
  const MasterConfig& config() const noexcept { return config_; }
  const MasterCounters& counters() const noexcept { return counters_; }

  bool pop_event(DriveEvent& event) noexcept { return events_.pop(event); }
  std::uint64_t events_lost() const noexcept { return events_.lost(); }

 private:
  void receive_all(std::int64_t now_ns) noexcept;
  void watch_bus(std::int64_t now_ns) noexcept;
  std::uint32_t judge_safety(std::int64_t now_ns, bool deadline_missed) noexcept;

  static constexpr std::uint8_t kNoDrive = 0xFF;
  CanBus& bus_;
  MasterConfig config_;
  DriveEventLog events_;
  std::vector<DriveLink> links_;
  std::array<std::uint8_t, canopen::kMaxNodeId + 1> drive_of_node_{};
  CanBusState bus_state_ = CanBusState::kErrorActive;
  std::uint32_t stop_reasons_ = 0;
  bool ever_all_enabled_ = false;  // stops are events only once the robot could drive
  std::int64_t next_heartbeat_ns_ = 0;
  std::int64_t next_restart_ns_ = 0;  // while bus-off: when to ask for a restart
  std::uint32_t restarts_asked_ = 0;
  MasterCounters counters_;
};

}  // namespace talus::drivers::cia402
