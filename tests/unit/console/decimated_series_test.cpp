// The console's chart decimation: bins by sim time or wall time, the worst of each bin kept, resets and bounds.
#include "console/decimated_series.hpp"

#include <gtest/gtest.h>

namespace gnc::console {
namespace {

SeriesPoint point_at(double t, double rate = 3.0, std::optional<double> avg = std::nullopt, double dwell = 0.0, bool sunlit = true) {
  return {t, rate, avg, dwell, sunlit};
}

TEST(DecimatedSeries, OnePointPerBinOfSimTime) {
  DecimatedSeries s(5.0, 10.0, 1000);
  for (int k = 0; k < 600; ++k) s.add(point_at(0.1 * k), 0.0);  // 60 s at 10 Hz, wall frozen
  // Bins of 50 samples close when the 51st arrives: 11 closed, the 12th still open.
  EXPECT_EQ(s.end_index(), 11u);
  s.flush_if_stale(10.0);
  ASSERT_EQ(s.end_index(), 12u);
  const auto points = s.since(0);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(points[i].t_s, 5.0 * i + 4.9, 1e-9);  // each bin's last sample
}

TEST(DecimatedSeries, ABinKeepsTheWorstOfItsSamples) {
  DecimatedSeries s(5.0, 10.0, 1000);
  s.add(point_at(0.0, 3.0, 2.0, 1.0, true), 0.0);
  s.add(point_at(1.0, 0.4, 2.5, 4.0, true), 0.0);   // the dip in the sun rate, the longest dwell
  s.add(point_at(2.0, 3.0, 1.2, 2.0, false), 0.0);  // the lowest window average, an eclipsed sample
  s.add(point_at(3.0, 3.0, std::nullopt, 0.5, true), 0.0);
  s.add(point_at(6.0), 0.0);                        // closes the bin
  const auto p = s.since(0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p[0].sun_rate_deg_per_min, 0.4);
  ASSERT_TRUE(p[0].window_avg_deg_per_min.has_value());
  EXPECT_DOUBLE_EQ(*p[0].window_avg_deg_per_min, 1.2);
  EXPECT_DOUBLE_EQ(p[0].max_cone_dwell_min, 4.0);
  EXPECT_FALSE(p[0].sunlit);
  EXPECT_DOUBLE_EQ(p[0].t_s, 3.0);
}

TEST(DecimatedSeries, WallTimeClosesBinsOfASlowClock) {
  DecimatedSeries s(5.0, 0.25, 1000);
  for (int k = 0; k < 10; ++k) s.add(point_at(0.1 * k), 0.3 * k);  // real time: a bin may not wait 5 wall seconds
  EXPECT_EQ(s.end_index(), 9u);
}

TEST(DecimatedSeries, AClockThatGoesBackStartsOver) {
  DecimatedSeries s(1.0, 10.0, 1000);
  for (int k = 0; k < 50; ++k) s.add(point_at(0.5 * k), 0.0);
  const auto generation = s.generation();
  ASSERT_GT(s.end_index(), 0u);
  s.add(point_at(3.0), 0.0);  // a replay restarted
  EXPECT_EQ(s.generation(), generation + 1);
  EXPECT_EQ(s.end_index(), 0u);
  s.add(point_at(4.5), 0.0);
  ASSERT_EQ(s.since(0).size(), 1u);
  EXPECT_DOUBLE_EQ(s.since(0)[0].t_s, 3.0);
}

TEST(DecimatedSeries, TheOldestPointsGoBeyondTheCapacity) {
  DecimatedSeries s(1.0, 10.0, 10);
  for (int k = 0; k <= 30; ++k) s.add(point_at(1.0 * k), 0.0);  // 30 closed bins of one sample each
  EXPECT_EQ(s.end_index(), 30u);
  EXPECT_EQ(s.first_index(), 20u);
  const auto kept = s.since(0);
  ASSERT_EQ(kept.size(), 10u);
  EXPECT_DOUBLE_EQ(kept.front().t_s, 20.0);
  EXPECT_EQ(s.since(25).size(), 5u);
  EXPECT_TRUE(s.since(30).empty());
}

TEST(DecimatedSeries, RefusesANonPositiveBin) {
  EXPECT_THROW(DecimatedSeries(0.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(DecimatedSeries(1.0, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(DecimatedSeries(1.0, 1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::console
