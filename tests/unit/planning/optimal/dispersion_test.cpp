// Monte Carlo dispersion sampler (docs/design.md §12 `montecarlo`): bounds, physical (positive definite) inertia,
// coverage of the ranges, reproducibility from (seed, run index), and the statistics helper.
#include <gtest/gtest.h>

#include <cmath>

#include "../planning_test_models.hpp"
#include "planning/optimal/monte_carlo.hpp"

using namespace gnc;
using namespace gnc::planning;
using optimal::Dispersion;
using optimal::DispersionSpec;
using optimal::RandomStream;

namespace {

constexpr int kDraws = 2000;

Dispersion draw(const spacecraft::SpacecraftModel& m, std::uint64_t seed, std::uint64_t i,
                const DispersionSpec& spec = {}) {
  RandomStream rs(seed, i);
  return optimal::sample_dispersion(m, spec, rs);
}

}  // namespace

TEST(PlanningDispersion, EveryDrawIsWithinItsBoundAndPhysical) {
  const auto model = test::iss_model();
  const DispersionSpec spec;
  const math::Mat3& J0 = model.inertia_kg_m2;
  double max_frac = 0.0, min_density = 1e9, max_density = 0.0, sum_angle = 0.0, sum_log_density = 0.0;
  double max_rate = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const Dispersion d = draw(model, 42, static_cast<std::uint64_t>(i));
    const math::Mat3& J = d.inertia_kg_m2;
    EXPECT_TRUE((J - J.transpose()).isZero(0.0)) << i;
    EXPECT_TRUE(optimal::physical_inertia(J)) << i;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<math::Mat3>(J).eigenvalues().minCoeff(), 0.0) << i;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double frac = std::abs(J(r, c) / J0(r, c) - 1.0);
        EXPECT_LE(frac, spec.inertia_fraction + 1e-12) << i << " J(" << r << "," << c << ")";
        max_frac = std::max(max_frac, frac);
      }
    const double angle_deg = math::rad_to_deg(d.attitude_rotation_rad.norm());
    EXPECT_LE(angle_deg, spec.attitude_deg + 1e-12) << i;
    sum_angle += angle_deg;
    for (int a = 0; a < 3; ++a) {
      const double w = math::rad_to_deg(std::abs(d.rate_offset_rad_per_s(a)));
      EXPECT_LE(w, spec.rate_deg_per_s + 1e-15) << i;
      max_rate = std::max(max_rate, w);
    }
    EXPECT_GE(d.density_scale, spec.density_min) << i;
    EXPECT_LE(d.density_scale, spec.density_max) << i;
    min_density = std::min(min_density, d.density_scale);
    max_density = std::max(max_density, d.density_scale);
    sum_log_density += std::log(d.density_scale);
  }
  // Coverage: each element's factor and each rate axis is uniform on ±bound, so a draw reaches 90 % of the
  // bound with probability 0.1; none in 2000 draws has chance 0.9^2000 ≈ 1e-92.
  EXPECT_GT(max_frac, 0.9 * spec.inertia_fraction);
  EXPECT_GT(max_rate, 0.9 * spec.rate_deg_per_s);
  // Density log-uniform on [min, max] = [0.5, 2]: P(d < 1.1 min) = ln 1.1 / ln(max/min) = 0.069 per draw, so no
  // draw below it in 2000 has chance 0.931^2000 ≈ e^-142; likewise above 0.9 max (ln(1/0.9) / ln 4 = 0.076).
  EXPECT_LT(min_density, 1.1 * spec.density_min);
  EXPECT_GT(max_density, 0.9 * spec.density_max);
  // Angle uniform on [0, A]: mean A/2, standard deviation A/√12 → standard error 0.0065 A over 2000 draws, 5σ
  // = 0.032 A.
  EXPECT_NEAR(sum_angle / kDraws, 0.5 * spec.attitude_deg, 0.033 * spec.attitude_deg);
  // ln d uniform on [ln min, ln max]: mean (ln min + ln max)/2 = 0, std ln(max/min)/√12 = 0.400 → standard
  // error 0.0089, 5σ = 0.045.
  const double log_width = std::log(spec.density_max / spec.density_min);
  EXPECT_NEAR(sum_log_density / kDraws, 0.5 * (std::log(spec.density_min) + std::log(spec.density_max)),
              5.0 * log_width / std::sqrt(12.0 * kDraws));
}

