#pragma once
// The long-range occupancy task (nav/long_range_layer.hpp), a thin wrapper: each new scan
// of every lidar, brought into the odometry frame through the base pose at its end, is
// inserted from that lidar's optical centre; the volume follows the base; the wall grid
// is projected. It runs in the sensing group down the chain from lidar_ingest.
#include <cstdint>
#include <vector>

#include "drivers/sensor_motion.hpp"
#include "nav/long_range_layer.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "rt/recorded_channel.hpp"

namespace talus::platform::sim {

struct LongRangeSummary {
  std::uint64_t scans, voxel_updates, points_left_out;
  std::int64_t stamp_ns;  // the latest scan inserted
  std::uint32_t walls, known;  // wall-grid cells
};

class LongRangeTask final : public rt::Task {
 public:
  LongRangeTask(rt::Journal& journal, const nav::LongRangeConfig& config, const RobotConfig& robot,
                const LidarIngestTask& lidars, drivers::SensorMotion& base_motion);
  void step(const rt::TaskContext& context) override;
  const nav::LongRangeLayer& layer() const noexcept { return layer_; }
  void clear() noexcept { layer_.clear(); }  // a recovery rebuilds the maps
  rt::RecordedChannel<LongRangeSummary>& output() noexcept { return output_; }

 private:
  struct Point {
    double x_m, y_m, z_m;
  };
  static constexpr std::size_t kMaxPoints = 262'144;  // a 128-beam scan's, with room
  const LidarIngestTask& lidars_;
  drivers::SensorMotion& base_motion_;
  std::vector<drivers::Vector3> mounts_;   // each lidar's optical centre in the base frame
  std::vector<std::uint64_t> unused_;      // per lidar: the first scan sequence not yet inserted
  std::vector<Point> points_;
  nav::LongRangeLayer layer_;
  LongRangeSummary summary_{};
  rt::RecordedChannel<LongRangeSummary> output_;
};

}  // namespace talus::platform::sim
