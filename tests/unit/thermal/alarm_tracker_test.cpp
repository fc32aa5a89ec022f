#include <gtest/gtest.h>

#include "thermal/alarm_tracker.hpp"

using namespace gnc::thermal;

namespace {

// The value a message states, read back from its text: the message must never disagree with the value field.
bool message_states(const Alarm& a, const char* format) {
  char expected[32];
  std::snprintf(expected, sizeof expected, format, a.value);
  return a.message.find(expected) != std::string::npos;
}

}  // namespace

TEST(AlarmTracker, RateAlarmRaisesClearsAndIsAcknowledged) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_TRUE(t.on_window(1200, 0, 3.0, "m1").empty());
  const auto raised = t.on_window(1210, 10, 1.5, "m1");
  ASSERT_EQ(raised.size(), 1u);
  EXPECT_EQ(raised[0].state, AlarmState::kRaised);
  EXPECT_EQ(raised[0].kind, AlarmKind::kRate);
  EXPECT_EQ(raised[0].severity, AlarmSeverity::kCritical);
  EXPECT_FALSE(raised[0].predicted);
  EXPECT_DOUBLE_EQ(raised[0].threshold, 1.67);
  EXPECT_TRUE(message_states(raised[0], "%.2f deg/min"));
  // Still violating and worse: the same alarm again, same state, carrying the new worst.
  const auto worse = t.on_window(1220, 20, 0.92, "m1");
  ASSERT_EQ(worse.size(), 1u);
  EXPECT_EQ(worse[0].id, raised[0].id);
  EXPECT_EQ(worse[0].state, AlarmState::kRaised);
  EXPECT_DOUBLE_EQ(worse[0].value, 0.92);
  EXPECT_DOUBLE_EQ(worse[0].window_start_t_s, 20.0);
  EXPECT_TRUE(message_states(worse[0], "%.2f deg/min"));
  // Better again, or worse inside the same 0.05-deg/min reporting band: nothing to publish, the worst is kept.
  EXPECT_TRUE(t.on_window(1230, 30, 1.2, "m1").empty());
  EXPECT_TRUE(t.on_window(1240, 40, 0.91, "m1").empty());
  EXPECT_DOUBLE_EQ(t.alarms().at(raised[0].id).value, 0.91);
  // An undefined (eclipsed) window ends the condition: CLEARED for the eclipse, still latched, one value.
  const auto cleared = t.on_window(1250, 50, std::nullopt, "m1");
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].state, AlarmState::kCleared);
  EXPECT_EQ(cleared[0].clear_reason, ClearReason::kEclipse);
  EXPECT_DOUBLE_EQ(cleared[0].value, 0.91);
  EXPECT_TRUE(message_states(cleared[0], "%.2f deg/min"));
  EXPECT_EQ(t.active_count(), 1u);
  const auto acked = t.acknowledge(raised[0].id, 1300);
  EXPECT_EQ(acked.state, AlarmState::kAcknowledged);
  EXPECT_EQ(t.active_count(), 0u);
  EXPECT_THROW(t.acknowledge(raised[0].id, 1301), std::invalid_argument);
  EXPECT_THROW(t.acknowledge("nope", 1301), std::invalid_argument);
  // A new violation later is a new alarm; a passing window clears it as recovered.
  const auto again = t.on_window(2000, 800, 1.0, "m1");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NE(again[0].id, raised[0].id);
  const auto recovered = t.on_window(2010, 810, 1.8, "m1");
  ASSERT_EQ(recovered.size(), 1u);
  EXPECT_EQ(recovered[0].clear_reason, ClearReason::kRateRecovered);
}

