// Snapshot of the streaming SSV monitor: a monitor restored from it (through the JSON text) continues
// bit-identically — completed windows, rate summary, dwell — and malformed snapshots are refused.
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cstdio>
#include <random>

#include "thermal/ssv_monitor_snapshot.hpp"

using namespace gnc;
using namespace gnc::thermal;
using nlohmann::json;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// 10 Hz samples (t = k / 10, as the lockstep ticks) of a slowly tumbling body: its rate random-walks around
// the 1.67 deg/min threshold (violating and passing windows), with an eclipse from 28 to 36 min (undefined
// windows, sunlit runs in the window).
std::vector<SunSample> tumbling_10hz(int count) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<SunSample> out;
  math::Quat q = math::Quat(0.3, -0.5, 0.2, 0.8).normalized();
  math::Vec3 w = math::deg_to_rad(1.6 / 60.0) * math::Vec3(0.2, 1.0, -0.4).normalized();
  const math::Vec3 sun_I = math::Vec3(0.6, -0.7, 0.4).normalized();
  for (int k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / 10.0;
    const bool sunlit = !(t >= 28.0 * 60.0 && t < 36.0 * 60.0);
    out.push_back({t, (q.conjugate() * sun_I).normalized(), sunlit});
    w += math::deg_to_rad(0.003 / 60.0) * math::Vec3(g(rng), g(rng), g(rng));
    q = math::propagate_constant_rate(q, w, 0.1);
  }
  return out;
}

const std::vector<SunSample>& samples() {
  static const auto s = tumbling_10hz(27600);  // 46 min
  return s;
}

void expect_same_completed(const std::vector<SsvMonitor::Completed>& a, const std::vector<SsvMonitor::Completed>& b, int k) {
  ASSERT_EQ(a.size(), b.size()) << k;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_bits(a[i].t_start_s, b[i].t_start_s)) << k;
    ASSERT_EQ(a[i].avg_rate_deg_per_min.has_value(), b[i].avg_rate_deg_per_min.has_value()) << k;
    if (a[i].avg_rate_deg_per_min) {
      EXPECT_TRUE(same_bits(*a[i].avg_rate_deg_per_min, *b[i].avg_rate_deg_per_min)) << k;
    }
  }
}

void expect_same_report(const SsvReport& a, const SsvReport& b) {
  EXPECT_EQ(a.sunlit_windows, b.sunlit_windows);
  ASSERT_EQ(a.min_forward_avg_rate_deg_per_min.has_value(), b.min_forward_avg_rate_deg_per_min.has_value());
  if (a.min_forward_avg_rate_deg_per_min) {
    EXPECT_TRUE(same_bits(*a.min_forward_avg_rate_deg_per_min, *b.min_forward_avg_rate_deg_per_min));
    EXPECT_TRUE(same_bits(*a.min_forward_avg_t_start_s, *b.min_forward_avg_t_start_s));
  }
  EXPECT_EQ(a.rate_ssv, b.rate_ssv);
  ASSERT_EQ(a.ssv_windows.size(), b.ssv_windows.size());
  for (std::size_t i = 0; i < a.ssv_windows.size(); ++i) {
    EXPECT_TRUE(same_bits(a.ssv_windows[i].t_start_s, b.ssv_windows[i].t_start_s));
    EXPECT_TRUE(same_bits(a.ssv_windows[i].t_end_s, b.ssv_windows[i].t_end_s));
    EXPECT_TRUE(same_bits(a.ssv_windows[i].t_worst_s, b.ssv_windows[i].t_worst_s));
    EXPECT_TRUE(same_bits(a.ssv_windows[i].min_avg_rate_deg_per_min, b.ssv_windows[i].min_avg_rate_deg_per_min));
  }
  EXPECT_TRUE(same_bits(a.max_cone_dwell_min, b.max_cone_dwell_min));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(a.max_cone_dwell_dir_B[i], b.max_cone_dwell_dir_B[i]));
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(same_bits(a.axis_dwell_min[i], b.axis_dwell_min[i]));
  EXPECT_EQ(a.dwell_ssv, b.dwell_ssv);
}

// Pushes samples [from, to) into both monitors, requiring identical outputs at every sample.
void run_both(SsvMonitor& a, SsvMonitor& b, int from, int to) {
  for (int k = from; k < to; ++k) {
    expect_same_completed(a.push(samples()[k]), b.push(samples()[k]), k);
    ASSERT_EQ(a.last_sun_rate_deg_per_min().has_value(), b.last_sun_rate_deg_per_min().has_value()) << k;
    if (a.last_sun_rate_deg_per_min()) {
      ASSERT_TRUE(same_bits(*a.last_sun_rate_deg_per_min(), *b.last_sun_rate_deg_per_min())) << k;
    }
    if (k % 600 == 0) {
      ASSERT_TRUE(same_bits(a.max_cone_dwell_min(), b.max_cone_dwell_min())) << k;
    }
  }
}

}  // namespace

