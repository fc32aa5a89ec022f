// SSV metrics against closed forms on generated trajectories (docs/design.md §6 sanity facts).
#include <gtest/gtest.h>

#include <random>

#include "ephemeris/ephemeris_model.hpp"
#include "frames/euler.hpp"
#include "thermal/ssv_batch.hpp"
#include "trajectory/kinematic.hpp"
#include "trajectory/sun_samples.hpp"

using namespace gnc;
using math::deg_to_rad;

namespace {

ephem::CircularOrbitParams no_drift() {
  ephem::CircularOrbitParams p;
  p.j2_nodal_regression = false;
  return p;
}

std::vector<thermal::SunSample> hold_samples(double beta_deg, double duration_min, double dt_s, bool drift = false) {
  const auto m = ephem::EphemerisModel::synthetic_beta(deg_to_rad(beta_deg), drift ? ephem::CircularOrbitParams{} : no_drift());
  return trajectory::sun_samples(
      trajectory::sample_profile(m, trajectory::lvlh_hold(math::Quat::Identity()), 0.0, duration_min * 60.0, dt_s));
}

double n_deg_per_min() {
  return math::rad_to_deg(ephem::CircularOrbit(no_drift()).mean_motion_rad_per_s()) * 60.0;
}

}  // namespace

TEST(SsvClosedForm, LvlhHoldSunRateIsNCosBeta) {
  for (double beta : {0.0, 30.0, -45.0, 60.0, 70.0}) {
    const auto samples = hold_samples(beta, 90.0, 5.0);
    // The sun turns at n about the orbit normal, on a cone of half-angle α = 90° − β about −y_L: its rate
    // along that circle is n cos β. Per 5-s step the sampled angle is the chord of the circle,
    // cos θ = cos²α + sin²α cos(nΔt), which differs from the arc by ~1e-6 relative at high β.
    const double expected = n_deg_per_min() * std::cos(deg_to_rad(beta));
    const double alpha = deg_to_rad(90.0 - beta), phi = deg_to_rad(n_deg_per_min() / 60.0 * 5.0);
    const double chord_rate =
        math::rad_to_deg(std::acos(std::cos(alpha) * std::cos(alpha) + std::sin(alpha) * std::sin(alpha) * std::cos(phi))) / (5.0 / 60.0);
    EXPECT_NEAR(chord_rate, expected, 2e-5 * expected);
    for (std::size_t k = 0; k + 1 < samples.size(); ++k)
      EXPECT_NEAR(thermal::sun_rate_deg_per_min(samples[k], samples[k + 1]), chord_rate, 1e-9 * expected);
    for (const auto& w : thermal::forward_average_windows(samples)) EXPECT_NEAR(w.avg_rate_deg_per_min, chord_rate, 1e-9 * expected);
  }
  // 3.87 deg/min at β = 0 for a 93-min orbit (docs/design.md §6 item 5).
  EXPECT_NEAR(n_deg_per_min(), 3.876, 0.002);
  // With J2 nodal drift the LVLH frame also turns at Ω̇ (~1e-3 of n): the rate moves by less than 0.5 %.
  const auto drifting = hold_samples(0.0, 90.0, 5.0, true);
  EXPECT_NEAR(thermal::evaluate_ssv(drifting).min_forward_avg_rate_deg_per_min.value(), n_deg_per_min(), 0.005 * n_deg_per_min());
}

TEST(SsvClosedForm, NoSsvInHoldAtBetaZeroAndBothAtBeta75) {
  const auto calm = thermal::evaluate_ssv(hold_samples(0.0, 90.0, 5.0));
  EXPECT_FALSE(calm.rate_ssv);
  EXPECT_FALSE(calm.dwell_ssv);
  EXPECT_GT(calm.sunlit_windows, 0u);
  // Longest dwell: the sun crosses a 16.7° cone through its centre at n: 2·16.7°/n, within a sample step
  // (5 s) and the sub-grid offset (< 0.25° → a negligible chord change).
  EXPECT_NEAR(calm.max_cone_dwell_min, 2.0 * 16.7 / n_deg_per_min(), 5.0 / 60.0 + 0.01);
  // At β = 75° the sun circles within 15° of the orbit normal (−y_L): the rate is n cos 75° < 1.67 and the
  // sun never leaves the 16.7° cone about −Y body... sign: sun = cos β û + sin β n̂ and y_L = −n̂.
  const auto hot = thermal::evaluate_ssv(hold_samples(75.0, 90.0, 5.0));
  EXPECT_TRUE(hot.rate_ssv);
  EXPECT_TRUE(hot.dwell_ssv);
  EXPECT_NEAR(hot.axis_dwell_min[3], 90.0, 5.0 / 60.0 + 1e-9);  // −Y: the whole (sunlit) 90 minutes
  EXPECT_NEAR(hot.max_cone_dwell_min, 90.0, 5.0 / 60.0 + 1e-9);
}

