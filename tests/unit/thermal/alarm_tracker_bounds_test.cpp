// Bounded alarm memory: acknowledged alarms beyond the retention are forgotten oldest first; raised and
// cleared ones never are.
#include <gtest/gtest.h>

#include "thermal/alarm_tracker.hpp"

using namespace gnc::thermal;

namespace {

// One raise → clear → acknowledge cycle of a measured rate alarm at time t; returns its id.
std::string cycle(AlarmTracker& t, double t_s) {
  const auto raised = t.on_window(t_s, t_s - 1200.0, 1.0, "m1");
  EXPECT_EQ(raised.size(), 1u);
  EXPECT_EQ(t.on_window(t_s + 10.0, t_s - 1190.0, 3.0, "m1").size(), 1u);  // cleared
  t.acknowledge(raised.at(0).id, t_s + 20.0);
  return raised.at(0).id;
}

}  // namespace

TEST(AlarmTrackerBounds, MemoryIsFlatOverManyRaiseClearAcknowledgeCycles) {
  AlarmTracker t{SsvThresholds{}};
  EXPECT_EQ(t.acknowledged_retention(), 256u);
  std::vector<std::string> ids;
  for (int n = 0; n < 100000; ++n) {
    ids.push_back(cycle(t, 1200.0 + 100.0 * n));
    ASSERT_LE(t.alarms().size(), 256u) << n;
    ASSERT_LE(t.acknowledged_order().size(), 256u) << n;
  }
  EXPECT_EQ(t.alarms().size(), 256u);
  // The newest 256 are kept, in acknowledgement order; older ones are gone (an ack of them is refused).
  EXPECT_EQ(t.acknowledged_order().front(), ids[100000 - 256]);
  EXPECT_EQ(t.acknowledged_order().back(), ids.back());
  EXPECT_TRUE(t.alarms().count(ids[100000 - 256]));
  EXPECT_FALSE(t.alarms().count(ids[100000 - 257]));
  EXPECT_THROW(t.acknowledge(ids[0], 1e9), std::invalid_argument);
}

TEST(AlarmTrackerBounds, RaisedAndClearedAlarmsAreNeverPruned) {
  AlarmTracker t{SsvThresholds{}, 4};
  std::vector<std::string> unacknowledged;
  for (int n = 0; n < 50; ++n) {
    const double t_s = 1200.0 + 100.0 * n;
    const auto raised = t.on_window(t_s, t_s - 1200.0, 1.0, "m1");
    t.on_window(t_s + 10.0, t_s - 1190.0, 3.0, "m1");
    if (n % 2 == 0) t.acknowledge(raised.at(0).id, t_s + 20.0); else unacknowledged.push_back(raised.at(0).id);
  }
  EXPECT_EQ(t.active_count(), 25u);
  EXPECT_EQ(t.alarms().size(), 25u + 4u);
  for (const auto& id : unacknowledged) EXPECT_EQ(t.alarms().at(id).state, AlarmState::kCleared) << id;
  // Acknowledging them all keeps only the last four acknowledgements.
  EXPECT_EQ(t.acknowledge_all(1e6).size(), 25u);
  EXPECT_EQ(t.alarms().size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_TRUE(t.alarms().count(unacknowledged[unacknowledged.size() - 1 - k]));
}

TEST(AlarmTrackerBounds, AlarmAcknowledgedWhileOpenStaysUntilItsConditionEnds) {
  AlarmTracker t{SsvThresholds{}, 1};
  const auto open = t.on_window(1200.0, 0.0, 1.0, "m1");
  t.acknowledge(open.at(0).id, 1201.0);  // its condition still lasts
  // A flood of other acknowledged alarms (predictions of successive plans) must not drop the open one: the
  // window stream still refers to it.
  for (int n = 0; n < 10; ++n) {
    const auto predicted = t.on_prediction(1300.0 + n, "plan" + std::to_string(n), true, 1.0, false, 0.0);
    t.acknowledge(predicted.at(0).id, 1300.5 + n);
  }
  ASSERT_TRUE(t.alarms().count(open.at(0).id));
  EXPECT_EQ(t.alarms().size(), 2u);  // the open one and the latest acknowledged prediction
  EXPECT_TRUE(t.on_window(1400.0, 200.0, 0.5, "m1").empty());  // still violating: the same alarm, no new one
  EXPECT_TRUE(t.on_window(1410.0, 210.0, 3.0, "m1").empty());  // condition over (acknowledged already: no change)
  t.acknowledge(t.on_prediction(2000.0, "late", true, 1.0, false, 0.0).at(0).id, 2001.0);
  EXPECT_FALSE(t.alarms().count(open.at(0).id));  // closed, so pruned with the next acknowledgement
  EXPECT_EQ(t.alarms().size(), 1u);
}