TEST(SsvMonitorSnapshot, RestoredMonitorContinuesBitIdentically) {
  // Snapshots with a full sunlit window (20 min), inside the eclipse (window with dark samples) and after it.
  for (int n : {12000, 18000, 23000}) {
    SsvMonitor original;
    for (int k = 0; k < n; ++k) original.push(samples()[k]);
    SsvMonitor restored;
    restore(restored, json::parse(snapshot(original).dump()));
    EXPECT_EQ(restored.samples_seen(), original.samples_seen());
    expect_same_report(restored.report(), original.report());
    run_both(original, restored, n, std::min<int>(n + 4000, static_cast<int>(samples().size())));
    expect_same_report(restored.report(), original.report());
    EXPECT_EQ(snapshot(restored), snapshot(original)) << n;
  }
  // The run exercises what it should: violating and passing windows, undefined windows, dwell.
  SsvMonitor full;
  std::size_t undefined = 0;
  for (const auto& s : samples())
    for (const auto& c : full.push(s)) undefined += !c.avg_rate_deg_per_min;
  const SsvReport r = full.report();
  std::printf("[ measured ] test trajectory: %zu defined windows, %zu violating runs, min average %.3f deg/min, "
              "%zu undefined, max dwell %.1f min\n", r.sunlit_windows, r.ssv_windows.size(),
              r.min_forward_avg_rate_deg_per_min.value_or(-1.0), undefined, r.max_cone_dwell_min);
  EXPECT_TRUE(r.rate_ssv);
  EXPECT_GT(r.sunlit_windows, r.ssv_windows.size());
  EXPECT_GT(*r.min_forward_avg_rate_deg_per_min, 0.0);
  EXPECT_GT(undefined, 0u);
  EXPECT_GT(r.max_cone_dwell_min, 10.0);
}

TEST(SsvMonitorSnapshot, FreshAndResetMonitorsRoundTrip) {
  SsvMonitor fresh;
  SsvMonitor restored;
  for (int k = 0; k < 50; ++k) restored.push(samples()[k]);
  restore(restored, json::parse(snapshot(fresh).dump()));  // back to nothing
  EXPECT_EQ(restored.samples_seen(), 0u);
  run_both(fresh, restored, 0, 3000);
}

TEST(SsvMonitorSnapshot, SizeOfAFullTwentyMinuteWindowAt10Hz) {
  // The thermal monitor checkpoints about once per wall second: measure what one checkpoint costs.
  SsvMonitor m;
  for (int k = 0; k < 12600; ++k) m.push(samples()[k]);  // 21 min: the window holds 20 min of samples
  const auto t0 = std::chrono::steady_clock::now();
  const json j = snapshot(m);
  const std::string text = j.dump();
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  const auto t2 = std::chrono::steady_clock::now();
  SsvMonitor back;
  restore(back, json::parse(text));
  const auto t3 = std::chrono::steady_clock::now();
  EXPECT_EQ(j.at("window").at("t_s").size(), 12000u);  // 20 min at 10 Hz: the windows still open
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const std::size_t window_bytes = j.at("window").dump().size();
  const std::size_t dwell_bytes = j.at("dwell").dump().size();
  std::printf("[ measured ] SSV monitor snapshot, 20-min window at 10 Hz: JSON %zu bytes (window %zu, dwell %zu: %zu "
              "non-zero sub-direction and %zu cell accumulators), CBOR %zu bytes; snapshot+dump %.1f ms, "
              "to_cbor %.1f ms, parse+restore %.1f ms\n",
              text.size(), window_bytes, dwell_bytes, j.at("dwell").at("sub_ns").at("step").size(),
              j.at("dwell").at("cell_full_ns").at("step").size(), cbor.size(), ms(t1 - t0), ms(t2 - t1), ms(t3 - t2));
  // A snapshot of the dense state would be ≈ 1.4 million numbers (> 10 MB as text); sparse must be far below.
  EXPECT_LT(text.size(), 4u * 1024u * 1024u);
  EXPECT_EQ(json::from_cbor(cbor), j);  // CBOR keeps doubles exactly too
}

TEST(SsvMonitorSnapshot, RefusesOtherSchemaThresholdsGridMissingKeysAndInconsistency) {
  SsvMonitor original;
  for (int k = 0; k < 13000; ++k) original.push(samples()[k]);
  const json j = snapshot(original);
  SsvMonitor target;
  for (int k = 0; k < 100; ++k) target.push(samples()[k]);
  const json before = snapshot(target);
  const auto refused = [&](const json& broken, const std::string& reason) {
    try {
      restore(target, broken);
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  json b = j;
  b["version"] = 99;
  refused(b, "version");
  for (const auto& [key, value] : j.items()) {
    b = j;
    b.erase(key);
    EXPECT_THROW(restore(target, b), std::invalid_argument) << key;
  }
  for (const char* section : {"window", "rate", "dwell"})
    for (const auto& [key, value] : j.at(section).items()) {
      b = j;
      b[section].erase(key);
      EXPECT_THROW(restore(target, b), std::invalid_argument) << section << "." << key;
    }
  SsvMonitor other_thresholds(SsvThresholds{15.0, 20.0, 20.0, 1.67});
  EXPECT_THROW(restore(other_thresholds, j), std::invalid_argument);
  const DirectionGrid coarse(1.0);
  SsvMonitor other_grid(SsvThresholds{}, coarse);
  EXPECT_THROW(restore(other_grid, j), std::invalid_argument);
  b = j;
  b["window"]["t_s"][5] = b["window"]["t_s"][4];
  refused(b, "times do not increase");
  b = j;
  b["window"]["sunlit_runs"].push_back(3);
  refused(b, "runs");
  b = j;
  b["last_cum_deg"] = 1.0;
  refused(b, "newest window entry");
  b = j;
  b["dwell"]["sub_ns"]["runs"][0] = 2000000000;
  refused(b, "out of range");
  b = j;
  b["dwell"]["sub_ns"]["step"].push_back(1);
  refused(b, "more steps");
  b = j;
  b["dwell"]["cell_full_ns"]["step"][0] = -1;
  refused(b, "out of range");
  b = j;
  b["dwell"]["cell_sub_argmax"]["step"][0] = 25;
  refused(b, "out of range");
  b = j;
  b["dwell"]["best_index"] = 1u << 31;
  refused(b, "out of range");
  b = j;
  b["rate"]["defined"] = 0;
  refused(b, "disagree");
  EXPECT_EQ(snapshot(target), before);
}
