// Finite burns: the rocket equation, the arc-averaged influence against its closed form, the impulsive limit of the
// nonlinear flight, and the seed's motive for splitting (a long first burn loses more than its halves).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "rendezvous/bounds.hpp"
#include "rendezvous/finite_burn.hpp"
#include "rendezvous/propagate.hpp"
#include "rendezvous/solve.hpp"
#include "rendezvous/split.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

TEST(rendezvous_Vehicle, DurationAndDvAreInverseAndMatchMomentumForSmallBurns) {
  const Vehicle v;
  const double c = v.exhaust_velocity_mps();
  for (double dv : {0.01, 1.0, 50.0, 150.0}) {
    const double tau = burn_duration_s(v, v.mass_kg, dv);
    EXPECT_NEAR(dv_for_duration_mps(v, v.mass_kg, tau), dv, 1e-9 * dv);
    // Impulse-momentum at constant mass gives m Δv / F; the mass falling shortens it by the factor
    // (1 − e^{−x}) / x = 1 − x/2 + x²/6 − …, x = Δv / c (alternating series: error below the next term, x³/24).
    const double x = dv / c;
    EXPECT_NEAR(tau / (v.mass_kg * dv / v.thrust_n), 1.0 - x / 2 + x * x / 6, x * x * x / 24 + 1e-15);
  }
  EXPECT_DOUBLE_EQ(burn_duration_s(v, v.mass_kg, 0.0), 0.0);
  EXPECT_THROW(dv_for_duration_mps(v, v.mass_kg, 1e9), std::invalid_argument);
}