TEST(PlanningDispersion, NonPhysicalDrawsAreRedrawnNearTheTriangleLimit) {
  // diag(1, 1, 2) sits on the triangle inequality λ1 + λ2 = λ3: about half the ±5 % draws violate it.
  auto model = test::iss_model();
  model.inertia_kg_m2 = math::Vec3(1e7, 1e7, 2e7).asDiagonal();
  model.inertia_kg_m2(0, 1) = model.inertia_kg_m2(1, 0) = 1e5;
  int redraws = 0;
  for (int i = 0; i < 200; ++i) {
    const Dispersion d = draw(model, 3, static_cast<std::uint64_t>(i));
    EXPECT_TRUE(optimal::physical_inertia(d.inertia_kg_m2)) << i;
    redraws += d.inertia_redraws;
  }
  EXPECT_GT(redraws, 20);
  EXPECT_FALSE(optimal::physical_inertia(math::Vec3(1.0, 1.0, 2.5).asDiagonal()));
  EXPECT_FALSE(optimal::physical_inertia(math::Vec3(1.0, -1.0, 1.0).asDiagonal()));
}

TEST(PlanningDispersion, ReproducibleFromSeedAndIndex) {
  const auto model = test::iss_model();
  const Dispersion a = draw(model, 7, 5), b = draw(model, 7, 5), c = draw(model, 8, 5), e = draw(model, 7, 6);
  EXPECT_EQ(a.inertia_kg_m2, b.inertia_kg_m2);
  EXPECT_EQ(a.attitude_rotation_rad, b.attitude_rotation_rad);
  EXPECT_EQ(a.rate_offset_rad_per_s, b.rate_offset_rad_per_s);
  EXPECT_EQ(a.density_scale, b.density_scale);
  EXPECT_NE(a.density_scale, c.density_scale);
  EXPECT_NE(a.density_scale, e.density_scale);
  EXPECT_NE(a.inertia_kg_m2, c.inertia_kg_m2);
  // The stream itself: SplitMix64 doubles lie in [0, 1).
  RandomStream rs(1, 0);
  for (int i = 0; i < 10000; ++i) {
    const double u = rs.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(PlanningDispersion, DispersedModelCarriesInertiaInverseAndDensity) {
  const auto model = test::iss_model();
  const Dispersion d = draw(model, 11, 0);
  const auto m = optimal::dispersed_model(model, d);
  EXPECT_TRUE((m.inertia_kg_m2 * m.inverse_inertia - math::Mat3::Identity()).isZero(1e-12));
  EXPECT_DOUBLE_EQ(m.environment.aero.rho0_kg_per_m3, model.environment.aero.rho0_kg_per_m3 * d.density_scale);
  EXPECT_EQ(m.thruster_arm_m, model.thruster_arm_m);
}

TEST(PlanningDispersion, RejectsBadSpecs) {
  DispersionSpec s;
  s.inertia_fraction = -0.01;
  EXPECT_THROW(optimal::validate_dispersion(s), std::invalid_argument);
  s = {};
  s.density_min = 2.0;
  s.density_max = 1.0;
  EXPECT_THROW(optimal::validate_dispersion(s), std::invalid_argument);
  s = {};
  s.rate_deg_per_s = std::nan("");
  EXPECT_THROW(optimal::validate_dispersion(s), std::invalid_argument);
  EXPECT_NO_THROW(optimal::validate_dispersion(DispersionSpec{}));
}

TEST(PlanningDispersion, StatisticsOfKnownSamples) {
  const optimal::Statistics s = optimal::statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, std::sqrt(5.0 / 3.0), 1e-15);  // Σ(x − 2.5)² = 5, n − 1 = 3
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.p50, 2.5);
  EXPECT_NEAR(s.p05, 1.15, 1e-12);  // position 0.05 · 3 = 0.15 between 1 and 2
  EXPECT_NEAR(s.p95, 3.85, 1e-12);
  EXPECT_EQ(optimal::statistics({}).count, 0u);
  EXPECT_DOUBLE_EQ(optimal::statistics({5.0}).std, 0.0);
}
