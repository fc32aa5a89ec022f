#pragma once
// Circular orbit with J2 nodal regression (docs/design.md §5, §7).
//   Ω(t) = Ω(epoch) + Ω̇ t,  Ω̇ = −1.5 n J2 (R/a)² cos i;   u(t) = u(epoch) + n t.
#include "ephemeris/geometry.hpp"

namespace gnc::ephem {

struct OrbitState {
  Vec3 r_I;  // m, ECI
  Vec3 v_I;  // m/s, ECI (in-plane orbital velocity: r × v stays the eq. 2 orbit normal)
};

struct CircularOrbitParams {
  double altitude_m = 415.0e3;
  double inclination_rad = math::deg_to_rad(51.6);
  double raan_epoch_rad = 0.0;     // Ω at t = 0
  double arg_lat_epoch_rad = 0.0;  // u at t = 0, from the ascending node
  bool j2_nodal_regression = true;
  EarthModel earth{};
};

class CircularOrbit {
 public:
  // Throws std::invalid_argument for a non-positive altitude or a non-finite parameter.
  explicit CircularOrbit(const CircularOrbitParams& params);

  const CircularOrbitParams& params() const { return params_; }
  double semi_major_axis_m() const { return params_.earth.radius_m + params_.altitude_m; }
  double mean_motion_rad_per_s() const { return mean_motion_; }
  double period_s() const { return math::kTwoPi / mean_motion_; }
  // −1.5 n J2 (R/a)² cos i, or 0 when regression is off.
  double raan_rate_rad_per_s() const { return raan_rate_; }

  double raan_rad(double t_s) const;
  double arg_lat_rad(double t_s) const;  // unwrapped
  Vec3 orbit_normal_I(double t_s) const;
  // Unit vectors of the orbit plane: P̂ toward the ascending node, Q̂ = n̂ × P̂ (90° ahead in the plane).
  Vec3 node_unit_I(double t_s) const;
  Vec3 in_plane_normal_to_node_I(double t_s) const;
  OrbitState state(double t_s) const;

 private:
  CircularOrbitParams params_;
  double mean_motion_ = 0.0;
  double raan_rate_ = 0.0;
};

// Nodal regression rate of a circular orbit, rad/s.
double j2_raan_rate_rad_per_s(const EarthModel& earth, double semi_major_axis_m, double inclination_rad);

}  // namespace gnc::ephem
