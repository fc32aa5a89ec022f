// CheckpointFile::save() of a ~2 KB state (the actuator sim's size: attitude, rates, a few queued commands),
// fsync never vs always. The directory is $GNC_BENCH_DIR or the system temp dir: fsync cost depends on the
// file system under it (tmpfs: none).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "persist/checkpoint_file.hpp"

namespace {

using namespace gnc::persist;

nlohmann::json state_2kb() {
  nlohmann::json j;
  j["t_s"] = 3348.1000000000004;
  j["q_B_I"] = {0.7071067811865476, 0.0123456789012345, -0.7070000000000001, 0.0001234567890123};
  j["w_B"] = {-0.0011311379021012, 2.2e-7, 0.0010887654321098};
  j["propellant_used_kg"] = 7.151234567890123;
  j["mode"] = "TRACKING";
  nlohmann::json queue = nlohmann::json::array();
  for (int i = 0; i < 6; ++i)
    queue.push_back({{"t_s", 3348.2 + 0.1 * i},
                     {"q_B_I", {0.7071067811865476, 0.0123456789012345, -0.7070000000000001, 0.0001234567890123}},
                     {"w_B", {-0.0011311379021012, 2.2e-7, 0.0010887654321098}},
                     {"wdot_B", {1.2345678901234e-9, -3.3e-10, 0.0}},
                     {"tau_ff_B", {12.345678901234567, -0.9876543210987654, 3.141592653589793}}});
  j["queued"] = queue;
  return j;
}

std::filesystem::path bench_dir() {
  const char* d = std::getenv("GNC_BENCH_DIR");
  return std::filesystem::path(d ? d : std::filesystem::temp_directory_path().string()) /
         ("gnc-bench-persist-" + std::to_string(::getpid()));
}

void save(benchmark::State& state, FsyncPolicy policy) {
  const nlohmann::json s = state_2kb();
  const auto dir = bench_dir();
  CheckpointFile file(dir, "state.ckpt", "gnc-bench", 1, {policy});
  for (auto _ : state) file.save(s);
  state.counters["payload_bytes"] = static_cast<double>(s.dump().size());
  state.counters["fsyncs"] = static_cast<double>(file.fsyncs());
  std::filesystem::remove_all(dir);
}

void BM_CheckpointSaveFsyncNever(benchmark::State& state) { save(state, FsyncPolicy::kNever); }
void BM_CheckpointSaveFsyncAlways(benchmark::State& state) { save(state, FsyncPolicy::kAlways); }

BENCHMARK(BM_CheckpointSaveFsyncNever)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CheckpointSaveFsyncAlways)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
