#include "drivers/lidar_model.hpp"

namespace talus::drivers {

const LidarModel* find_lidar_model(std::string_view name) noexcept {
  for (const LidarModel* model : {&kVlp16, &kHdl32e}) {
    if (model->name == name) return model;
  }
  return nullptr;
}

bool is_valid_nbeam_count(std::size_t beams) noexcept {
  return beams == 16 || beams == 32 || beams == 64 || beams == 96 || beams == 128;
}

LidarModel make_nbeam_model(std::size_t beams, double lowest_deg, double highest_deg) noexcept {
  constexpr std::int64_t kFiringGroupNs = 2'665;
  constexpr std::int64_t kMaintenanceNs = 2 * 5'330;
  constexpr std::size_t kSimultaneous = 8;
  const bool banked = beams > kVelodynePointsPerBlock;
  LidarModel model{};
  model.name = kNbeamModelName;
  model.product_id = banked ? 0x63 : beams == 16 ? 0x22 : 0x21;
  model.lasers = beams;
  model.sequences_per_block = banked ? 1 : kVelodynePointsPerBlock / beams;
  model.banks = banked ? beams / kVelodynePointsPerBlock : 1;
  model.distance_unit_m = banked ? 0.004 : 0.002;
  model.sequence_period_ns =
      static_cast<std::int64_t>(beams / kSimultaneous) * kFiringGroupNs + kMaintenanceNs;
  model.first_firing_after_timestamp_ns = 0;
  model.max_rotation_hz = 20.0;
  model.dual_return_timing_known = false;
  for (std::size_t laser = 0; laser < beams; ++laser) {
    model.elevation_deg[laser] = lowest_deg + (highest_deg - lowest_deg) *
                                                  static_cast<double>(laser) /
                                                  static_cast<double>(beams - 1);
    model.firing_time_ns[laser] = static_cast<std::int64_t>(laser / kSimultaneous) * kFiringGroupNs;
  }
  return model;
}

std::string_view velodyne_product_name(std::uint8_t product_id) noexcept {
  switch (product_id) {
    case 0x21: return "HDL-32E";
    case 0x22: return "VLP-16 / Puck LITE";
    case 0x24: return "Puck Hi-Res";
    case 0x28: return "VLP-32C";
    case 0x31: return "Velarray";
    case 0x63: return "VLS-128";
    default: return "";
  }
}

}  // namespace talus::drivers
