#pragma once
// The CAN bus as the control task sees it, through the journal (DESIGN.md §1, §6): the
// frames received since the last poll and the bus state come in through an input port,
// the frames sent leave through an output port. Both are recorded, so a replay runs the
// CiA 402 master on the very bytes of the run, without a bus.
//
// Live, CanBusSource and CanBusSink stand between the ports and a real bus (SocketCAN,
// slcan, the simulator's virtual bus). Under virtual time the simulator may run ahead of
// the tasks, so the source takes only frames received at or before the polling tick.
#include <cstddef>
#include <optional>
#include <vector>

#include "drivers/can_bus.hpp"
#include "drivers/can_frame_record.hpp"
#include "rt/input_port.hpp"
#include "rt/output_port.hpp"

namespace talus::platform {

class JournaledCanBus final : public drivers::CanBus {
 public:
  // `received` and `transmit` are null in replay. Room for `batch_frames` frames a poll.
  JournaledCanBus(rt::Journal& journal, const std::string& task, rt::LiveSource* received, rt::LiveSink* transmit,
                  std::size_t batch_frames);

  // Takes this release's frames and bus state; send() goes out at this release.
  void poll(const rt::TaskContext& context);

  drivers::CanSendResult send(const drivers::CanFrame& frame) noexcept override;
  bool receive(drivers::CanFrame& frame) noexcept override;
  drivers::CanBusState state() const noexcept override { return state_; }
  drivers::CanBusCounters counters() const noexcept override { return counters_; }
  std::string_view name() const noexcept override { return "journal"; }
  // Passed on to the live bus as a one-byte record on the transmit stream; whether the
  // transport could restart shows in the bus state the next polls bring.
  bool request_restart() noexcept override;

 private:
  rt::InputPort received_;
  rt::OutputPort transmit_;
  std::vector<drivers::CanFrame> frames_;
  std::size_t count_ = 0, next_ = 0;
  rt::TaskContext context_;
  drivers::CanBusState state_ = drivers::CanBusState::kErrorActive;
  drivers::CanBusCounters counters_;
};

// A live bus's received frames for an input port: first the bus state (one byte), then
// each frame (drivers/can_frame_record.hpp). On the transmit side a one-byte record is a
// restart request.
class CanBusSource final : public rt::LiveSource {
 public:
  // `hold_later_frames`: keep a frame received after the polling tick for the next poll.
  CanBusSource(drivers::CanBus& bus, bool hold_later_frames) : bus_(bus), hold_(hold_later_frames) {}
  std::size_t pop(const rt::TaskContext& context, std::span<std::byte> into) override;
  std::size_t max_packet_bytes() const override { return drivers::kCanFrameRecordBytes; }
  void hold_later_frames(bool hold) noexcept { hold_ = hold; }

 private:
  drivers::CanBus& bus_;
  bool hold_;
  std::optional<drivers::CanFrame> held_;
  rt::Tick state_sent_for_ = ~rt::Tick{0};
};

class CanBusSink final : public rt::LiveSink {
 public:
  explicit CanBusSink(drivers::CanBus& bus) : bus_(bus) {}
  void send(const rt::TaskContext& context, std::span<const std::byte> bytes) override;

 private:
  drivers::CanBus& bus_;
};

}  // namespace talus::platform
