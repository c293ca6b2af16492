#include "platform/cli/sessions.hpp"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "platform/application.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/config/recorder_config.hpp"
#include "platform/config/schedule_config.hpp"
#include "platform/linux_watchdog.hpp"
#include "rt/allocation_counter.hpp"
#include "rt/journal.hpp"
#include "rt/recorder.hpp"

namespace talus::platform::cli {

namespace {

// Status and progress lines are written while tasks run: no allocation, no stdio buffers.
void write_line(const char* text) noexcept {
  const std::size_t n = std::char_traits<char>::length(text);
  if (::write(STDERR_FILENO, text, n) < 0) return;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }

struct RunTotals {
  std::uint64_t deadline_misses = 0, overruns = 0, slips = 0;
};

RunTotals totals(const rt::Executive& e) {
  RunTotals t;
  for (std::size_t i = 0; i < e.schedule().tasks.size(); ++i) {
    t.deadline_misses += e.accounting(i).deadline_misses.load();
    t.overruns += e.accounting(i).overruns.load();
    t.slips += e.accounting(i).slips.load();
  }
  return t;
}

void write_summary(const std::string& path, const RunHeader& header, Application& app,
                   const rt::log::Recorder& recorder, std::uint64_t allocations,
                   const std::optional<bool>& replay_verified) {
  const rt::Executive& e = app.executive();
  const rt::ExecutiveStatus s = e.status();
  const double sim_s = seconds(static_cast<std::int64_t>(s.ticks) * e.schedule().base_period_ns);
  const double wall_s = seconds(s.wall_ns);
  const RunTotals t = totals(e);
  std::ofstream out(path);
  char text[2048];
  std::snprintf(text, sizeof text,
                "{\n  \"app\": \"%s\",\n  \"mode\": \"%s\",\n  \"ticks\": %" PRIu64
                ",\n  \"sim_time_s\": %.6f,\n  \"wall_time_s\": %.6f,\n  \"realtime_factor\": %.3f,\n"
                "  \"deadline_misses\": %" PRIu64 ",\n  \"overruns\": %" PRIu64 ",\n  \"slips\": %" PRIu64
                ",\n  \"missed_periods\": %" PRIu64 ",\n  \"heap_allocations_after_init\": %" PRIu64
                ",\n  \"allocation_counting\": \"%s\",\n  \"log_records_written\": %" PRIu64
                ",\n  \"log_records_dropped\": %" PRIu64 ",\n  \"replay_verified\": %s,\n  ",
                header.app.c_str(), header.mode.c_str(), s.ticks, sim_s, wall_s,
                wall_s > 0 ? sim_s / wall_s : 0.0, t.deadline_misses, t.overruns, t.slips,
                s.missed_periods, allocations,
                rt::allocation_counter::counts_malloc() ? "malloc and operator new" : "operator new only",
                recorder.written_records(), recorder.dropped_records(),
                replay_verified ? (*replay_verified ? "true" : "false") : "null");
  out << text << app.summary_fields() << "\n}\n";
}

}  // namespace

int record_run(const RecordRequest& request) {
  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "talus: cannot create %s: %s\n", request.out_dir.c_str(), ec.message().c_str());
    return 2;
  }
  const std::string log_path = request.out_dir + "/run.tlog";
  RunHeader header = request.header;
  std::string error;

  const RunDocument& config = header.document("config");
  const RunDocument& table = header.document("schedule");
  rt::log::RecorderConfig recorder_config = parse_recorder_config(config.text, config.file);
  recorder_config.path = log_path;
  recorder_config.producers = parse_schedule(table.text, table.file).groups.size() + 1;
  const LiveMode mode = header.mode == "realtime" ? LiveMode::kRealtime : LiveMode::kVirtual;
  recorder_config.block_when_full = mode == LiveMode::kVirtual;
  rt::log::Recorder recorder(recorder_config);
  rt::Journal journal(recorder);
  LinuxWatchdog watchdog;
  if (!request.watchdog_device.empty() && !watchdog.open(request.watchdog_device, error)) {
    std::fprintf(stderr, "talus: %s\n", error.c_str());
    return 1;
  }
  std::unique_ptr<Application> app =
      make_application(header, journal, mode, request.watchdog_device.empty() ? nullptr : &watchdog);
  header.stream_table = journal.stream_table();

  const std::string header_text = header.to_text();
  if (!recorder.start(std::as_bytes(std::span(header_text.data(), header_text.size())), error)) {
    std::fprintf(stderr, "talus: %s\n", error.c_str());
    return 1;
  }
  rt::Executive& executive = app->executive();
  rt::Tick ticks = request.ticks.value_or(app->configured_ticks());
  if (request.duration_s) {
    ticks = static_cast<rt::Tick>(*request.duration_s * 1e9 /
                                  static_cast<double>(executive.schedule().base_period_ns));
  }
  const double total_s = seconds(static_cast<std::int64_t>(ticks) * executive.schedule().base_period_ns);
  if (!request.quiet) {
    std::fprintf(stderr, "talus: %s run, %s time, %.1f s (%" PRIu64 " ticks), recording %s\n",
                 header.app.c_str(), header.mode.c_str(), total_s, ticks, log_path.c_str());
  }

  // The status line: progress, speed, and every task's slips, overruns and misses summed
  // (the table at the end breaks them down per task).
  const auto progress = [&](const rt::ExecutiveStatus& s) {
    if (request.quiet) return;
    char line[200];
    const double done_s = seconds(static_cast<std::int64_t>(s.ticks) * executive.schedule().base_period_ns);
    const RunTotals t = totals(executive);
    std::snprintf(line, sizeof line,
                  "  %7.1f / %.1f s  %6.1fx real time  slips %" PRIu64 "  overruns %" PRIu64
                  "  deadline misses %" PRIu64 "  missed periods %" PRIu64 "\n",
                  done_s, total_s, s.wall_ns > 0 ? done_s / seconds(s.wall_ns) : 0.0, t.slips, t.overruns,
                  t.deadline_misses, s.missed_periods);
    write_line(line);
  };
  const std::uint64_t allocations_before = rt::allocation_counter::count();
  app->start_devices();
  std::string warning;
  if (mode == LiveMode::kRealtime) {
    warning = executive.run_realtime(ticks, progress);
  } else {
    rt::Executive::VirtualRun run;
    app->attach_virtual_devices(run);
    run.keep_going = [&] {
      if (request.after_tick) request.after_tick(*app);
      return !app->finished();
    };
    run.progress = [&](rt::Tick) { progress(executive.status()); };
    run.progress_ticks = std::max<rt::Tick>(ticks / 10, 1);
    executive.run_virtual(ticks, run);
  }
  const std::uint64_t allocations = rt::allocation_counter::count() - allocations_before;
  app->stop_devices();
  if (!warning.empty()) std::fprintf(stderr, "talus: %s\n", warning.c_str());

  const std::string accounting = executive.accounting_table();
  journal.note(rt::log::RecordType::kAccounting, std::as_bytes(std::span(accounting.data(), accounting.size())));
  journal.finish(executive.ticks_run());
  app->write_artifacts(request.out_dir);
  if (!request.quiet) {
    std::fputs(accounting.c_str(), stdout);
    if (const std::string report = app->report(); !report.empty()) std::fputs(report.c_str(), stdout);
    std::printf("recorded %" PRIu64 " records (%" PRIu64 " bytes), dropped %" PRIu64
                "; heap allocations after init: %" PRIu64 "\n",
                recorder.written_records(), recorder.written_bytes(), recorder.dropped_records(), allocations);
  }

  std::optional<bool> verified;
  int exit_code = 0;
  if (request.verify_after) {
    const ReplayOutcome outcome = replay_log(log_path, true);
    if (!request.quiet || outcome.exit_code != 0) std::fputs(outcome.report.c_str(), stdout);
    verified = outcome.exit_code == 0;
    exit_code = outcome.exit_code;
  }
  write_summary(request.out_dir + "/summary.json", header, *app, recorder, allocations, verified);
  if (!request.quiet) std::printf("summary: %s/summary.json\n", request.out_dir.c_str());
  if (allocations != 0) exit_code = 1;
  return exit_code;
}

