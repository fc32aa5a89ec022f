#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "trajectory/ephemeris_sampling.hpp"

using namespace gnc;
using math::Vec3;

namespace {

// A circular orbit without nodal regression (Ω = 0, u = 0 at t = 0) under a fixed sun along x̂ (β = 0, orbit noon
// at t = 0): every column has a closed form the test recomputes without the ephemeris code.
constexpr double kIncl = 0.9;  // rad
ephem::CircularOrbitParams plain_orbit() {
  ephem::CircularOrbitParams p;
  p.inclination_rad = kIncl;
  p.j2_nodal_regression = false;
  return p;
}

// A body attitude that depends on t alone, so each row shows which time its columns were taken at.
trajectory::AttitudeColumns attitude_of(double t) {
  return {math::Quat(Eigen::AngleAxisd(1e-3 * t, Vec3::UnitZ())), Vec3(1e-6 * t, -2e-6 * t, 3e-6 * t),
          Vec3(0.0, t, -t)};
}

}  // namespace

TEST(EphemerisSampling, ColumnsMatchTheClosedFormOrbitAndShadow) {
  const ephem::CircularOrbitParams p = plain_orbit();
  const ephem::EphemerisModel m(ephem::CircularOrbit(p), ephem::SunModel::fixed_direction(Vec3::UnitX()));
  const double R = p.earth.radius_m, a = R + p.altitude_m;
  const double n = std::sqrt(p.earth.mu_m3_per_s2 / (a * a * a));
  // Eclipse entry at u = π − asin(R/a) ≈ 1705 s: the span holds sunlit rows and shadowed ones.
  const double t0 = 1500.0, tf = 2113.0, dt = 20.0;
  int snapshot_time_mismatches = 0;
  const trajectory::Trajectory traj =
      trajectory::sample_over_ephemeris(m, t0, tf, dt, [&](double t, const ephem::EphemerisSnapshot& e) {
        if (e.t_s != t) ++snapshot_time_mismatches;
        return attitude_of(t);
      });
  EXPECT_EQ(snapshot_time_mismatches, 0);

  // 613 s every 20 s: 30 full steps, then a 13-s one onto tf.
  ASSERT_EQ(traj.size(), 32u);
  EXPECT_EQ(traj.back().t_s, tf);
  int lit = 0, shadowed = 0;
  for (std::size_t k = 0; k < traj.size(); ++k) {
    const trajectory::TrajectorySample& s = traj[k];
    EXPECT_DOUBLE_EQ(s.t_s, k + 1 < traj.size() ? t0 + static_cast<double>(k) * dt : tf);
    const double u = n * s.t_s;
    // r = a (cos u P̂ + sin u Q̂), P̂ = x̂, Q̂ = (0, cos i, sin i); v = ṙ.
    const Vec3 r(a * std::cos(u), a * std::sin(u) * std::cos(kIncl), a * std::sin(u) * std::sin(kIncl));
    const Vec3 v(-a * n * std::sin(u), a * n * std::cos(u) * std::cos(kIncl), a * n * std::cos(u) * std::sin(kIncl));
    EXPECT_LT((s.r_I - r).norm(), 1e-6 * a);
    EXPECT_LT((s.v_I - v).norm(), 1e-6 * a * n);
    EXPECT_LT((s.sun_I - Vec3::UnitX()).norm(), 1e-15);
    // Cylindrical shadow: behind the Earth (r·ŝ < 0) and within R of the Earth–Sun line.
    const bool in_shadow = r.x() < 0.0 && std::hypot(r.y(), r.z()) < R;
    EXPECT_EQ(s.sunlit, !in_shadow) << "t = " << s.t_s;
    (s.sunlit ? lit : shadowed)++;
    const trajectory::AttitudeColumns want = attitude_of(s.t_s);
    EXPECT_EQ(s.q_B_I.coeffs(), want.q_B_I.coeffs());
    EXPECT_EQ(s.w_B, want.w_B);
    EXPECT_EQ(s.tau_B, want.tau_B);
  }
  EXPECT_GT(lit, 0);
  EXPECT_GT(shadowed, 0);
}

TEST(EphemerisSampling, SpanThatIsAMultipleOfTheStepGetsNoExtraRow) {
  const auto m = ephem::EphemerisModel::synthetic_beta(0.0, plain_orbit());
  const auto hold = [](double t, const ephem::EphemerisSnapshot&) { return attitude_of(t); };
  // In binary 2.1 / 0.3 = 7.000000000000001: the end must still be the 8th row, not repeated as a 9th after a
  // zero-length step.
  const auto traj = trajectory::sample_over_ephemeris(m, 0.0, 2.1, 0.3, hold);
  ASSERT_EQ(traj.size(), 8u);
  EXPECT_EQ(traj.back().t_s, 2.1);
  for (std::size_t k = 1; k < traj.size(); ++k) EXPECT_NEAR(traj[k].t_s - traj[k - 1].t_s, 0.3, 1e-12);
  // A zero-length span is one row at t0.
  const auto one = trajectory::sample_over_ephemeris(m, 42.0, 42.0, 5.0, hold);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.front().t_s, 42.0);
}

TEST(EphemerisSampling, RejectsBadStepOrSpan) {
  const auto m = ephem::EphemerisModel::synthetic_beta(0.0);
  const auto hold = [](double t, const ephem::EphemerisSnapshot&) { return attitude_of(t); };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(trajectory::sample_over_ephemeris(m, 0.0, 10.0, 0.0, hold), std::invalid_argument);
  EXPECT_THROW(trajectory::sample_over_ephemeris(m, 0.0, 10.0, -1.0, hold), std::invalid_argument);
  EXPECT_THROW(trajectory::sample_over_ephemeris(m, 0.0, 10.0, nan, hold), std::invalid_argument);
  EXPECT_THROW(trajectory::sample_over_ephemeris(m, 10.0, 0.0, 1.0, hold), std::invalid_argument);
  EXPECT_THROW(trajectory::sample_over_ephemeris(m, 0.0, inf, 1.0, hold), std::invalid_argument);
}
