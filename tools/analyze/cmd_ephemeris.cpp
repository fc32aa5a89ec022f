// `ephemeris`: sun vector, orbit normal, beta, β*, eclipse fraction (seed 000 eqs 1–6) for one geometry.
#include <iostream>

#include "commands.hpp"
#include "ephemeris/almanac.hpp"
#include "ephemeris/geometry.hpp"
#include "ephemeris/orbit.hpp"
#include "table.hpp"

namespace gnc::analyze {
namespace {

struct EphemerisArgs {
  double gamma_deg = 0.0;
  std::string utc;
  double raan_deg = 0.0;
  double incl_deg = 0.0;
  double alt_km = 0.0;
};

nlohmann::json vec_json(const math::Vec3& v) { return {v.x(), v.y(), v.z()}; }
std::string vec_text(const math::Vec3& v) {
  return "[" + fixed(v.x(), 6) + ", " + fixed(v.y(), 6) + ", " + fixed(v.z(), 6) + "]";
}

void run(GlobalOptions& global, const EphemerisArgs& a, const CLI::App& sub) {
  const auto& cfg = global.config();
  const double incl_deg = sub.count("--incl-deg") ? a.incl_deg : math::rad_to_deg(cfg.orbit.inclination_rad);
  const double alt_km = sub.count("--alt-km") ? a.alt_km : cfg.orbit.altitude_m / 1e3;
  const bool from_date = sub.count("--utc") > 0;
  const double gamma_rad = from_date ? ephem::solar_longitude_rad(ephem::julian_date_from_iso8601(a.utc))
                                     : math::deg_to_rad(a.gamma_deg);
  const math::Vec3 sun = ephem::sun_unit_eci(gamma_rad);
  const math::Vec3 normal = ephem::orbit_normal_eci(math::deg_to_rad(a.raan_deg), math::deg_to_rad(incl_deg));
  const double beta = ephem::beta_angle_rad(sun, normal);
  const double beta_star = ephem::beta_star_rad(cfg.orbit.earth.radius_m, alt_km * 1e3);
  const double f_e = ephem::eclipse_fraction(beta, beta_star);
  ephem::CircularOrbitParams p = cfg.orbit;
  p.altitude_m = alt_km * 1e3;
  const double period_min = ephem::CircularOrbit(p).period_s() / 60.0;

  if (global.json) {
    nlohmann::json j{{"gamma_deg", math::rad_to_deg(gamma_rad)},
                     {"raan_deg", a.raan_deg},
                     {"incl_deg", incl_deg},
                     {"alt_km", alt_km},
                     {"beta_deg", math::rad_to_deg(beta)},
                     {"beta_star_deg", math::rad_to_deg(beta_star)},
                     {"eclipse_fraction", f_e},
                     {"eclipse_min", f_e * period_min},
                     {"orbit_period_min", period_min},
                     {"sun_eci", vec_json(sun)},
                     {"orbit_normal_eci", vec_json(normal)}};
    if (from_date) j["utc"] = a.utc;
    print_json(j);
    return;
  }
  std::cout << "Sun/orbit geometry (seed 000 eqs 1-6)\n";
  if (from_date) std::cout << "  date (UTC)            " << a.utc << '\n';
  std::cout << "  solar longitude Γ     " << fixed(math::rad_to_deg(gamma_rad), 3) << " deg\n"
            << "  node Ω, inclination   " << fixed(a.raan_deg, 3) << " deg, " << fixed(incl_deg, 3) << " deg\n"
            << "  altitude, period      " << fixed(alt_km, 1) << " km, " << fixed(period_min, 2) << " min\n"
            << "  beta                  " << fixed(math::rad_to_deg(beta), 3) << " deg\n"
            << "  beta* (critical)      " << fixed(math::rad_to_deg(beta_star), 3) << " deg\n"
            << "  eclipse fraction      " << fixed(f_e, 4) << " (" << fixed(f_e * period_min, 1) << " min per orbit)\n"
            << "  sun (ECI)             " << vec_text(sun) << '\n'
            << "  orbit normal (ECI)    " << vec_text(normal) << '\n';
}

}  // namespace

void add_ephemeris_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<EphemerisArgs>();
  CLI::App* sub = app.add_subcommand("ephemeris", "Beta angle, critical beta and eclipse fraction for one sun/orbit geometry");
  auto* gamma = add_number(sub, "--gamma-deg", args->gamma_deg, -360.0, 360.0, "Solar longitude Γ, deg");
  auto* utc = sub->add_option("--utc", args->utc, "UTC date (ISO-8601); Γ from the docs/design.md §7 almanac");
  gamma->excludes(utc);
  utc->excludes(gamma);
  add_number(sub, "--raan-deg", args->raan_deg, -360.0, 360.0, "Right ascension of the ascending node Ω, deg")->required();
  add_number(sub, "--incl-deg", args->incl_deg, 0.0, 180.0, "Inclination, deg (default: configuration)");
  add_number(sub, "--alt-km", args->alt_km, 100.0, 50000.0, "Circular orbit altitude, km (default: configuration)");
  sub->callback([&global, args, sub] {
    if (!sub->count("--gamma-deg") && !sub->count("--utc")) throw CLI::RequiredError("--gamma-deg or --utc");
    run(global, *args, *sub);
  });
}

}  // namespace gnc::analyze
