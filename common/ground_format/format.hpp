#pragma once
// One line per event for operators (sim time first), or one JSON object per sample: how the ground tools
// (gnc-ground, gnc-console) show bus samples. IDL types only, no participant.
#include <string>

#include <nlohmann/json.hpp>

#include "bus/text.hpp"
#include "gnc_attitude.h"
#include "gnc_ephemeris.h"
#include "gnc_ground.h"
#include "gnc_health.h"
#include "gnc_plan.h"
#include "gnc_thermal.h"

namespace gnc::ground {

const char* ack_state_name(gnc::AckState state);
const char* command_kind_name(gnc::GroundCommandKind kind);  // MANEUVER, HOLD, ...
const char* alarm_state_name(gnc::AlarmState state);
const char* alarm_kind_name(gnc::AlarmKind kind);
// A maneuver in flight against its plan: percent, elapsed and remaining sim minutes, attitude error, propellant
// used against the plan's prediction.
// How far a maneuver of `duration_s` starting at `start_t_s` is at sim time `t_s` (clamped to the maneuver; 0 %
// for a duration that is not positive): the one rule of the watch's progress lines and the console.
struct ManeuverProgress {
  double elapsed_s = 0.0;
  double remaining_s = 0.0;
  double percent = 0.0;
};
ManeuverProgress maneuver_progress(double t_s, double start_t_s, double duration_s);
nlohmann::json progress_json(const gnc::AttitudeState& state, const gnc::ManeuverPlan& plan, double propellant_at_start_kg);
std::string progress_line(const gnc::AttitudeState& state, const gnc::ManeuverPlan& plan, double propellant_at_start_kg);
const char* alarm_severity_name(gnc::AlarmSeverity severity);
const char* clear_reason_name(gnc::AlarmClearReason reason);  // empty for CLEAR_NONE
bool is_terminal(gnc::AckState state);

nlohmann::json to_json(const gnc::CommandAck& ack);
nlohmann::json to_json(const gnc::SsvAlarm& alarm);
nlohmann::json to_json(const gnc::ThermalStatus& status);
nlohmann::json to_json(const gnc::ManeuverPlan& plan, bool with_samples);
nlohmann::json to_json(const gnc::ServiceHealth& health);
nlohmann::json to_json(const gnc::AttitudeState& state);
nlohmann::json to_json(const gnc::AttitudeCommand& command);
nlohmann::json to_json(const gnc::EphemerisState& state);
nlohmann::json to_json(const gnc::GroundCommand& command);

std::string line(const gnc::CommandAck& ack);
std::string line(const gnc::SsvAlarm& alarm);
std::string line(const gnc::ThermalStatus& status);
std::string line(const gnc::ManeuverPlan& plan);
std::string line(const gnc::ServiceHealth& health);
std::string line(const gnc::AttitudeState& state);
std::string stamp(double t_s);
// A wall-clock time (ns since the Unix epoch) as ISO 8601 UTC to the second, e.g. 2026-12-24T10:41:39Z.
std::string iso_utc(std::int64_t ns);

// A bounded IDL string as the operator may see it: any bytes, printed escaped (bus::printable) in text and JSON
// alike, so a forged id neither stops `watch --json` nor writes control sequences to a terminal.
template <std::size_t N>
std::string text(const eprosima::fastrtps::fixed_string<N>& s) {
  return bus::printable(std::string_view(s.c_str(), s.size()));
}

}  // namespace gnc::ground
