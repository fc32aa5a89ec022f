// Accelerate–coast–decelerate profile (docs/design.md §8).
#include <gtest/gtest.h>

#include <cmath>

#include "planning/maneuver_profile.hpp"

using namespace gnc::planning;

TEST(ManeuverProfile, EndsAtTheAngleAtRestAndPeaksAtTheTrapezoidRate) {
  const double angle = std::acos(-1.0), T = 5580.0;
  const AccelCoastDecelProfile p(angle, T);
  EXPECT_EQ(p.at(-1.0).angle_rad, 0.0);
  EXPECT_EQ(p.at(-1.0).rate_rad_per_s, 0.0);
  EXPECT_EQ(p.at(T).angle_rad, angle);
  EXPECT_EQ(p.at(T).rate_rad_per_s, 0.0);
  EXPECT_EQ(p.at(T + 10.0).angle_rad, angle);
  // Trapezoid area: angle = rate · (T − 0.1 T / 2 − 0.1 T / 2) = 0.9 T rate.
  EXPECT_NEAR(p.coast_rate_rad_per_s(), angle / (0.9 * T), 1e-15);
  EXPECT_DOUBLE_EQ(p.at(0.5 * T).rate_rad_per_s, p.coast_rate_rad_per_s());
  EXPECT_DOUBLE_EQ(p.accelerate_end_s(), 0.1 * T);
  EXPECT_DOUBLE_EQ(p.decelerate_start_s(), 0.9 * T);
  // Just before the end the deceleration phase is analytic: angle − ½ a ε².
  const double a = p.coast_rate_rad_per_s() / (0.1 * T), eps = 1e-3;
  EXPECT_NEAR(p.at(T - eps).angle_rad, angle - 0.5 * a * eps * eps, 1e-15);
}

TEST(ManeuverProfile, RateIsContinuousAndIntegratesToTheAngle) {
  const double angle = 2.5, T = 3000.0;
  const AccelCoastDecelProfile p(angle, T, {0.2, 0.15});
  const double a_acc = p.coast_rate_rad_per_s() / (0.2 * T);
  const double a_dec = p.coast_rate_rad_per_s() / (0.15 * T);
  for (double tb : {0.0, p.accelerate_end_s(), p.decelerate_start_s(), T}) {
    const double eps = 1e-6;
    const ProfilePoint before = p.at(tb - eps), after = p.at(tb + eps);
    EXPECT_NEAR(before.rate_rad_per_s, after.rate_rad_per_s, 2.0 * eps * std::max(a_acc, a_dec)) << tb;
    EXPECT_NEAR(before.angle_rad, after.angle_rad, 2.0 * eps * p.coast_rate_rad_per_s()) << tb;
  }
  // Right-continuous: at a boundary the acceleration of the phase that starts there.
  EXPECT_DOUBLE_EQ(p.at(0.0).accel_rad_per_s2, a_acc);
  EXPECT_EQ(p.at(p.accelerate_end_s()).accel_rad_per_s2, 0.0);
  EXPECT_DOUBLE_EQ(p.at(p.decelerate_start_s()).accel_rad_per_s2, -a_dec);
  // Independent integration of the rate (Simpson per phase, where the rate is polynomial: exact).
  const double edges[4] = {0.0, p.accelerate_end_s(), p.decelerate_start_s(), T};
  double integral = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = edges[k], hi = edges[k + 1], mid = 0.5 * (lo + hi), in = 1e-9;
    integral += (hi - lo) / 6.0 *
                (p.at(lo + in).rate_rad_per_s + 4.0 * p.at(mid).rate_rad_per_s + p.at(hi - in).rate_rad_per_s);
  }
  EXPECT_NEAR(integral, angle, 1e-8);
  // And the rate is the derivative of the angle inside each phase.
  for (double t : {100.0, 1500.0, 2900.0}) {
    const double h = 1e-3;
    EXPECT_NEAR((p.at(t + h).angle_rad - p.at(t - h).angle_rad) / (2 * h), p.at(t).rate_rad_per_s, 1e-10);
  }
}

TEST(ManeuverProfile, BadArgumentsAreRejected) {
  EXPECT_THROW(AccelCoastDecelProfile(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(AccelCoastDecelProfile(1.0, -5.0), std::invalid_argument);
  EXPECT_THROW(AccelCoastDecelProfile(-1.0, 10.0), std::invalid_argument);
  EXPECT_THROW(AccelCoastDecelProfile(NAN, 10.0), std::invalid_argument);
  EXPECT_THROW(AccelCoastDecelProfile(1.0, 10.0, {0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(AccelCoastDecelProfile(1.0, 10.0, {0.6, 0.5}), std::invalid_argument);
  EXPECT_NO_THROW(AccelCoastDecelProfile(1.0, 10.0, {0.5, 0.5}));  // no coast: a triangle
  EXPECT_NO_THROW(AccelCoastDecelProfile(0.0, 10.0));              // a hold
}
