// `eclipse-curve`: eclipse fraction versus beta (seed 000 Figure 4): the closed form of eq. 5 next to the
// shadow test of eq. 7 integrated over one orbit of the synthetic geometry (an independent re-computation).
#include <cmath>
#include <fstream>
#include <iostream>

#include "cli_error.hpp"
#include "commands.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "table.hpp"

namespace gnc::analyze {
namespace {

struct EclipseArgs {
  double beta_min = -90.0, beta_max = 90.0, step = 5.0, alt_km = 0.0;
  std::string csv;
};

// Fraction of one orbit in shadow by eq. 7, sampled every `samples` of the period (no nodal drift).
double shadow_fraction_eq7(double beta_rad, ephem::CircularOrbitParams p, int samples) {
  p.j2_nodal_regression = false;
  const auto model = ephem::EphemerisModel::synthetic_beta(beta_rad, p);
  const double period = model.orbit().period_s();
  int dark = 0;
  for (int k = 0; k < samples; ++k) dark += model.sunlit((k + 0.5) * period / samples) ? 0 : 1;
  return static_cast<double>(dark) / samples;
}

void run(GlobalOptions& global, EclipseArgs a, const CLI::App& sub) {
  if (a.beta_max < a.beta_min) throw InputError("--beta-max must not be below --beta-min");
  const auto& cfg = global.config();
  ephem::CircularOrbitParams p = cfg.orbit;
  if (sub.count("--alt-km")) p.altitude_m = a.alt_km * 1e3;
  const double beta_star = ephem::beta_star_rad(p.earth.radius_m, p.altitude_m);
  const double period_min = ephem::CircularOrbit(p).period_s() / 60.0;
  struct Row { double beta_deg, closed, numeric; };
  std::vector<Row> rows;
  const auto count = static_cast<long long>(std::floor((a.beta_max - a.beta_min) / a.step + 1e-9));
  for (long long k = 0; k <= count; ++k) {
    const double beta_deg = a.beta_min + static_cast<double>(k) * a.step;
    const double beta = math::deg_to_rad(beta_deg);
    rows.push_back({beta_deg, ephem::eclipse_fraction(beta, beta_star), shadow_fraction_eq7(beta, p, 20000)});
  }
  if (!a.csv.empty()) {
    std::ofstream out(a.csv);
    if (!out) throw InputError(a.csv + ": cannot open for writing");
    out << "beta_deg,eclipse_fraction,eclipse_fraction_eq7,eclipse_min\n";
    for (const Row& r : rows) out << r.beta_deg << ',' << r.closed << ',' << r.numeric << ',' << r.closed * period_min << '\n';
    if (!out) throw InputError(a.csv + ": write failed");
  }
  if (global.json) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Row& r : rows)
      pts.push_back({{"beta_deg", r.beta_deg}, {"eclipse_fraction", r.closed}, {"eclipse_fraction_eq7", r.numeric},
                     {"eclipse_min", r.closed * period_min}});
    print_json({{"alt_km", p.altitude_m / 1e3}, {"beta_star_deg", math::rad_to_deg(beta_star)},
                {"orbit_period_min", period_min}, {"points", pts}});
    return;
  }
  std::cout << "Eclipse fraction versus beta at " << fixed(p.altitude_m / 1e3, 1) << " km (seed 000 Fig. 4); beta* = "
            << fixed(math::rad_to_deg(beta_star), 2) << " deg\n\n";
  Table table({"β deg", "f_E eq.5", "f_E eq.7", "eclipse min", ""});
  for (const Row& r : rows)
    table.add_row({fixed(r.beta_deg, 1), fixed(r.closed, 4), fixed(r.numeric, 4), fixed(r.closed * period_min, 1),
                   std::string(static_cast<std::size_t>(std::lround(r.closed * 100.0)), '#')});
  table.print(std::cout);
}

}  // namespace

void add_eclipse_curve_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<EclipseArgs>();
  CLI::App* sub = app.add_subcommand("eclipse-curve", "Eclipse fraction versus beta (seed 000 Fig. 4), eq. 5 and eq. 7");
  add_number(sub, "--beta-min", args->beta_min, -90.0, 90.0, "First beta, deg (default -90)");
  add_number(sub, "--beta-max", args->beta_max, -90.0, 90.0, "Last beta, deg (default 90)");
  add_number(sub, "--step", args->step, 0.1, 90.0, "Beta step, deg (default 5)");
  add_number(sub, "--alt-km", args->alt_km, 100.0, 50000.0, "Altitude, km (default: configuration)");
  sub->add_option("--csv", args->csv, "Write the curve to this CSV file");
  sub->callback([&global, args, sub] { run(global, *args, *sub); });
}

}  // namespace gnc::analyze
