// `beta-year`: the solar beta angle over a span of days (seed 000 Figure 2): Γ from the almanac, Ω regressing
// at the J2 rate, β from eq. 3, eclipse fraction from eq. 5.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include "cli_error.hpp"
#include "commands.hpp"
#include "ephemeris/almanac.hpp"
#include "ephemeris/geometry.hpp"
#include "ephemeris/orbit.hpp"
#include "table.hpp"

namespace gnc::analyze {
namespace {

struct BetaYearArgs {
  std::string start_utc;
  double days = 365.0;
  double raan_deg = 0.0;
  double step_hours = 24.0;
  std::string csv;
};

std::string today_utc() {
  const auto now = std::chrono::system_clock::now();
  const auto days = std::chrono::floor<std::chrono::days>(now);
  const std::chrono::year_month_day ymd{days};
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT00:00:00Z", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()));
  return buf;
}

// Largest |β| the geometry allows: ε + i (seed eq. 4) for prograde orbits with ε + i <= 90°.
double beta_bound_deg(const config::IssConfig& cfg) {
  const double i_deg = math::rad_to_deg(cfg.orbit.inclination_rad);
  return std::min(90.0, ephem::kObliquityDeg + std::min(i_deg, 180.0 - i_deg));
}

struct Row {
  double t_days, gamma_deg, raan_deg, beta_deg, eclipse_fraction;
  std::string utc;
};

void run(GlobalOptions& global, BetaYearArgs a, const CLI::App& sub) {
  const auto& cfg = global.config();
  if (a.start_utc.empty()) a.start_utc = today_utc();
  const double jd0 = ephem::julian_date_from_iso8601(a.start_utc);
  if (!sub.count("--raan-deg")) a.raan_deg = math::rad_to_deg(cfg.orbit.raan_epoch_rad);
  ephem::CircularOrbitParams p = cfg.orbit;
  p.raan_epoch_rad = math::deg_to_rad(a.raan_deg);
  const ephem::CircularOrbit orbit(p);
  const double beta_star = ephem::beta_star_rad(p.earth.radius_m, p.altitude_m);
  const double beta_star_deg = math::rad_to_deg(beta_star);
  // LVLH hold sun rate n cos β falls below the rate threshold above this |β| (docs/design.md §6 item 5).
  const double n_deg_per_min = math::rad_to_deg(orbit.mean_motion_rad_per_s()) * 60.0;
  const double hold_rate_limit_deg =
      math::rad_to_deg(std::acos(std::min(1.0, cfg.thermal.min_avg_rate_deg_per_min / n_deg_per_min)));

  std::vector<Row> rows;
  const auto steps = static_cast<long long>(std::floor(a.days * 24.0 / a.step_hours + 1e-9));
  for (long long k = 0; k <= steps; ++k) {
    const double t_s = static_cast<double>(k) * a.step_hours * 3600.0;
    const double jd = jd0 + t_s / math::kSecondsPerDay;
    const double gamma = ephem::solar_longitude_rad(jd);
    const double beta = ephem::beta_angle_rad(ephem::sun_unit_eci(gamma), orbit.orbit_normal_I(t_s));
    rows.push_back({t_s / math::kSecondsPerDay, math::rad_to_deg(gamma), math::rad_to_deg(math::wrap_two_pi(orbit.raan_rad(t_s))),
                    math::rad_to_deg(beta), ephem::eclipse_fraction(beta, beta_star), ephem::iso8601_from_julian_date(jd)});
  }

  if (!a.csv.empty()) {
    std::ofstream out(a.csv);
    if (!out) throw InputError(a.csv + ": cannot open for writing");
    out << "t_days,utc,gamma_deg,raan_deg,beta_deg,eclipse_fraction\n";
    for (const Row& r : rows)
      out << r.t_days << ',' << r.utc << ',' << r.gamma_deg << ',' << r.raan_deg << ',' << r.beta_deg << ','
          << r.eclipse_fraction << '\n';
    if (!out) throw InputError(a.csv + ": write failed");
  }

  const auto [lo, hi] = std::minmax_element(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.beta_deg < y.beta_deg; });
  std::size_t no_eclipse = 0, hold_fails = 0;
  for (const Row& r : rows) {
    no_eclipse += std::abs(r.beta_deg) >= beta_star_deg;
    hold_fails += std::abs(r.beta_deg) >= hold_rate_limit_deg;
  }
  const double raan_rate_deg_per_day = math::rad_to_deg(orbit.raan_rate_rad_per_s()) * math::kSecondsPerDay;

