#pragma once
// What a costmap cell says (DESIGN.md §4): a cost 0-252 for traversable ground, LETHAL
// for ground the platform must not enter, UNKNOWN where nothing was seen, and the reasons
// behind it, so planners, recoveries and pictures can say why.
#include <algorithm>
#include <cstdint>
#include <span>

namespace talus::nav {

inline constexpr std::uint8_t kCostMaxTraversable = 252;
inline constexpr std::uint8_t kCostLethal = 254;
inline constexpr std::uint8_t kCostUnknown = 255;

enum Reason : std::uint8_t {
  kReasonNone = 0,
  kReasonSlope = 1 << 0,      // tilt of the settled pose beyond the platform's limit
  kReasonStep = 1 << 1,       // something inside the settled body above its clearance
  kReasonNegative = 1 << 2,   // too little ground under the footprint: a hole, a drop, a shadow
  kReasonRoughness = 1 << 3,  // the ground under the footprint is far from a plane
  kReasonUnknown = 1 << 4,    // no ground seen there at all
  // Why an unknown cell was not seen (sight_lines.hpp):
  kReasonInView = 1 << 5,      // level ground there lay in a lidar's view, and none came back: a drop, a hole
  kReasonBelowBeams = 1 << 6,  // level ground there lay below the lowest beams of a tilted body: past a crest
};

struct CellCost {
  std::uint8_t cost = kCostUnknown;
  std::uint8_t reasons = kReasonUnknown;
  bool operator==(const CellCost&) const = default;
};

// A cell's verdicts at every heading judged as one, as a planner without a heading must:
// lethal if any heading is, unknown if none is known, else the worst known cost.
inline CellCost worst_of(std::span<const CellCost> headings) noexcept {
  std::uint8_t cost = 0, reasons = kReasonNone, lethal_reasons = kReasonNone;
  bool known = false, any_lethal = false;
  for (const CellCost& c : headings) {
    if (c.cost == kCostLethal) {
      any_lethal = true;
      lethal_reasons |= c.reasons;
    } else if (c.cost != kCostUnknown) {
      known = true;
      cost = std::max(cost, c.cost);
      reasons |= c.reasons;
    }
  }
  if (any_lethal) return {kCostLethal, lethal_reasons};
  if (!known) return {kCostUnknown, kReasonUnknown};
  return {cost, reasons};
}

}  // namespace talus::nav
