#include "thermal/alarm_tracker_snapshot.hpp"

#include <stdexcept>

#include "snapshot/snapshot_json.hpp"
#include "thermal/ssv_thresholds_json.hpp"

namespace gnc::thermal {
namespace {

using nlohmann::json;
namespace snap = gnc::snapshot;

const char* kind_name(AlarmKind k) { return k == AlarmKind::kRate ? "RATE" : "DWELL"; }
const char* state_name(AlarmState s) {
  return s == AlarmState::kRaised ? "RAISED" : s == AlarmState::kCleared ? "CLEARED" : "ACKNOWLEDGED";
}

AlarmKind kind_from(const std::string& s) {
  if (s == "RATE") return AlarmKind::kRate;
  if (s == "DWELL") return AlarmKind::kDwell;
  throw std::invalid_argument("snapshot: unknown alarm kind '" + s + "'");
}

AlarmSeverity severity_from(const std::string& s) {
  if (s == severity_name(AlarmSeverity::kWarning)) return AlarmSeverity::kWarning;
  if (s == severity_name(AlarmSeverity::kCritical)) return AlarmSeverity::kCritical;
  throw std::invalid_argument("snapshot: unknown alarm severity '" + s + "'");
}

ClearReason clear_reason_from(const std::string& s) {
  for (ClearReason r : {ClearReason::kNone, ClearReason::kEclipse, ClearReason::kRateRecovered, ClearReason::kManeuverEnded,
                        ClearReason::kEscalated})
    if (s == clear_reason_name(r)) return r;
  throw std::invalid_argument("snapshot: unknown clear reason '" + s + "'");
}

AlarmState state_from(const std::string& s) {
  if (s == "RAISED") return AlarmState::kRaised;
  if (s == "CLEARED") return AlarmState::kCleared;
  if (s == "ACKNOWLEDGED") return AlarmState::kAcknowledged;
  throw std::invalid_argument("snapshot: unknown alarm state '" + s + "'");
}

json alarm_json(const Alarm& a) {
  return {{"id", a.id},
          {"kind", kind_name(a.kind)},
          {"state", state_name(a.state)},
          {"severity", severity_name(a.severity)},
          {"clear_reason", clear_reason_name(a.clear_reason)},
          {"predicted", a.predicted},
          {"maneuver_id", a.maneuver_id},
          {"raised_t_s", a.raised_t_s},
          {"cleared_t_s", a.cleared_t_s},
          {"acknowledged_t_s", a.acknowledged_t_s},
          {"window_start_t_s", a.window_start_t_s},
          {"window_end_t_s", a.window_end_t_s},
          {"value", a.value},
          {"threshold", a.threshold},
          {"direction_B", snap::vec3(a.direction_B)},
          {"message", a.message}};
}

Alarm alarm_from(const json& j) {
  Alarm a;
  a.id = snap::value<std::string>(j, "id");
  a.kind = kind_from(snap::value<std::string>(j, "kind"));
  a.state = state_from(snap::value<std::string>(j, "state"));
  a.severity = severity_from(snap::value<std::string>(j, "severity"));
  a.clear_reason = clear_reason_from(snap::value<std::string>(j, "clear_reason"));
  a.predicted = snap::value<bool>(j, "predicted");
  a.maneuver_id = snap::value<std::string>(j, "maneuver_id");
  a.raised_t_s = snap::finite_number(j, "raised_t_s");
  a.cleared_t_s = snap::finite_number(j, "cleared_t_s");
  a.acknowledged_t_s = snap::finite_number(j, "acknowledged_t_s");
  a.window_start_t_s = snap::finite_number(j, "window_start_t_s");
  a.window_end_t_s = snap::finite_number(j, "window_end_t_s");
  a.value = snap::finite_number(j, "value");
  a.threshold = snap::finite_number(j, "threshold");
  a.direction_B = snap::vec3_from(j, "direction_B");
  a.message = snap::value<std::string>(j, "message");
  return a;
}

std::optional<std::string> optional_id(const json& j, const char* key) {
  const json& v = snap::field(j, key);
  if (v.is_null()) return std::nullopt;
  return snap::value<std::string>(j, key);
}

}  // namespace

json snapshot(const AlarmTracker& t) {
  json j = snap::header(kAlarmTrackerSnapshotSchema, kAlarmTrackerSnapshotVersion);
  j["thresholds"] = thresholds_json(t.thresholds());
  json alarms = json::array();
  for (const auto& [id, a] : t.alarms()) alarms.push_back(alarm_json(a));
  j["alarms"] = std::move(alarms);
  j["acknowledged_order"] = t.acknowledged_order();
  const auto id_or_null = [](const std::optional<std::string>& id) { return id ? json(*id) : json(nullptr); };
  j["open_rate_id"] = id_or_null(t.open().rate);
  j["open_dwell_id"] = id_or_null(t.open().dwell);
  j["open_rate_warning_id"] = id_or_null(t.open().rate_warning);
  j["open_dwell_warning_id"] = id_or_null(t.open().dwell_warning);
  return j;
}

void restore(AlarmTracker& t, const json& j) {
  snap::check_header(j, kAlarmTrackerSnapshotSchema, kAlarmTrackerSnapshotVersion);
  try {
    check_same_thresholds(snap::field(j, "thresholds"), t.thresholds());
    std::map<std::string, Alarm> alarms;
    const json& list = snap::field(j, "alarms");
    if (!list.is_array()) throw std::invalid_argument("snapshot: 'alarms' is not an array");
    for (const json& a : list) {
      Alarm alarm = alarm_from(a);
      const std::string id = alarm.id;
      if (!alarms.emplace(id, std::move(alarm)).second) throw std::invalid_argument("snapshot: alarm '" + id + "' listed twice");
    }
    const auto order = snap::value<std::vector<std::string>>(j, "acknowledged_order");
    AlarmTracker::OpenAlarms open{optional_id(j, "open_rate_id"), optional_id(j, "open_dwell_id"),
                                  optional_id(j, "open_rate_warning_id"), optional_id(j, "open_dwell_warning_id")};
    t.restore(std::move(alarms), std::deque<std::string>(order.begin(), order.end()), std::move(open));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kAlarmTrackerSnapshotSchema) + " " + e.what());
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string(kAlarmTrackerSnapshotSchema) + " snapshot: " + e.what());
  }
}

}  // namespace gnc::thermal
