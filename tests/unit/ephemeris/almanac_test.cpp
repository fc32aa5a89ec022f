#include <gtest/gtest.h>

#include "ephemeris/almanac.hpp"
#include "math/units.hpp"

using namespace gnc;

TEST(Almanac, JulianDates) {
  EXPECT_DOUBLE_EQ(ephem::julian_date_from_iso8601("2000-01-01T12:00:00Z"), 2451545.0);
  EXPECT_DOUBLE_EQ(ephem::julian_date_from_iso8601("1970-01-01"), 2440587.5);
  EXPECT_DOUBLE_EQ(ephem::julian_date_from_iso8601("2024-02-29T06:00"), 2460369.75);
  EXPECT_EQ(ephem::iso8601_from_julian_date(ephem::julian_date_from_iso8601("2026-12-13T03:58:07Z")), "2026-12-13T03:58:07Z");
}

TEST(Almanac, SolarLongitudeAtEquinoxesAndSolstices) {
  // Astronomical facts (UTC): 2026 March equinox 03-20 14:46, June solstice 06-21 08:24,
  // September equinox 09-23 00:05, December solstice 12-21 20:50. The almanac is good to ~0.01°.
  const auto gamma_deg = [](const char* utc) { return math::rad_to_deg(ephem::solar_longitude_rad(ephem::julian_date_from_iso8601(utc))); };
  EXPECT_NEAR(math::rad_to_deg(math::wrap_pi(math::deg_to_rad(gamma_deg("2026-03-20T14:46:00Z")))), 0.0, 0.05);
  EXPECT_NEAR(gamma_deg("2026-06-21T08:24:00Z"), 90.0, 0.05);
  EXPECT_NEAR(gamma_deg("2026-09-23T00:05:00Z"), 180.0, 0.05);
  EXPECT_NEAR(gamma_deg("2026-12-21T20:50:00Z"), 270.0, 0.05);
}

TEST(Almanac, RejectsMalformedDates) {
  for (const char* bad : {"", "2026", "2026-13-01", "2026-02-30", "2026-1-01", "2026-01-01T25:00", "2026-01-01T10:61",
                          "2026-01-01T10:00:60", "2026-01-01X10:00", "yyyy-mm-dd", "2026-01-01T10:00:xx"})
    EXPECT_THROW(ephem::julian_date_from_iso8601(bad), std::invalid_argument) << bad;
}
