#include "platform/sim/costmap_render.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "platform/sim/world/png_file.hpp"
#include "platform/sim/world/rgb_image.hpp"

namespace talus::platform::sim {
namespace {

constexpr int kCellPx = 3;
constexpr int kMarginPx = 24;
constexpr Rgb kPaper{250, 250, 247}, kInk{25, 25, 30};
constexpr Rgb kNegative{130, 40, 200}, kStep{215, 45, 45}, kSlope{250, 130, 20}, kRough{245, 210, 20};
constexpr Rgb kUnknown{200, 200, 200}, kMaybeHole{205, 180, 225}, kCeiling{30, 120, 255};

Rgb verdict_colour(const nav::CellCost& c) {
  if (c.cost == nav::kCostUnknown) return c.reasons & nav::kReasonNegative ? kMaybeHole : kUnknown;
  if (c.cost == nav::kCostLethal) {
    if (c.reasons & nav::kReasonNegative) return kNegative;
    if (c.reasons & nav::kReasonStep) return kStep;
    if (c.reasons & nav::kReasonSlope) return kSlope;
    return kRough;
  }
  // White for free, towards green as the cost rises.
  const double f = static_cast<double>(c.cost) / nav::kCostMaxTraversable;
  return {static_cast<std::uint8_t>(255 - 150 * f), static_cast<std::uint8_t>(255 - 60 * f),
          static_cast<std::uint8_t>(255 - 150 * f)};
}

// Cell (cx, cy) of the robot frame (x forward, y left) at pixel column/row with x up the
// page and y to the left.
template <class Paint>
void paint_cells(RgbImage& image, int left, std::size_t side, Paint colour_of) {
  const int n = static_cast<int>(side);
  for (int cy = 0; cy < n; ++cy) {
    for (int cx = 0; cx < n; ++cx) {
      const int px = left + (n - 1 - cy) * kCellPx, py = kMarginPx + (n - 1 - cx) * kCellPx;
      image.fill_rect(px, py, px + kCellPx, py + kCellPx,
                      colour_of(static_cast<std::size_t>(cx), static_cast<std::size_t>(cy)));
    }
  }
  const double centre = left + 0.5 * n * kCellPx;
  image.disc(centre, kMarginPx + 0.5 * n * kCellPx, 3, kInk);
  image.line(centre, kMarginPx + 0.5 * n * kCellPx, centre, kMarginPx + 0.5 * n * kCellPx - 15, 2, kInk);
}

}  // namespace

Rgb truth_colour(Hazard h) noexcept {
  switch (h) {
    case Hazard::kSafe: return {255, 255, 255};
    case Hazard::kNegative: return kNegative;
    case Hazard::kObstacle: return kStep;
    case Hazard::kLowCeiling: return kCeiling;
    case Hazard::kStep: return kRough;
    case Hazard::kSlope: return kSlope;
  }
  return kUnknown;
}

std::string short_range_title(const nav::Costmap& costmap) {
  return "SHORT RANGE  SCAN " + std::to_string(costmap.sequence);
}

void write_costmap_png(const std::string& path, const std::string& title, const nav::Costmap& costmap,
                       std::size_t cells_per_side,
                       double resolution_m, const HazardMap* truth, const TruePose* pose) {
  const int panel = static_cast<int>(cells_per_side) * kCellPx;
  const bool with_truth = truth != nullptr && pose != nullptr;
  RgbImage image(kMarginPx + panel + (with_truth ? kMarginPx + panel : 0) + kMarginPx, panel + 2 * kMarginPx + 16,
                 kPaper);
  paint_cells(image, kMarginPx, cells_per_side, [&](std::size_t cx, std::size_t cy) {
    return verdict_colour(costmap.worst(cy * cells_per_side + cx));
  });
  char heading[200];
  std::snprintf(heading, sizeof heading, "%s  %.0f M A SIDE", title.c_str(),
                resolution_m * static_cast<double>(cells_per_side));
  image.text(kMarginPx, 6, heading, kInk, 2);
  if (with_truth) {
    const double c = std::cos(pose->yaw_rad), s = std::sin(pose->yaw_rad);
    const double half = 0.5 * resolution_m * static_cast<double>(cells_per_side);
    paint_cells(image, 2 * kMarginPx + panel, cells_per_side, [&](std::size_t cx, std::size_t cy) {
      const double x = (static_cast<double>(cx) + 0.5) * resolution_m - half;
      const double y = (static_cast<double>(cy) + 0.5) * resolution_m - half;
      const auto h = truth->at(pose->x_m + c * x - s * y, pose->y_m + s * x + c * y);
      return h ? truth_colour(*h) : kUnknown;
    });
    image.text(2 * kMarginPx + panel, 6, "GROUND TRUTH", kInk, 2);
  }
  image.text(kMarginPx, kMarginPx + panel + 6,
             "PURPLE NEGATIVE  RED STEP/OBSTACLE  ORANGE SLOPE  YELLOW ROUGH/STEP  GREY UNKNOWN", kInk, 1);
  write_png(path, image);
}

}  // namespace talus::platform::sim