TEST(rendezvous_Vehicle, BadFieldsAreNamed) {
  auto message = [](Vehicle v) {
    try {
      validate_vehicle(v);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(Vehicle{}), "");
  EXPECT_NE(message(Vehicle{0.0, 1960.0, 310.0}).find("mass_kg"), std::string::npos);
  EXPECT_NE(message(Vehicle{-5.0, 1960.0, 310.0}).find("mass_kg"), std::string::npos);
  EXPECT_NE(message(Vehicle{20000.0, 0.0, 310.0}).find("thrust_n"), std::string::npos);
  EXPECT_NE(message(Vehicle{20000.0, 1960.0, 20.0}).find("isp_s"), std::string::npos);
  EXPECT_NE(message(Vehicle{20000.0, 1960.0, 5000.0}).find("isp_s"), std::string::npos);
  EXPECT_NE(message(Vehicle{20000.0, 1960.0, NAN}).find("isp_s"), std::string::npos);
}

// κ = 0, one tangential burn: averaging cos ψ and sin ψ over an arc θ centred on ψ₀ multiplies them by
// sinc(θ/2); the secular −3ψ takes the arc's mean ψ₀. The thrust's weight F / m(t) varies by x = Δv / c over the
// burn, which moves the weighted mean by at most x θ / 12 ≤ 1e-3 rad here: the tolerance.
TEST(rendezvous_FiniteBurn, ArcAveragedColumnIsTheSmearedImpulse) {
  const LinearModel model(0.0);
  const Vehicle v;
  const double n = 0.00113;
  const double psi0 = 7.0;
  const Strategy s{{{psi0, 90.0, 0.0, 0.0}}};
  const auto burns = burn_schedule(s, v, n);
  ASSERT_EQ(burns.size(), 1u);
  const double theta = burns[0].arc_rad();
  EXPECT_NEAR(theta, n * burn_duration_s(v, v.mass_kg, 90.0), 1e-12);
  EXPECT_NEAR(0.5 * (burns[0].start_psi_rad + burns[0].end_psi_rad), psi0, 1e-12);
  const double sinc = std::sin(theta / 2) / (theta / 2);
  const auto col = finite_influence(model, Axis::tangential, burns[0], v, n);
  const double tol = 90.0 / v.exhaust_velocity_mps() * theta / 12.0 * 4.0;
  EXPECT_NEAR(col[0], 2.0 * (1.0 - std::cos(psi0) * sinc), tol);
  EXPECT_NEAR(col[1], 2.0 * std::sin(psi0) * sinc, tol);
  EXPECT_NEAR(col[2], 2.0 * std::cos(psi0) * sinc - 1.0, tol);
  EXPECT_NEAR(col[3], 4.0 * std::sin(psi0) * sinc - 3.0 * psi0, 3.0 * tol);
  std::cout << "  90 m/s burn: arc " << theta * 180 / M_PI << " deg, sinc(arc/2) " << sinc << "\n";
}

TEST(rendezvous_FiniteBurn, ABurnThatWouldPassRendezvousEndsThere) {
  const Vehicle v;
  const double n = 0.00113;
  const auto burns = burn_schedule(Strategy{{{0.05, 20.0, 0.0, 0.0}}}, v, n);
  ASSERT_EQ(burns.size(), 1u);
  EXPECT_TRUE(burns[0].ends_at_rendezvous);
  EXPECT_DOUBLE_EQ(burns[0].end_psi_rad, 0.0);
  EXPECT_NEAR(burns[0].start_psi_rad, n * burns[0].duration_s, 1e-15);
}

TEST(rendezvous_FiniteBurn, OverlappingBurnsAreRefusedWithTheirNumbers) {
  const Vehicle v;
  const Strategy s{{{3.0, 90.0, 0.0, 0.0}, {2.9, 5.0, 0.0, 0.0}}};  // 90 m/s lasts ≈ 60° of arc: overlaps 0.1 rad later
  try {
    burn_schedule(s, v, 0.00113);
    FAIL() << "overlapping burns accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("burns 1 and 2 overlap"), std::string::npos) << e.what();
  }
}

// Two impulses 1° apart (an optimum's neighbouring grid points) are one burn: merged at their Δv-weighted time-to-go
// with their components summed; a zero impulse is no burn; a burn far from both stays apart.
TEST(rendezvous_FiniteBurn, OverlappingImpulsesMergeIntoOneBurn) {
  const Vehicle v;
  const double deg = M_PI / 180.0;
  const Strategy s{{{100.0, 30.0, 0.0, 0.0}, {100.0 - deg, 10.0, 0.0, 0.0}, {80.0, 0.0, 0.0, 0.0}, {50.0, -5.0, 0.0, 0.0}}};
  const auto m = merge_overlapping_impulses(s, v, 0.00113);
  ASSERT_EQ(m.strategy.maneuvers.size(), 2u);
  EXPECT_NEAR(m.strategy.maneuvers[0].t_mps, 40.0, 1e-12);
  EXPECT_NEAR(m.strategy.maneuvers[0].psi_rad, (30.0 * 100.0 + 10.0 * (100.0 - deg)) / 40.0, 1e-12);
  EXPECT_EQ(m.sources[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(m.sources[1], (std::vector<int>{3}));
  EXPECT_NO_THROW(burn_schedule(m.strategy, v, 0.00113));
}

// The corrected burns satisfy the finite-arc equations; a finite burn is a continuum of impulses along one
// direction with the same total |Δv|, so the corrected strategy obeys the lower bound of every impulsive strategy.
TEST(rendezvous_FiniteBurn, CorrectedBurnsSolveTheFiniteEquationsAboveTheLowerBound) {
  for (const auto& file : test::seed_case_files()) {
    const auto c = load_seed_case(file);
    const LinearModel model(case_kappa(c));
    const double n = c.orbit.mean_motion_rad_per_s();
    const auto s = solve_strategy(model, c.points, c.b);
    const auto plan = plan_finite_burns(model, s.strategy, c.b, c.vehicle, n);
    std::cout << "  " << file << ": impulsive F " << plan.impulsive.total_dv_mps() << " m/s, finite "
              << plan.corrected.total_dv_mps() << " m/s (loss " << plan.loss_mps() << "), first burn "
              << plan.burns.front().duration_s << " s, " << plan.burns.front().arc_rad() * 180 / M_PI << " deg, "
              << plan.iterations << " iterations, uncorrected residual " << plan.impulsive_residual.max_abs_mps
              << " m/s\n";
    EXPECT_TRUE(plan.solved);
    EXPECT_LT(plan.residual.relative, 1e-9);
    EXPECT_GT(plan.impulsive_residual.max_abs_mps, 1e3 * plan.residual.max_abs_mps);
    EXPECT_GE(plan.corrected.total_dv_mps(), lower_bound(c.b).total_mps - 1e-6);
    EXPECT_LT(plan.iterations, 50);
    // Mass bookkeeping: each burn starts from the mass the previous one left.
    for (std::size_t i = 1; i < plan.burns.size(); ++i) {
      EXPECT_DOUBLE_EQ(plan.burns[i].mass_before_kg, plan.burns[i - 1].mass_after_kg);
    }
  }
}

// The seed's motive (seed 002: ATV's first burns last "about half an orbital period"): splitting the first
// maneuver halves its duration, and since the smearing loss grows with the arc (1 − sinc(θ/2) ≈ θ²/24 of the
// periodic part), the split's finite-burn loss is smaller than the 4-impulse strategy's.
TEST(rendezvous_FiniteBurn, SplittingTheFirstBurnHalvesItAndCutsTheLoss) {
  for (const char* file : {"atv_case1_coplanar.json", "atv_case2_coplanar.json"}) {
    const auto c = load_seed_case(file);
    const LinearModel model(case_kappa(c));
    const double n = c.orbit.mean_motion_rad_per_s();
    const auto four = plan_finite_burns(model, solve_strategy(model, c.points, c.b).strategy, c.b, c.vehicle, n);
    const auto split = split_first_maneuver(model, c.points, c.b, {0.5, WeightForm::uniform});
    const auto five = plan_finite_burns(model, split.strategy, c.b, c.vehicle, n);
    double longest_split = 0.0;
    for (const auto& b : five.burns) longest_split = std::max(longest_split, b.duration_s);
    std::cout << "  " << file << ": first burn " << four.burns.front().duration_s << " s (loss "
              << four.loss_mps() << " m/s) vs split longest " << longest_split << " s (loss " << five.loss_mps()
              << " m/s)\n";
    EXPECT_LT(longest_split, 0.6 * four.burns.front().duration_s);
    EXPECT_GT(four.loss_mps(), 0.0);
    EXPECT_LT(five.loss_mps(), four.loss_mps());
  }
}

// As the thrust grows the burns shrink to impulses: the finite flight's arrival converges on the impulsive one.
// A burn centred on the impulse cancels the first-order effect of its duration, so the difference falls faster than
// τ (checked: more than 10× per 10× thrust; τ² would give 100×, the falling mass leaves a part in τ).
TEST(rendezvous_FiniteFlight, ShortBurnsConvergeOnTheImpulsiveFlight) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(case_kappa(c));
  const double n = c.orbit.mean_motion_rad_per_s();
  const auto s = solve_strategy(model, c.points, c.b).strategy;
  const auto impulsive = propagate_strategy(c.orbit, c.rendezvous->u_rad, c.b, s, model, c.propagation);
  double previous = 0.0;
  for (double scale : {1.0, 10.0, 100.0}) {
    Vehicle v = c.vehicle;
    v.thrust_n *= scale;
    const auto burns = burn_schedule(s, v, n);
    const auto f = propagate_finite_burns(c.orbit, c.rendezvous->u_rad, c.b, burns, v, model, c.propagation);
    const double diff = (f.propagation.miss_rtn_m - impulsive.miss_rtn_m).norm();
    std::cout << "  thrust x" << scale << ": first burn " << burns.front().duration_s << " s, arrival differs by "
              << diff << " m\n";
    // The integrated Δv of each burn is the rocket equation's, and so is the final mass.
    for (std::size_t i = 0; i < burns.size(); ++i) {
      EXPECT_NEAR(f.spent_dv_mps[i], burns[i].dv_mps, 1e-9 * burns[i].dv_mps + 1e-12);
    }
    EXPECT_NEAR(f.final_mass_kg, burns.back().mass_after_kg, 1e-9 * v.mass_kg);
    if (previous > 0.0) {
      EXPECT_LT(diff, previous / 10.0);
    }
    previous = diff;
  }
}

// Flown nonlinearly, the corrected burns arrive where the impulses do, and the impulses' Δv simply stretched into
// burns does not. At full
// scale the seed cases' open-loop miss (~10³ km, second order in B) hides both; so B is scaled by ε = 10⁻³ and the
// thrust with it, which keeps the burns' durations and arcs (hundreds of seconds, tens of degrees). The linear theory's error then falls as ε² (≈ 2 m),
// the stretched burns' linear residual only as ε: the corrected burns' arrival must be far closer. Two-body
// gravity and κ = 0, where the linear model is the exact first-order theory (with J2 the fitted κ leaves a
// first-order model error, ~1 km at this scale).
TEST(rendezvous_FiniteFlight, CorrectedBurnsArriveWhereStretchedImpulsesMiss) {
  constexpr double eps = 1e-3;
  for (const auto& file : test::seed_case_files()) {
    auto c = load_seed_case(file);
    c.propagation.j2 = false;
    const LinearModel model(0.0);
    const double n = c.orbit.mean_motion_rad_per_s();
    const DeviationVector b = eps * c.b;
    Vehicle v = c.vehicle;
    v.thrust_n *= 3.0 * eps;  // κ = 0's strategies carry more Δv: a third of the durations keeps the burns apart
    const auto s = solve_strategy(model, c.points, b).strategy;
    const auto plan = plan_finite_burns(model, s, b, v, n);
    const double u = c.rendezvous->u_rad;
    const auto impulsive = propagate_strategy(c.orbit, u, b, s, model, c.propagation);
    const auto stretched = propagate_finite_burns(c.orbit, u, b, plan.impulsive_burns, v, model, c.propagation);
    const auto corrected = propagate_finite_burns(c.orbit, u, b, plan.burns, v, model, c.propagation);
    const double d_stretched = (stretched.propagation.miss_rtn_m - impulsive.miss_rtn_m).norm();
    const double d_corrected = (corrected.propagation.miss_rtn_m - impulsive.miss_rtn_m).norm();
    std::cout << "  " << file << " x" << eps << ": first burn " << plan.burns.front().duration_s << " s; miss impulsive "
              << impulsive.miss_distance_m << " m; stretched burns arrive " << d_stretched
              << " m from the impulses' arrival, corrected burns " << d_corrected << " m\n";
    EXPECT_LT(d_corrected, 0.1 * d_stretched);
  }
}

}  // namespace
}  // namespace gnc::rendezvous