TEST(AlarmTracker, RateWarningFromTheProjectionEscalatesToCritical) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_TRUE(t.on_projection(100, 2.0, "m1").empty());
  const auto warn = t.on_projection(110, 1.0, "m1");
  ASSERT_EQ(warn.size(), 1u);
  EXPECT_EQ(warn[0].severity, AlarmSeverity::kWarning);
  EXPECT_EQ(warn[0].kind, AlarmKind::kRate);
  EXPECT_FALSE(warn[0].predicted);
  EXPECT_DOUBLE_EQ(warn[0].threshold, 1.67);
  // The projected window is the one completing 10 min ahead.
  EXPECT_DOUBLE_EQ(warn[0].window_end_t_s - 110.0, kRateWarningLookaheadMin * 60.0);
  // Inside the hysteresis band (threshold ≤ projection < 1.05 × threshold) the warning stays.
  EXPECT_TRUE(t.on_projection(120, 1.70, "m1").empty());
  // The SSV itself: the warning is cleared as escalated, the CRITICAL alarm raised, both in one step.
  const auto escalated = t.on_window(1200, 0, 1.2, "m1");
  ASSERT_EQ(escalated.size(), 2u);
  EXPECT_EQ(escalated[0].id, warn[0].id);
  EXPECT_EQ(escalated[0].clear_reason, ClearReason::kEscalated);
  EXPECT_EQ(escalated[1].severity, AlarmSeverity::kCritical);
  // No new warning while the SSV is open.
  EXPECT_TRUE(t.on_projection(1210, 0.5, "m1").empty());
  t.on_window(1220, 20, 2.0, "m1");
  const auto again = t.on_projection(1230, 0.5, "m1");
  ASSERT_EQ(again.size(), 1u);
  const auto recovered = t.on_projection(1240, 1.05 * 1.67 + 1e-9, "m1");
  ASSERT_EQ(recovered.size(), 1u);
  EXPECT_EQ(recovered[0].clear_reason, ClearReason::kRateRecovered);
  t.on_projection(1250, 0.5, "m1");
  const auto eclipse = t.on_projection(1260, std::nullopt, "m1");
  ASSERT_EQ(eclipse.size(), 1u);
  EXPECT_EQ(eclipse[0].clear_reason, ClearReason::kEclipse);
}

TEST(AlarmTracker, DwellWarningAt75PercentThenCriticalOncePerManeuver) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_TRUE(t.on_dwell(100, 14.99, {0, 0, -1}, "m1").empty());
  const auto warn = t.on_dwell(101, 15.0, {0, 0, -1}, "m1");
  ASSERT_EQ(warn.size(), 1u);
  EXPECT_EQ(warn[0].severity, AlarmSeverity::kWarning);
  EXPECT_TRUE(message_states(warn[0], "%.1f min"));
  EXPECT_EQ(t.on_dwell(102, 16.2, {0, 0, -1}, "m1").size(), 1u);  // a reporting step (1 min) later
  EXPECT_TRUE(t.on_dwell(103, 16.5, {0, 0, -1}, "m1").empty());
  const auto critical = t.on_dwell(110, 20.0, {0, 0, -1}, "m1");
  ASSERT_EQ(critical.size(), 2u);
  EXPECT_EQ(critical[0].clear_reason, ClearReason::kEscalated);
  EXPECT_EQ(critical[1].severity, AlarmSeverity::kCritical);
  // It grows while the maneuver lasts: one alarm, its value the longest dwell, republished by the minute.
  EXPECT_TRUE(t.on_dwell(115, 20.5, {0, 0, -1}, "m1").empty());
  const auto longer = t.on_dwell(120, 25.0, {0, 0, -1}, "m1");
  ASSERT_EQ(longer.size(), 1u);
  EXPECT_EQ(longer[0].id, critical[1].id);
  EXPECT_DOUBLE_EQ(longer[0].value, 25.0);
  // A new maneuver restarts accumulation: the raised alarm is cleared (maneuver ended), not forgotten.
  const auto changed = t.on_maneuver_change(200);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].state, AlarmState::kCleared);
  EXPECT_EQ(changed[0].clear_reason, ClearReason::kManeuverEnded);
  EXPECT_DOUBLE_EQ(changed[0].value, 25.0);
  const auto predicted = t.on_prediction(300, "m2", true, 0.4, true, 30.0);
  ASSERT_EQ(predicted.size(), 2u);
  for (const auto& a : predicted) {
    EXPECT_TRUE(a.predicted);
    EXPECT_EQ(a.severity, AlarmSeverity::kWarning);
  }
  EXPECT_TRUE(t.on_prediction(301, "m2", true, 0.4, true, 30.0).empty());  // same plan again: no duplicates
  EXPECT_EQ(t.acknowledge_all(400).size(), 4u);
  EXPECT_EQ(t.active_count(), 0u);
}
