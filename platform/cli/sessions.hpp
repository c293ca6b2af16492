#pragma once
// The two things every executive-running command does: record a run, and replay a log.
#include <functional>
#include <optional>
#include <string>

#include "platform/application.hpp"
#include "platform/run_header.hpp"
#include "rt/tick.hpp"

namespace talus::platform::cli {

struct RecordRequest {
  RunHeader header;                  // app, mode, config and schedule as written
  std::string out_dir;               // run.tlog and summary.json go here
  std::optional<rt::Tick> ticks;     // overrides the configuration's duration
  std::optional<double> duration_s;  // likewise, in logical seconds
  bool verify_after = true;          // replay the fresh log with --verify semantics
  std::string watchdog_device;       // hardware watchdog to kick, "" for none
  bool quiet = false;                // no status lines, table or report on the terminal (a batch of
                                     // runs prints its own); errors and warnings still
  // Virtual time only: called after every tick, for tools that score a run as it goes.
  std::function<void(const Application&)> after_tick;
};

// Returns the process exit code (0, 1 runtime failure or divergence, 2 configuration).
int record_run(const RecordRequest& request);

struct ReplayOutcome {
  int exit_code = 0;
  std::string report;  // what the replay found, for the terminal
};

ReplayOutcome replay_log(const std::string& log_path, bool verify);

}  // namespace talus::platform::cli
