// Benchmarks of the rendezvous planner on the seed's ATV cases (targets: ≤ 0.5 s each on 2 cores).
#include <benchmark/benchmark.h>

#include <string>

#include "rendezvous/case_file.hpp"
#include "rendezvous/case_planner.hpp"
#include "rendezvous/optimum.hpp"
#include "rendezvous/retarget.hpp"
#include "rendezvous/search.hpp"

namespace {

using namespace gnc::rendezvous;

RendezvousCase seed_case(const std::string& file) {
  return load_case_file(std::string(GNC_TEST_DATA_DIR) + "/rendezvous/" + file);
}

// Search of the case's windows (2° grid) for the minimum F: every combination solved exactly.
void BM_SearchSeedCase(benchmark::State& state, const std::string& file) {
  const auto c = seed_case(file);
  const LinearModel model(case_kappa(c));
  const auto windows = search_windows(c);
  double f = 0.0;
  for (auto _ : state) {
    const auto r = search_min_total_dv(model, windows, c.b);
    f = r.best.strategy.total_dv_mps();
    state.counters["combinations"] = double(r.combinations_evaluated);
    benchmark::DoNotOptimize(f);
  }
  state.counters["F_mps"] = f;
}

// Constrained optimum over the 72 h before rendezvous at a 1° grid (≈ 16 600 points), optionally capped and with
// an altitude floor (km above the equatorial radius; 0: none); the restricted LP on Clp, and on Ipopt (the first
// implementation: the baseline, `_ipopt_lp`).
void BM_OptimumSeedCase(benchmark::State& state, const std::string& file, double cap_mps, double floor_km = 0.0,
                        LpSolver lp_solver = LpSolver::clp) {
  const auto c = seed_case(file);
  const LinearModel model(case_kappa(c));
  const auto grid = optimum_grid(c);
  OptimumOptions o;
  o.components = c.optimum->components.value_or(default_optimum_components(c.mode));
  if (cap_mps > 0.0) o.cap_per_burn_mps = cap_mps;
  if (floor_km > 0.0) o.altitude_floor = altitude_floor_over(c.orbit, floor_km * 1e3);
  o.lp_solver = lp_solver;
  double f = 0.0;
  for (auto _ : state) {
    const auto r = constrained_optimum(model, grid, c.b, o);
    // A floor that cannot be held (455 km for case 2) must be reported as such; anything else must solve.
    const bool expected = floor_km >= 450.0 ? r.status == OptimumStatus::infeasible_altitude : r.solved;
    if (!expected) state.SkipWithError(to_string(r.status));
    f = r.strategy.total_dv_mps();
    state.counters["rounds"] = r.rounds;
    state.counters["ipopt_iterations"] = r.iterations;
    state.counters["altitude_rounds"] = r.altitude_rounds;
    benchmark::DoNotOptimize(f);
  }
  state.counters["F_mps"] = f;
  state.counters["grid_points"] = double(grid.size());
}

// The chosen strategy's finite burns flown to rendezvous: open loop (the baseline, one flight) and re-targeted
// before each burn with the flown predictor (target ≤ 2 s). The plan is made once, outside the timing.
void BM_FlySeedCase(benchmark::State& state, const std::string& file, bool retarget) {
  const auto c = seed_case(file);
  const CasePlanResult plan = plan_case(c, {});
  const LinearModel model(plan.kappa);
  const double u_rdv = c.rendezvous ? c.rendezvous->u_rad : 0.0;
  const auto& burns = plan.finite->plan->burns;
  double miss_m = 0.0, dv = 0.0;
  for (auto _ : state) {
    if (retarget) {
      const RetargetedFlight f = fly_retargeted(c.orbit, u_rdv, c.b, burns, c.vehicle, model, c.propagation);
      miss_m = f.arrival.miss_distance_m;
      dv = f.total_dv_mps;
    } else {
      const FiniteFlightResult f = propagate_finite_burns(c.orbit, u_rdv, c.b, burns, c.vehicle, model, c.propagation);
      miss_m = f.propagation.miss_distance_m;
      dv = 0.0;
      for (double d : f.spent_dv_mps) dv += d;
    }
    benchmark::DoNotOptimize(miss_m);
  }
  state.counters["miss_m"] = miss_m;
  state.counters["dv_mps"] = dv;
}

BENCHMARK_CAPTURE(BM_SearchSeedCase, case1, std::string("atv_case1_coplanar.json"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SearchSeedCase, case2, std::string("atv_case2_coplanar.json"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SearchSeedCase, case3, std::string("atv_case3_noncoplanar.json"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_uncapped, std::string("atv_case2_coplanar.json"), 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_uncapped_ipopt_lp, std::string("atv_case2_coplanar.json"), 0.0, 0.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_cap_75, std::string("atv_case2_coplanar.json"), 75.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_cap_75_ipopt_lp, std::string("atv_case2_coplanar.json"), 75.0, 0.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case1_cap_40, std::string("atv_case1_coplanar.json"), 40.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case1_cap_40_ipopt_lp, std::string("atv_case1_coplanar.json"), 40.0, 0.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case3_noncoplanar_uncapped, std::string("atv_case3_noncoplanar.json"), 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case3_noncoplanar_uncapped_ipopt_lp, std::string("atv_case3_noncoplanar.json"), 0.0, 0.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_floor_200km, std::string("atv_case2_coplanar.json"), 0.0, 200.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_floor_200km_ipopt_lp, std::string("atv_case2_coplanar.json"), 0.0, 200.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_cap_75_floor_200km, std::string("atv_case2_coplanar.json"), 75.0, 200.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_cap_75_floor_200km_ipopt_lp, std::string("atv_case2_coplanar.json"), 75.0, 200.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case3_noncoplanar_floor_200km, std::string("atv_case3_noncoplanar.json"), 0.0,
                  200.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case3_noncoplanar_floor_200km_ipopt_lp, std::string("atv_case3_noncoplanar.json"), 0.0, 200.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_unreachable_floor_455km, std::string("atv_case2_coplanar.json"), 0.0, 455.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimumSeedCase, case2_unreachable_floor_455km_ipopt_lp, std::string("atv_case2_coplanar.json"), 0.0,
                  455.0, LpSolver::ipopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case1_open_loop, std::string("atv_case1_coplanar.json"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case1_retargeted, std::string("atv_case1_coplanar.json"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case2_open_loop, std::string("atv_case2_coplanar.json"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case2_retargeted, std::string("atv_case2_coplanar.json"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case3_open_loop, std::string("atv_case3_noncoplanar.json"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlySeedCase, case3_retargeted, std::string("atv_case3_noncoplanar.json"), true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
