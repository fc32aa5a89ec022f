#pragma once
// Sun/orbit geometry of seed 000 ("The thermal environment"), equations 1–7.
#include "math/rotation.hpp"

namespace gnc::ephem {

using math::Vec3;

inline constexpr double kObliquityDeg = 23.4;  // ε of seed eq. 1

struct EarthModel {
  double mu_m3_per_s2 = 3.986004418e14;
  double radius_m = 6378137.0;
  double j2 = 1.08263e-3;
};

// Eq. 1: unit vector to the sun in ECI from the ecliptic true solar longitude Γ.
Vec3 sun_unit_eci(double gamma_rad, double obliquity_rad = math::deg_to_rad(kObliquityDeg));

// Eq. 2: orbit normal r × v/|r × v| from the node Ω and inclination i.
Vec3 orbit_normal_eci(double raan_rad, double inclination_rad);

// Eq. 3: solar beta angle, asin(ŝ · n̂), in [−π/2, π/2].
double beta_angle_rad(const Vec3& sun_unit_I, const Vec3& orbit_normal_I);

// Eq. 6: critical beta above which a circular orbit at `altitude_m` never enters the cylindrical shadow.
double beta_star_rad(double earth_radius_m, double altitude_m);

// Eq. 5: fraction of a circular orbit spent in the cylindrical shadow; 0 for |β| >= β*.
double eclipse_fraction(double beta_rad, double beta_star_rad);

// Eq. 7: the ISS is in the shadow when φ < 90° and |r| sin φ < R, φ being the angle between the ISS→Earth
// and ISS→Sun vectors. `to_sun_I` is the ISS→Sun vector (any length; a unit vector for a sun at infinity).
bool in_shadow(const Vec3& r_I, const Vec3& to_sun_I, double earth_radius_m);

// Continuous signed shadow margin (m): negative inside the cylindrical shadow, positive outside, zero on its
// boundary. Equals |r| sin φ − R on the night side and |r| − R on the day side (they agree at φ = 90°), so a
// root finder can locate eclipse entry and exit.
double shadow_margin_m(const Vec3& r_I, const Vec3& sun_unit_I, double earth_radius_m);

}  // namespace gnc::ephem
