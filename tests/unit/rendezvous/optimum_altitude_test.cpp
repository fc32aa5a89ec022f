// Altitude floor of the constrained optimum (optimum.hpp): the linear lowest altitude, the floor respected in
// the linear theory and, within the linearisation error, by the nonlinear propagation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "rendezvous/optimum.hpp"
#include "rendezvous/propagate.hpp"
#include "rendezvous/solve.hpp"
#include "rendezvous/split.hpp"
#include "optimum_setup.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

constexpr double kSlackMps = 1e-4;  // as optimum_test.cpp: Ipopt tolerance and purification on F

using Setup = test::OptimumSetup;
const auto setup = test::prepare_optimum;

double propagated_lowest(const Setup& s, const Strategy& st) {
  return propagate_strategy(s.c.orbit, s.c.rendezvous->u_rad, s.c.b, st, s.model, s.c.propagation)
      .min_chaser_altitude_m;
}


// Linearisation margin on the propagated lowest altitude. The linear and the propagated (two-body + J2)
// lowest altitudes of the seed strategies — reference, split, optimum with and without floor, capped or not —
// differ by up to 22 km (case 2, optimum without floor, −115 km linear against −93 km propagated; 15 km the
// other way for case 1 capped at 200 km): the open-loop error of a first-order theory whose along-track misses
// at rendezvous are hundreds of km (docs/rendezvous.md). 25 km covers it.
constexpr double kLinearisationMarginM = 25e3;
// Sampling of the floor (optimum.hpp): at most |E| (1 − cos 0.25°) ≈ 1e-5 · 500 m/s below a sample, < 5 m.
constexpr double kSamplingMarginM = 5.0;
constexpr double kFloorM = 200e3;

class SeedAltitude : public ::testing::TestWithParam<std::string> {};

