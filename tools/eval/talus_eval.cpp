// talus-eval: how right and how fast Talus's perception is, against labelled data.
//
//   talus-eval ground --bin SCAN.bin --label SCAN.label
//   talus-eval ground --dir DIR          (every NAME.bin with a NAME.label beside it)
//   talus-eval traversability --world NAME --platform ROBOT
//   talus-eval missions [--platforms A,B] [--worlds A,B] [--seeds N] [--drive planned|scripted]
//
// Prints a line per scan and a total; the last line is a JSON object.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <stdlib.h>

#include "drivers/kitti_bin.hpp"
#include "nav/ground_segmentation.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/cli/subcommands.hpp"
#include "rt/allocation_counter.hpp"
#include "rt/monotonic_clock.hpp"
#include "platform/cli/sessions.hpp"
#include "platform/sim/costmap_render.hpp"
#include "platform/sim/sim_app.hpp"
#include "platform/sim/sim_documents.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "platform/sim/world/world_loader.hpp"
#include "platform/version.hpp"
#include "tools/eval/ground_score.hpp"
#include "tools/eval/mission_table.hpp"
#include "tools/eval/traversability_score.hpp"

namespace {

using talus::platform::cli::CommandLine;
using talus::platform::cli::UsageError;

constexpr const char* kUsage =
    "usage: talus-eval <command> [options]\n"
    "\n"
    "commands:\n"
    "  ground          ground segmentation against SemanticKITTI labels (precision, recall, F1, ms/scan)\n"
    "  traversability  the short-range costmap against the simulator's ground truth, scan by scan\n"
    "  missions        every built-in world for each robot: the seed system's field table\n"
    "\n"
    "  talus-eval <command> --help    options of one command\n";

struct Scan {
  std::string name, bin, label;
};

// A fresh directory under /tmp for runs no one asked to keep.
std::string temporary_directory() {
  char pattern[] = "/tmp/talus-eval-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("cannot create a temporary directory");
  return pattern;
}

std::vector<Scan> scans_in(const std::string& dir) {
  std::vector<Scan> scans;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".bin") continue;
    auto label = entry.path();
    label.replace_extension(".label");
    if (std::filesystem::exists(label)) scans.push_back({entry.path().stem().string(), entry.path().string(), label.string()});
  }
  std::sort(scans.begin(), scans.end(), [](const Scan& a, const Scan& b) { return a.name < b.name; });
  return scans;
}

