// Constrained optimum over a dense grid (Ipopt), against the seed's reference and split strategies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "rendezvous/bounds.hpp"
#include "rendezvous/optimum.hpp"
#include "rendezvous/split.hpp"
#include "optimum_setup.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

// Absolute slack for comparisons with feasible strategies: Ipopt's tolerance on F (~1e-9 relative) and the
// purification's re-solve leave F within micro-m/s of the optimum.
constexpr double kSlackMps = 1e-4;

using Prepared = test::OptimumSetup;
const auto prepare = test::prepare_optimum;

void check_caps(const OptimumResult& r, const OptimumOptions& o, const std::vector<GridPoint>& grid) {
  EXPECT_TRUE(r.caps_respected);
  if (o.cap_per_burn_mps) {
    EXPECT_LE(r.max_burn_mps, *o.cap_per_burn_mps * (1.0 + 1e-6));
  }
  // Independent re-count of the revolution totals from the grid.
  std::map<double, int> rev_of;
  for (const auto& g : grid) rev_of[g.psi_rad] = g.revolution;
  std::map<int, double> totals;
  for (const auto& m : r.strategy.maneuvers) totals[rev_of.at(m.psi_rad)] += m.dv_mps();
  if (o.cap_per_revolution_mps) {
    for (const auto& [rev, total] : totals) {
      EXPECT_LE(total, *o.cap_per_revolution_mps * (1.0 + 1e-6)) << rev;
    }
  }
}

class SeedOptimum : public ::testing::TestWithParam<std::string> {};

TEST_P(SeedOptimum, UncappedNeverAboveTheReference) {
  const auto p = prepare(GetParam());
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  std::cout << "  " << GetParam() << ": uncapped optimum F = " << r.strategy.total_dv_mps() << " m/s ("
            << r.strategy.maneuvers.size() << " impulses, " << r.iterations << " Ipopt iterations, interior F = "
            << r.interior_total_dv_mps << "), reference F = " << p.reference.strategy.total_dv_mps()
            << ", lower bound " << lower_bound(p.c.b).total_mps << "\n";
  ASSERT_TRUE(r.solved) << to_string(r.status);
  EXPECT_LE(r.strategy.total_dv_mps(), p.reference.strategy.total_dv_mps() + kSlackMps);
  EXPECT_GE(r.strategy.total_dv_mps(), lower_bound(p.c.b).total_mps - kSlackMps);
  EXPECT_LE(r.residual.relative, 1e-9);
  EXPECT_LE(r.strategy.total_dv_mps(), r.interior_total_dv_mps + kSlackMps);  // purification never adds
}

TEST_P(SeedOptimum, CappedAtTheSplitsLargestBurnNeverAboveTheSplit) {
  auto p = prepare(GetParam());
  p.options.cap_per_burn_mps = p.split.strategy.max_burn_mps();
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  std::cout << "  " << GetParam() << ": capped at " << *p.options.cap_per_burn_mps << " m/s: F = "
            << r.strategy.total_dv_mps() << " m/s (largest burn " << r.max_burn_mps << "), split F = "
            << p.split.strategy.total_dv_mps() << "\n";
  ASSERT_TRUE(r.solved) << to_string(r.status);
  EXPECT_LE(r.strategy.total_dv_mps(), p.split.strategy.total_dv_mps() + kSlackMps);
  EXPECT_LE(r.residual.relative, 1e-9);
  check_caps(r, p.options, p.grid);
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, SeedOptimum, ::testing::ValuesIn(test::seed_case_files()));

// Case 2 (κ fitted): the 4-impulse "optimum" of Table 3 (204.30 m/s) is not optimal; the linear optimum is at
// the e-vector bound ½ |(B₁ + 2B₃, B₂)| = 197.3 m/s (docs/design.md §10). On the 1° grid a tangential burn can turn the
// e-vector within ½° of any direction, which costs at most 1/cos ½° − 1 = 3.8e-5 more (7.5e-3 m/s), and the
// pricing stops within 1e-5 F (optimum.hpp, 2e-3 m/s): 0.01 m/s above the bound covers both.
TEST(rendezvous_Optimum, Case2ReachesTheLinearOptimum) {
  const auto p = prepare("atv_case2_coplanar.json");
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  ASSERT_TRUE(r.solved);
  const LowerBound lb = lower_bound(p.c.b);
  EXPECT_EQ(lb.total_mps, lb.eccentricity_mps);
  EXPECT_LE(r.strategy.total_dv_mps(), lb.total_mps + 0.01);
  EXPECT_LT(r.strategy.total_dv_mps(), *p.c.reference_total_dv_mps);  // beats Table 3's 204.30 m/s
}

