#include "platform/bench/can_bench.hpp"

#include <cmath>

namespace talus::platform::bench {
namespace {

using drivers::cia402::DriveEvent;
using drivers::cia402::DriveEventKind;

constexpr double kHoldBeforeProfileS = 0.5;

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

// What ends a bench run once the drives are up: anything that would stop a robot.
bool ends_the_run(DriveEventKind kind) {
  switch (kind) {
    case DriveEventKind::kFault:
    case DriveEventKind::kHeartbeatLost:
    case DriveEventKind::kFailed:
    case DriveEventKind::kBusOff:
    case DriveEventKind::kEnableRefused:
    case DriveEventKind::kSafetyStop: return true;
    default: return false;
  }
}

drivers::cia402::MasterConfig master_config(const RobotConfig& robot, std::int64_t period_ns) {
  drivers::cia402::MasterConfig config = robot.can->master;
  config.period_ns = period_ns;
  return config;
}

}  // namespace

CanBench::CanBench(drivers::CanBus& bus, const RobotConfig& robot, std::int64_t period_ns, BenchOptions options, std::FILE* out)
    : master_(bus, master_config(robot, period_ns)), robot_(robot), options_(options), out_(out), bus_name_(bus.name()),
      profile_(robot.wheel_radius_m > 0 ? options.steps.speed_fraction * robot.max_speed_mps / robot.wheel_radius_m : 0,
               options.steps.step_s),
      wheels_(robot.can->master.drives.size(), 0.0), meters_(wheels_.size()), responses_(wheels_.size()) {}

std::string CanBench::drive_name(std::uint8_t drive) const {
  return drive == drivers::cia402::kWholeBus ? "bus" : robot_.can->master.drives[drive].name;
}

void CanBench::interrupt() noexcept { interrupted_ = true; }

void CanBench::stop(std::int64_t now_ns, const std::string& reason, bool failure) {
  if (phase_ == Phase::kStopping || phase_ == Phase::kDone) return;
  std::fprintf(out_, "%9.3f s  stopping: %s\n", seconds(now_ns - start_ns_), reason.c_str());
  if (failure) {
    failed_ = true;
    result_ = "failed";
    reason_ = reason;
  }
  std::fill(wheels_.begin(), wheels_.end(), 0.0);
  phase_ = Phase::kStopping;
  phase_ns_ = now_ns;
}

void CanBench::report_events(std::int64_t now_ns) {
  DriveEvent event;
  while (master_.pop_event(event)) {
    std::fprintf(out_, "%9.3f s  %-12s %s\n", seconds(event.time_ns - start_ns_), drive_name(event.drive).c_str(),
                 describe(event).c_str());
    const bool up = phase_ == Phase::kHolding || phase_ == Phase::kProfile;
    if ((up && ends_the_run(event.kind)) || (phase_ == Phase::kBringUp && event.kind == DriveEventKind::kFailed)) {
      stop(now_ns, drive_name(event.drive) + ": " + describe(event), true);
    }
  }
}

bool CanBench::step(std::int64_t now_ns) {
  if (!started_) {
    started_ = true;
    start_ns_ = phase_ns_ = now_ns;
    std::fprintf(out_, "bench-can: %s, %zu drives on %s\n", robot_.name.c_str(), wheels_.size(), bus_name_.c_str());
    master_.start(now_ns);
  }
  if (interrupted_) {
    interrupted_ = false;
    if (result_ == "ok") result_ = "interrupted";
    stop(now_ns, "interrupted", false);
  }
  const double since_phase_s = seconds(now_ns - phase_ns_);
  switch (phase_) {
    case Phase::kBringUp:
      if (master_.all_enabled()) {
        enabled_after_s_ = seconds(now_ns - start_ns_);
        std::fprintf(out_, "%9.3f s  all %zu drives enabled\n", enabled_after_s_, wheels_.size());
        phase_ = options_.steps.profile ? Phase::kHolding : Phase::kStopping;
        phase_ns_ = now_ns;
        if (options_.steps.profile) {
          std::fprintf(out_, "           profile: %+.2f, 0, %+.2f, 0 rad/s at every wheel, %.1f s each\n", profile_.peak(),
                       -profile_.peak(), options_.steps.step_s);
        }
      } else if (since_phase_s >= options_.bring_up_timeout_s) {
        std::string waiting;
        for (std::size_t i = 0; i < master_.drive_count(); ++i) {
          if (master_.drive(i).enabled()) continue;
          waiting += (waiting.empty() ? "" : ", ") + master_.drive(i).config().name + " " +
                     std::string(drivers::cia402::to_string(master_.drive(i).phase()));
        }
        char within[32];
        std::snprintf(within, sizeof within, "%.1f s", options_.bring_up_timeout_s);
        stop(now_ns, "not every drive enabled within " + std::string(within) + " (" + waiting + ")", true);
      }
      break;
    case Phase::kHolding:
      if (since_phase_s >= kHoldBeforeProfileS) {
        phase_ = Phase::kProfile;
        phase_ns_ = now_ns;
        segment_ = 0;
        for (std::size_t i = 0; i < meters_.size(); ++i) meters_[i].begin(0, 0, profile_.at(0), options_.steps.step_s);
        std::fill(wheels_.begin(), wheels_.end(), profile_.at(0));
      }
      break;
    case Phase::kProfile: {
      const std::size_t segment = profile_.level(since_phase_s);
      if (segment != segment_) {
        finish_step(now_ns, since_phase_s);
        segment_ = segment;
        if (segment_ == StepProfile::kLevels) {
          stop(now_ns, "profile done", false);
          break;
        }
      }
      std::fill(wheels_.begin(), wheels_.end(), profile_.at(since_phase_s));
      break;
    }
    case Phase::kStopping:
      if (since_phase_s >= options_.stop_s) {
        master_.shut_down();
        phase_ = Phase::kDone;
        std::fflush(out_);
        return false;
      }
      break;
    case Phase::kDone: return false;
  }
  master_.step(now_ns, wheels_, false);
  // The feedback the step just read answers the SYNC of the period before.
  if (phase_ == Phase::kProfile) {
    for (std::size_t i = 0; i < meters_.size(); ++i) {
      meters_[i].sample(seconds(now_ns - phase_ns_), master_.drive(i).feedback().wheel_radps);
    }
  }
  report_events(now_ns);
  std::fflush(out_);
  return true;
}

void CanBench::finish_step(std::int64_t now_ns, double profile_t_s) {
  for (std::size_t i = 0; i < meters_.size(); ++i) {
    responses_[i].push_back(meters_[i].result());
    meters_[i].begin(profile_t_s, profile_.at(profile_t_s - options_.steps.step_s), profile_.at(profile_t_s), options_.steps.step_s);
  }
  std::fprintf(out_, "%9.3f s  step %zu to %+.2f rad/s:", seconds(now_ns - start_ns_), segment_ + 1, responses_[0].back().to_radps);
  for (std::size_t i = 0; i < responses_.size(); ++i) {
    const StepResult& r = responses_[i].back();
    std::fprintf(out_, "  %s latency %.0f ms, 90%% %.0f ms, rms %.3f rad/s", master_.drive(i).config().name.c_str(),
                 r.latency_s * 1e3, r.rise_s * 1e3, r.rms_error_radps);
  }
  std::fputc('\n', out_);
}

std::string CanBench::summary_json() const {
  std::string json = "{\"bench\": \"can\", \"robot\": \"" + robot_.name + "\", \"result\": \"" + result_ + "\"";
  if (!reason_.empty()) {
    std::string escaped;
    for (const char c : reason_) escaped += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    json += ", \"reason\": \"" + escaped + "\"";
  }
  char number[64];
  std::snprintf(number, sizeof number, "%.3f", enabled_after_s_);
  json += std::string(", \"enabled_after_s\": ") + number + ", \"steps\": [";
  for (std::size_t i = 0; i < responses_.size(); ++i) {
    for (std::size_t k = 0; k < responses_[i].size(); ++k) {
      const StepResult& r = responses_[i][k];
      std::snprintf(number, sizeof number, "%.3f", r.to_radps);
      json += std::string(i + k ? ", " : "") + "{\"drive\": \"" + master_.drive(i).config().name + "\", \"step\": " +
              std::to_string(k + 1) + ", \"to_radps\": " + number;
      std::snprintf(number, sizeof number, "%.1f", r.latency_s * 1e3);
      json += std::string(", \"latency_ms\": ") + number;
      std::snprintf(number, sizeof number, "%.1f", r.rise_s * 1e3);
      json += std::string(", \"rise_90_ms\": ") + number;
      std::snprintf(number, sizeof number, "%.4f", r.rms_error_radps);
      json += std::string(", \"rms_error_radps\": ") + number + "}";
    }
  }
  return json + "]}";
}

}  // namespace talus::platform::bench
