#include "tools/eval/error_map.hpp"

#include <algorithm>
#include <cstdio>

#include "platform/sim/costmap_render.hpp"
#include "platform/sim/world/png_file.hpp"
#include "platform/sim/world/rgb_image.hpp"

namespace talus::eval {

using platform::sim::Rgb;
using platform::sim::RgbImage;

namespace {
constexpr int kMarginPx = 24, kLegendPx = 20, kMaxSidePx = 2400;
constexpr Rgb kPaper{250, 250, 247}, kInk{25, 25, 30}, kGrid{215, 215, 215};
constexpr Rgb kFalsePositive{215, 20, 60}, kMiss{20, 80, 230};
constexpr double kTruthAlpha = 0.3;
}  // namespace

ErrorMap::ErrorMap(const platform::sim::HazardMap& hazards)
    : hazards_(hazards), false_positives_(hazards.cells.size(), 0), misses_(hazards.cells.size(), 0) {}

void ErrorMap::write_png(const std::string& path, const std::string& title) const {
  const int nx = static_cast<int>(hazards_.cells_x), ny = static_cast<int>(hazards_.cells_y);
  const int px = std::clamp(kMaxSidePx / std::max({nx, ny, 1}), 1, 4);
  RgbImage image(2 * kMarginPx + nx * px, 2 * kMarginPx + ny * px + kLegendPx, kPaper);
  const std::uint32_t worst_fp = *std::max_element(false_positives_.begin(), false_positives_.end());
  const std::uint32_t worst_miss = *std::max_element(misses_.begin(), misses_.end());
  // Full colour at a tenth of the worst cell's count: a cell wrong in a few costmaps shows.
  const auto strength = [](std::uint32_t n, std::uint32_t worst) {
    return worst == 0 ? 0.0 : std::min(1.0, 10.0 * n / static_cast<double>(worst));
  };
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t cell = static_cast<std::size_t>(iy) * hazards_.cells_x + static_cast<std::size_t>(ix);
      const int x0 = kMarginPx + ix * px, y0 = kMarginPx + (ny - 1 - iy) * px;  // north up
      image.fill_rect(x0, y0, x0 + px, y0 + px, platform::sim::truth_colour(hazards_.cells[cell]), kTruthAlpha);
      if (false_positives_[cell] > 0) {
        image.fill_rect(x0, y0, x0 + px, y0 + px, kFalsePositive, strength(false_positives_[cell], worst_fp));
      }
      if (misses_[cell] > 0) image.fill_rect(x0, y0, x0 + px, y0 + px, kMiss, strength(misses_[cell], worst_miss));
    }
  }
  const double per_10m = 10.0 / hazards_.resolution_m * px;
  for (double x = kMarginPx; x <= kMarginPx + nx * px; x += per_10m) {
    image.line(x, kMarginPx, x, kMarginPx + ny * px, 1, kGrid);
  }
  for (double y = kMarginPx + ny * px; y >= kMarginPx; y -= per_10m) {
    image.line(kMarginPx, y, kMarginPx + nx * px, y, 1, kGrid);
  }
  image.text(kMarginPx, 6, title, kInk, 2);
  char legend[200];
  std::snprintf(legend, sizeof legend,
                "RED FALSE POSITIVE (WORST CELL %u COSTMAPS)  BLUE MISSED HAZARD (WORST %u)  PALE: TRUTH  GRID 10 M",
                worst_fp, worst_miss);
  image.text(kMarginPx, kMarginPx + ny * px + 8, legend, kInk, 1);
  platform::sim::write_png(path, image);
}

}  // namespace talus::eval
