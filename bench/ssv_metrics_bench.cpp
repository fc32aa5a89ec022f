// SSV metrics over a beta sweep's worth of trajectories: 31 betas (−75°…75° by 5°) × 1116 samples (93 min at
// 5 s), both metrics; a 180° yaw at constant rate relative to LVLH from orbit noon (an eigenaxis-like path).
// Target: ≤ 1 s for all 31 on the 2-core machine.
#include <benchmark/benchmark.h>

#include "ephemeris/ephemeris_model.hpp"
#include "thermal/ssv_batch.hpp"
#include "thermal/ssv_stream.hpp"
#include "trajectory/kinematic.hpp"
#include "trajectory/sun_samples.hpp"

namespace {

using namespace gnc;

const std::vector<std::vector<thermal::SunSample>>& sweep() {
  static const auto data = [] {
    std::vector<std::vector<thermal::SunSample>> out;
    const double duration_s = 93.0 * 60.0, dt_s = 5.0;
    const auto profile = trajectory::constant_rate_rotation(math::Quat::Identity(), math::Vec3::UnitZ(), math::kPi / duration_s, 0.0);
    for (int b = -75; b <= 75; b += 5) {
      const auto model = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(b));
      auto samples = trajectory::sun_samples(trajectory::sample_profile(model, profile, 0.0, duration_s - dt_s, dt_s));
      out.push_back(std::move(samples));
    }
    return out;
  }();
  return data;
}

void BM_SsvBatchBetaSweep(benchmark::State& state) {
  const auto& data = sweep();
  thermal::DirectionGrid::standard();
  for (auto _ : state) {
    for (const auto& samples : data) benchmark::DoNotOptimize(thermal::evaluate_ssv(samples));
  }
  state.counters["trajectories"] = static_cast<double>(data.size());
  state.counters["samples_each"] = static_cast<double>(data.front().size());
}
BENCHMARK(BM_SsvBatchBetaSweep)->Unit(benchmark::kMillisecond);

void BM_SsvStreamingBetaSweep(benchmark::State& state) {
  const auto& data = sweep();
  thermal::SsvMonitor monitor;
  for (auto _ : state) {
    for (const auto& samples : data) {
      monitor.reset();
      for (const auto& s : samples) benchmark::DoNotOptimize(monitor.push(s));
      benchmark::DoNotOptimize(monitor.report());
    }
  }
}
BENCHMARK(BM_SsvStreamingBetaSweep)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