TEST(SsvClosedForm, FrozenSunPitchRaisesBothFlags) {
  // Pitching at +n about +y from orbit noon cancels the LVLH rotation: the body is inertially fixed and the
  // sun static in the body frame for the whole sunlit arc.
  const auto m = ephem::EphemerisModel::synthetic_beta(0.0, no_drift());
  const double n = m.orbit().mean_motion_rad_per_s();
  const auto profile = trajectory::constant_rate_rotation(math::Quat::Identity(), math::Vec3::UnitY(), n, 0.0);
  const auto traj = trajectory::sample_profile(m, profile, 0.0, 40.0 * 60.0, 5.0);
  for (const auto& s : traj) EXPECT_LT(s.w_B.norm(), 1e-12);
  const auto report = thermal::evaluate_ssv(trajectory::sun_samples(traj));
  EXPECT_TRUE(report.rate_ssv);
  EXPECT_TRUE(report.dwell_ssv);
  EXPECT_LT(report.min_forward_avg_rate_deg_per_min.value(), 1e-6);
  // Sunlit from noon until eclipse entry (half the sunlit arc: (1 − f_E)/2 of the period).
  const double sunlit_min = 0.5 * (1.0 - ephem::eclipse_fraction(0.0, m.beta_star_rad())) * m.orbit().period_s() / 60.0;
  EXPECT_NEAR(report.max_cone_dwell_min, sunlit_min, 5.0 / 60.0 + 1e-9);
  // At orbit noon the sun is overhead: along −z_L (nadir is +z_L), i.e. body −Z, and it stays there.
  EXPECT_LT(report.max_cone_dwell_dir_B.z(), -std::cos(deg_to_rad(16.7)));
  EXPECT_NEAR(report.axis_dwell_min[5], sunlit_min, 5.0 / 60.0 + 1e-9);
}

TEST(SsvClosedForm, WindowsAreDefinedOnlyWhenFullySunlit) {
  // From noon at β = 0, a window starting at t is fully sunlit iff t + 20 min <= eclipse entry or t >= exit.
  const auto m = ephem::EphemerisModel::synthetic_beta(0.0, no_drift());
  const auto ev = m.orbit_events(0.0);
  const double dt = 5.0, T = 92.0 * 60.0, W = 20.0 * 60.0;
  const auto samples = hold_samples(0.0, T / 60.0, dt);
  std::size_t expected = 0;
  for (const auto& s : samples) {
    const double t = s.t_s;
    if (t + W > T + 1e-6) break;
    // Samples are at multiples of dt; the window's samples are [t, t + W].
    const bool before = t + W < *ev.eclipse_entry_t_s, after = t > *ev.eclipse_exit_t_s;
    expected += (before || after) ? 1 : 0;
  }
  const auto windows = thermal::forward_average_windows(samples);
  EXPECT_EQ(windows.size(), expected);
  for (const auto& w : windows) EXPECT_TRUE(w.t_start_s + W < *ev.eclipse_entry_t_s || w.t_start_s > *ev.eclipse_exit_t_s);
}

TEST(SsvClosedForm, IrregularSamplingKeepsTheAverageOfAConstantRate) {
  // Θ(t) is linear for a constant rotation rate, so the interpolated window end makes the average exact
  // whatever the sampling. Rotation at 2 deg/min about body z with the sun fixed along body x at t = 0.
  std::vector<thermal::SunSample> samples;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> step(0.5, 13.0);
  const double rate = deg_to_rad(2.0) / 60.0;
  for (double t = 0.0; t < 3600.0; t += step(rng))
    samples.push_back({t, math::Vec3(std::cos(rate * t), -std::sin(rate * t), 0.0), true});
  const auto windows = thermal::forward_average_windows(samples);
  ASSERT_FALSE(windows.empty());
  for (const auto& w : windows) EXPECT_NEAR(w.avg_rate_deg_per_min, 2.0, 1e-9);
  // 1.67 threshold: 2 deg/min passes, 1.5 deg/min would not.
  EXPECT_FALSE(thermal::evaluate_ssv(samples).rate_ssv);
}

TEST(SsvClosedForm, StaticSunDwellEqualsSunlitTimeAndMovingSunBreaksIt) {
  std::vector<thermal::SunSample> samples;
  const math::Vec3 s = math::Vec3(0.3, -0.5, 0.8).normalized();
  for (int k = 0; k <= 30 * 60; ++k) samples.push_back({static_cast<double>(k), s, k < 25 * 60});
  const auto r = thermal::evaluate_ssv(samples);
  EXPECT_DOUBLE_EQ(r.max_cone_dwell_min, 25.0);  // exact: integer-ns accumulation of 1 s steps
  EXPECT_TRUE(r.dwell_ssv);
  EXPECT_LT(math::rad_to_deg(math::angle_between_rad(r.max_cone_dwell_dir_B, s)), 16.7);
  EXPECT_NEAR(thermal::cone_dwell_min(samples, s), 25.0, 1e-12);
  // 19 sunlit minutes stay under the 20-min limit.
  for (auto& x : samples) x.sunlit = x.t_s < 19 * 60;
  EXPECT_FALSE(thermal::evaluate_ssv(samples).dwell_ssv);
}

TEST(SsvClosedForm, RejectsBadSamples) {
  std::vector<thermal::SunSample> samples{{0.0, math::Vec3::UnitX(), true}, {0.0, math::Vec3::UnitX(), true}};
  EXPECT_THROW(thermal::evaluate_ssv(samples), std::invalid_argument);
  samples[1].t_s = 1.0;
  samples[1].sun_B.x() = std::nan("");
  EXPECT_THROW(thermal::evaluate_ssv(samples), std::invalid_argument);
  thermal::SsvThresholds bad;
  bad.cone_half_angle_deg = -1;
  samples[1].sun_B = math::Vec3::UnitY();
  EXPECT_THROW(thermal::evaluate_ssv(samples, bad), std::invalid_argument);
}
