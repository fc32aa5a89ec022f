// Snapshot of the alarm tracker: a restored tracker continues exactly (same alarms, same ids, same acks, same
// pruning); malformed snapshots are refused with the tracker unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "alarm_equal.hpp"
#include "thermal/alarm_tracker_snapshot.hpp"

using namespace gnc::thermal;
using nlohmann::json;

namespace {

constexpr std::size_t kRetention = 8;  // small, so pruning happens on both sides of the snapshot

// Step k of a scripted monitor: window averages swinging across the threshold, growing dwell, a new maneuver
// every 60 steps, plan predictions, acknowledgements of single alarms and of all.
std::vector<Alarm> step(AlarmTracker& t, int k) {
  std::vector<Alarm> out;
  const auto add = [&](std::vector<Alarm> v) { out.insert(out.end(), v.begin(), v.end()); };
  const double t_s = 1200.0 + 0.1 * k;
  const std::string maneuver = "m" + std::to_string(k / 60);
  if (k % 60 == 0) add(t.on_maneuver_change(t_s));
  const std::optional<double> avg = k % 17 == 5 ? std::nullopt : std::optional<double>(1.67 + std::sin(0.3 * k) / 3.0);
  add(t.on_window(t_s, t_s - 1200.0, avg, maneuver));
  const std::optional<double> projected = k % 13 == 4 ? std::nullopt : std::optional<double>(1.67 + std::cos(0.2 * k) / 3.0);
  add(t.on_projection(t_s, projected, maneuver));
  add(t.on_dwell(t_s, 0.5 * (k % 60), {std::cos(0.01 * k), std::sin(0.01 * k), 0.0}, maneuver));
  if (k % 45 == 7) add(t.on_prediction(t_s, "plan" + std::to_string(k), true, 1.2, k % 2 == 1, 21.5));
  if (k % 11 == 3 && !t.alarms().empty()) {
    for (const auto& [id, a] : t.alarms())
      if (a.state != AlarmState::kAcknowledged) {
        out.push_back(t.acknowledge(id, t_s));
        break;
      }
  }
  if (k % 97 == 50) add(t.acknowledge_all(t_s));
  return out;
}

}  // namespace

TEST(AlarmTrackerSnapshot, RestoredTrackerContinuesExactly) {
  for (int n : {0, 100, 333, 500}) {
    AlarmTracker original{SsvThresholds{}, kRetention};
    for (int k = 0; k < n; ++k) step(original, k);
    AlarmTracker restored{SsvThresholds{}, kRetention};
    restore(restored, json::parse(snapshot(original).dump()));
    EXPECT_EQ(snapshot(restored), snapshot(original)) << n;
    std::size_t changes = 0;
    for (int k = n; k < n + 400; ++k) {
      const auto a = step(original, k);
      const auto b = step(restored, k);
      changes += a.size();
      gnc::thermal::test::expect_same_alarms(a, b);
    }
    EXPECT_GT(changes, 20u) << "the script must exercise the tracker";
    ASSERT_EQ(original.alarms().size(), restored.alarms().size());
    for (const auto& [id, a] : original.alarms()) gnc::thermal::test::expect_same_alarm(a, restored.alarms().at(id));
    EXPECT_EQ(original.acknowledged_order(), restored.acknowledged_order());
    EXPECT_EQ(snapshot(restored).dump(), snapshot(original).dump());
  }
}

TEST(AlarmTrackerSnapshot, OldAlarmsAreAckableByTheirOldIdsAfterRestore) {
  AlarmTracker original{SsvThresholds{}};
  const auto rate = original.on_window(1300.0, 100.0, 1.0, "eig-1");
  original.on_window(1310.0, 110.0, 3.0, "eig-1");
  const auto dwell = original.on_dwell(1320.0, 20.5, {0, 0, 1}, "eig-1");
  AlarmTracker restored{SsvThresholds{}};
  restore(restored, json::parse(snapshot(original).dump()));
  EXPECT_EQ(restored.active_count(), 2u);
  EXPECT_EQ(restored.acknowledge(rate.at(0).id, 1400.0).state, AlarmState::kAcknowledged);
  // The dwell alarm is still the open one: no second dwell alarm for the same maneuver, the same one growing.
  const auto longer = restored.on_dwell(1330.0, 22.0, {0, 0, 1}, "eig-1");
  ASSERT_EQ(longer.size(), 1u);
  EXPECT_EQ(longer[0].id, dwell.at(0).id);
  EXPECT_EQ(longer[0].state, AlarmState::kRaised);
  EXPECT_EQ(restored.on_maneuver_change(1340.0).at(0).id, dwell.at(0).id);
}

TEST(AlarmTrackerSnapshot, RefusesOtherSchemaThresholdsMissingKeysAndInconsistency) {
  AlarmTracker original{SsvThresholds{}};
  for (int k = 0; k < 300; ++k) step(original, k);
  const json j = snapshot(original);
  ASSERT_GE(j.at("alarms").size(), 3u);
  ASSERT_FALSE(j.at("acknowledged_order").empty());
  AlarmTracker target{SsvThresholds{}};
  target.on_window(1200.0, 0.0, 1.0, "x");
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
  b["version"] = 1;  // before severities and clear reasons
  refused(b, "version");
  b = j;
  b["schema"] = "gnc.ssv_monitor";
  refused(b, "schema");
  for (const auto& [key, value] : j.items()) {
    b = j;
    b.erase(key);
    EXPECT_THROW(restore(target, b), std::invalid_argument) << key;
  }
  for (const auto& [key, value] : j.at("alarms")[0].items()) {
    b = j;
    b["alarms"][0].erase(key);
    refused(b, key);
  }
  AlarmTracker other{SsvThresholds{16.7, 20.0, 20.0, 1.5}};
  EXPECT_THROW(restore(other, j), std::invalid_argument);
  b = j;
  b["acknowledged_order"].push_back(j["acknowledged_order"][0]);
  refused(b, "acknowledged order");
  b = j;
  b["open_rate_id"] = "no-such-alarm";
  refused(b, "open alarm");
  b = j;
  b["alarms"][0]["severity"] = "MILD";
  refused(b, "unknown alarm severity");
  b = j;
  b["alarms"][0]["clear_reason"] = "BORED";
  refused(b, "unknown clear reason");
  b = j;
  b["alarms"][0]["state"] = "FORGOTTEN";
  refused(b, "unknown alarm state");
  b = j;
  b["alarms"].push_back(j["alarms"][0]);
  refused(b, "listed twice");
  EXPECT_EQ(snapshot(target), before);
}
