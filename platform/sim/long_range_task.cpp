#include "platform/sim/long_range_task.hpp"

namespace talus::platform::sim {

LongRangeTask::LongRangeTask(rt::Journal& journal, const nav::LongRangeConfig& config, const RobotConfig& robot,
                             const LidarIngestTask& lidars, drivers::SensorMotion& base_motion)
    : lidars_(lidars),
      base_motion_(base_motion),
      unused_(lidars.lidars(), 0),
      points_(kMaxPoints),
      layer_(config),
      output_(journal, "long_range_summary", "long_range") {
  for (const LidarMount& mount : robot.lidars) mounts_.push_back(mount.base_from_sensor.apply({0, 0, 0}));
}

void LongRangeTask::step(const rt::TaskContext& context) {
  bool inserted = false;
  for (std::size_t unit = 0; unit < lidars_.lidars(); ++unit) {
    const drivers::Scan* scan = lidars_.latest_scan(unit);
    drivers::Pose3 base;
    if (scan == nullptr || scan->sequence < unused_[unit] || !base_motion_.sensor_pose_at(scan->end_time_ns, base)) {
      continue;
    }
    unused_[unit] = scan->sequence + 1;
    const auto world_from_base = drivers::RigidTransform::from_pose(base);
    const std::size_t n = std::min(scan->points.size(), points_.size());
    summary_.points_left_out += scan->points.size() - n;
    for (std::size_t i = 0; i < n; ++i) {
      const drivers::ScanPoint& p = scan->points[i];
      const drivers::Vector3 q = world_from_base.apply({p.x_m, p.y_m, p.z_m});
      points_[i] = {q.x, q.y, q.z};
    }
    const drivers::Vector3 origin = world_from_base.apply(mounts_[unit]);
    layer_.follow(base.x_m, base.y_m, base.z_m);
    layer_.insert(std::span<const Point>(points_.data(), n), origin.x, origin.y, origin.z);
    summary_.stamp_ns = scan->end_time_ns;
    inserted = true;
  }
  if (inserted) {
    layer_.project();
    summary_.scans = layer_.scans();
    summary_.voxel_updates = layer_.voxel_updates();
    summary_.walls = summary_.known = 0;
    const nav::LongRangeLayer::Walls& walls = layer_.walls();
    for (std::size_t slot = 0; slot < walls.sides()[0] * walls.sides()[1]; ++slot) {
      const nav::CellCost c = walls.at_slot(slot);
      summary_.walls += c.cost == nav::kCostLethal;
      summary_.known += c.cost != nav::kCostUnknown;
    }
  }
  output_.publish(context, summary_);
}

}  // namespace talus::platform::sim
