#include <gtest/gtest.h>

#include "thermal/alarm_tracker.hpp"

using namespace gnc::thermal;

TEST(AlarmTracker, RateAlarmRaisesClearsAndIsAcknowledged) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_TRUE(t.on_window(1200, 0, 3.0, "m1").empty());
  const auto raised = t.on_window(1210, 10, 1.5, "m1");
  ASSERT_EQ(raised.size(), 1u);
  EXPECT_EQ(raised[0].state, AlarmState::kRaised);
  EXPECT_EQ(raised[0].kind, AlarmKind::kRate);
  EXPECT_FALSE(raised[0].predicted);
  EXPECT_DOUBLE_EQ(raised[0].threshold, 1.67);
  // Still violating: no new alarm, the worst value is kept.
  EXPECT_TRUE(t.on_window(1220, 20, 0.9, "m1").empty());
  EXPECT_DOUBLE_EQ(t.alarms().at(raised[0].id).value, 0.9);
  // An undefined (eclipsed) window ends the condition: CLEARED, still latched.
  const auto cleared = t.on_window(1230, 30, std::nullopt, "m1");
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].state, AlarmState::kCleared);
  EXPECT_EQ(t.active_count(), 1u);
  const auto acked = t.acknowledge(raised[0].id, 1300);
  EXPECT_EQ(acked.state, AlarmState::kAcknowledged);
  EXPECT_EQ(t.active_count(), 0u);
  EXPECT_THROW(t.acknowledge(raised[0].id, 1301), std::invalid_argument);
  EXPECT_THROW(t.acknowledge("nope", 1301), std::invalid_argument);
  // A new violation later is a new alarm.
  const auto again = t.on_window(2000, 800, 1.0, "m1");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NE(again[0].id, raised[0].id);
}

TEST(AlarmTracker, DwellAlarmOncePerManeuverAndPredictionsApart) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_TRUE(t.on_dwell(100, 19.99, {0, 0, -1}, "m1").empty());
  ASSERT_EQ(t.on_dwell(110, 20.0, {0, 0, -1}, "m1").size(), 1u);
  EXPECT_TRUE(t.on_dwell(120, 25.0, {0, 0, -1}, "m1").empty());
  // A new maneuver restarts accumulation: the raised alarm is cleared, not forgotten.
  const auto changed = t.on_maneuver_change(200);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].state, AlarmState::kCleared);
  const auto predicted = t.on_prediction(300, "m2", true, 0.4, true, 30.0);
  ASSERT_EQ(predicted.size(), 2u);
  for (const auto& a : predicted) EXPECT_TRUE(a.predicted);
  EXPECT_TRUE(t.on_prediction(301, "m2", true, 0.4, true, 30.0).empty());  // same plan again: no duplicates
  EXPECT_EQ(t.acknowledge_all(400).size(), 3u);
  EXPECT_EQ(t.active_count(), 0u);
}
