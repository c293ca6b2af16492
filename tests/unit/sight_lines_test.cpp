// Where the lidars looked, on hand-made scans: a level body's view and blind radius, a body
// pitched up as on the mine's 12° ramp, a wall that hides what lies behind it, a landing
// above the lidar, and a lidar tilted down on its mount.
#include "nav/sight_lines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace talus::nav;

constexpr std::size_t kSide = 200;
constexpr double kRes = 0.1;
constexpr double kDeg = std::numbers::pi / 180;

// Spot's VLP-16: 0.2 m forward, 0.7 m up, beams 15° either side of its horizontal.
MountedLidar spot_lidar() {
  MountedLidar m;
  m.x_m = 0.2;
  m.z_m = 0.7;
  m.lowest_rad = -15 * kDeg;
  m.highest_rad = 15 * kDeg;
  return m;
}

SightLines sight_lines(const std::vector<MountedLidar>& lidars) {
  SightConfig config;
  config.lidars = lidars;
  config.cells_per_side = kSide;
  config.resolution_m = kRes;
  return SightLines(config);
}

// The cell whose centre is nearest (x, y), robot frame.
std::size_t cell_at(double x_m, double y_m) {
  const auto index = [](double v) { return static_cast<std::size_t>(std::floor(v / kRes + 0.5 * kSide)); };
  return index(y_m) * kSide + index(x_m);
}

TEST(SightLines, LevelGroundBeyondTheBlindRadiusIsInView) {
  SightLines sight = sight_lines({spot_lidar()});
  sight.look({}, 0, 0);
  // The lowest beam meets level ground 0.7 / tan 15° = 2.6 m from the lidar.
  EXPECT_EQ(sight.at(cell_at(5.05, 0.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(0.05, -4.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(3.05, 0.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(2.55, 0.05)), Sight::kNeither);  // 2.35 m from the lidar: blind
  EXPECT_EQ(sight.at(cell_at(1.55, 0.05)), Sight::kNeither);
}

// Climbing the 12° ramp: the lowest beam is 3° down ahead, 27° down behind, 15° down on
// either side.
TEST(SightLines, PitchedUpTheGroundAheadIsBelowTheBeams) {
  SightLines sight = sight_lines({spot_lidar()});
  sight.look({}, 0, -12 * kDeg);
  EXPECT_EQ(sight.at(cell_at(5.05, 0.05)), Sight::kBelowBeams);
  EXPECT_EQ(sight.at(cell_at(9.05, 0.05)), Sight::kBelowBeams);
  // The 3° beam meets level ground 0.73 / tan 3° = 14 m on: out of the grid.
  EXPECT_EQ(sight.at(cell_at(0.05, 5.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(-4.95, 0.05)), Sight::kInView);
  // Within the blind radius a level body has too: nothing new.
  EXPECT_EQ(sight.at(cell_at(1.55, 0.05)), Sight::kNeither);
  // Nose down the same, the ground ahead comes into view from 1.2 m.
  sight.look({}, 0, 12 * kDeg);
  EXPECT_EQ(sight.at(cell_at(1.55, 0.05)), Sight::kInView);
}

TEST(SightLines, AWallHidesTheGroundBehindIt) {
  std::vector<LabelledPoint> wall;
  for (double y = -3; y <= 3; y += 0.05) {
    for (double z = 0; z <= 2; z += 0.05) {
      wall.push_back({4.0f, static_cast<float>(y), static_cast<float>(z), static_cast<float>(z), GroundLabel::kObstacle});
    }
  }
  SightLines sight = sight_lines({spot_lidar()});
  sight.look(wall, 0, 0);
  EXPECT_EQ(sight.at(cell_at(3.05, 0.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(6.05, 0.05)), Sight::kNeither);
  EXPECT_EQ(sight.at(cell_at(6.05, 5.05)), Sight::kInView);  // past its end
  // Pitched up, behind it is not below the beams either: it hides whatever lies there.
  sight.look(wall, 0, -12 * kDeg);
  EXPECT_EQ(sight.at(cell_at(6.05, 0.05)), Sight::kNeither);
  EXPECT_EQ(sight.at(cell_at(3.05, 0.05)), Sight::kBelowBeams);
}

// Short of the mine's ramp: it rises 12° from 3 m ahead to a landing 1.28 m up, above the
// lidar. Level ground continues the last ground seen nearer, and a landing above the lidar
// shows it no surface: not in view, so its silence is no evidence of a drop — seen from
// here as in view, the landing would stay a drop when the robot, pitched up at the top,
// could not see it (Spot held at the crest so).
TEST(SightLines, ALandingAboveTheLidarIsNotInView) {
  std::vector<LabelledPoint> ramp;
  for (double x = 3.0; x <= 9.0; x += 0.05) {
    for (double y = -2; y <= 2; y += 0.05) {
      const auto z = static_cast<float>(std::min(1.28, (x - 3.0) * std::tan(12 * kDeg)));
      ramp.push_back({static_cast<float>(x), static_cast<float>(y), z, 0.0f, GroundLabel::kGround});
    }
  }
  SightLines sight = sight_lines({spot_lidar()});
  sight.look(ramp, 0, 0);
  EXPECT_EQ(sight.at(cell_at(9.55, 0.05)), Sight::kNeither);
  EXPECT_EQ(sight.at(cell_at(2.95, 0.05)), Sight::kInView);  // the foot of the ramp
  // Flat beyond 6 m, and grazing: 0.7 m over 9 m is 4.4° down, too shallow to tell.
  sight.look({}, 0, 0);
  EXPECT_EQ(sight.at(cell_at(6.05, 0.05)), Sight::kInView);
  EXPECT_EQ(sight.at(cell_at(9.25, 0.05)), Sight::kNeither);
}

// The Telemax's second lidar, 0.5 m forward and 0.45 m up, tilted 20° down: it sees the
// ground the level lidar's blind radius leaves out, and keeps the ground ahead in view up
// the ramp.
TEST(SightLines, ALidarTiltedDownSeesWhereTheLevelOneIsBlind) {
  MountedLidar tilted;
  tilted.x_m = 0.5;
  tilted.z_m = 0.45;
  tilted.pitch_rad = 20 * kDeg;
  tilted.lowest_rad = -15 * kDeg;
  tilted.highest_rad = 15 * kDeg;
  SightLines both = sight_lines({spot_lidar(), tilted});
  both.look({}, 0, 0);
  EXPECT_EQ(both.at(cell_at(1.55, 0.05)), Sight::kInView);  // 23° down from the tilted one
  // Pitched up 12°, it still looks 8° down: the ground ahead stays in view, from 1.8 m.
  both.look({}, 0, -12 * kDeg);
  EXPECT_EQ(both.at(cell_at(2.05, 0.05)), Sight::kInView);
  EXPECT_EQ(both.at(cell_at(5.05, 0.05)), Sight::kInView);
  EXPECT_EQ(both.at(cell_at(1.55, 0.05)), Sight::kBelowBeams);  // below its beams, not the level body's
}

}  // namespace