  if (global.json) {
    nlohmann::json samples = nlohmann::json::array();
    for (const Row& r : rows)
      samples.push_back({{"t_days", r.t_days}, {"utc", r.utc}, {"gamma_deg", r.gamma_deg}, {"raan_deg", r.raan_deg},
                         {"beta_deg", r.beta_deg}, {"eclipse_fraction", r.eclipse_fraction}});
    print_json({{"start_utc", a.start_utc}, {"days", a.days}, {"step_hours", a.step_hours}, {"raan_deg", a.raan_deg},
                {"raan_rate_deg_per_day", raan_rate_deg_per_day}, {"beta_star_deg", beta_star_deg},
                {"beta_min_deg", lo->beta_deg}, {"beta_max_deg", hi->beta_deg},
                {"beta_bound_deg", beta_bound_deg(cfg)}, {"samples_without_eclipse", no_eclipse},
                {"hold_rate_limit_beta_deg", hold_rate_limit_deg}, {"samples_hold_fails_rate_test", hold_fails},
                {"samples", samples}});
    return;
  }
  std::cout << "Solar beta angle from " << a.start_utc << " over " << a.days << " days (seed 000 Fig. 2)\n"
            << "  orbit: " << fixed(p.altitude_m / 1e3, 1) << " km, i = " << fixed(math::rad_to_deg(p.inclination_rad), 1)
            << " deg, node " << fixed(a.raan_deg, 1) << " deg at start, regressing " << fixed(raan_rate_deg_per_day, 3)
            << " deg/day (J2)\n\n";
  Table table({"date (UTC)", "day", "Γ deg", "Ω deg", "β deg", "eclipse %", "eclipse min"});
  const double period_min = orbit.period_s() / 60.0;
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(7.0 * 24.0 / a.step_hours)));
  for (std::size_t k = 0; k < rows.size(); k += stride) {
    const Row& r = rows[k];
    table.add_row({r.utc.substr(0, 10), fixed(r.t_days, 0), fixed(r.gamma_deg, 1), fixed(r.raan_deg, 1), fixed(r.beta_deg, 1),
                   fixed(100.0 * r.eclipse_fraction, 1), fixed(r.eclipse_fraction * period_min, 1)});
  }
  table.print(std::cout);
  std::cout << "\n  (every " << stride << " samples shown; --csv FILE writes all " << rows.size() << ")\n"
            << "  beta range: " << fixed(lo->beta_deg, 2) << " deg (" << lo->utc.substr(0, 10) << ") to " << fixed(hi->beta_deg, 2)
            << " deg (" << hi->utc.substr(0, 10) << "); bound ε + i = " << fixed(beta_bound_deg(cfg), 1) << " deg\n"
            << "  |β| >= β* = " << fixed(beta_star_deg, 1) << " deg (no eclipse): " << no_eclipse << " of " << rows.size()
            << " samples\n"
            << "  |β| >= " << fixed(hold_rate_limit_deg, 1) << " deg (an LVLH hold fails the "
            << fixed(cfg.thermal.min_avg_rate_deg_per_min, 2) << " deg/min rate test): " << hold_fails << " of " << rows.size()
            << " samples\n";
}

}  // namespace

void add_beta_year_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<BetaYearArgs>();
  CLI::App* sub = app.add_subcommand("beta-year", "Beta angle over days from a UTC date (seed 000 Fig. 2)");
  sub->add_option("--start-utc", args->start_utc, "Start date, ISO-8601 UTC (default: today 00:00Z)");
  add_number(sub, "--days", args->days, 0.0, 3660.0, "Span, days (default 365)");
  add_number(sub, "--raan-deg", args->raan_deg, -360.0, 360.0, "Node Ω at the start, deg (default: configuration)");
  add_number(sub, "--step-hours", args->step_hours, 0.01, 240.0, "Sample step, hours (default 24)");
  sub->add_option("--csv", args->csv, "Write every sample to this CSV file");
  sub->callback([&global, args, sub] { run(global, *args, *sub); });
}

}  // namespace gnc::analyze
