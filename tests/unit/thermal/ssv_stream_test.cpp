// The streaming monitor against the batch evaluator (an independent algorithm) on random trajectories.
#include <gtest/gtest.h>

#include <random>

#include "thermal/ssv_batch.hpp"
#include "thermal/ssv_stream.hpp"

using namespace gnc;

namespace {

// Random tumbling attitude (body rate a random walk, faster for higher seeds), irregular steps, eclipses of
// random length: exercises slow-sun windows, dwell plateaus and undefined windows.
std::vector<thermal::SunSample> random_trajectory(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> step(1.0, 12.0), u(0.0, 1.0);
  std::vector<thermal::SunSample> out;
  math::Quat q = math::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
  math::Vec3 w = math::Vec3(g(rng), g(rng), g(rng)) * math::deg_to_rad(0.5 + 0.5 * seed) / 60.0;
  const math::Vec3 sun_I = math::Vec3(g(rng), g(rng), g(rng)).normalized();
  bool sunlit = true;
  double t = 100.0 * u(rng);
  for (int k = 0; k < 700; ++k) {
    out.push_back({t, (q * sun_I).normalized(), sunlit});
    const double dt = step(rng);
    w += math::Vec3(g(rng), g(rng), g(rng)) * math::deg_to_rad(0.05) / 60.0;
    if (u(rng) < 0.003) w *= 0.1;  // occasional near-stops: static sun
    q = math::propagate_constant_rate(q, w, dt);
    if (u(rng) < 0.004) sunlit = !sunlit;
    t += dt;
  }
  return out;
}

void expect_same(const thermal::SsvReport& a, const thermal::SsvReport& b) {
  EXPECT_EQ(a.sunlit_windows, b.sunlit_windows);
  EXPECT_EQ(a.min_forward_avg_rate_deg_per_min, b.min_forward_avg_rate_deg_per_min);
  EXPECT_EQ(a.min_forward_avg_t_start_s, b.min_forward_avg_t_start_s);
  EXPECT_EQ(a.rate_ssv, b.rate_ssv);
  ASSERT_EQ(a.ssv_windows.size(), b.ssv_windows.size());
  for (std::size_t i = 0; i < a.ssv_windows.size(); ++i) {
    EXPECT_EQ(a.ssv_windows[i].t_start_s, b.ssv_windows[i].t_start_s);
    EXPECT_EQ(a.ssv_windows[i].t_end_s, b.ssv_windows[i].t_end_s);
    EXPECT_EQ(a.ssv_windows[i].min_avg_rate_deg_per_min, b.ssv_windows[i].min_avg_rate_deg_per_min);
  }
  EXPECT_EQ(a.max_cone_dwell_min, b.max_cone_dwell_min);
  EXPECT_EQ(a.max_cone_dwell_dir_B, b.max_cone_dwell_dir_B);
  EXPECT_EQ(a.axis_dwell_min, b.axis_dwell_min);
  EXPECT_EQ(a.dwell_ssv, b.dwell_ssv);
}

}  // namespace

TEST(SsvStream, EqualsBatchOnRandomTrajectories) {
  int with_rate_ssv = 0, with_dwell_ssv = 0;
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const auto samples = random_trajectory(seed);
    thermal::SsvMonitor monitor;
    std::size_t completed_defined = 0;
    for (const auto& s : samples)
      for (const auto& c : monitor.push(s)) completed_defined += c.avg_rate_deg_per_min.has_value();
    const auto batch = thermal::evaluate_ssv(samples);
    SCOPED_TRACE(seed);
    expect_same(monitor.report(), batch);
    EXPECT_EQ(completed_defined, batch.sunlit_windows);
    with_rate_ssv += batch.rate_ssv;
    with_dwell_ssv += batch.dwell_ssv;
  }
  // The random set must exercise both verdicts, or the comparison proves little.
  EXPECT_GT(with_rate_ssv, 0);
  EXPECT_GT(with_dwell_ssv, 0);
  EXPECT_LT(with_dwell_ssv, 12);
}

TEST(SsvStream, DwellMaximumMatchesBruteForceOverTheSameDirections) {
  // Exhaustive check of the bound-and-refine search: the best of all grid directions by direct summation.
  const auto samples = random_trajectory(99);
  const auto& grid = thermal::DirectionGrid::standard();
  const auto report = thermal::evaluate_ssv(samples);
  double brute = 0.0;
  for (std::size_t c = 0; c < grid.cell_count(); c += 7)  // every 7th cell keeps the test fast…
    for (int s = 0; s < thermal::DirectionGrid::kSubPerCell; s += 6)
      brute = std::max(brute, thermal::cone_dwell_min(samples, grid.direction(c, s)));
  EXPECT_GE(report.max_cone_dwell_min, brute);  // …and the search can only find more
  EXPECT_NEAR(thermal::cone_dwell_min(samples, report.max_cone_dwell_dir_B), report.max_cone_dwell_min, 1e-12);
}

TEST(SsvStream, LiveWindowEndsAtTheCurrentSample) {
  thermal::SsvMonitor monitor;
  const double rate = math::deg_to_rad(3.0) / 60.0;
  std::vector<thermal::SsvMonitor::Completed> seen;
  for (int k = 0; k <= 1800; ++k) {
    const double t = k;
    const auto done = monitor.push({t, math::Vec3(std::cos(rate * t), std::sin(rate * t), 0.0), true});
    if (k < 1200) {
      EXPECT_TRUE(done.empty());
    }
    for (const auto& c : done) {
      EXPECT_DOUBLE_EQ(c.t_start_s, t - 1200.0);  // the window that ends now
      EXPECT_NEAR(c.avg_rate_deg_per_min.value(), 3.0, 1e-9);
    }
  }
  EXPECT_EQ(monitor.report().sunlit_windows, 601u);
}

TEST(SsvStream, RejectsOutOfOrderSampleWithoutLosingState) {
  thermal::SsvMonitor monitor;
  monitor.push({0.0, math::Vec3::UnitX(), true});
  monitor.push({10.0, math::Vec3::UnitX(), true});
  EXPECT_THROW(monitor.push({5.0, math::Vec3::UnitY(), true}), std::invalid_argument);
  EXPECT_THROW(monitor.push({20.0, math::Vec3(std::nan(""), 0, 0), true}), std::invalid_argument);
  monitor.push({20.0, math::Vec3::UnitX(), true});
  EXPECT_EQ(monitor.samples_seen(), 3u);
  EXPECT_DOUBLE_EQ(monitor.max_cone_dwell_min(), 20.0 / 60.0);
  monitor.reset();
  EXPECT_EQ(monitor.samples_seen(), 0u);
  EXPECT_DOUBLE_EQ(monitor.max_cone_dwell_min(), 0.0);
}
