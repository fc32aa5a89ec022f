#include <gtest/gtest.h>

#include "ephemeris/almanac.hpp"
#include "ephemeris/ephemeris_model.hpp"

using namespace gnc;
using math::deg_to_rad;

namespace {
ephem::CircularOrbitParams no_drift() {
  ephem::CircularOrbitParams p;
  p.j2_nodal_regression = false;
  return p;
}
}  // namespace

TEST(EphemerisModel, SyntheticGeometryHasRequestedBetaAndNoonAtZero) {
  for (double b : {-75.0, -30.0, 0.0, 12.5, 60.0, 75.0}) {
    const auto m = ephem::EphemerisModel::synthetic_beta(deg_to_rad(b));
    EXPECT_NEAR(math::rad_to_deg(m.beta_rad(0.0)), b, 1e-9);
    EXPECT_NEAR(m.orbit_noon_at_or_before(0.0), 0.0, 1e-3);
    // At orbit noon the ISS is as close to the sun direction as the orbit allows: r̂·ŝ = cos β.
    const auto snap = m.at(0.0);
    EXPECT_NEAR(snap.orbit.r_I.normalized().dot(snap.sun_I), std::cos(deg_to_rad(b)), 1e-9);
    EXPECT_TRUE(snap.sunlit);
  }
}

TEST(EphemerisModel, ShadowTestIntegratedOverAnOrbitAgreesWithEclipseFraction) {
  // Independent re-computation: eq. 7 sampled over one orbit against the closed form of eq. 5.
  const int samples = 40000;  // the sampled fraction is exact to ±2/samples
  for (double b : {0.0, 20.0, 45.0, 60.0, 65.0, 69.0, 70.0, -50.0}) {
    const auto m = ephem::EphemerisModel::synthetic_beta(deg_to_rad(b), no_drift());
    const double period = m.orbit().period_s();
    int dark = 0;
    for (int k = 0; k < samples; ++k) dark += m.sunlit((k + 0.5) * period / samples) ? 0 : 1;
    EXPECT_NEAR(static_cast<double>(dark) / samples, ephem::eclipse_fraction(deg_to_rad(b), m.beta_star_rad()), 1e-4) << b;
  }
}

TEST(EphemerisModel, EclipseEventsOfAnOrbit) {
  const auto m = ephem::EphemerisModel::synthetic_beta(deg_to_rad(30.0), no_drift());
  const double period = m.orbit().period_s();
  const auto ev = m.orbit_events(100.0);
  EXPECT_NEAR(ev.noon_t_s, 0.0, 1e-3);
  EXPECT_NEAR(ev.next_noon_t_s, period, 1e-3);
  ASSERT_TRUE(ev.eclipse_entry_t_s && ev.eclipse_exit_t_s);
  // Symmetric about orbit midnight, lasting f_E of the period (bisection to 1 ms).
  EXPECT_NEAR(0.5 * (*ev.eclipse_entry_t_s + *ev.eclipse_exit_t_s), period / 2, 0.01);
  EXPECT_NEAR(*ev.eclipse_exit_t_s - *ev.eclipse_entry_t_s, ephem::eclipse_fraction(deg_to_rad(30.0), m.beta_star_rad()) * period, 0.01);
  EXPECT_TRUE(m.sunlit(*ev.eclipse_entry_t_s - 0.1));
  EXPECT_FALSE(m.sunlit(*ev.eclipse_entry_t_s + 0.1));
  EXPECT_FALSE(m.sunlit(*ev.eclipse_exit_t_s - 0.1));
  EXPECT_TRUE(m.sunlit(*ev.eclipse_exit_t_s + 0.1));
  // Next orbit: same events shifted by one period.
  const auto ev2 = m.orbit_events(period + 10.0);
  EXPECT_NEAR(*ev2.eclipse_entry_t_s - *ev.eclipse_entry_t_s, period, 0.01);
  // Above β* the whole orbit is sunlit.
  const auto high = ephem::EphemerisModel::synthetic_beta(deg_to_rad(72.0), no_drift());
  EXPECT_FALSE(high.orbit_events(0.0).eclipse_entry_t_s.has_value());
}

TEST(EphemerisModel, OrbitAngleFromNoonAdvancesAtMeanMotion) {
  const auto m = ephem::EphemerisModel::synthetic_beta(deg_to_rad(10.0), no_drift());
  const double n = m.orbit().mean_motion_rad_per_s();
  for (double t : {0.0, 500.0, 2000.0, 5000.0})
    EXPECT_NEAR(m.at(t).orbit_angle_from_noon_rad, math::wrap_two_pi(n * t), 1e-9);
  EXPECT_NEAR(m.next_orbit_noon(1.0), m.orbit().period_s(), 1e-3);
}

TEST(EphemerisModel, DatedScenarioFollowsAlmanacAndRegression) {
  ephem::CircularOrbitParams p;
  p.raan_epoch_rad = deg_to_rad(120.0);
  const double jd0 = ephem::julian_date_from_iso8601("2026-06-21T08:24:00Z");
  const ephem::EphemerisModel m(ephem::CircularOrbit(p), ephem::SunModel::from_epoch(jd0));
  const double day = 86400.0;
  EXPECT_NEAR(math::rad_to_deg(m.at(0.0).gamma_rad), 90.0, 0.05);
  // Near aphelion (early July) the sun's longitude moves slowest: n (1 + e)^-2 √(1 − e²) ≈ 0.9856 (1 − 2e)
  // deg/day with e = 0.0167, i.e. ≈ 0.953 deg/day.
  EXPECT_NEAR(math::rad_to_deg(m.at(10 * day).gamma_rad - m.at(0.0).gamma_rad) / 10.0, 0.9856 * (1 - 2 * 0.0167), 0.003);
  EXPECT_NEAR(math::rad_to_deg(m.at(day).raan_rad - m.at(0.0).raan_rad), math::rad_to_deg(m.orbit().raan_rate_rad_per_s()) * day, 1e-9);
  // The orbit noon found by the model is where r̂·ŝ peaks.
  const double noon = m.orbit_noon_at_or_before(3 * day);
  const auto peak = [&](double t) { const auto s = m.at(t); return s.orbit.r_I.normalized().dot(s.sun_I); };
  EXPECT_GT(peak(noon), peak(noon - 5.0));
  EXPECT_GT(peak(noon), peak(noon + 5.0));
  EXPECT_LE(noon, 3 * day);
  EXPECT_GT(noon, 3 * day - m.orbit().period_s());
}
