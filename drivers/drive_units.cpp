#include "drivers/drive_units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace talus::drivers::cia402 {
namespace {

// Motor revolutions per second in one unit of drive velocity.
double motor_revps_per_unit(const DriveUnits& units) noexcept {
  switch (units.velocity_unit) {
    case VelocityUnit::kRpm: return 1.0 / 60.0;
    case VelocityUnit::kDeciRpm: return 1.0 / 600.0;
    case VelocityUnit::kCountsPerSecond: return 1.0 / units.counts_per_motor_rev;
  }
  return 1.0 / 60.0;
}

}  // namespace

std::string_view to_string(VelocityUnit unit) noexcept {
  switch (unit) {
    case VelocityUnit::kRpm: return "rpm";
    case VelocityUnit::kDeciRpm: return "0.1rpm";
    case VelocityUnit::kCountsPerSecond: return "counts_per_s";
  }
  return "?";
}

std::int32_t drive_velocity_from_wheel(const DriveUnits& units, double wheel_radps) noexcept {
  const double motor_revps = wheel_radps / (2 * std::numbers::pi) * units.gear_ratio * units.polarity;
  const double value = std::round(motor_revps / motor_revps_per_unit(units));
  if (!std::isfinite(value)) return 0;
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::clamp(value, -kMax, kMax));
}

double wheel_radps_from_drive(const DriveUnits& units, std::int32_t drive_velocity) noexcept {
  return drive_velocity * motor_revps_per_unit(units) * 2 * std::numbers::pi / units.gear_ratio * units.polarity;
}

double wheel_rad_from_counts(const DriveUnits& units, std::int64_t counts) noexcept {
  return static_cast<double>(counts) / units.counts_per_motor_rev * 2 * std::numbers::pi / units.gear_ratio * units.polarity;
}

double counts_per_second_per_velocity_unit(const DriveUnits& units) noexcept {
  return motor_revps_per_unit(units) * units.counts_per_motor_rev;
}

}  // namespace talus::drivers::cia402