TEST(rendezvous_Optimum, RevolutionCapIsRespected) {
  auto p = prepare("atv_case2_coplanar.json");
  p.options.cap_per_burn_mps = 60.0;
  p.options.cap_per_revolution_mps = 90.0;
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  std::cout << "  case 2 with 60 m/s per burn and 90 m/s per revolution: F = " << r.strategy.total_dv_mps()
            << " m/s in " << r.strategy.maneuvers.size() << " impulses\n";
  ASSERT_TRUE(r.solved) << to_string(r.status);
  check_caps(r, p.options, p.grid);
  EXPECT_LE(r.residual.relative, 1e-9);
  EXPECT_GE(r.strategy.total_dv_mps(), lower_bound(p.c.b).total_mps - kSlackMps);
}

// Tight caps spread the correction over many small burns; the cost can only rise above the uncapped optimum.
TEST(rendezvous_Optimum, TightCapsAreRespectedAndNeverBeatTheUncappedOptimum) {
  auto p = prepare("atv_case2_coplanar.json");
  const auto free = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  p.options.cap_per_burn_mps = 10.0;
  p.options.cap_per_revolution_mps = 25.0;
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  ASSERT_TRUE(r.solved) << to_string(r.status);
  check_caps(r, p.options, p.grid);
  EXPECT_GE(r.strategy.total_dv_mps(), free.strategy.total_dv_mps() - kSlackMps);
  // F ≥ the lower bound (197.3 m/s) in burns of ≤ 10 m/s: at least ⌈197.3 / 10⌉ = 20 of them.
  EXPECT_GE(double(r.strategy.maneuvers.size()), std::ceil(lower_bound(p.c.b).total_mps / *p.options.cap_per_burn_mps));
  EXPECT_LE(r.residual.relative, 1e-9);
}

// 5 m/s per revolution over 46 revolutions passes the lower-bound pre-check (230 m/s ≥ 197.3 m/s) but the
// phase equation needs most of the Δa change early: infeasible, reported rather than returned.
TEST(rendezvous_Optimum, InfeasibleCapsAreReported) {
  auto p = prepare("atv_case2_coplanar.json");
  p.options.cap_per_revolution_mps = 5.0;
  const auto r = constrained_optimum(p.model, p.grid, p.c.b, p.options);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.status, OptimumStatus::infeasible_caps);
  EXPECT_TRUE(r.strategy.maneuvers.empty());
}

TEST(rendezvous_Optimum, RejectsBadInputs) {
  const auto p = prepare("atv_case2_coplanar.json");
  OptimumOptions o = p.options;
  EXPECT_THROW(constrained_optimum(p.model, {}, p.c.b, o), std::invalid_argument);
  o.cap_per_burn_mps = -1.0;
  EXPECT_THROW(constrained_optimum(p.model, p.grid, p.c.b, o), std::invalid_argument);
  o.cap_per_burn_mps = 1e-3;  // 1e-3 m/s × 16 600 points cannot reach 197 m/s
  EXPECT_THROW(constrained_optimum(p.model, p.grid, p.c.b, o), std::invalid_argument);
  o = p.options;
  o.components = Components{true, false, true};
  EXPECT_THROW(constrained_optimum(p.model, p.grid, p.c.b, o), std::invalid_argument);
  const auto c3 = load_seed_case("atv_case3_noncoplanar.json");
  EXPECT_THROW(constrained_optimum(p.model, p.grid, c3.b, p.options), std::invalid_argument);  // W rows, no W
}

}  // namespace
}  // namespace gnc::rendezvous
