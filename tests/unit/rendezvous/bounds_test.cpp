// Lower bounds on F (Δa and eccentricity-vector terms, plane term).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rendezvous/bounds.hpp"
#include "rendezvous/solve.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

TEST(rendezvous_LowerBound, NeverAboveAnyStrategyThatSatisfiesTheEquations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> psi(0.0, 290.0);
  for (const auto& file : test::seed_case_files()) {
    const auto c = test::load_seed_case(file);
    const LowerBound lb = lower_bound(c.b);
    for (double kappa : {0.0, 6e-4}) {
      const LinearModel model(kappa);
      EXPECT_LE(lb.total_mps, solve_strategy(model, c.points, c.b).strategy.total_dv_mps() + 1e-9);
      for (int trial = 0; trial < 200; ++trial) {
        std::vector<ApplicationPoint> pts;
        for (const auto& p : c.points) pts.push_back({psi(rng), p.components});
        try {
          const auto s = solve_strategy(model, pts, c.b);
          EXPECT_LE(lb.total_mps, s.strategy.total_dv_mps() * (1.0 + 1e-12));
        } catch (const std::invalid_argument&) {
          // a singular random layout: nothing to compare
        }
      }
    }
  }
}

TEST(rendezvous_LowerBound, SeedCaseValues) {
  // Case 1: the reference is already optimal, F = |B₁ + B₃| = 34.491 + 67.207 = 101.698 (seed Table 1, docs/design.md §10).
  const auto c1 = test::load_seed_case("atv_case1_coplanar.json");
  const auto lb1 = lower_bound(c1.b);
  EXPECT_NEAR(lb1.delta_a_mps, 101.698, 1e-9);
  EXPECT_NEAR(lb1.total_mps, c1.reference->total_dv_mps(), 0.005);
  // Case 2: the eccentricity term dominates, ½ |(B₁ + 2B₃, B₂)| ≈ 197.3 m/s (the linear optimum), here from the
  // seed's B (Table 3: B₁ = −50.792, B₂ = −208.262, B₃ = 192.973) by hand.
  const auto lb2 = lower_bound(test::load_seed_case("atv_case2_coplanar.json").b);
  EXPECT_NEAR(lb2.eccentricity_mps, 0.5 * std::hypot(-50.792 + 2.0 * 192.973, -208.262), 1e-9);
  EXPECT_EQ(lb2.total_mps, lb2.eccentricity_mps);
  // Case 3: Δa term with the plane term in quadrature; the seed's B (Table 5): B₁ + B₃ = 107.91 + 56.219 = 164.129,
  // (B₅, B₆) = (−0.529, −4.997).
  const auto lb3 = lower_bound(test::load_seed_case("atv_case3_noncoplanar.json").b);
  EXPECT_NEAR(lb3.out_of_plane_mps, std::hypot(0.529, 4.997), 1e-12);
  EXPECT_NEAR(lb3.total_mps, std::hypot(164.129, lb3.out_of_plane_mps), 1e-9);
  EXPECT_THROW(lower_bound(DeviationVector::Ones(5)), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
