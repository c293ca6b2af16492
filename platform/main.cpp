// talus: the navigation executive's single executable. Subcommands select what runs.
#include <cstdio>
#include <string>

#include "platform/bench/bench_can_command.hpp"
#include "platform/bench/bench_legged_command.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/cli/sessions.hpp"
#include "platform/cli/subcommands.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/config/named_config.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/robot/robot_report.hpp"
#include "platform/sim/sim_documents.hpp"
#include "platform/version.hpp"

namespace {

using talus::platform::cli::CommandLine;

const char* kUsage =
    "usage: talus <command> [options]\n"
    "\n"
    "commands:\n"
    "  sim       closed-loop mission against the simulated platform (the main job)\n"
    "  demo      run the demonstration task set, record it, verify its own replay\n"
    "  replay    re-execute a recorded log under virtual time (--verify: bit for bit)\n"
    "  robot-info  what Talus derives from a URDF: footprint, clearance, contacts, mounts\n"
    "  bench-can   bring a robot's CiA 402 drives up on a bench, run a step profile\n"
    "  bench-legged  send a legged robot's controller its body velocity over UDP\n"
    "\n"
    "  talus <command> --help    options of one command\n"
    "  talus --version           build identification\n"
    "\n"
    "exit codes: 0 success, 1 runtime failure or replay divergence, 2 bad usage or configuration\n";

std::string default_config(const char* name) { return std::string(TALUS_SOURCE_CONFIG_DIR) + "/" + name; }

// What every recording command takes from its command line alike.
talus::platform::cli::RecordRequest recording_request(const std::string& app, const CommandLine& cl) {
  const auto out = cl.value("--out");
  if (!out) throw talus::platform::cli::UsageError("talus " + app + ": --out DIR is required");
  talus::platform::cli::RecordRequest request;
  request.header.app = app;
  request.header.mode = cl.flag("--realtime") ? "realtime" : "virtual";
  request.header.build = talus::platform::kBuildId;
  request.out_dir = *out;
  request.verify_after = !cl.flag("--no-verify");
  request.duration_s = cl.number("--duration-s");
  if (request.duration_s && *request.duration_s <= 0) {
    throw talus::platform::cli::UsageError("talus " + app + ": --duration-s must be positive");
  }
  return request;
}

int demo_command(int argc, char** argv) {
  CommandLine cl("demo",
                 "Runs the demonstration task set (a 1 kHz sensor, a filter, a 100 Hz controller,\n"
                 "telemetry and the health task) under virtual time, or real time with --realtime;\n"
                 "records DIR/run.tlog, replays it with verification and writes DIR/summary.json.",
                 {{"--out", "DIR", "output directory (required)"},
                  {"--config", "FILE", "demo configuration (default config/demo/demo.yaml)"},
                  {"--schedule", "FILE", "task table (default config/demo/schedule.yaml)"},
                  {"--ticks", "N", "run N base ticks instead of the configured duration"},
                  {"--duration-s", "S", "run S seconds of logical time"},
                  {"--realtime", "", "threads on SCHED_FIFO rate groups, paced by the monotonic clock"},
                  {"--watchdog", "DEV", "hardware watchdog the health task kicks (e.g. /dev/watchdog)"},
                  {"--no-verify", "", "skip the replay verification after recording"}});
  if (!cl.parse(argc, argv)) return 0;
  talus::platform::cli::RecordRequest request = recording_request("demo", cl);
  const auto config = talus::platform::ConfigReader::from_file(cl.value_or("--config", default_config("demo/demo.yaml")));
  const auto schedule = talus::platform::ConfigReader::from_file(cl.value_or("--schedule", default_config("demo/schedule.yaml")));

  request.header.add("schedule", schedule.file(), schedule.text());
  request.header.add("config", config.file(), config.text());
  request.watchdog_device = cl.value_or("--watchdog", "");
  request.ticks = cl.unsigned_value("--ticks");
  return talus::platform::cli::record_run(request);
}

int sim_command(int argc, char** argv) {
  CommandLine cl("sim",
                 "Runs the navigation executive closed loop against the simulated platform: a world\n"
                 "(terrain, obstacles, a lidar emitting real VLP-16 packets, odometry sources) and a\n"
                 "robot that drives through its CiA 402 drives (emulated on a virtual CAN bus), settles\n"
                 "and can tip over, collide, fall or get stuck. By default the robot tracks the route\n"
                 "the world's scripted drive traces; with --drive planned it drives itself to the\n"
                 "world's goals (a cost to go on the mid-range costmap, motion primitives scored on\n"
                 "the short-range one, the chosen one tracked), which does not yet finish every world;\n"
                 "a health monitor answers trouble with recovery behaviours and, once they are spent,\n"
                 "stops the robot safely (the recovery section of the navigation file). --faults\n"
                 "injects sensor, odometry, drive and terrain faults at given times (a fault file:\n"
                 "platform/sim/fault_script.hpp says what each does).\n"
                 "Writes DIR/summary.json, DIR/run.tlog (replay it with `talus replay`), DIR/map.png,\n"
                 "DIR/hazards.pgm (the platform's ground-truth hazards) and DIR/short_range.png (the\n"
                 "last short-range costmap beside the ground truth).",
                 {{"--world", "NAME|FILE", "built-in world (config/worlds/) or a world file (default mine)"},
                  {"--platform", "ROBOT", "built-in robot (config/robots/) or a robot file (default husky)"},
                  {"--seed", "N", "seed for the world's generation and the sensors' noise"},
                  {"--out", "DIR", "output directory (required)"},
                  {"--realtime", "", "pace the run in real time on SCHED_FIFO rate groups"},
                  {"--duration-s", "S", "stop after S seconds of simulated time"},
                  {"--sim-config", "FILE", "sensor and physics configuration (default config/sim.yaml)"},
                  {"--navigation", "FILE", "the navigation stack's knobs (default config/navigation.yaml)"},
                  {"--schedule", "FILE", "task table (default config/schedule.yaml)"},
                  {"--drive", "scripted|planned", "who drives: the world's script, tracked (default), or the planners"},
                  {"--faults", "NAME|FILE", "inject faults: a built-in set (config/faults/, e.g. default) or a fault file"},
                  {"--no-verify", "", "skip the replay verification after recording"}});
  if (!cl.parse(argc, argv)) return 0;
  talus::platform::cli::RecordRequest request = recording_request("sim", cl);
  request.header.seed = cl.unsigned_value("--seed").value_or(0);
  talus::platform::sim::add_sim_documents(
      request.header, {cl.value_or("--world", "mine"), cl.value_or("--platform", "husky"), cl.value_or("--sim-config", ""),
                       cl.value_or("--navigation", ""), cl.value_or("--schedule", ""), cl.value_or("--drive", "scripted"),
                       cl.value_or("--faults", "")});
  return talus::platform::cli::record_run(request);
}

int replay_command(int argc, char** argv) {
  CommandLine cl("replay",
                 "Re-executes a recorded run under virtual time as fast as it can, from the log\n"
                 "alone. With --verify every output and channel digest is compared bit for bit\n"
                 "and the first divergence (tick, task, channel) is reported with exit code 1.",
                 {{"--verify", "", "compare every output with the recording"}}, {"LOG"});
  if (!cl.parse(argc, argv)) return 0;
  const auto outcome = talus::platform::cli::replay_log(cl.positionals()[0], cl.flag("--verify"));
  std::fputs(outcome.report.c_str(), outcome.exit_code == 0 ? stdout : stderr);
  return outcome.exit_code;
}

int robot_info_command(int argc, char** argv) {
  CommandLine cl("robot-info",
                 "Reads a URDF as Talus does before driving and prints what it derives: the link\n"
                 "tree, the footprint and ground clearance, every collision shape, the wheel or foot\n"
                 "contacts and, with --robot, the mounts of the robot's lidars through their joint\n"
                 "chains, its lidars and its limits. A URDF Talus cannot use stops with exit code 2.",
                 {{"--urdf", "FILE", "the robot description (default: the one --robot names)"},
                  {"--robot", "ROBOT", "built-in robot (config/robots/) or a robot YAML"}});
  if (!cl.parse(argc, argv)) return 0;
  const auto urdf = cl.value("--urdf");
  const auto robot = cl.value("--robot");
  if (!urdf && !robot) throw talus::platform::cli::UsageError("talus robot-info: give --urdf FILE, --robot ROBOT or both");
  if (robot) {
    const auto files = talus::platform::read_robot_files(
        talus::platform::resolve_named_config("robots", *robot, "--robot"), urdf.value_or(""));
    std::fputs(talus::platform::describe_robot(talus::platform::parse_robot_config(files)).c_str(), stdout);
  } else {
    const std::string text = talus::platform::read_config_text(*urdf);
    std::fputs(talus::platform::describe_robot_model(talus::platform::read_robot_model(text, *urdf, {})).c_str(), stdout);
  }
  return 0;
}

int version_command(int, char**) {
  std::printf("talus %s (build %s)\n", talus::platform::kVersion, talus::platform::kBuildId);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  static constexpr talus::platform::cli::Subcommand kCommands[] = {
      {"demo", demo_command},       {"replay", replay_command}, {"robot-info", robot_info_command},
      {"sim", sim_command},         {"bench-can", talus::platform::bench::bench_can_command},
      {"bench-legged", talus::platform::bench::bench_legged_command},
      {"--version", version_command},
  };
  return talus::platform::cli::run_subcommands("talus", kUsage, kCommands, argc, argv);
}
