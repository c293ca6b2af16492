#include "nav/recovery_ladder.hpp"

#include <utility>

namespace talus::nav {

namespace {

constexpr std::array<const char*, kRecoveries + 1> kRecoveryNames = {"none", "clear_maps", "backtrack",
                                                                     "max_clearance", "wall_follow"};
constexpr std::array<const char*, kTroubles + 1> kTroubleNames = {"none", "nothing_safe", "no_progress", "no_route", "tip_over"};

template <class Enum, std::size_t N>
bool named(const std::array<const char*, N>& names, std::string_view name, Enum& out) noexcept {
  for (std::size_t i = 1; i < N; ++i) {
    if (name == names[i]) {
      out = static_cast<Enum>(i);
      return true;
    }
  }
  return false;
}

}  // namespace

const char* to_string(Recovery recovery) noexcept {
  const auto i = static_cast<std::size_t>(recovery);
  return i < kRecoveryNames.size() ? kRecoveryNames[i] : "?";
}

const char* to_string(Trouble trouble) noexcept {
  const auto i = static_cast<std::size_t>(trouble);
  return i < kTroubleNames.size() ? kTroubleNames[i] : "?";
}

bool recovery_named(std::string_view name, Recovery& out) noexcept { return named(kRecoveryNames, name, out); }
bool trouble_named(std::string_view name, Trouble& out) noexcept { return named(kTroubleNames, name, out); }

RecoveryLadder::RecoveryLadder(Ladders ladders) : ladders_(std::move(ladders)) {}

Recovery RecoveryLadder::next(Trouble trouble) noexcept {
  if (trouble == Trouble::kNone) return Recovery::kNone;
  const auto t = static_cast<std::size_t>(trouble) - 1;
  const Ladder& ladder = ladders_[t];
  Climb& climb = climbs_[t];
  while (climb.rung < ladder.size() && climb.tries >= ladder[climb.rung].tries) {
    ++climb.rung;
    climb.tries = 0;
  }
  if (climb.rung == ladder.size()) return Recovery::kNone;
  ++climb.tries;
  return ladder[climb.rung].behaviour;
}

void RecoveryLadder::reset() noexcept { climbs_.fill({}); }

}  // namespace talus::nav
