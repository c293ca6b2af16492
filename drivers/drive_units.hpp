#pragma once
// How a drive counts: the unit of its velocity objects (0x60FF, 0x606C), the encoder
// counts of its position (0x6064) per motor revolution, the gearbox between motor and
// wheel, and the motor's mounting sense (the left and right motors of a skid-steer face
// opposite ways). Converts between the wheel's rad/s and rad and the drive's integers.
#include <cstdint>
#include <string_view>

namespace talus::drivers::cia402 {

enum class VelocityUnit : std::uint8_t {
  kRpm,              // motor revolutions per minute (Roboteq, ZLAC8015D)
  kDeciRpm,          // 0.1 rpm (some Kinco and Delta firmware)
  kCountsPerSecond,  // encoder counts per second (maxon EPOS4 in its default units, Elmo)
};
std::string_view to_string(VelocityUnit unit) noexcept;

struct DriveUnits {
  VelocityUnit velocity_unit = VelocityUnit::kRpm;
  double counts_per_motor_rev = 4096;
  double gear_ratio = 1;  // motor revolutions per wheel revolution
  int polarity = 1;       // -1: the motor turns backwards for a forward wheel
};

// The drive's velocity for a wheel speed, rounded to its unit and held within int32.
std::int32_t drive_velocity_from_wheel(const DriveUnits& units, double wheel_radps) noexcept;
double wheel_radps_from_drive(const DriveUnits& units, std::int32_t drive_velocity) noexcept;
// The wheel's angle for a position count (already unwrapped by the caller).
double wheel_rad_from_counts(const DriveUnits& units, std::int64_t counts) noexcept;
// Encoder counts per second that one unit of drive velocity makes (motor side, signed
// as the drive counts).
double counts_per_second_per_velocity_unit(const DriveUnits& units) noexcept;

}  // namespace talus::drivers::cia402
