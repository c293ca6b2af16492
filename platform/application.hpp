#pragma once
// What a recorded run is made of, to the commands that record and replay it: a task set
// wired to an executive. The factory rebuilds one from a log's header, which is what lets
// `talus replay` re-execute any log without its original files.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "platform/run_header.hpp"
#include "rt/executive.hpp"
#include "rt/journal.hpp"
#include "rt/watchdog.hpp"

namespace talus::platform {

enum class LiveMode {
  kVirtual,   // live devices stepped by virtual time
  kRealtime,  // live devices on their own clocks, executive on real time
  kReplay,    // no devices: every input comes from the log
};

class Application {
 public:
  virtual ~Application() = default;
  virtual rt::Executive& executive() = 0;
  // Devices stepped by virtual time: sets the run's advance_devices (called before each
  // tick) and, for devices that run ahead, devices_commanded (none by default).
  virtual void attach_virtual_devices(rt::Executive::VirtualRun& /*run*/) {}
  // Devices and their threads, started before RUN and stopped after it.
  virtual void start_devices() {}
  virtual void stop_devices() {}
  // The run's logical length in ticks, from its configuration.
  virtual rt::Tick configured_ticks() const = 0;
  // True once a live run has nothing left to do (a mission over): the run stops early.
  virtual bool finished() const { return false; }
  // Application fields for summary.json: `"key": value` pairs joined by ",\n  ".
  virtual std::string summary_fields() const = 0;
  // A line or two for the terminal at the end of a live run ("" for none).
  virtual std::string report() const { return {}; }
  // Pictures and exports of a live run (map.png, ...).
  virtual void write_artifacts(const std::string& /*out_dir*/) const {}
};

// Throws ConfigException for bad configuration or schedule, std::runtime_error for an
// application name this build does not know.
// `watchdog` (may be null) is kicked by the health task while live.
std::unique_ptr<Application> make_application(const RunHeader& header, rt::Journal& journal,
                                              LiveMode mode, rt::WatchdogDevice* watchdog = nullptr);

}  // namespace talus::platform