int ground_command(int argc, char** argv) {
  CommandLine cl("ground",
                 "Labels each scan ground or obstacle with Talus's line-fit segmentation\n"
                 "(nav/ground_segmentation.hpp) and scores it against SemanticKITTI: ground is\n"
                 "classes 40, 44, 48, 49, 60, 72; classes 0 and 1 are not scored. The time is the\n"
                 "median of --repeat labellings of the scan, on one core.",
                 {{"--bin", "FILE", "a KITTI scan (float32 x y z intensity)"},
                  {"--label", "FILE", "its SemanticKITTI labels"},
                  {"--dir", "DIR", "every NAME.bin with NAME.label beside it"},
                  {"--sensor-height-m", "H", "lidar above the ground (default 1.73, KITTI's HDL-64E)"},
                  {"--step-height-m", "S", "what counts as ground above the fitted line (default 0.10)"},
                  {"--repeat", "N", "labellings timed per scan (default 20)"}});
  if (!cl.parse(argc, argv)) return 0;
  std::vector<Scan> scans;
  if (const auto dir = cl.value("--dir")) {
    scans = scans_in(*dir);
    if (scans.empty()) throw UsageError("talus-eval ground: no NAME.bin with NAME.label in " + *dir);
  } else {
    const auto bin = cl.value("--bin"), label = cl.value("--label");
    if (!bin || !label) throw UsageError("talus-eval ground: give --bin FILE --label FILE, or --dir DIR");
    scans.push_back({std::filesystem::path(*bin).stem().string(), *bin, *label});
  }
  talus::nav::GroundSegmentationConfig config;
  config.sensor_height_m = cl.number("--sensor-height-m").value_or(config.sensor_height_m);
  config.step_height_m = cl.number("--step-height-m").value_or(config.step_height_m);

  const auto repeat = static_cast<std::size_t>(std::max<std::uint64_t>(1, cl.unsigned_value("--repeat").value_or(20)));
  talus::nav::GroundSegmentation segmentation(config);

  talus::eval::GroundScore total;
  double total_ms = 0;
  for (const Scan& scan : scans) {
    std::string error;
    const auto cloud = talus::drivers::read_kitti_bin(scan.bin, error);
    if (!cloud) throw UsageError("talus-eval ground: " + error);
    const auto classes = talus::eval::read_semantic_kitti_labels(scan.label, error);
    if (!classes) throw UsageError("talus-eval ground: " + error);
    if (classes->size() != cloud->points.size()) {
      throw UsageError("talus-eval ground: " + scan.label + " has " + std::to_string(classes->size()) + " labels for " +
                       std::to_string(cloud->points.size()) + " points in " + scan.bin);
    }
    std::vector<talus::nav::GroundLabel> labels(cloud->points.size());
    std::vector<double> ms(repeat);
    for (double& m : ms) {
      const std::int64_t start = talus::rt::MonotonicClock::now_ns();
      segmentation.label(std::span<const talus::drivers::CloudPoint>(cloud->points), std::span(labels));
      m = static_cast<double>(talus::rt::MonotonicClock::now_ns() - start) * 1e-6;
    }
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(repeat / 2), ms.end());
    const double scan_ms = ms[repeat / 2];
    const auto score = talus::eval::score_ground(labels, *classes);
    std::printf("%-24s %7zu points  precision %5.1f %%  recall %5.1f %%  F1 %5.1f %%  %6.2f ms\n", scan.name.c_str(),
                cloud->points.size(), 100 * score.precision(), 100 * score.recall(), 100 * score.f1(), scan_ms);
    total += score;
    total_ms += scan_ms;
  }
  const double ms_per_scan = total_ms / static_cast<double>(scans.size());
  std::printf("total: %zu scans  precision %.1f %%  recall %.1f %%  F1 %.1f %%  %.2f ms per scan\n", scans.size(),
              100 * total.precision(), 100 * total.recall(), 100 * total.f1(), ms_per_scan);
  std::printf("{\"scans\": %zu, \"precision\": %.4f, \"recall\": %.4f, \"f1\": %.4f, \"ms_per_scan\": %.3f, "
              "\"true_positives\": %llu, \"false_positives\": %llu, \"false_negatives\": %llu, \"not_scored\": %llu}\n",
              scans.size(), total.precision(), total.recall(), total.f1(), ms_per_scan,
              static_cast<unsigned long long>(total.true_positives), static_cast<unsigned long long>(total.false_positives),
              static_cast<unsigned long long>(total.false_negatives), static_cast<unsigned long long>(total.not_scored));
  return 0;
}

