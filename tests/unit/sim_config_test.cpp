// config/sim.yaml: the lidar model is a named table or a configured N-beam sensor, and
// every mistake in it names file, line and key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "platform/config/config_reader.hpp"
#include "platform/sim/sim_config.hpp"

namespace {

using talus::platform::ConfigException;
using talus::platform::sim::parse_sim_config;

std::string shipped_config() {
  std::ifstream in(std::string(TALUS_SOURCE_DIR) + "/config/sim.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped file with its `model: vlp16` line replaced by `lines`.
std::string with_lidar(const std::string& lines) {
  std::string text = shipped_config();
  const std::size_t at = text.find("  model: vlp16");
  text.replace(at, text.find('\n', at) + 1 - at, lines);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    parse_sim_config(text, "sim.yaml");
  } catch (const ConfigException& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SimConfig, ShippedFileNamesTheVlp16) {
  const auto config = parse_sim_config(shipped_config(), "sim.yaml");
  EXPECT_EQ(config.lidar_model.name, "vlp16");
  EXPECT_EQ(config.lidar_model.lasers, 16u);
}

TEST(SimConfig, AnNbeamLidarTakesItsBeamsAndFieldOfView) {
  const auto config =
      parse_sim_config(with_lidar("  model: nbeam\n  beams: 64\n  lowest_deg: -30\n  highest_deg: 10\n"), "sim.yaml");
  EXPECT_EQ(config.lidar_model.name, "nbeam");
  EXPECT_EQ(config.lidar_model.lasers, 64u);
  EXPECT_EQ(config.lidar_model.banks, 2u);
  EXPECT_DOUBLE_EQ(config.lidar_model.elevation_deg[0], -30.0);
  EXPECT_DOUBLE_EQ(config.lidar_model.elevation_deg[63], 10.0);
}

TEST(SimConfig, LidarMistakesNameFileLineAndKey) {
  // The lidar map starts on line 6; its model line is line 7.
  EXPECT_EQ(error_of(with_lidar("  model: vls16\n")),
            "sim.yaml:7: lidar.model: unknown lidar model 'vls16' (known: vlp16, hdl32e, nbeam)");
  EXPECT_EQ(error_of(with_lidar("  model: nbeam\n  beams: 100\n  lowest_deg: -25\n  highest_deg: 15\n")),
            "sim.yaml:8: lidar.beams: 100 beams: an N-beam lidar has 16, 32, 64, 96 or 128");
  EXPECT_EQ(error_of(with_lidar("  model: nbeam\n  beams: 128\n  lowest_deg: 5\n  highest_deg: -5\n")),
            "sim.yaml:10: lidar.highest_deg: must be above lowest_deg (5.000000)");
  EXPECT_EQ(error_of(with_lidar("  model: nbeam\n  beams: 128\n  highest_deg: 15\n")), "sim.yaml:7: lidar.lowest_deg: missing");
  EXPECT_EQ(error_of(with_lidar("  model: vlp16\n  beams: 16\n")),
            "sim.yaml:8: lidar.beams: only an nbeam lidar takes this key");
}

}  // namespace
