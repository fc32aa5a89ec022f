// The restricted LP on Clp against the first implementation on Ipopt: the same grid problem, so the same optimum.
// Coplanar (T only) the optimum is a vertex of one LP and both reach it: F equal to 1e-6 m/s. Non-coplanar the
// Euclidean phase (Ipopt, smoothed cone, pricing tolerance 1e-5 of the unit price) finishes from the LP's support,
// so both meet within that tolerance of F (they agree to ~1e-6 relative here), unless the phase did not finish
// after one of them.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "rendezvous/optimum.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

struct Variant {
  std::string name;
  std::optional<double> cap_per_burn_mps;
  std::optional<double> cap_per_revolution_mps;
  std::optional<double> floor_m;
};

TEST(rendezvous_OptimumSolvers, ClpAndIpoptReachTheSameOptimum) {
  const std::vector<Variant> variants{{"uncapped", {}, {}, {}},
                                      {"cap 75 m/s per burn", 75.0, {}, {}},
                                      {"cap 120 m/s per revolution", {}, 120.0, {}},
                                      {"floor 200 km", {}, {}, 200e3},
                                      {"cap 75 m/s, floor 200 km", 75.0, {}, 200e3}};
  for (const auto& file : test::seed_case_files()) {
    const RendezvousCase c = load_seed_case(file);
    const LinearModel model(case_kappa(c));
    const auto grid = optimum_grid(c);
    for (const auto& v : variants) {
      OptimumOptions o;
      o.components = c.optimum->components.value_or(default_optimum_components(c.mode));
      o.cap_per_burn_mps = v.cap_per_burn_mps;
      o.cap_per_revolution_mps = v.cap_per_revolution_mps;
      if (v.floor_m) o.altitude_floor = altitude_floor_over(c.orbit, *v.floor_m);
      o.lp_solver = LpSolver::clp;
      const OptimumResult clp = constrained_optimum(model, grid, c.b, o);
      o.lp_solver = LpSolver::ipopt;
      const OptimumResult ipopt = constrained_optimum(model, grid, c.b, o);
      std::cout.precision(10);
      std::cout << file << ", " << v.name << ": Clp " << to_string(clp.status) << " F " << clp.strategy.total_dv_mps()
                << " m/s (" << clp.rounds << " rounds" << (clp.lp_directions_only ? ", LP directions only" : "") << "), Ipopt " << to_string(ipopt.status) << " F "
                << ipopt.strategy.total_dv_mps() << " m/s (" << ipopt.rounds << " rounds" << (ipopt.lp_directions_only ? ", LP directions only" : "") << ")\n";
      ASSERT_EQ(clp.status, ipopt.status) << file << ", " << v.name;
      if (!clp.solved) continue;
      const double f = ipopt.strategy.total_dv_mps();
      const double tolerance = o.components.count() == 1 ? 1e-6 : 1e-5 * f;
      if (ipopt.lp_directions_only) {
        // The Euclidean phase did not finish after the interior-point LP (case 3 with a revolution cap): its
        // strategy is only optimal over the directions generated; from Clp's vertex it finishes, and does better.
        EXPECT_FALSE(clp.lp_directions_only) << file << ", " << v.name;
        EXPECT_LE(clp.strategy.total_dv_mps(), f + tolerance) << file << ", " << v.name;
      } else {
        EXPECT_NEAR(clp.strategy.total_dv_mps(), f, tolerance) << file << ", " << v.name;
      }
      EXPECT_LE(clp.residual.relative, 1e-6) << file << ", " << v.name;
    }
  }
}

}  // namespace
}  // namespace gnc::rendezvous
