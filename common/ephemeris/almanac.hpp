#pragma once
// UTC dates and the low-precision solar almanac of docs/design.md §7 (contract).
#include <string>
#include <string_view>

namespace gnc::ephem {

// Julian date of a UTC calendar instant.
double julian_date_utc(int year, int month, int day, int hour, int minute, double second);

// Parses ISO-8601 UTC "YYYY-MM-DD", "YYYY-MM-DDTHH:MM[:SS[.fff]]" with optional trailing 'Z'.
// Throws std::invalid_argument naming the text on anything else (including out-of-range fields).
double julian_date_from_iso8601(std::string_view text);

// ISO-8601 "YYYY-MM-DDTHH:MM:SSZ" of a Julian date (rounded to the second).
std::string iso8601_from_julian_date(double jd_utc);

// Ecliptic true solar longitude Γ (rad, wrapped to [0, 2π)):
// d = JD − 2451545.0, L = 280.460° + 0.9856474° d, g = 357.528° + 0.9856003° d,
// Γ = L + 1.915° sin g + 0.020° sin 2g.
double solar_longitude_rad(double jd_utc);

// Mean rate of Γ, rad/s (0.9856474°/day).
double solar_longitude_rate_rad_per_s();

}  // namespace gnc::ephem
