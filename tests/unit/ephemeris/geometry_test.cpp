#include <gtest/gtest.h>

#include "ephemeris/geometry.hpp"

using namespace gnc;
using math::deg_to_rad;
using math::rad_to_deg;

TEST(Geometry, MaximumBetaIsObliquityPlusInclination) {
  // Seed eq. 4: Γ = 90°, Ω = 180° gives β = ε + i = 75°.
  const auto s = ephem::sun_unit_eci(deg_to_rad(90.0));
  const auto n = ephem::orbit_normal_eci(deg_to_rad(180.0), deg_to_rad(51.6));
  EXPECT_NEAR(rad_to_deg(ephem::beta_angle_rad(s, n)), 23.4 + 51.6, 1e-9);
}

TEST(Geometry, BetaMatchesExpandedEquation3) {
  for (double gamma = 0; gamma < 360; gamma += 37)
    for (double raan = 0; raan < 360; raan += 41) {
      const double G = deg_to_rad(gamma), O = deg_to_rad(raan), i = deg_to_rad(51.6), e = deg_to_rad(23.4);
      const double expanded = std::asin(std::cos(G) * std::sin(O) * std::sin(i) -
                                        std::sin(G) * std::cos(e) * std::cos(O) * std::sin(i) + std::sin(G) * std::sin(e) * std::cos(i));
      EXPECT_NEAR(ephem::beta_angle_rad(ephem::sun_unit_eci(G), ephem::orbit_normal_eci(O, i)), expanded, 1e-12);
    }
}

TEST(Geometry, CriticalBetaAt415km) {
  EXPECT_NEAR(rad_to_deg(ephem::beta_star_rad(6378.137e3, 415e3)), 69.9, 0.05);
}

TEST(Geometry, EclipseFraction) {
  const double beta_star = ephem::beta_star_rad(6378.137e3, 415e3);
  // f_E(0) = β*/π: nearly two fifths of an orbit (seed: 0.388).
  EXPECT_NEAR(ephem::eclipse_fraction(0.0, beta_star), 0.388, 5e-4);
  EXPECT_NEAR(ephem::eclipse_fraction(0.0, beta_star), beta_star / math::kPi, 1e-12);
  for (double b : {69.87, 70.0, 75.0, 89.9, 90.0, -70.0, -90.0})
    EXPECT_EQ(ephem::eclipse_fraction(deg_to_rad(b), beta_star), 0.0) << b;
  // Monotone decreasing in |β| below β*.
  double previous = 1.0;
  for (double b = 0; b < 69.8; b += 0.5) {
    const double f = ephem::eclipse_fraction(deg_to_rad(b), beta_star);
    EXPECT_LT(f, previous);
    EXPECT_DOUBLE_EQ(f, ephem::eclipse_fraction(deg_to_rad(-b), beta_star));
    previous = f;
  }
}

TEST(Geometry, ShadowTestEquation7) {
  const double R = 6378.137e3;
  const math::Vec3 sun = math::Vec3::UnitX();
  EXPECT_TRUE(ephem::in_shadow({-7e6, 0, 0}, sun, R));         // midnight
  EXPECT_FALSE(ephem::in_shadow({7e6, 0, 0}, sun, R));         // noon
  EXPECT_FALSE(ephem::in_shadow({-7e6, 6.4e6, 0}, sun, R));    // behind, but outside the cylinder
  EXPECT_TRUE(ephem::in_shadow({-7e6, 6.3e6, 0}, sun, R));
  EXPECT_FALSE(ephem::in_shadow({0, 7e6, 0}, sun, R));         // terminator side: φ = 90°
  // The margin changes sign exactly where the test flips.
  EXPECT_LT(ephem::shadow_margin_m({-7e6, 6.3e6, 0}, sun, R), 0.0);
  EXPECT_GT(ephem::shadow_margin_m({-7e6, 6.4e6, 0}, sun, R), 0.0);
  // A finite sun distance (the literal form of eq. 7) agrees for the real Sun.
  const math::Vec3 r(-6.9e6, 1.0e6, 0.3e6), r_sun(1.496e11, 0, 0);
  EXPECT_EQ(ephem::in_shadow(r, r_sun - r, R), ephem::in_shadow(r, sun, R));
}
