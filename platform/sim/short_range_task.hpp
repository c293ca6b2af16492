#pragma once
// The short-range traversability task: when a lidar has completed a scan, the latest scan
// of every lidar — brought to the newest one's instant with the base motion and levelled
// by its roll and pitch — goes through the short-range layer (nav/short_range_layer.hpp).
// A thin wrapper: the algorithm is in nav/. It runs in the sensing group after
// lidar_ingest and reads its scans straight down the chain.
#include <cstdint>
#include <vector>

#include "drivers/sensor_motion.hpp"
#include "nav/short_range_layer.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "rt/recorded_channel.hpp"

namespace talus::platform::sim {

struct ShortRangeSummary {
  std::uint64_t updates;
  std::uint64_t points_left_out;
  std::int64_t stamp_ns;  // the latest costmap's instant
  std::uint32_t points, lethal, unknown, traversable;
};

class ShortRangeTask final : public rt::Task {
 public:
  ShortRangeTask(rt::Journal& journal, const nav::ShortRangeConfig& config, const LidarIngestTask& lidars,
                 drivers::SensorMotion& base_motion);
  void step(const rt::TaskContext& context) override;
  const nav::ShortRangeLayer& layer() const noexcept { return layer_; }
  void clear() noexcept { layer_.clear(); }  // a recovery rebuilds the maps
  rt::RecordedChannel<ShortRangeSummary>& output() noexcept { return output_; }

 private:
  struct Point {
    float x_m, y_m, z_m;
  };
  const LidarIngestTask& lidars_;
  drivers::SensorMotion& base_motion_;
  nav::ShortRangeLayer layer_;
  std::vector<std::uint64_t> unused_;  // per lidar: the first scan sequence not yet used
  std::vector<Point> points_;
  ShortRangeSummary summary_{};
  rt::RecordedChannel<ShortRangeSummary> output_;
};

}  // namespace talus::platform::sim
