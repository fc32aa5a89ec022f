#include "ephemeris/almanac.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "math/units.hpp"

namespace gnc::ephem {
namespace {

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civil_from_days(long long z, int& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long yy = static_cast<long long>(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<int>(yy + (m <= 2));
}

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : kDays[m - 1];
}

[[noreturn]] void bad_date(std::string_view text, const char* why) {
  throw std::invalid_argument("invalid UTC date '" + std::string(text) + "': " + why +
                              " (expected ISO-8601 like 2026-12-21T12:00:00Z)");
}

int parse_fixed_int(std::string_view text, std::string_view whole, std::size_t pos, std::size_t len) {
  if (pos + len > text.size()) bad_date(whole, "too short");
  int value = 0;
  const char* first = text.data() + pos;
  const auto [end, ec] = std::from_chars(first, first + len, value);
  if (ec != std::errc() || end != first + len) bad_date(whole, "non-numeric field");
  return value;
}

}  // namespace

double julian_date_utc(int year, int month, int day, int hour, int minute, double second) {
  const long long days = days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  return 2440587.5 + static_cast<double>(days) + (hour * 3600.0 + minute * 60.0 + second) / 86400.0;
}

double julian_date_from_iso8601(std::string_view text) {
  std::string_view s = text;
  if (!s.empty() && (s.back() == 'Z' || s.back() == 'z')) s.remove_suffix(1);
  if (s.size() < 10 || s[4] != '-' || s[7] != '-') bad_date(text, "date must be YYYY-MM-DD");
  const int year = parse_fixed_int(s, text, 0, 4);
  const int month = parse_fixed_int(s, text, 5, 2);
  const int day = parse_fixed_int(s, text, 8, 2);
  if (month < 1 || month > 12) bad_date(text, "month out of range");
  if (day < 1 || day > days_in_month(year, month)) bad_date(text, "day out of range");
  int hour = 0, minute = 0;
  double second = 0.0;
  if (s.size() > 10) {
    if ((s[10] != 'T' && s[10] != ' ') || s.size() < 16 || s[13] != ':') bad_date(text, "time must be THH:MM[:SS]");
    hour = parse_fixed_int(s, text, 11, 2);
    minute = parse_fixed_int(s, text, 14, 2);
    if (s.size() > 16) {
      if (s[16] != ':' || s.size() < 19) bad_date(text, "seconds must be :SS[.fff]");
      const char* first = s.data() + 17;
      const auto [end, ec] = std::from_chars(first, s.data() + s.size(), second);
      if (ec != std::errc() || end != s.data() + s.size()) bad_date(text, "non-numeric seconds");
    }
    if (hour > 23 || minute > 59 || !(second >= 0.0 && second < 60.0)) bad_date(text, "time out of range");
  }
  return julian_date_utc(year, month, day, hour, minute, second);
}

std::string iso8601_from_julian_date(double jd_utc) {
  const double unix_s = std::round((jd_utc - 2440587.5) * 86400.0);
  const long long total = static_cast<long long>(unix_s);
  long long days = total / 86400;
  long long rem = total % 86400;
  if (rem < 0) {
    rem += 86400;
    --days;
  }
  int y = 0;
  unsigned m = 0, d = 0;
  civil_from_days(days, y, m, d);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, rem / 3600, (rem / 60) % 60,
                rem % 60);
  return buf;
}

double solar_longitude_rad(double jd_utc) {
  const double d = jd_utc - 2451545.0;
  const double L_deg = 280.460 + 0.9856474 * d;
  const double g_rad = math::deg_to_rad(357.528 + 0.9856003 * d);
  const double gamma_deg = L_deg + 1.915 * std::sin(g_rad) + 0.020 * std::sin(2.0 * g_rad);
  return math::wrap_two_pi(math::deg_to_rad(gamma_deg));
}

double solar_longitude_rate_rad_per_s() { return math::deg_to_rad(0.9856474) / math::kSecondsPerDay; }

}  // namespace gnc::ephem
