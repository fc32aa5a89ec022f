#pragma once
// Field-by-field, bit-for-bit alarm comparison for the snapshot and bounds tests.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "thermal/alarm_tracker.hpp"

namespace gnc::thermal::test {

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline void expect_same_alarm(const Alarm& a, const Alarm& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind) << a.id;
  EXPECT_EQ(a.state, b.state) << a.id;
  EXPECT_EQ(a.severity, b.severity) << a.id;
  EXPECT_EQ(a.clear_reason, b.clear_reason) << a.id;
  EXPECT_EQ(a.predicted, b.predicted) << a.id;
  EXPECT_EQ(a.maneuver_id, b.maneuver_id) << a.id;
  EXPECT_TRUE(same_bits(a.raised_t_s, b.raised_t_s)) << a.id;
  EXPECT_TRUE(same_bits(a.cleared_t_s, b.cleared_t_s)) << a.id;
  EXPECT_TRUE(same_bits(a.acknowledged_t_s, b.acknowledged_t_s)) << a.id;
  EXPECT_TRUE(same_bits(a.window_start_t_s, b.window_start_t_s)) << a.id;
  EXPECT_TRUE(same_bits(a.window_end_t_s, b.window_end_t_s)) << a.id;
  EXPECT_TRUE(same_bits(a.value, b.value)) << a.id;
  EXPECT_TRUE(same_bits(a.threshold, b.threshold)) << a.id;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(a.direction_B[i], b.direction_B[i])) << a.id;
  EXPECT_EQ(a.message, b.message) << a.id;
}

inline void expect_same_alarms(const std::vector<Alarm>& a, const std::vector<Alarm>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same_alarm(a[i], b[i]);
}

}  // namespace gnc::thermal::test
