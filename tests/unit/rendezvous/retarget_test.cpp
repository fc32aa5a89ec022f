// Closed-loop re-targeting: the measured deviation inverts the initial placement, the linear predictor's first
// re-solve is the plan itself, and the flown predictor meets the station (the goal: miss ≤ 1 km, relative
// speed ≤ 1 m/s; total Δv within 3 % of the linear finite-burn plan on the seed cases) on the seed cases and on
// random feasible ones whose open-loop flights miss by thousands of kilometres.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "rendezvous/case_planner.hpp"
#include "rendezvous/flight.hpp"
#include "rendezvous/retarget.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;
using test::seed_case_files;

constexpr double kMissGoalM = 1000.0;
constexpr double kSpeedGoalMps = 1.0;
constexpr double kDvGoalFraction = 0.03;

CasePlanResult plan_retargeted(const RendezvousCase& c, RetargetPredictor predictor) {
  CasePlanOptions o;
  o.retarget = predictor;
  return plan_case(c, o);
}

// The station-minus-chaser deviation measured at the start is the free drift the chaser was placed from. In plane
// the placement is polar and its inversion exact (rounding: 1e-9 of the largest row); out of plane the chaser sits
// at z off the station's plane, so its radius grows by z² / (2 r) and its in-plane rows by that order.
TEST(rendezvous_Retarget, MeasuredDeviationInvertsThePlacement) {
  for (const auto& file : seed_case_files()) {
    const RendezvousCase c = load_seed_case(file);
    const LinearModel model(0.0);
    const double psi0 = 250.0;
    const detail::Flight flight(c.orbit, 0.0, c.b, model, c.propagation, psi0);
    const DeviationVector expected = model.free_drift_deviation(c.b, psi0);
    const DeviationVector measured = flight.deviation(int(c.b.size()));
    const double scale = expected.cwiseAbs().maxCoeff();
    const double r = c.orbit.semi_major_axis_m;
    const double n = c.orbit.mean_motion_rad_per_s();
    const double z = c.b.size() == kAllRows ? expected[4] / n : 0.0;
    const double out_of_plane = n * z * z / r + 1e-9 * scale;
    for (int i = 0; i < int(c.b.size()); ++i) {
      EXPECT_NEAR(measured[i], expected[i], i < 4 ? out_of_plane : 1e-9 * scale) << file << " row " << i;
    }
    EXPECT_NEAR(flight.psi_of(flight.now_s()), psi0, 1e-9 * psi0) << file;
  }
}

// At the first burn the chaser is exactly where the linear model placed it, so the linear predictor sees what the
// plan leaves of its own equations: the finite-burn plan's residual (≈ 0 when solved; case 3's points cannot carry
// every correction, 3.38 m/s), to the out-of-plane placement term n z² / r (< 0.01 m/s here). A sign or frame error
// in the measured deviation would show the size of B (thousands of m/s in the phase row).
TEST(rendezvous_Retarget, LinearPredictorsFirstResolveIsThePlan) {
  for (const auto& file : seed_case_files()) {
    const CasePlanResult r = plan_retargeted(load_seed_case(file), RetargetPredictor::linear);
    ASSERT_TRUE(r.finite && r.finite->retargeted) << file << ": " << (r.finite ? r.finite->retarget_error : "");
    const RetargetStep& first = r.finite->retargeted->steps.front();
    std::cout << file << ": linear predictor, first re-solve changes the plan by " << first.change_mps << " m/s; "
              << "before the second burn it predicts " << r.finite->retargeted->steps[1].predicted_before_mps
              << " m/s (max row) at rendezvous\n";
    EXPECT_NEAR(first.predicted_before_mps, r.finite->plan->residual.max_abs_mps, 0.01) << file;
  }
}

