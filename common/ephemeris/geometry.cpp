#include "ephemeris/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::ephem {

Vec3 sun_unit_eci(double gamma_rad, double obliquity_rad) {
  return {std::cos(gamma_rad), std::sin(gamma_rad) * std::cos(obliquity_rad),
          std::sin(gamma_rad) * std::sin(obliquity_rad)};
}

Vec3 orbit_normal_eci(double raan_rad, double inclination_rad) {
  return {std::sin(raan_rad) * std::sin(inclination_rad), -std::cos(raan_rad) * std::sin(inclination_rad),
          std::cos(inclination_rad)};
}

double beta_angle_rad(const Vec3& sun_unit_I, const Vec3& orbit_normal_I) {
  return std::asin(std::clamp(sun_unit_I.normalized().dot(orbit_normal_I.normalized()), -1.0, 1.0));
}

double beta_star_rad(double earth_radius_m, double altitude_m) {
  return std::asin(std::clamp(earth_radius_m / (earth_radius_m + altitude_m), 0.0, 1.0));
}

double eclipse_fraction(double beta_rad, double beta_star) {
  const double ratio = std::cos(beta_star) / std::cos(beta_rad);
  if (!(ratio < 1.0)) return 0.0;  // |β| >= β*: always sunlit (also covers cos β = 0)
  return std::acos(ratio) / math::kPi;
}

bool in_shadow(const Vec3& r_I, const Vec3& to_sun_I, double earth_radius_m) {
  const double cos_phi = -r_I.dot(to_sun_I) / (r_I.norm() * to_sun_I.norm());
  const double phi = std::acos(std::clamp(cos_phi, -1.0, 1.0));
  return phi < math::kPi / 2.0 && r_I.norm() * std::sin(phi) < earth_radius_m;
}

double shadow_margin_m(const Vec3& r_I, const Vec3& sun_unit_I, double earth_radius_m) {
  const Vec3 s = sun_unit_I.normalized();
  const double along = r_I.dot(s);
  if (along >= 0.0) return r_I.norm() - earth_radius_m;
  return (r_I - along * s).norm() - earth_radius_m;  // distance from the shadow axis
}

}  // namespace gnc::ephem
