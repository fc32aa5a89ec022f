// Closed-loop steps per second of the actuator simulator's core at 10 Hz with its substeps (RK4 segments
// aligned to the PWM pulse ends, ≤ 0.05 s each), flying the 93-min +XVV → −XVV eigenaxis from orbit noon at
// β = 0. The service graph's target is ≥ 2000 ticks/s overall (issue 3), so the core must be far above it.
#include <benchmark/benchmark.h>

#include <vector>

#include "config/iss_config.hpp"
#include "frames/euler.hpp"
#include "planning/eigenaxis.hpp"
#include "spacecraft/actuator_sim.hpp"

namespace {

using namespace gnc;

constexpr double kDt = 0.1;

struct Scenario {
  spacecraft::SpacecraftModel model;
  ephem::EphemerisModel eph;
  planning::EigenaxisManeuver maneuver;
  std::vector<ephem::EphemerisSnapshot> snapshots;
  std::vector<spacecraft::AttitudeCommand> commands;
};

const Scenario& scenario() {
  static const Scenario s = [] {
    const config::IssConfig cfg = config::load_config(config::default_config_path());
    const auto model = spacecraft::make_spacecraft_model(cfg);
    const auto eph = ephem::EphemerisModel::synthetic_beta(0.0, cfg.orbit);
    planning::EigenaxisRequest req;
    req.q_B_Lf = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
    req.t0_s = eph.next_orbit_noon(0.0);
    planning::EigenaxisManeuver m(req, model, eph);
    Scenario out{model, eph, m, {}, {}};
    const auto ticks = static_cast<int>(std::llround(req.duration_s / kDt));
    for (int k = 0; k < ticks; ++k) {
      const double t = req.t0_s + k * kDt;
      out.snapshots.push_back(eph.at(t));
      out.commands.push_back(planning::to_command(m.at(t)));
    }
    return out;
  }();
  return s;
}

void reset(spacecraft::ActuatorSimCore& sim, const Scenario& s) {
  const planning::ReferencePoint r0 = s.maneuver.at(s.maneuver.t0_s());
  sim.reset(s.maneuver.t0_s(), r0.q_B_I, r0.w_B);
}

// The DDS service's shape: one ephemeris/state snapshot and one attitude/command per tick, the orbit
// propagated across the tick from the snapshot.
void BM_ActuatorSimStepFromSnapshot(benchmark::State& state) {
  const Scenario& s = scenario();
  spacecraft::ActuatorSimCore sim(s.model);
  reset(sim, s);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == s.snapshots.size()) {
      reset(sim, s);
      k = 0;
    }
    benchmark::DoNotOptimize(sim.step(s.snapshots[k], s.commands[k], kDt));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ActuatorSimStepFromSnapshot);

// Offline closed loop (screening, Monte Carlo): the orbit from the ephemeris model at every substep.
void BM_ActuatorSimStepWithEphemerisModel(benchmark::State& state) {
  const Scenario& s = scenario();
  spacecraft::ActuatorSimCore sim(s.model);
  const spacecraft::OrbitSampler orbit_at = spacecraft::orbit_sampler(s.eph);
  reset(sim, s);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == s.snapshots.size()) {
      reset(sim, s);
      k = 0;
    }
    benchmark::DoNotOptimize(sim.step(s.snapshots[k], orbit_at, s.commands[k], kDt));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ActuatorSimStepWithEphemerisModel);

// The whole offline tick: ephemeris snapshot + eigenaxis reference + simulator step; and a full 93-min
// maneuver (55 800 ticks) end to end.
void BM_ClosedLoopTickIncludingReference(benchmark::State& state) {
  const Scenario& s = scenario();
  spacecraft::ActuatorSimCore sim(s.model);
  const spacecraft::OrbitSampler orbit_at = spacecraft::orbit_sampler(s.eph);
  reset(sim, s);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == s.snapshots.size()) {
      reset(sim, s);
      k = 0;
    }
    const double t = s.maneuver.t0_s() + static_cast<double>(k) * kDt;
    benchmark::DoNotOptimize(sim.step(s.eph.at(t), orbit_at, planning::to_command(s.maneuver.at(t)), kDt));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopTickIncludingReference);

void BM_EigenaxisPredictedPropellant(benchmark::State& state) {
  const Scenario& s = scenario();
  for (auto _ : state) benchmark::DoNotOptimize(s.maneuver.predicted_propellant_kg());
}
BENCHMARK(BM_EigenaxisPredictedPropellant)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
