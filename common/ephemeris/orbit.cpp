#include "ephemeris/orbit.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::ephem {

double j2_raan_rate_rad_per_s(const EarthModel& earth, double a_m, double inclination_rad) {
  const double n = std::sqrt(earth.mu_m3_per_s2 / (a_m * a_m * a_m));
  const double ratio = earth.radius_m / a_m;
  return -1.5 * n * earth.j2 * ratio * ratio * std::cos(inclination_rad);
}

CircularOrbit::CircularOrbit(const CircularOrbitParams& params) : params_(params) {
  const auto& p = params_;
  if (!std::isfinite(p.altitude_m) || !(p.altitude_m > 0.0))
    throw std::invalid_argument("orbit altitude must be a positive number of metres");
  if (!std::isfinite(p.inclination_rad) || std::abs(p.inclination_rad) > math::kPi)
    throw std::invalid_argument("orbit inclination must be within [-180, 180] deg");
  if (!std::isfinite(p.raan_epoch_rad) || !std::isfinite(p.arg_lat_epoch_rad))
    throw std::invalid_argument("orbit node and argument of latitude must be finite");
  if (!(p.earth.mu_m3_per_s2 > 0.0) || !(p.earth.radius_m > 0.0) || !std::isfinite(p.earth.j2))
    throw std::invalid_argument("Earth model constants must be positive and finite");
  const double a = semi_major_axis_m();
  mean_motion_ = std::sqrt(p.earth.mu_m3_per_s2 / (a * a * a));
  raan_rate_ = p.j2_nodal_regression ? j2_raan_rate_rad_per_s(p.earth, a, p.inclination_rad) : 0.0;
}

double CircularOrbit::raan_rad(double t_s) const { return params_.raan_epoch_rad + raan_rate_ * t_s; }

double CircularOrbit::arg_lat_rad(double t_s) const { return params_.arg_lat_epoch_rad + mean_motion_ * t_s; }

Vec3 CircularOrbit::orbit_normal_I(double t_s) const {
  return orbit_normal_eci(raan_rad(t_s), params_.inclination_rad);
}

Vec3 CircularOrbit::node_unit_I(double t_s) const {
  const double raan = raan_rad(t_s);
  return {std::cos(raan), std::sin(raan), 0.0};
}

Vec3 CircularOrbit::in_plane_normal_to_node_I(double t_s) const {
  const double raan = raan_rad(t_s), i = params_.inclination_rad;
  return {-std::sin(raan) * std::cos(i), std::cos(raan) * std::cos(i), std::sin(i)};
}

OrbitState CircularOrbit::state(double t_s) const {
  const double u = arg_lat_rad(t_s);
  const Vec3 P = node_unit_I(t_s), Q = in_plane_normal_to_node_I(t_s);
  const double a = semi_major_axis_m();
  return {a * (std::cos(u) * P + std::sin(u) * Q), a * mean_motion_ * (-std::sin(u) * P + std::cos(u) * Q)};
}

}  // namespace gnc::ephem