TEST_P(SeedAltitude, FloorKeepsTheOptimumFlyable) {
  const auto s = setup(GetParam());
  const AltitudeFloor fl = altitude_floor_over(s.c.orbit, kFloorM);
  const double grid_start = s.grid.front().psi_rad;  // the grid's first point (grid by decreasing ψ)
  for (bool capped : {false, true}) {
    OptimumOptions o = s.options;
    o.altitude_floor = fl;
    if (capped) o.cap_per_burn_mps = s.split.strategy.max_burn_mps();
    const auto r = constrained_optimum(s.model, s.grid, s.c.b, o);
    ASSERT_TRUE(r.solved) << to_string(r.status);
    EXPECT_TRUE(r.caps_respected);
    EXPECT_LE(r.residual.relative, 1e-9);
    const auto lin = linear_lowest_altitude(s.model, s.c.b, r.strategy, fl, grid_start - kAltitudeSampleStepRad);
    const double prop = propagated_lowest(s, r.strategy);
    std::cout << "  " << GetParam() << (capped ? " capped" : " uncapped") << ", floor 200 km: F = "
              << r.strategy.total_dv_mps() << " m/s, " << r.altitude_rows << " altitude rows, lowest altitude "
              << lin.min_altitude_m / 1e3 << " km linear, " << prop / 1e3 << " km propagated\n";
    EXPECT_GE(lin.min_altitude_m, kFloorM - kSamplingMarginM);
    ASSERT_TRUE(r.min_linear_altitude_m.has_value());
    EXPECT_NEAR(*r.min_linear_altitude_m, lin.min_altitude_m, kSamplingMarginM);
    EXPECT_GE(prop, kFloorM - kLinearisationMarginM);
    // Never above a seed strategy that itself keeps the floor (in the same linear theory, on this grid).
    const Strategy& seed = capped ? s.split.strategy : s.reference.strategy;
    const auto seed_lin = linear_lowest_altitude(s.model, s.c.b, seed, fl, grid_start - kAltitudeSampleStepRad);
    if (seed_lin.min_altitude_m >= kFloorM) {
      EXPECT_LE(r.strategy.total_dv_mps(), seed.total_dv_mps() + kSlackMps);
    } else {
      std::cout << "    (the seed's " << (capped ? "split" : "reference") << " flies down to "
                << seed_lin.min_altitude_m / 1e3 << " km: not comparable)\n";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, SeedAltitude, ::testing::ValuesIn(test::seed_case_files()));

// Without the floor the case-2 optimum delays the raising burns and dives below the ground; with it, it still
// reaches ≤ 197.5 m/s (the e-vector bound is 197.295 m/s), and the reference strategy keeps the floor.
TEST(rendezvous_OptimumAltitude, Case2WithTheFloorStillBeatsTheSeed) {
  const auto s = setup("atv_case2_coplanar.json");
  const auto free = constrained_optimum(s.model, s.grid, s.c.b, s.options);
  ASSERT_TRUE(free.solved);
  EXPECT_LT(propagated_lowest(s, free.strategy), 0.0);
  OptimumOptions o = s.options;
  o.altitude_floor = altitude_floor_over(s.c.orbit, kFloorM);
  const auto r = constrained_optimum(s.model, s.grid, s.c.b, o);
  ASSERT_TRUE(r.solved) << to_string(r.status);
  EXPECT_LE(r.strategy.total_dv_mps(), 197.5);
  EXPECT_GE(r.strategy.total_dv_mps(), free.strategy.total_dv_mps() - kSlackMps);
}

TEST(rendezvous_OptimumAltitude, UnreachableFloorIsReportedPromptly) {
  const auto s = setup("atv_case2_coplanar.json");
  OptimumOptions o = s.options;
  // 455 km, 5 km below the station: the along-track drift of a revolution is −3π times its mean radial offset,
  // so holding the chaser within 5 km below the station catches up at most 1.5 · 5 km per radian of ψ, about
  // 2 200 km over the grid's ψ₀ ≈ 295 rad, against the seed's initial phasing of 29.47° (≈ 3 500 km at
  // 6 838 km): infeasible in the linear theory, though the chaser is above 455 km at the grid's first point.
  const double psi0 = s.grid.front().psi_rad;
  const double catch_up_m = 1.5 * 5e3 * psi0;
  const double phasing_m = 29.472 * std::numbers::pi / 180.0 * s.c.orbit.semi_major_axis_m;
  ASSERT_LT(catch_up_m, 0.75 * phasing_m);
  o.altitude_floor = altitude_floor_over(s.c.orbit, 455e3);
  const auto r = constrained_optimum(s.model, s.grid, s.c.b, o);
  EXPECT_FALSE(r.solved);
  EXPECT_TRUE(r.strategy.maneuvers.empty());
  EXPECT_EQ(r.status, OptimumStatus::infeasible_altitude);
  EXPECT_FALSE(r.detail.empty());
  // Prompt: the revolution-averaged rows carry the secular constraint, a few rounds, not the round limit.
  EXPECT_LE(r.altitude_rounds, 4);
  std::cout << "  floor 455 km: " << to_string(r.status) << " after " << r.altitude_rounds << " altitude rounds, "
            << r.altitude_rows << " rows: " << r.detail << "\n";
}

// At the grid's first point the chaser's position does not depend on the impulses: a floor above its altitude
// there is reported at once (no LP), with that altitude — h_ref − d₁(ψ₀)/n of the free drift, recomputed here.
TEST(rendezvous_OptimumAltitude, FloorAboveTheStartIsReportedWithoutSolving) {
  const auto s = setup("atv_case3_noncoplanar.json");
  const double psi0 = s.grid.front().psi_rad;
  const AltitudeFloor probe = altitude_floor_over(s.c.orbit, 0.0);
  const double h0 = probe.reference_altitude_m - s.model.free_drift_deviation(s.c.b, psi0)[0] / probe.mean_motion_rad_per_s;
  OptimumOptions o = s.options;
  o.altitude_floor = altitude_floor_over(s.c.orbit, h0 + 1e3);
  const auto r = constrained_optimum(s.model, s.grid, s.c.b, o);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.status, OptimumStatus::infeasible_altitude);
  EXPECT_EQ(r.rounds, 0);
  ASSERT_TRUE(r.min_linear_altitude_m.has_value());
  EXPECT_NEAR(*r.min_linear_altitude_m, h0, 1.0);
  // A floor below the start altitude goes to the LP (the seed cases' 200 km).
  ASSERT_LT(kFloorM, h0);
  o.altitude_floor = altitude_floor_over(s.c.orbit, kFloorM);
  EXPECT_NE(constrained_optimum(s.model, s.grid, s.c.b, o).rounds, 0);
}

TEST(rendezvous_OptimumAltitude, BadFloorsThrow) {
  const auto s = setup("atv_case2_coplanar.json");
  OptimumOptions o = s.options;
  o.altitude_floor = altitude_floor_over(s.c.orbit, 460e3);  // at the reference orbit
  EXPECT_THROW(constrained_optimum(s.model, s.grid, s.c.b, o), std::invalid_argument);
  o.altitude_floor = altitude_floor_over(s.c.orbit, 200e3);
  o.altitude_floor->mean_motion_rad_per_s = 0.0;
  EXPECT_THROW(constrained_optimum(s.model, s.grid, s.c.b, o), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
