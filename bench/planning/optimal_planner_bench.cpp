// OPM/TCOPM solve times (issue 5 targets, 2 cores, default envelope): OPM 93-min +XVV → −XVV with all its starts
// ≤ 2 s; TCOPM ≤ 5 s; warm re-plan ≤ 0.5 s.
#include <benchmark/benchmark.h>

#include "config/iss_config.hpp"
#include "frames/euler.hpp"
#include "planning/optimal/planner.hpp"

using namespace gnc;
using namespace gnc::planning::optimal;

namespace {

struct Setup {
  config::IssConfig cfg = config::load_config(config::default_config_path());
  spacecraft::SpacecraftModel model = spacecraft::make_spacecraft_model(cfg);
};

PlanRequest yaw_flip(Algorithm a) {
  PlanRequest rq;
  rq.algorithm = a;
  rq.q_B_L0 = math::Quat::Identity();
  rq.q_B_Lf = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
  return rq;
}

void BM_OpmAllStarts(benchmark::State& state) {
  const Setup s;
  const auto eph = ephem::EphemerisModel::synthetic_beta(0.0, s.cfg.orbit);
  const PlanRequest rq = yaw_flip(Algorithm::kOpm);
  PlanResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = plan(rq, s.model, eph));
  state.counters["propellant_kg"] = r.propellant_kg;
  state.counters["starts"] = r.starts;
  state.counters["agreed"] = r.starts_agreed;
  state.counters["iterations"] = r.iterations;
}
BENCHMARK(BM_OpmAllStarts)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_Tcopm(benchmark::State& state) {
  const Setup s;
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(static_cast<double>(state.range(0))), s.cfg.orbit);
  const PlanRequest rq = yaw_flip(Algorithm::kTcopm);
  PlanResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = plan(rq, s.model, eph));
  state.counters["propellant_kg"] = r.propellant_kg;
  state.counters["opm_kg"] = r.thermal ? r.thermal->opm_propellant_kg : 0.0;
  state.counters["iterations"] = r.iterations;
  state.counters["ratio_to_opm"] = r.thermal && r.thermal->opm_propellant_kg > 0 ? r.propellant_kg / r.thermal->opm_propellant_kg : 0.0;
  state.counters["continuation_solves"] = r.thermal ? r.thermal->continuation_solves : 0;
}
BENCHMARK(BM_Tcopm)->Arg(0)->Arg(-75)->Arg(75)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_WarmReplan(benchmark::State& state) {
  const Setup s;
  const auto eph = ephem::EphemerisModel::synthetic_beta(0.0, s.cfg.orbit);
  PlanRequest rq = yaw_flip(Algorithm::kOpm);
  const PlanResult first = plan(rq, s.model, eph);
  rq.start = {StartTime::Kind::kAt, first.plan->t0_s() + 30.0};
  PlanResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = replan(rq, s.model, eph, first.warm_start));
  state.counters["iterations"] = r.iterations;
  state.counters["propellant_kg"] = r.propellant_kg;
}
BENCHMARK(BM_WarmReplan)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
