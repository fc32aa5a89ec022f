#pragma once
// The station's circular reference orbit of the linear theory (seed 002: "w is the orbital velocity of the
// reference circular orbit"), with the Earth constants of docs/design.md §5.
namespace gnc::rendezvous {

struct EarthModel {
  double mu_m3_per_s2 = 3.986004418e14;
  double radius_m = 6378.137e3;
  double j2 = 1.08263e-3;
};

struct ReferenceOrbit {
  double semi_major_axis_m = 0.0;
  double inclination_rad = 0.0;
  EarthModel earth{};

  double mean_motion_rad_per_s() const;  // n = √(μ / a³)
  double speed_mps() const;              // n a
};

// Both throw std::invalid_argument for non-finite values, a non-positive radius or an inclination outside
// [0, π].
ReferenceOrbit orbit_from_altitude(double altitude_m, double inclination_rad, const EarthModel& earth = {});
ReferenceOrbit orbit_from_mean_motion(double mean_motion_rad_per_s, double inclination_rad,
                                      const EarthModel& earth = {});

// J2 apsidal-motion factor of docs/design.md §10: κ = ω̇ / n = ¾ J2 (R/a)² (5 cos² i − 1).
double kappa_j2_theory(const ReferenceOrbit& orbit);

}  // namespace gnc::rendezvous
