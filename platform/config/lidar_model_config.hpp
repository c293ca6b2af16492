#pragma once
// A lidar's model from configuration: a named table ("vlp16", "hdl32e") or the
// configurable N-beam sensor ("nbeam" with `beams`, `lowest_deg`, `highest_deg`).
#include "drivers/lidar_model.hpp"
#include "platform/config/config_reader.hpp"

namespace talus::platform {

// `map` holds `model` and, for "nbeam", its three keys (the caller's allow_only lists
// them); `path` names `map` in messages.
// Throws ConfigException naming file, line and key.
drivers::LidarModel parse_lidar_model(const ConfigReader& reader, const YAML::Node& map, const std::string& path);

}  // namespace talus::platform
