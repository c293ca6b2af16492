#pragma once
// One node's SDO client: a single expedited read or write in flight at a time (CiA 301
// allows no more per server), its reply awaited for `timeout_ns` on the caller's clock,
// then aborted toward the server (0x05040000) and sent again up to `retries` times. It
// sends through the bus the caller passes and never blocks; the caller feeds it the
// node's replies (0x580 + node) and polls it once per period.
#include <cstdint>

#include "drivers/can_bus.hpp"
#include "drivers/sdo_codec.hpp"

namespace talus::drivers::canopen {

struct SdoClientConfig {
  std::int64_t timeout_ns = 50'000'000;
  std::uint32_t retries = 2;
};

enum class SdoOutcome : std::uint8_t {
  kIdle,     // nothing asked since the last outcome was taken
  kPending,  // waiting for the reply
  kDone,     // written, or read: value()
  kAborted,  // the server refused: abort_code()
  kTimedOut, // no reply after every retry
};

class SdoClient {
 public:
  SdoClient(NodeId node, SdoClientConfig config) noexcept : node_(node), config_(config) {}

  // Starts a transfer; false (nothing sent) while another is pending.
  bool write(CanBus& bus, ObjectAddress object, std::uint32_t value, std::uint8_t size_bytes, std::int64_t now_ns) noexcept;
  bool read(CanBus& bus, ObjectAddress object, std::int64_t now_ns) noexcept;

  // A reply from the server. Replies for another object (a late reply to an earlier,
  // timed-out attempt) are ignored and counted.
  void on_reply(const SdoMessage& reply) noexcept;
  // Retries or gives up on the pending transfer once its reply is overdue.
  void poll(CanBus& bus, std::int64_t now_ns) noexcept;

  SdoOutcome outcome() const noexcept { return outcome_; }
  // Takes a finished outcome, leaving the client idle.
  void clear() noexcept;

  ObjectAddress object() const noexcept { return request_.object; }
  std::uint32_t value() const noexcept { return value_; }
  std::uint32_t abort_code() const noexcept { return abort_code_; }
  std::uint32_t attempts() const noexcept { return attempts_; }
  std::uint64_t stray_replies() const noexcept { return stray_replies_; }
  std::uint64_t timeouts() const noexcept { return timeouts_; }

 private:
  bool start(CanBus& bus, const SdoMessage& request, std::int64_t now_ns) noexcept;
  void send_request(CanBus& bus, std::int64_t now_ns) noexcept;

  NodeId node_;
  SdoClientConfig config_;
  SdoMessage request_;
  SdoOutcome outcome_ = SdoOutcome::kIdle;
  std::int64_t deadline_ns_ = 0;
  std::uint32_t attempts_ = 0;
  std::uint32_t value_ = 0, abort_code_ = 0;
  std::uint64_t stray_replies_ = 0, timeouts_ = 0;
  bool abort_owed_ = false;  // a segmented reply to refuse
};

}  // namespace talus::drivers::canopen
