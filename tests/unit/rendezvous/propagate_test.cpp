// Validation by nonlinear propagation: the integrator, the second-order agreement with the linear model, and
// the open-loop miss of the seed strategies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "rendezvous/propagate.hpp"
#include "rendezvous/solve.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

TEST(rendezvous_Propagation, Rk4KeepsACircularOrbitOverADay) {
  const auto orbit = orbit_from_altitude(460e3, 51.6 * M_PI / 180.0);
  OrbitalState s = circular_state(orbit, 0.3);
  const double period = 2.0 * M_PI / orbit.mean_motion_rad_per_s();
  const int steps = int(std::ceil(period / 10.0));
  const double h = period / steps;
  for (int revs = 0; revs < 15; ++revs) {
    for (int k = 0; k < steps; ++k) s = rk4_step(s, h, orbit.earth, false);
  }
  // After whole periods a Keplerian circular orbit returns to its start (RK4 at 10 s: error ≪ 1 m/rev).
  EXPECT_LT((s.head<3>() - circular_state(orbit, 0.3).head<3>()).norm(), 15.0);
  const double energy = s.tail<3>().squaredNorm() / 2 - orbit.earth.mu_m3_per_s2 / s.head<3>().norm();
  EXPECT_NEAR(energy, -orbit.earth.mu_m3_per_s2 / (2 * orbit.semi_major_axis_m), 1e-9 * std::abs(energy));
}

// With κ = 0 and two-body gravity the linear model is the first-order expansion of the propagation, so the
// miss of a linearly exact strategy is second order: scaling B (and so the strategy) by ε scales the miss by
// ε². The seed case's miss at full scale is ~ 10² km; at ε = 0.1 and 0.01 it must fall by ≈ 100 each time.
TEST(rendezvous_Propagation, MissIsSecondOrderInTheDeviation) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(0.0);
  PropagationOptions opt;
  opt.j2 = false;
  double previous = 0.0;
  double previous_speed = 0.0;
  for (double eps : {1.0, 0.1, 0.01}) {
    const DeviationVector b = eps * c.b;
    const auto s = solve_strategy(model, c.points, b);
    const auto r = propagate_strategy(c.orbit, c.rendezvous->u_rad, b, s.strategy, model, opt);
    std::cout << "  eps " << eps << ": miss " << r.miss_distance_m << " m, relative speed " << r.relative_speed_mps
              << " m/s inertial, " << r.relative_speed_local_mps << " m/s local\n";
    if (previous > 0.0) {
      EXPECT_GT(r.miss_distance_m, previous / 200.0);
      EXPECT_LT(r.miss_distance_m, previous / 50.0);
      EXPECT_GT(r.relative_speed_local_mps, previous_speed / 200.0);
      EXPECT_LT(r.relative_speed_local_mps, previous_speed / 50.0);
    }
    previous = r.miss_distance_m;
    previous_speed = r.relative_speed_local_mps;
  }
}

// The seed strategies, propagated with J2: the miss and relative speed are reported and bounded by the linear
// theory's order,
// 3 ε |Δτ| with ε = max(e, |Δa|/a) of the chaser's initial relative orbit and |Δτ| = |B₄|/n the along-track
// distance the strategy corrects (the constant 3 covers the second-order coefficients of vis-viva).
TEST(rendezvous_Propagation, SeedStrategiesMissWithinTheLinearTheorysOrder) {
  for (const auto& file : test::seed_case_files()) {
    const auto c = load_seed_case(file);
    const LinearModel model(case_kappa(c));
    const auto s = solve_strategy(model, c.points, c.b);
    const auto r = propagate_strategy(c.orbit, c.rendezvous->u_rad, c.b, s.strategy, model, c.propagation);
    const double v = c.orbit.speed_mps();
    const double eps = std::max(std::hypot(c.b[0] + 2 * c.b[2], c.b[1]) / v, 2.0 * std::abs(c.b[0] + c.b[2]) / v);
    const double along = std::abs(c.b[3]) / c.orbit.mean_motion_rad_per_s();
    std::cout << "  " << file << ": miss " << r.miss_distance_m / 1e3 << " km (rtn " << r.miss_rtn_m.transpose() / 1e3
              << " km), relative speed " << r.relative_speed_mps << " m/s, bound " << 3 * eps * along / 1e3
              << " km, local relative speed " << r.relative_speed_local_mps << " m/s (bound " << 3 * eps * s.strategy.total_dv_mps()
              << "), eps " << eps << ", initial phase " << r.initial_phase_rad * 180 / M_PI << " deg, min altitude "
              << r.min_chaser_altitude_m / 1e3 << " km\n";
    EXPECT_TRUE(std::isfinite(r.miss_distance_m));
    EXPECT_LT(r.miss_distance_m, 3.0 * eps * along);
    // Velocities in each body's local frame (the model's ΔV_r, ΔV_τ, ΔV_z; the inertial difference is mostly
    // the frame's rotation over the miss, v · miss / r): each impulse acts on an orbit that is off the
    // reference by O(ε), so its linear effect is wrong by O(ε |Δv|); the same constant 3 over F.
    EXPECT_LT(r.relative_speed_local_mps, 3.0 * eps * s.strategy.total_dv_mps());
    EXPECT_NEAR(r.relative_speed_mps, c.orbit.speed_mps() * r.miss_distance_m / c.orbit.semi_major_axis_m,
                0.2 * r.relative_speed_mps);
    EXPECT_LT(r.start_time_s, 0.0);
    // The implied initial phase (chaser behind) is near the seed's stated phasing (30.7° case 1, 29.5° cases
    // 2–3). A sanity band, not a derived bound: ±10° is a third of the phase, ≈ 6ε at the cases' ε ≤ 0.052 (the
    // linear theory's O(ε) relative error with twice the constant 3 used above); measured 28.3°, 28.9°, 25.2°.
    EXPECT_LT(r.initial_phase_rad, -20.0 * M_PI / 180.0);
    EXPECT_GT(r.initial_phase_rad, -40.0 * M_PI / 180.0);
  }
}

TEST(rendezvous_Propagation, RejectsBadInputs) {
  const auto c = load_seed_case("atv_case1_coplanar.json");
  const LinearModel model(0.0);
  EXPECT_THROW(propagate_strategy(c.orbit, 0.0, c.b, Strategy{}, model), std::invalid_argument);
  const Strategy s{{{1.0, 1.0, 0.0, 0.0}}};
  PropagationOptions bad;
  bad.max_step_s = 0.0;
  EXPECT_THROW(propagate_strategy(c.orbit, 0.0, c.b, s, model, bad), std::invalid_argument);
  EXPECT_THROW(propagate_strategy(c.orbit, 0.0, DeviationVector::Ones(3), s, model), std::invalid_argument);
  const Strategy negative{{{-1.0, 1.0, 0.0, 0.0}}};
  EXPECT_THROW(propagate_strategy(c.orbit, 0.0, c.b, negative, model), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
