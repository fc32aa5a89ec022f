#pragma once
// The alarm tracker's whole state as JSON: every alarm with every field, the acknowledgement order, the open
// alarm ids (rate, dwell and their warnings), and the thresholds (checked on restore: alarms judged against other thresholds would
// not resume the same). A restarted thermal monitor republishes its alarms and accepts acks by their old ids.
#include <nlohmann/json.hpp>

#include "thermal/alarm_tracker.hpp"

namespace gnc::thermal {

inline constexpr const char* kAlarmTrackerSnapshotSchema = "gnc.alarm_tracker";
inline constexpr int kAlarmTrackerSnapshotVersion = 2;  // 2: severity, clear reason, open warnings

nlohmann::json snapshot(const AlarmTracker& tracker);

// Throws std::invalid_argument (the tracker unchanged) for another schema or version, other thresholds, a
// missing or mistyped key, or an inconsistent state (AlarmTracker::restore).
void restore(AlarmTracker& tracker, const nlohmann::json& snapshot);

}  // namespace gnc::thermal
