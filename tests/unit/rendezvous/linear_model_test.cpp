// The linear model against the Clohessy–Wiltshire closed form and its own identities (docs/design.md §10).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rendezvous/linear_model.hpp"
#include "rendezvous/reference_orbit.hpp"

namespace gnc::rendezvous {
namespace {

// Vehicle displacement at rendezvous caused by an impulse (dx', dy', dz') given a time τ = ψ / n earlier, from
// the CW solution (x radial, y along-track, z normal), in B units (n x, ẋ, ẏ + n x, n y, n z, ż).
InfluenceColumn cw_response(double n, double psi, double vx, double vy, double vz) {
  const double t = psi / n;
  const double c = std::cos(n * t);
  const double s = std::sin(n * t);
  const double x = s / n * vx + 2.0 / n * (1.0 - c) * vy;
  const double y = -2.0 / n * (1.0 - c) * vx + (4.0 * s - 3.0 * n * t) / n * vy;
  const double z = s / n * vz;
  const double xd = c * vx + 2.0 * s * vy;
  const double yd = -2.0 * s * vx + (4.0 * c - 3.0) * vy;
  const double zd = c * vz;
  InfluenceColumn out;
  out << n * x, xd, yd + n * x, n * y, n * z, zd;
  return out;
}

TEST(rendezvous_LinearModel, KeplerianColumnsAreTheClohessyWiltshireResponse) {
  const double n = orbit_from_altitude(400e3, 0.9).mean_motion_rad_per_s();
  const LinearModel model(0.0);
  for (double psi : {0.0, 0.3, 1.7, 3.2, 6.0, 42.5, 295.87}) {
    const auto t = model.influence(Axis::tangential, psi);
    const auto r = model.influence(Axis::radial, psi);
    const auto w = model.influence(Axis::lateral, psi);
    const double scale = 3.0 * psi + 4.0;
    EXPECT_LT((t - cw_response(n, psi, 0, 1, 0)).norm(), 1e-12 * scale) << psi;
    EXPECT_LT((r - cw_response(n, psi, 1, 0, 0)).norm(), 1e-12 * scale) << psi;
    EXPECT_LT((w - cw_response(n, psi, 0, 0, 1)).norm(), 1e-12 * scale) << psi;
  }
}

TEST(rendezvous_LinearModel, KappaRotatesOnlyTheInPlanePeriodicTerms) {
  const double kappa = 6.5e-4;
  const LinearModel with(kappa);
  const LinearModel without(0.0);
  for (double psi : {0.5, 10.0, 288.58}) {
    const double theta = psi * (1.0 - kappa);
    auto expected = without.influence(Axis::tangential, theta);
    expected[3] += -3.0 * psi + 3.0 * theta;  // the secular −3ψ keeps ψ
    EXPECT_LT((with.influence(Axis::tangential, psi).head<4>() - expected.head<4>()).norm(), 1e-10);
    EXPECT_EQ(with.influence(Axis::lateral, psi), without.influence(Axis::lateral, psi));
  }
}

TEST(rendezvous_LinearModel, DeltaAIdentityHoldsForAnyStrategyAndKappa) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> psi(0.0, 300.0);
  std::uniform_real_distribution<double> dv(-50.0, 50.0);
  for (double kappa : {0.0, 6.0e-4, -2e-3}) {
    const LinearModel model(kappa);
    Strategy s;
    double sum_t = 0.0;
    for (int i = 0; i < 7; ++i) {
      s.maneuvers.push_back({psi(rng), dv(rng), dv(rng), dv(rng)});
      sum_t += s.maneuvers.back().t_mps;
    }
    const auto b = model.produced_deviation(s, kAllRows);
    EXPECT_NEAR(b[0] + b[2], sum_t, 1e-10 * 300.0);
  }
}

TEST(rendezvous_LinearModel, FreeDriftMovesAnImpulseResponseAlongItsOwnArc) {
  // The free motion that reaches rendezvous with deviation A(ψ_i) is, at time-to-go ψ, A(ψ_i − ψ).
  for (double kappa : {0.0, 6.6e-4}) {
    const LinearModel model(kappa);
    for (Axis axis : {Axis::tangential, Axis::radial, Axis::lateral}) {
      const double psi_i = 250.3;
      const DeviationVector b = model.influence(axis, psi_i);
      EXPECT_LT((model.free_drift_deviation(b, 0.0) - b).norm(), 1e-9);
      for (double psi : {1.0, 100.0, 250.0}) {
        const DeviationVector expect = model.influence(axis, psi_i - psi);
        EXPECT_LT((model.free_drift_deviation(b, psi) - expect).norm(), 1e-9) << psi;
      }
    }
  }
}

TEST(rendezvous_LinearModel, J2TheoryKappaMatchesTheApsidalRate) {
  // docs/design.md §10: ≈ 6.6–6.8e-4 for the ISS orbits of the seed; zero at the critical inclination.
  const double k350 = kappa_j2_theory(orbit_from_altitude(350e3, 51.6 * M_PI / 180.0));
  const double k460 = kappa_j2_theory(orbit_from_altitude(460e3, 51.6 * M_PI / 180.0));
  EXPECT_GT(k350, 6.7e-4);
  EXPECT_LT(k350, 6.9e-4);
  EXPECT_GT(k460, 6.5e-4);
  EXPECT_LT(k460, 6.7e-4);
  EXPECT_NEAR(kappa_j2_theory(orbit_from_altitude(460e3, std::acos(std::sqrt(0.2)))), 0.0, 1e-15);
}

TEST(rendezvous_LinearModel, RejectsBadInputs) {
  const LinearModel model(0.0);
  EXPECT_THROW(model.influence(Axis::tangential, -0.1), std::invalid_argument);
  EXPECT_THROW(model.influence(Axis::tangential, std::nan("")), std::invalid_argument);
  EXPECT_THROW(LinearModel(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(LinearModel(0.2), std::invalid_argument);
  Strategy s{{{1.0, 1.0, 0.0, 0.0}}};
  EXPECT_THROW(model.residual(s, DeviationVector::Zero(5)), std::invalid_argument);
  DeviationVector nan_b = DeviationVector::Zero(4);
  nan_b[2] = std::nan("");
  EXPECT_THROW(model.residual(s, nan_b), std::invalid_argument);
  EXPECT_THROW(orbit_from_altitude(-5.0, 0.9), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
