// The early-warning projection of the streaming monitor against its closed form: the sun turning about body z
// at a known piecewise-constant rate, so the angle swept over any interval is rate × time exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "thermal/ssv_stream.hpp"

using namespace gnc;

namespace {

constexpr double kStepS = 10.0;

// Sun in the body xy plane at angle theta(t) (deg), theta' = rate1 before t_switch, rate2 after (deg/min).
struct Turning {
  double rate1, rate2, t_switch_s;
  double angle_deg(double t) const {
    return t < t_switch_s ? rate1 * t / 60.0 : rate1 * t_switch_s / 60.0 + rate2 * (t - t_switch_s) / 60.0;
  }
  thermal::SunSample at(double t, bool sunlit = true) const {
    const double a = math::deg_to_rad(angle_deg(t));
    return {t, math::Vec3(std::cos(a), std::sin(a), 0.0), sunlit};
  }
};

}  // namespace

TEST(SsvProjection, ProjectsTheWindowCompletingAheadAtTheCurrentRate) {
  const Turning sun{3.0, 0.2, 900.0};  // 3 deg/min for 15 min, then nearly static
  thermal::SsvMonitor monitor;
  for (double t = 0.0; t <= 1200.0 + 1e-9; t += kStepS) {
    monitor.push(sun.at(t));
    const auto p = monitor.projected_window_avg(10.0);
    if (t < 600.0 - 1e-9) {
      EXPECT_FALSE(p) << "the projected window began before the first sample, t=" << t;
      continue;
    }
    ASSERT_TRUE(p) << t;
    // Closed form: the angle seen over [t − 10 min, t] plus the last rate for the 10 unseen minutes, over 20.
    const double last_rate = t > sun.t_switch_s ? sun.rate2 : sun.rate1;
    const double expected = (sun.angle_deg(t) - sun.angle_deg(t - 600.0) + last_rate * 10.0) / 20.0;
    EXPECT_NEAR(*p, expected, 1e-9) << t;
  }
  // 5 min after the switch: (5 × 3 + 5 × 0.2 + 10 × 0.2) / 20 = 0.9 deg/min, below 1.67 although the last full
  // window's average (the SSV test) is still far above it.
  thermal::SsvMonitor again;
  for (double t = 0.0; t <= 1200.0 + 1e-9; t += kStepS) again.push(sun.at(t));
  EXPECT_NEAR(*again.projected_window_avg(10.0), (5 * 3.0 + 5 * 0.2 + 10 * 0.2) / 20.0, 1e-9);
}

TEST(SsvProjection, UndefinedWhileTheProjectedWindowHasAnEclipsedSample) {
  const Turning sun{3.0, 3.0, 0.0};
  thermal::SsvMonitor monitor;
  for (double t = 0.0; t <= 1500.0 + 1e-9; t += kStepS) {
    const bool dark = t >= 700.0 && t < 800.0;
    monitor.push(sun.at(t, !dark));
    const auto p = monitor.projected_window_avg(10.0);
    // The window starting at t − 600 s holds a dark sample (or the interval after one) until t − 600 ≥ 800.
    if (t >= 700.0 && t < 1400.0) {
      EXPECT_FALSE(p) << t;
    } else if (t >= 600.0) {
      ASSERT_TRUE(p) << t;
      EXPECT_NEAR(*p, 3.0, 1e-9) << t;
    }
  }
  monitor.reset();
  EXPECT_FALSE(monitor.projected_window_avg(10.0));
}
