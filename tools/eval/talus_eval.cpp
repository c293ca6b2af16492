// talus-eval: how right and how fast Talus's perception is, against labelled data.
//
//   talus-eval ground --bin SCAN.bin --label SCAN.label
//   talus-eval ground --dir DIR          (every NAME.bin with a NAME.label beside it)
//
// Prints a line per scan and a total; the last line is a JSON object.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "drivers/kitti_bin.hpp"
#include "nav/ground_segmentation.hpp"
#include "platform/cli/command_line.hpp"
#include "platform/cli/subcommands.hpp"
#include "rt/monotonic_clock.hpp"
#include "tools/eval/ground_score.hpp"

namespace {

using talus::platform::cli::CommandLine;
using talus::platform::cli::UsageError;

constexpr const char* kUsage =
    "usage: talus-eval <command> [options]\n"
    "\n"
    "commands:\n"
    "  ground    ground segmentation against SemanticKITTI labels (precision, recall, F1, ms/scan)\n"
    "\n"
    "  talus-eval <command> --help    options of one command\n";

struct Scan {
  std::string name, bin, label;
};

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

}  // namespace

int main(int argc, char** argv) {
  static constexpr talus::platform::cli::Subcommand kCommands[] = {{"ground", ground_command}};
  return talus::platform::cli::run_subcommands("talus-eval", kUsage, kCommands, argc, argv);
}
