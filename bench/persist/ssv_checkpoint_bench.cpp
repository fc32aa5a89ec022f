// The thermal monitor's heaviest checkpoint: the SSV monitor with a full 20-min window at 10 Hz and its dwell
// accumulators, snapshot + save (fsync never), as JSON text and as CBOR. It runs about once per wall second.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "persist/checkpoint_file.hpp"
#include "thermal/ssv_monitor_snapshot.hpp"

namespace {

using namespace gnc;

// 21 min of a slow tumble at 10 Hz, sunlit throughout: the window is full.
const thermal::SsvMonitor& full_monitor() {
  static const thermal::SsvMonitor m = [] {
    thermal::SsvMonitor out;
    math::Quat q = math::Quat(0.3, -0.5, 0.2, 0.8).normalized();
    const math::Vec3 w = math::deg_to_rad(1.6 / 60.0) * math::Vec3(0.2, 1.0, -0.4).normalized();
    const math::Vec3 sun_I = math::Vec3(0.6, -0.7, 0.4).normalized();
    for (int k = 0; k < 12600; ++k) {
      out.push({static_cast<double>(k) / 10.0, (q.conjugate() * sun_I).normalized(), true});
      q = math::propagate_constant_rate(q, w, 0.1);
    }
    return out;
  }();
  return m;
}

void save_snapshot(benchmark::State& state, persist::PayloadEncoding encoding) {
  const thermal::SsvMonitor& m = full_monitor();
  const auto dir = std::filesystem::temp_directory_path() / ("gnc-bench-ssv-" + std::to_string(::getpid()));
  persist::CheckpointFile file(dir, "ssv.ckpt", "gnc-bench", 1, {persist::FsyncPolicy::kNever, 1.0, encoding});
  for (auto _ : state) file.save(thermal::snapshot(m));
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(file.path()));
  std::filesystem::remove_all(dir);
}

void BM_SsvMonitorCheckpointJson(benchmark::State& state) { save_snapshot(state, persist::PayloadEncoding::kJsonText); }
void BM_SsvMonitorCheckpointCbor(benchmark::State& state) { save_snapshot(state, persist::PayloadEncoding::kCbor); }

BENCHMARK(BM_SsvMonitorCheckpointJson)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SsvMonitorCheckpointCbor)->Unit(benchmark::kMillisecond);

}  // namespace