ReplayOutcome replay_log(const std::string& log_path, bool verify) {
  std::string error;
  const auto header = read_run_header(log_path, error);
  if (!header) return {2, "talus replay: " + error + "\n"};
  rt::Journal journal(log_path, verify ? rt::Journal::Mode::kVerify : rt::Journal::Mode::kReplay);
  std::unique_ptr<Application> app;
  try {
    app = make_application(*header, journal, LiveMode::kReplay);
  } catch (const ConfigException& e) {
    return {2, "talus replay: the log's own configuration is rejected: " + std::string(e.what()) + "\n"};
  } catch (const std::runtime_error& e) {
    return {2, "talus replay: " + std::string(e.what()) + "\n"};
  }
  if (!journal.open_replay(error)) return {2, "talus replay: " + error + "\n"};
  const rt::LogSummary& log = journal.log_summary();
  rt::Executive& executive = app->executive();
  rt::Executive::VirtualRun run;
  run.keep_going = [&] { return !journal.divergence(); };
  executive.run_virtual(log.ticks_run, run);

  char line[512];
  std::snprintf(line, sizeof line,
                "replay: %s: %" PRIu64 " records, %s; %s; %" PRIu64 " ticks re-executed\n",
                log_path.c_str(), log.records, log.clean_end ? "clean end" : "no clean end",
                log.recovery.c_str(), executive.ticks_run());
  std::string report = line;
  if (!verify) return {0, report};
  if (const auto d = journal.divergence()) {
    return {1, report + "replay: DIVERGED at " + journal.describe(*d) + "\n"};
  }
  std::snprintf(line, sizeof line,
                "replay: identical: %" PRIu64 " outputs and digests compared bit for bit%s\n",
                journal.compared(),
                journal.unverified() ? " (some beyond the recording left unverified)" : "");
  report += line;
  if (log.dropped_records != 0) {
    report += "replay: the recording dropped " + std::to_string(log.dropped_records) +
              " records; those were not compared\n";
  }
  return {0, report};
}

}  // namespace talus::platform::cli
