#pragma once
// Where a traversability run went wrong, in the world: per ground-truth cell, how many
// costmaps called it lethal although it is traversable (a false positive) and how many
// called it traversable although it is a hazard (a miss). Drawn over the truth, a run's
// errors show the feature that causes them — a ramp's crest, a hole's rim — where the
// totals only count them. Sized from the hazard map before the run; counting allocates
// nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "platform/sim/world/hazard_map.hpp"

namespace talus::eval {

class ErrorMap {
 public:
  explicit ErrorMap(const platform::sim::HazardMap& hazards);

  // `cell` indexes the hazard map's cells.
  void add_false_positive(std::size_t cell) noexcept { ++false_positives_[cell]; }
  void add_miss(std::size_t cell) noexcept { ++misses_[cell]; }
  std::uint32_t false_positives(std::size_t cell) const noexcept { return false_positives_[cell]; }
  std::uint32_t misses(std::size_t cell) const noexcept { return misses_[cell]; }

  // A picture, north up, up to 4 px a cell and at most 2400 px a side: the truth's hazards
  // pale, traversable white, false positives red and misses blue, the stronger the more
  // costmaps made them (full colour at a tenth of the run's worst cell), a grid line every
  // 10 m and a legend. Throws std::runtime_error naming the path when it cannot be written.
  void write_png(const std::string& path, const std::string& title) const;

 private:
  const platform::sim::HazardMap& hazards_;
  std::vector<std::uint32_t> false_positives_, misses_;
};

}  // namespace talus::eval
