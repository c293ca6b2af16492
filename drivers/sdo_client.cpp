#include "drivers/sdo_client.hpp"

namespace talus::drivers::canopen {

bool SdoClient::write(CanBus& bus, ObjectAddress object, std::uint32_t value, std::uint8_t size_bytes, std::int64_t now_ns) noexcept {
  return start(bus, SdoMessage{SdoKind::kDownloadRequest, object, value, size_bytes}, now_ns);
}

bool SdoClient::read(CanBus& bus, ObjectAddress object, std::int64_t now_ns) noexcept {
  return start(bus, SdoMessage{SdoKind::kUploadRequest, object, 0, 0}, now_ns);
}

bool SdoClient::start(CanBus& bus, const SdoMessage& request, std::int64_t now_ns) noexcept {
  if (outcome_ == SdoOutcome::kPending) return false;
  request_ = request;
  outcome_ = SdoOutcome::kPending;
  attempts_ = 0;
  value_ = abort_code_ = 0;
  send_request(bus, now_ns);
  return true;
}

// A request the transport would not take is not retried at once: its timeout covers
// it, as it covers a request lost on the wire.
void SdoClient::send_request(CanBus& bus, std::int64_t now_ns) noexcept {
  ++attempts_;
  deadline_ns_ = now_ns + config_.timeout_ns;
  bus.send(encode_sdo(node_, true, request_));
}

void SdoClient::on_reply(const SdoMessage& reply) noexcept {
  if (outcome_ != SdoOutcome::kPending || !(reply.object == request_.object)) {
    ++stray_replies_;
    return;
  }
  const bool reading = request_.kind == SdoKind::kUploadRequest;
  switch (reply.kind) {
    case SdoKind::kDownloadResponse:
      if (reading) break;
      outcome_ = SdoOutcome::kDone;
      return;
    case SdoKind::kUploadResponse:
      if (!reading) break;
      value_ = reply.value;
      outcome_ = SdoOutcome::kDone;
      return;
    case SdoKind::kAbort:
      abort_code_ = reply.value;
      outcome_ = SdoOutcome::kAborted;
      return;
    // A segmented reply to a read of a value longer than four bytes: this client only
    // speaks expedited transfers, so it tells the server (at the next poll) and reports
    // the refusal.
    case SdoKind::kUnsupported:
      abort_code_ = sdo_abort::kUnknownCommand;
      outcome_ = SdoOutcome::kAborted;
      abort_owed_ = true;
      return;
    case SdoKind::kDownloadRequest:
    case SdoKind::kUploadRequest:
    case SdoKind::kMalformed: break;
  }
  ++stray_replies_;
}

void SdoClient::poll(CanBus& bus, std::int64_t now_ns) noexcept {
  if (abort_owed_) {
    abort_owed_ = false;
    bus.send(encode_sdo(node_, true, SdoMessage{SdoKind::kAbort, request_.object, sdo_abort::kUnknownCommand, 4}));
  }
  if (outcome_ != SdoOutcome::kPending || now_ns < deadline_ns_) return;
  ++timeouts_;
  bus.send(encode_sdo(node_, true, SdoMessage{SdoKind::kAbort, request_.object, sdo_abort::kTimeout, 4}));
  if (attempts_ <= config_.retries) {
    send_request(bus, now_ns);
    return;
  }
  abort_code_ = sdo_abort::kTimeout;
  outcome_ = SdoOutcome::kTimedOut;
}

void SdoClient::clear() noexcept {
  outcome_ = SdoOutcome::kIdle;
}

}  // namespace talus::drivers::canopen
