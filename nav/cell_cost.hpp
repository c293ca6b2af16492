#pragma once
// What a costmap cell says (DESIGN.md §4): a cost 0-252 for traversable ground, LETHAL
// for ground the platform must not enter, UNKNOWN where nothing was seen, and the reasons
// behind it, so planners, recoveries and pictures can say why.
#include <cstdint>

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
};

struct CellCost {
  std::uint8_t cost = kCostUnknown;
  std::uint8_t reasons = kReasonUnknown;
  bool operator==(const CellCost&) const = default;
};

}  // namespace talus::nav
