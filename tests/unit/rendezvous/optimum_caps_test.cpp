// The constrained optimum respects its caps on the case's own grid, as `gnc-analyze rendezvous --optimal`
// builds it: 1° points aligned on whole degrees of u plus the case's points (include_points), which are whole
// degrees too, so every reference point appears twice. Two grid entries at one time are one burn under one cap
// (the old code capped each entry and merged them: case 3 at a 69.39 m/s cap gave a 97.80 m/s burn).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "rendezvous/optimum.hpp"
#include "rendezvous/split.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

// Burns leave the purification clipped at the cap (re-solve accepted within 1e-9 relative) and revolution
// totals within Ipopt's constraint tolerance (tol 1e-9 on the scaled problem, ≪ 1e-6 of a ≥ 1 m/s cap).
constexpr double kCapRelTol = 1e-6;
// F of a feasible strategy vs the optimum: Ipopt's 1e-9 relative tolerance and the pricing tolerance
// (1e-5 of the unit price in the Euclidean phase, optimum.hpp) on F ≈ 100–200 m/s.
constexpr double kSlackMps = 5e-3;

struct Capped {
  RendezvousCase c;
  std::vector<GridPoint> grid;
  SplitResult split;
  double split_max_revolution_mps = 0.0;
};

std::map<int, double> revolution_totals(const RendezvousPoint& rdv, const Strategy& s) {
  std::map<int, double> totals;
  for (const auto& m : s.maneuvers) totals[revolution_of(rdv, m.psi_rad)] += m.dv_mps();
  return totals;
}

Capped capped(const std::string& file) {
  Capped k{test::load_seed_case(file), {}, {}, 0.0};
  const LinearModel model(case_kappa(k.c));
  k.grid = optimum_grid(k.c);
  const bool six = k.c.mode == CaseMode::noncoplanar;
  k.split = split_first_maneuver(model, k.c.points, k.c.b,
                                 {0.5, six ? WeightForm::lateral_in_first : WeightForm::uniform});
  for (const auto& [rev, total] : revolution_totals(*k.c.rendezvous, k.split.strategy)) {
    k.split_max_revolution_mps = std::max(k.split_max_revolution_mps, total);
  }
  return k;
}

void expect_within_caps(const RendezvousCase& c, const OptimumResult& r, const OptimumOptions& o) {
  ASSERT_TRUE(r.solved) << to_string(r.status);
  EXPECT_TRUE(r.caps_respected);
  EXPECT_LE(r.residual.relative, 1e-9);
  for (const auto& m : r.strategy.maneuvers) {
    if (o.cap_per_burn_mps) {
      EXPECT_LE(m.dv_mps(), *o.cap_per_burn_mps * (1.0 + kCapRelTol)) << m.psi_rad;
    }
  }
  for (const auto& [rev, total] : revolution_totals(*c.rendezvous, r.strategy)) {
    if (o.cap_per_revolution_mps) {
      EXPECT_LE(total, *o.cap_per_revolution_mps * (1.0 + kCapRelTol)) << rev;
    }
  }
}

class CappedOptimum : public ::testing::TestWithParam<std::string> {};

TEST_P(CappedOptimum, BurnCapAtTheSplitsLargestBurn) {
  const auto k = capped(GetParam());
  OptimumOptions o;
  o.components = k.c.optimum->components.value_or(default_optimum_components(k.c.mode));
  o.cap_per_burn_mps = k.split.strategy.max_burn_mps();
  const auto r = constrained_optimum(LinearModel(case_kappa(k.c)), k.grid, k.c.b, o);
  expect_within_caps(k.c, r, o);
  EXPECT_LE(r.strategy.total_dv_mps(), k.split.strategy.total_dv_mps() + kSlackMps);  // the split is feasible
}

TEST_P(CappedOptimum, BurnAndRevolutionCapsAtTheSplits) {
  const auto k = capped(GetParam());
  OptimumOptions o;
  o.components = k.c.optimum->components.value_or(default_optimum_components(k.c.mode));
  o.cap_per_burn_mps = k.split.strategy.max_burn_mps();
  o.cap_per_revolution_mps = k.split_max_revolution_mps;
  const auto r = constrained_optimum(LinearModel(case_kappa(k.c)), k.grid, k.c.b, o);
  expect_within_caps(k.c, r, o);
  EXPECT_LE(r.strategy.total_dv_mps(), k.split.strategy.total_dv_mps() + kSlackMps);
}

// Every grid entry twice: an interior-point solve splits each burn evenly between the two copies, so the old
// per-entry cap let merged burns reach twice the cap. The doubled grid is the same grid: same F, same caps.
TEST_P(CappedOptimum, DoubledGridIsTheSameGrid) {
  const auto k = capped(GetParam());
  OptimumOptions o;
  o.components = k.c.optimum->components.value_or(default_optimum_components(k.c.mode));
  o.cap_per_burn_mps = k.split.strategy.max_burn_mps();
  auto doubled = k.grid;
  doubled.insert(doubled.end(), k.grid.begin(), k.grid.end());
  const LinearModel model(case_kappa(k.c));
  const auto single = constrained_optimum(model, k.grid, k.c.b, o);
  const auto r = constrained_optimum(model, doubled, k.c.b, o);
  expect_within_caps(k.c, r, o);
  EXPECT_NEAR(r.strategy.total_dv_mps(), single.strategy.total_dv_mps(), kSlackMps);
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, CappedOptimum, ::testing::ValuesIn(test::seed_case_files()));

// Column generation against the full grid: with every point in the first restricted LP (T only: the whole LP
// of the grid, nothing left to price) the optimum is the same within the pricing tolerance (1e-7 of the unit
// price, i.e. ~1e-7 F) and Ipopt's; 1e-4 m/s on F ≈ 100–200 m/s covers both.
TEST(rendezvous_OptimumCaps, ColumnGenerationEqualsTheFullGrid) {
  for (const char* file : {"atv_case1_coplanar.json", "atv_case2_coplanar.json"}) {
    const auto k = capped(file);
    const LinearModel model(case_kappa(k.c));
    std::vector<GridPoint> grid;  // 72 h at 4° (~4 200 points): the full LP is still solved in one piece
    for (std::size_t j = 0; j < k.grid.size(); j += 4) grid.push_back(k.grid[j]);
    for (const bool with_cap : {false, true}) {
      OptimumOptions o;
      o.components = k.c.optimum->components.value_or(default_optimum_components(k.c.mode));
      if (with_cap) o.cap_per_burn_mps = k.split.strategy.max_burn_mps();
      const auto cg = constrained_optimum(model, grid, k.c.b, o);
      o.initial_points = int(grid.size());
      const auto full = constrained_optimum(model, grid, k.c.b, o);
      ASSERT_TRUE(cg.solved && full.solved) << file << ' ' << to_string(cg.status) << ' ' << to_string(full.status);
      EXPECT_EQ(full.rounds, 1) << file;
      EXPECT_NEAR(cg.strategy.total_dv_mps(), full.strategy.total_dv_mps(), 1e-4) << file << " cap " << with_cap;
    }
  }
}

// Entries of the grid at one time with different revolutions are contradictory input.
TEST(rendezvous_OptimumCaps, RejectsOneTimeInTwoRevolutions) {
  const auto k = capped("atv_case2_coplanar.json");
  auto grid = k.grid;
  grid.push_back({grid.front().psi_rad, grid.front().revolution + 1});
  OptimumOptions o;
  EXPECT_THROW(constrained_optimum(LinearModel(case_kappa(k.c)), grid, k.c.b, o), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