int traversability_command(int argc, char** argv) {
  using talus::platform::sim::Hazard;
  CommandLine cl("traversability",
                 "Drives the world's scripted route in the simulator (virtual time) and, at every\n"
                 "short-range costmap (the ring of the last second's scans, fused), compares each cell\n"
                 "within the radius with the platform's ground-truth hazard map, the cell placed by\n"
                 "the robot's true pose at the scan; cells on the boundary between traversable and\n"
                 "hazardous ground are not scored. A cell is seen when the costmap judged it at every\n"
                 "heading. Prints, per hazard kind, the share of its cells not seen (unseen), the\n"
                 "recall of the seen (called lethal) and the misses (called traversable); again over\n"
                 "the hazards the fused scans' returns showed (reached what makes them hazards); and\n"
                 "the false-positive rate on traversable cells the costmap saw.",
                 {{"--world", "NAME|FILE", "built-in world or a world file (default mine)"},
                  {"--platform", "ROBOT", "built-in robot or a robot file (default husky)"},
                  {"--seed", "N", "seed for the world and the sensors' noise"},
                  {"--duration-s", "S", "stop after S seconds of simulated time"},
                  {"--radius-m", "R", "cells within R metres of the robot (default 10)"},
                  {"--picture-every", "N", "with --out: DIR/costmap_NNNNN.png of every N-th costmap beside the truth"},
                  {"--out", "DIR", "keep the run (run.tlog, map.png) and errors.png, where it went wrong, here (default: a temporary directory)"}});
  if (!cl.parse(argc, argv)) return 0;
  const double radius_m = cl.number("--radius-m").value_or(10.0);
  const std::uint64_t picture_every = cl.unsigned_value("--picture-every").value_or(0);
  talus::platform::cli::RecordRequest request;
  request.header.app = "sim";
  request.header.mode = "virtual";
  request.header.build = talus::platform::kBuildId;
  request.header.seed = cl.unsigned_value("--seed").value_or(0);
  talus::platform::sim::add_sim_documents(
      request.header, {cl.value_or("--world", "mine"), cl.value_or("--platform", "husky"), "", "", "", "scripted", ""});
  const auto out = cl.value("--out");
  const std::string scratch = out ? "" : temporary_directory();
  request.out_dir = out ? *out : scratch;
  request.duration_s = cl.number("--duration-s");
  request.verify_after = false;

  // The ground truth, from the run's own documents, before the run: scoring as it goes
  // allocates nothing, so the run's allocation count stays the stack's.
  const talus::platform::RunDocument& world_doc = request.header.document("world");
  const auto world = talus::platform::sim::load_world_text(world_doc.text, world_doc.file, request.header.seed);
  const talus::platform::RobotConfig robot = talus::platform::parse_robot_config(
      {request.header.document("robot").file, request.header.document("robot").text, request.header.document("urdf").file,
       request.header.document("urdf").text});
  talus::platform::sim::HazardOptions options;
  options.body_height_m = robot.ground_clearance_m + robot.height_m;
  const talus::platform::sim::ShownHazards truth_map(
      *world, {robot.length_m, robot.width_m, robot.ground_clearance_m, robot.max_step_m, robot.max_tilt_rad}, options);
  const talus::platform::sim::HazardMap& hazard_map = truth_map.map();
  talus::eval::ScoredTruth hazards(truth_map);

  talus::eval::TraversabilityScore score;
  talus::eval::ErrorMap errors(hazard_map);
  std::uint64_t scored = 0;
  request.after_tick = [&](const talus::platform::Application& application) {
    const auto& app = static_cast<const talus::platform::sim::SimApp&>(application);
    const talus::nav::ShortRangeLayer& layer = app.short_range().layer();
    if (layer.size() == 0 || layer.fused().sequence + 1 == scored) return;
    const talus::nav::Costmap& costmap = layer.fused();
    scored = costmap.sequence + 1;
    talus::platform::sim::TruePose truth;
    if (!app.platform()->true_pose_at(costmap.pose.stamp_ns, truth)) return;
    hazards.add_returns(layer.labelled(), truth, costmap.sequence);
    talus::eval::score_costmap(costmap, layer.cells_per_side(), layer.config().settling.resolution_m, truth, hazards,
                               layer.at(layer.size() - 1).sequence, radius_m, score, &errors);
    if (out && picture_every > 0 && costmap.sequence % picture_every == 0) {
      // The picture is the tool's, not the stack's: its allocations are not counted.
      talus::rt::allocation_counter::disarm();
      char name[64];
      std::snprintf(name, sizeof name, "/costmap_%05llu.png", static_cast<unsigned long long>(costmap.sequence));
      talus::platform::sim::write_costmap_png(*out + name, talus::platform::sim::short_range_title(costmap), costmap,
                                              layer.cells_per_side(),
                                              layer.config().settling.resolution_m, &hazard_map, &truth);
      talus::rt::allocation_counter::arm();
    }
  };
  const int code = talus::platform::cli::record_run(request);
  if (!scratch.empty()) std::filesystem::remove_all(scratch);
  if (code != 0) return code;
  if (out) {
    errors.write_png(*out + "/errors.png", "TRAVERSABILITY ERRORS  " + cl.value_or("--world", "mine") + "  " +
                                               cl.value_or("--platform", "husky"));
  }

  std::printf("\ntraversability of %s for %s: %llu costmaps, cells within %.1f m (%llu on hazard boundaries not scored)\n",
              cl.value_or("--world", "mine").c_str(), cl.value_or("--platform", "husky").c_str(),
              static_cast<unsigned long long>(score.costmaps), radius_m,
              static_cast<unsigned long long>(score.boundary_cells));
  std::string json = "{\"costmaps\": " + std::to_string(score.costmaps);
  const auto report = [&](const char* name, const talus::eval::HazardTally& t) {
    std::printf("  %-12s %11llu cells  unseen %6.2f %%  recall of the seen %7.3f %%  called traversable %llu\n", name,
                static_cast<unsigned long long>(t.cells), 100 * t.unknown_share(), 100 * t.recall(),
                static_cast<unsigned long long>(t.missed()));
    if (t.cells > t.unknown) {
      std::printf("  %-12s %11s shown by the returns %6.2f %% of the seen: recall %7.3f %%, called traversable %llu\n", "",
                  "", 100.0 * static_cast<double>(t.shown) / static_cast<double>(t.cells - t.unknown),
                  100 * t.shown_recall(), static_cast<unsigned long long>(t.shown_missed()));
    }
    char field[320];
    std::snprintf(field, sizeof field,
                  ", \"%s_cells\": %llu, \"%s_recall\": %.5f, \"%s_unknown\": %.4f, \"%s_missed\": %llu"
                  ", \"%s_shown\": %llu, \"%s_shown_recall\": %.5f, \"%s_shown_missed\": %llu",
                  name, static_cast<unsigned long long>(t.cells), name, t.recall(), name, t.unknown_share(), name,
                  static_cast<unsigned long long>(t.missed()), name, static_cast<unsigned long long>(t.shown), name,
                  t.shown_recall(), name, static_cast<unsigned long long>(t.shown_missed()));
    json += field;
  };
  for (std::size_t k = 1; k < score.by_hazard.size(); ++k) {
    report(talus::platform::sim::to_string(static_cast<Hazard>(k)), score.by_hazard[k]);
  }
  report("hazards", score.hazards());
  std::printf("  %-12s %11llu cells seen  false positives %6.2f %%\n", "traversable",
              static_cast<unsigned long long>(score.safe_seen), 100 * score.false_positive_rate());
  const auto share = [&](std::size_t bit) {
    return score.safe_seen == 0 ? 0.0
                                : 100.0 * static_cast<double>(score.safe_lethal_by_reason[bit]) /
                                      static_cast<double>(score.safe_seen);
  };
  std::printf("  %-12s false positives by reason: slope %.2f %%, step %.2f %%, negative %.2f %%, roughness %.2f %%\n",
              "", share(0), share(1), share(2), share(3));
  char tail[200];
  std::snprintf(tail, sizeof tail, ", \"boundary_cells\": %llu, \"safe_seen\": %llu, \"false_positive_rate\": %.4f}",
                static_cast<unsigned long long>(score.boundary_cells), static_cast<unsigned long long>(score.safe_seen),
                score.false_positive_rate());
  std::printf("%s%s\n", json.c_str(), tail);
  return 0;
}