// `dv_goal`: the 3 % of the plan, asked of the seed cases; a random case reports its Δv only.
void expect_goal(const CasePlanResult& r, const std::string& what, bool dv_goal) {
  ASSERT_TRUE(r.finite && r.finite->flown_corrected && r.finite->retargeted)
      << what << ": " << (r.finite ? r.finite->retarget_error : "no finite plan");
  const RetargetedFlight& f = *r.finite->retargeted;
  const double open_loop_m = r.finite->flown_corrected->propagation.miss_distance_m;
  std::cout << what << ": open-loop miss " << open_loop_m / 1e3 << " km; re-targeted miss " << f.arrival.miss_distance_m
            << " m, relative speed " << f.arrival.relative_speed_mps << " m/s, dv " << f.total_dv_mps << " m/s vs "
            << f.planned_dv_mps << " m/s planned (" << 100.0 * f.dv_increase_fraction() << " %)\n";
  for (const auto& s : f.steps) {
    std::cout << "  burn " << s.burn + 1 << ": predicted " << s.predicted_before_mps << " -> " << s.predicted_after_mps
              << " m/s (max row), change " << s.change_mps << " m/s, " << s.iterations << " iterations\n";
  }
  std::cout << "  B";
  for (int i = 0; i < int(r.b.size()); ++i) std::cout << ' ' << r.b[i];
  std::cout << '\n';
  EXPECT_GT(open_loop_m, 10.0 * kMissGoalM) << what << ": the open loop already meets the goal; nothing is tested";
  EXPECT_LE(f.arrival.miss_distance_m, kMissGoalM) << what;
  EXPECT_LE(f.arrival.relative_speed_mps, kSpeedGoalMps) << what;
  if (dv_goal) {
    EXPECT_LE(std::abs(f.dv_increase_fraction()), kDvGoalFraction) << what;
  }
  EXPECT_GT(f.arrival.min_chaser_altitude_m, 0.0) << what;
  // The flown Δv is the rocket equation's: the integrated F / m of each burn equals its Δv.
  for (std::size_t i = 0; i < f.flown.size(); ++i) EXPECT_NEAR(f.spent_dv_mps[i], f.flown[i].dv_mps, 1e-6 * f.flown[i].dv_mps + 1e-9);
}

TEST(rendezvous_Retarget, FlownPredictorMeetsTheStationOnTheSeedCases) {
  for (const auto& file : seed_case_files()) expect_goal(plan_retargeted(load_seed_case(file), RetargetPredictor::flown), file, true);
}

// Random feasible cases: each seed case's B with every row scaled by a factor in [0.8, 1.2] (the strategy found by
// the same search), fixed seed so a failure reproduces. Their open-loop misses are larger (2 500–5 900 km) and the
// re-solve keeps the least change, not the least Δv, so only the miss goal is asked of them.
TEST(rendezvous_Retarget, FlownPredictorMeetsTheStationOnRandomFeasibleCases) {
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> factor(0.8, 1.2);
  for (const auto& file : seed_case_files()) {
    for (int k = 0; k < 2; ++k) {
      RendezvousCase c = load_seed_case(file);
      for (int i = 0; i < int(c.b.size()); ++i) c.b[i] *= factor(rng);
      expect_goal(plan_retargeted(c, RetargetPredictor::flown), file + " random " + std::to_string(k + 1), false);
    }
  }
}

TEST(rendezvous_Retarget, RejectsBadInputs) {
  const RendezvousCase c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(0.0);
  EXPECT_THROW(fly_retargeted(c.orbit, 0.0, c.b, {}, c.vehicle, model), std::invalid_argument);
  FiniteBurn burn;
  burn.psi_rad = 10.0;
  burn.dv_tnw_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  burn.dv_mps = 1.0;
  burn.mass_before_kg = c.vehicle.mass_kg;
  RetargetOptions bad;
  bad.max_iterations = 0;
  EXPECT_THROW(fly_retargeted(c.orbit, 0.0, c.b, {burn}, c.vehicle, model, {}, bad), std::invalid_argument);
  Vehicle no_thrust = c.vehicle;
  no_thrust.thrust_n = 0.0;
  EXPECT_THROW(fly_retargeted(c.orbit, 0.0, c.b, {burn}, no_thrust, model), std::invalid_argument);
  EXPECT_THROW(retarget_predictor_from("closed"), std::invalid_argument);
  EXPECT_EQ(retarget_predictor_from("linear"), RetargetPredictor::linear);
}

}  // namespace
}  // namespace gnc::rendezvous
