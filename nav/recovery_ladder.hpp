#pragma once
// The escalation ladder (DESIGN.md §5): for each kind of trouble, the recovery behaviours
// to try in turn and how many times each, from configuration. Progress resets it; once a
// trouble's ladder is spent, the robot stops safely.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace talus::nav {

// The seed's four recovery behaviours (health_monitor.hpp says what each does).
enum class Recovery : std::uint8_t { kNone = 0, kClearMaps, kBacktrack, kMaxClearance, kWallFollow };
inline constexpr std::size_t kRecoveries = 4;

// What the health monitor calls trouble.
enum class Trouble : std::uint8_t { kNone = 0, kNothingSafe, kNoProgress, kNoRoute, kTipOver };
inline constexpr std::size_t kTroubles = 4;

const char* to_string(Recovery recovery) noexcept;
const char* to_string(Trouble trouble) noexcept;
// By to_string's name (not "none"); false for any other.
bool recovery_named(std::string_view name, Recovery& out) noexcept;
bool trouble_named(std::string_view name, Trouble& out) noexcept;

struct LadderRung {
  Recovery behaviour = Recovery::kNone;
  std::uint32_t tries = 1;
};
using Ladder = std::vector<LadderRung>;
using Ladders = std::array<Ladder, kTroubles>;  // [trouble - 1]

class RecoveryLadder {
 public:
  explicit RecoveryLadder(Ladders ladders);

  // The next behaviour to try for `trouble`, counted as tried; kNone once its ladder is spent.
  Recovery next(Trouble trouble) noexcept;
  // Every ladder from its first rung again.
  void reset() noexcept;

 private:
  struct Climb {
    std::size_t rung = 0;
    std::uint32_t tries = 0;  // on this rung
  };
  Ladders ladders_;
  std::array<Climb, kTroubles> climbs_{};
};

}  // namespace talus::nav
