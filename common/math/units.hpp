#pragma once
// Unit conversions and physical constants shared by every model. Names carry their units.
#include <numbers>

namespace gnc::math {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kSecondsPerMinute = 60.0;
inline constexpr double kSecondsPerDay = 86400.0;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

// Angle wrapped to [0, 2π).
double wrap_two_pi(double angle_rad);
// Angle wrapped to (−π, π].
double wrap_pi(double angle_rad);

}  // namespace gnc::math
