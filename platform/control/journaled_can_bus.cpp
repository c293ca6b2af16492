#include "platform/control/journaled_can_bus.hpp"

#include <cstring>

namespace talus::platform {

using drivers::CanFrame;

JournaledCanBus::JournaledCanBus(rt::Journal& journal, const std::string& task, rt::LiveSource* received,
                                 rt::LiveSink* transmit, std::size_t batch_frames)
    : received_(journal, "can/rx", task, batch_frames * (2 + drivers::kCanFrameRecordBytes) + 3, received),
      transmit_(journal, "can/tx", task, transmit),
      frames_(batch_frames) {}

void JournaledCanBus::poll(const rt::TaskContext& context) {
  context_ = context;
  count_ = next_ = 0;
  rt::PacketBatch batch = received_.poll(context);
  while (const auto packet = batch.next()) {
    if (packet->size() == 1) {
      state_ = static_cast<drivers::CanBusState>(std::to_integer<unsigned>((*packet)[0]) & 3u);
    } else if (const auto frame = drivers::decode_can_frame_record(*packet); frame && count_ < frames_.size()) {
      frames_[count_++] = *frame;
      ++counters_.received;
    } else {
      ++counters_.malformed;
    }
  }
}

drivers::CanSendResult JournaledCanBus::send(const CanFrame& frame) noexcept {
  if (!frame.valid()) {
    ++counters_.invalid_frames;
    return drivers::CanSendResult::kInvalid;
  }
  const auto record = drivers::encode_can_frame_record(frame);
  transmit_.emit(context_, record);
  ++counters_.sent;
  return drivers::CanSendResult::kSent;
}

bool JournaledCanBus::request_restart() noexcept {
  const std::byte request[1] = {std::byte{1}};
  transmit_.emit(context_, request);
  return true;
}

bool JournaledCanBus::receive(CanFrame& frame) noexcept {
  if (next_ == count_) return false;
  frame = frames_[next_++];
  return true;
}

std::size_t CanBusSource::pop(const rt::TaskContext& context, std::span<std::byte> into) {
  if (context.tick != state_sent_for_) {
    state_sent_for_ = context.tick;
    into[0] = static_cast<std::byte>(bus_.state());
    return 1;
  }
  CanFrame frame;
  if (held_) {
    if (held_->stamp_ns > context.time_ns) return 0;
    frame = *held_;
    held_.reset();
  } else if (!bus_.receive(frame)) {
    return 0;
  } else if (hold_ && frame.stamp_ns > context.time_ns) {
    held_ = frame;
    return 0;
  }
  const auto record = drivers::encode_can_frame_record(frame);
  std::memcpy(into.data(), record.data(), record.size());
  return record.size();
}

void CanBusSink::send(const rt::TaskContext&, std::span<const std::byte> bytes) {
  if (bytes.size() == 1) {
    bus_.request_restart();
  } else if (const auto frame = drivers::decode_can_frame_record(bytes)) {
    bus_.send(*frame);
  }
}

}  // namespace talus::platform
