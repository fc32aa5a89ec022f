#include "rendezvous/reference_orbit.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gnc::rendezvous {
namespace {

void check(const ReferenceOrbit& orbit) {
  const auto& e = orbit.earth;
  if (!(std::isfinite(e.mu_m3_per_s2) && e.mu_m3_per_s2 > 0.0 && std::isfinite(e.radius_m) && e.radius_m > 0.0 &&
        std::isfinite(e.j2))) {
    throw std::invalid_argument("Earth model: mu and radius must be positive and finite, J2 finite");
  }
  if (!std::isfinite(orbit.semi_major_axis_m) || orbit.semi_major_axis_m <= e.radius_m) {
    throw std::invalid_argument("reference orbit: semi-major axis must be finite and above the Earth radius, got " +
                                std::to_string(orbit.semi_major_axis_m) + " m");
  }
  if (!std::isfinite(orbit.inclination_rad) || orbit.inclination_rad < 0.0 ||
      orbit.inclination_rad > std::numbers::pi) {
    throw std::invalid_argument("reference orbit: inclination must be within [0, 180] deg");
  }
}

}  // namespace

double ReferenceOrbit::mean_motion_rad_per_s() const {
  return std::sqrt(earth.mu_m3_per_s2 / (semi_major_axis_m * semi_major_axis_m * semi_major_axis_m));
}

double ReferenceOrbit::speed_mps() const { return mean_motion_rad_per_s() * semi_major_axis_m; }

ReferenceOrbit orbit_from_altitude(double altitude_m, double inclination_rad, const EarthModel& earth) {
  if (!std::isfinite(altitude_m) || altitude_m <= 0.0) {
    throw std::invalid_argument("reference orbit: altitude must be positive and finite");
  }
  ReferenceOrbit orbit{earth.radius_m + altitude_m, inclination_rad, earth};
  check(orbit);
  return orbit;
}

ReferenceOrbit orbit_from_mean_motion(double mean_motion_rad_per_s, double inclination_rad, const EarthModel& earth) {
  if (!std::isfinite(mean_motion_rad_per_s) || mean_motion_rad_per_s <= 0.0) {
    throw std::invalid_argument("reference orbit: mean motion must be positive and finite");
  }
  ReferenceOrbit orbit{std::cbrt(earth.mu_m3_per_s2 / (mean_motion_rad_per_s * mean_motion_rad_per_s)),
                       inclination_rad, earth};
  check(orbit);
  return orbit;
}

double kappa_j2_theory(const ReferenceOrbit& orbit) {
  check(orbit);
  const double r_over_a = orbit.earth.radius_m / orbit.semi_major_axis_m;
  const double c = std::cos(orbit.inclination_rad);
  return 0.75 * orbit.earth.j2 * r_over_a * r_over_a * (5.0 * c * c - 1.0);
}

}  // namespace gnc::rendezvous
