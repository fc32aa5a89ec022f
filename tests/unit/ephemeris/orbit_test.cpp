#include <gtest/gtest.h>

#include "ephemeris/orbit.hpp"

using namespace gnc;

TEST(Orbit, CircularTwoBodyInvariants) {
  ephem::CircularOrbitParams p;
  p.raan_epoch_rad = 0.7;
  p.arg_lat_epoch_rad = 0.3;
  const ephem::CircularOrbit orbit(p);
  const double a = p.earth.radius_m + p.altitude_m;
  EXPECT_NEAR(orbit.mean_motion_rad_per_s(), std::sqrt(p.earth.mu_m3_per_s2 / (a * a * a)), 1e-15);
  EXPECT_NEAR(orbit.period_s() / 60.0, 92.87, 0.01);  // docs/design.md §5 reference magnitude
  for (double t = 0; t < 20000; t += 777) {
    const auto s = orbit.state(t);
    EXPECT_NEAR(s.r_I.norm(), a, 1e-6);
    EXPECT_NEAR(s.v_I.norm(), std::sqrt(p.earth.mu_m3_per_s2 / a), 1e-6);
    EXPECT_NEAR(s.r_I.dot(s.v_I), 0.0, 1e-3);
    // r × v is the eq. 2 normal of the current node.
    EXPECT_TRUE((s.r_I.cross(s.v_I).normalized() - orbit.orbit_normal_I(t)).isZero(1e-12));
    // The velocity is the orbital motion: a central difference of r agrees up to the nodal drift Ω̇ ẑ × r.
    const double h = 0.5;
    const math::Vec3 dr = (orbit.state(t + h).r_I - orbit.state(t - h).r_I) / (2 * h);
    const math::Vec3 drift = orbit.raan_rate_rad_per_s() * math::Vec3::UnitZ().cross(s.r_I);
    EXPECT_LT((dr - s.v_I - drift).norm(), 1e-3);
  }
  // Ascending node at u = 0: z = 0 and moving north.
  ephem::CircularOrbitParams q;
  const auto s0 = ephem::CircularOrbit(q).state(0.0);
  EXPECT_NEAR(s0.r_I.z(), 0.0, 1e-6);
  EXPECT_GT(s0.v_I.z(), 0.0);
}

TEST(Orbit, J2NodalRegressionNearMinusFiveDegreesPerDay) {
  const ephem::CircularOrbit orbit{ephem::CircularOrbitParams{}};
  const double deg_per_day = math::rad_to_deg(orbit.raan_rate_rad_per_s()) * 86400.0;
  EXPECT_GT(deg_per_day, -5.2);
  EXPECT_LT(deg_per_day, -4.8);
  ephem::CircularOrbitParams off;
  off.j2_nodal_regression = false;
  EXPECT_EQ(ephem::CircularOrbit(off).raan_rate_rad_per_s(), 0.0);
  // Polar orbits do not regress; retrograde ones advance.
  EXPECT_NEAR(ephem::j2_raan_rate_rad_per_s({}, 6.793e6, math::kPi / 2), 0.0, 1e-20);
  EXPECT_GT(ephem::j2_raan_rate_rad_per_s({}, 6.793e6, math::deg_to_rad(98.0)), 0.0);
}

TEST(Orbit, RejectsBadParameters) {
  ephem::CircularOrbitParams p;
  p.altitude_m = -1.0;
  EXPECT_THROW(ephem::CircularOrbit{p}, std::invalid_argument);
  p.altitude_m = std::nan("");
  EXPECT_THROW(ephem::CircularOrbit{p}, std::invalid_argument);
}
