#include "platform/config/lidar_model_config.hpp"

namespace talus::platform {

drivers::LidarModel parse_lidar_model(const ConfigReader& reader, const YAML::Node& map, const std::string& path) {
  const auto name = reader.required<std::string>(map, "model", path);
  if (name == drivers::kNbeamModelName) {
    const auto beams = reader.required<std::size_t>(map, "beams", path);
    if (!drivers::is_valid_nbeam_count(beams)) {
      reader.fail(map["beams"], ConfigReader::join(path, "beams"),
                  std::to_string(beams) + " beams: an N-beam lidar has 16, 32, 64, 96 or 128");
    }
    const double lowest_deg = reader.required_in_range(map, "lowest_deg", path, -90.0, 90.0);
    const double highest_deg = reader.required_in_range(map, "highest_deg", path, -90.0, 90.0);
    if (highest_deg <= lowest_deg) {
      reader.fail(map["highest_deg"], ConfigReader::join(path, "highest_deg"),
                  "must be above lowest_deg (" + std::to_string(lowest_deg) + ")");
    }
    return drivers::make_nbeam_model(beams, lowest_deg, highest_deg);
  }
  const drivers::LidarModel* model = drivers::find_lidar_model(name);
  if (model == nullptr) {
    reader.fail(map["model"], ConfigReader::join(path, "model"),
                "unknown lidar model '" + name + "' (known: vlp16, hdl32e, nbeam)");
  }
  for (const char* key : {"beams", "lowest_deg", "highest_deg"}) {
    if (map[key]) reader.fail(map[key], ConfigReader::join(path, key), "only an nbeam lidar takes this key");
  }
  return *model;
}

}  // namespace talus::platform