// "a,b,c" split at the commas.
std::vector<std::string> list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return {};
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

int missions_command(int argc, char** argv) {
  CommandLine cl("missions",
                 "Runs every built-in world for each robot in the simulator (virtual time), a line per\n"
                 "mission as it ends, then per robot the seed system's field figures: distance, average\n"
                 "speed while moving, autonomous recoveries and critical failures per km, and the share\n"
                 "of missions that reached every goal, with the seed's own figures beside them. No\n"
                 "pairing is skipped: every built-in world has a way for every robot (the stairs world\n"
                 "a ramp beside its stairs). The last line is a JSON object.",
                 {{"--platforms", "A,B", "robots (default husky,telemax,xmaxx,spot)"},
                  {"--worlds", "A,B", "worlds: built-in names or files (default every built-in world)"},
                  {"--seeds", "N", "missions per pairing, seeds 1 to N (default 1)"},
                  {"--drive", "planned|scripted", "who drives (default planned)"},
                  {"--faults", "NAME|FILE", "inject these faults into every mission (talus sim --faults)"},
                  {"--verify", "", "replay every mission and compare it bit for bit"},
                  {"--out", "DIR", "keep every mission's run here, DIR/ROBOT/WORLD/seedN (default: a temporary directory)"}});
  if (!cl.parse(argc, argv)) return 0;
  const std::vector<std::string> platforms = list(cl.value_or("--platforms", "husky,telemax,xmaxx,spot"));
  const auto worlds_given = cl.value("--worlds");
  const std::vector<std::string> worlds =
      worlds_given ? list(*worlds_given) : talus::platform::sim::builtin_world_names();
  const std::uint64_t seeds = cl.unsigned_value("--seeds").value_or(1);
  const std::string drive = cl.value_or("--drive", "planned");
  if (drive != "planned" && drive != "scripted") throw UsageError("--drive: planned or scripted, not '" + drive + "'");
  if (platforms.empty() || worlds.empty() || seeds == 0) throw UsageError("nothing to run");
  const auto out = cl.value("--out");
  const std::string root = out ? *out : temporary_directory();

  std::vector<talus::eval::MissionResult> results;
  const std::size_t total = platforms.size() * worlds.size() * seeds;
  for (const std::string& platform : platforms) {
    for (const std::string& world : worlds) {
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        talus::platform::cli::RecordRequest request;
        request.header.app = "sim";
        request.header.mode = "virtual";
        request.header.build = talus::platform::kBuildId;
        request.header.seed = seed;
        talus::platform::sim::add_sim_documents(request.header,
                                                {world, platform, "", "", "", drive, cl.value_or("--faults", "")});
        const std::string name = std::filesystem::path(world).stem().string();
        request.out_dir = root + "/" + platform + "/" + name + "/seed" + std::to_string(seed);
        request.verify_after = cl.flag("--verify");
        request.quiet = true;
        const int code = talus::platform::cli::record_run(request);
        std::string error;
        const auto result = talus::eval::read_mission_summary(read_file(request.out_dir + "/summary.json"), error);
        if (!result) {
          std::fprintf(stderr, "talus-eval: %s on %s, seed %llu: exit code %d, %s\n", platform.c_str(), name.c_str(),
                       static_cast<unsigned long long>(seed), code, error.c_str());
          return code != 0 ? code : 1;
        }
        results.push_back(*result);
        results.back().seed = seed;
        std::printf("[%zu/%zu] %-8s %-10s seed %llu: %7.1f m  avg %4.2f m/s  goals %llu/%llu  critical failures %llu"
                    "  %6.1f s%s\n",
                    results.size(), total, platform.c_str(), name.c_str(), static_cast<unsigned long long>(seed),
                    result->distance_m, result->avg_speed_mps, static_cast<unsigned long long>(result->goals_reached),
                    static_cast<unsigned long long>(result->goals),
                    static_cast<unsigned long long>(result->critical_failures), result->sim_time_s,
                    code != 0 ? "  (the run itself failed: see its directory)" : "");
        std::fflush(stdout);
      }
    }
  }
  if (!out) std::filesystem::remove_all(root);
  const auto robots = talus::eval::tally(results);
  std::printf("\nmissions, %s drive:\n%s", drive.c_str(), talus::eval::format_table(robots).c_str());
  std::printf("%s\n", talus::eval::format_json(robots, drive).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  static constexpr talus::platform::cli::Subcommand kCommands[] = {{"ground", ground_command},
                                                                   {"traversability", traversability_command},
                                                                   {"missions", missions_command}};
  return talus::platform::cli::run_subcommands("talus-eval", kUsage, kCommands, argc, argv);
}
