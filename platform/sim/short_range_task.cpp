#include "platform/sim/short_range_task.hpp"

namespace talus::platform::sim {

ShortRangeTask::ShortRangeTask(rt::Journal& journal, const nav::ShortRangeConfig& config, const LidarIngestTask& lidars,
                               drivers::SensorMotion& base_motion)
    : lidars_(lidars),
      base_motion_(base_motion),
      layer_(config),
      unused_(lidars.lidars(), 0),
      points_(config.segmentation.max_points),
      output_(journal, "short_range_summary", "short_range") {}

void ShortRangeTask::step(const rt::TaskContext& context) {
  // The newest scan decides the instant; nothing new, nothing to do.
  const drivers::Scan* newest = nullptr;
  bool fresh = false;
  for (std::size_t unit = 0; unit < lidars_.lidars(); ++unit) {
    const drivers::Scan* scan = lidars_.latest_scan(unit);
    if (scan == nullptr) continue;
    if (scan->sequence >= unused_[unit]) fresh = true;
    if (newest == nullptr || scan->end_time_ns > newest->end_time_ns) newest = scan;
  }
  drivers::Pose3 at_newest;
  if (fresh && newest != nullptr && base_motion_.sensor_pose_at(newest->end_time_ns, at_newest)) {
    // Robot frame: the base at the newest scan's end, levelled (roll and pitch taken out).
    const auto level = drivers::RigidTransform::from_pose({0, 0, 0, at_newest.roll_rad, at_newest.pitch_rad, 0});
    const auto base_from_world = drivers::RigidTransform::from_pose(at_newest).inverse();
    std::size_t n = 0;
    for (std::size_t unit = 0; unit < lidars_.lidars(); ++unit) {
      const drivers::Scan* scan = lidars_.latest_scan(unit);
      drivers::Pose3 at_scan;
      if (scan == nullptr || !base_motion_.sensor_pose_at(scan->end_time_ns, at_scan)) continue;
      const drivers::RigidTransform robot_from_scan =
          level * base_from_world * drivers::RigidTransform::from_pose(at_scan);
      for (const drivers::ScanPoint& p : scan->points) {
        if (n == points_.size()) break;
        const drivers::Vector3 q = robot_from_scan.apply({p.x_m, p.y_m, p.z_m});
        points_[n++] = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
      }
      unused_[unit] = scan->sequence + 1;
    }
    // z left at 0: the mid range registers its window without the scans' heights. With them
    // the Husky, Spot and X-Maxx did worse on the mine (BENCHMARKS.md); not yet traced.
    layer_.update(std::span<const Point>(points_.data(), n),
                  {at_newest.x_m, at_newest.y_m, at_newest.yaw_rad, newest->end_time_ns, 0, at_newest.roll_rad,
                   at_newest.pitch_rad});
    const nav::Costmap& costmap = layer_.fused();
    summary_ = {summary_.updates + 1, layer_.points_left_out(), newest->end_time_ns, static_cast<std::uint32_t>(n),
                costmap.lethal, costmap.unknown, costmap.traversable};
  }
  output_.publish(context, summary_);
}

}  // namespace talus::platform::sim
