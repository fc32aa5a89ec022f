#include "ground_format/format.hpp"

#include <algorithm>

#include <cstdio>
#include <ctime>

namespace gnc::ground {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

nlohmann::json vec(const gnc::Vector3& v) { return {v.x(), v.y(), v.z()}; }

// " (3 ephemeris/state: time not finite, ...)": the most frequent refusals, for the health line.
std::string refusal_summary(const gnc::ServiceHealth& h) {
  std::string out;
  std::size_t shown = 0;
  for (const auto& r : h.refusals()) {
    if (shown++ == 3) {
      out += ", ...";
      break;
    }
    out += (out.empty() ? " (" : ", ") + std::to_string(r.count()) + " " + text(r.topic()) + ": " + text(r.reason());
  }
  return out.empty() ? out : out + ")";
}

}  // namespace

std::string stamp(double t_s) { return fmt("[t=%9.1f s]", t_s); }

const char* command_kind_name(gnc::GroundCommandKind k) {
  switch (k) {
    case gnc::GROUND_MANEUVER: return "MANEUVER";
    case gnc::GROUND_HOLD: return "HOLD";
    case gnc::GROUND_ABORT: return "ABORT";
    case gnc::GROUND_ACK_ALARM: return "ACK_ALARM";
    case gnc::GROUND_SET_TIME_SCALE: return "SET_TIME_SCALE";
  }
  return "UNKNOWN";
}

const char* ack_state_name(gnc::AckState s) {
  switch (s) {
    case gnc::ACK_RECEIVED: return "RECEIVED";
    case gnc::ACK_ACCEPTED: return "ACCEPTED";
    case gnc::ACK_REJECTED: return "REJECTED";
    case gnc::ACK_PLANNING: return "PLANNING";
    case gnc::ACK_PLAN_READY: return "PLAN_READY";
    case gnc::ACK_EXECUTING: return "EXECUTING";
    case gnc::ACK_COMPLETED: return "COMPLETED";
    case gnc::ACK_ABORTED: return "ABORTED";
    case gnc::ACK_FAILED: return "FAILED";
  }
  return "UNKNOWN";
}

bool is_terminal(gnc::AckState s) {
  return s == gnc::ACK_REJECTED || s == gnc::ACK_COMPLETED || s == gnc::ACK_ABORTED || s == gnc::ACK_FAILED;
}

const char* alarm_state_name(gnc::AlarmState s) {
  switch (s) {
    case gnc::ALARM_RAISED: return "RAISED";
    case gnc::ALARM_CLEARED: return "CLEARED";
    case gnc::ALARM_ACKNOWLEDGED: return "ACKNOWLEDGED";
  }
  return "UNKNOWN";
}

const char* alarm_kind_name(gnc::AlarmKind k) { return k == gnc::ALARM_RATE ? "rate" : "dwell"; }

const char* alarm_severity_name(gnc::AlarmSeverity s) { return s == gnc::ALARM_WARNING ? "WARNING" : "CRITICAL"; }

const char* clear_reason_name(gnc::AlarmClearReason r) {
  switch (r) {
    case gnc::CLEAR_NONE: return "";
    case gnc::CLEAR_ECLIPSE: return "eclipse";
    case gnc::CLEAR_RATE_RECOVERED: return "rate recovered";
    case gnc::CLEAR_MANEUVER_ENDED: return "maneuver ended";
    case gnc::CLEAR_ESCALATED: return "escalated";
  }
  return "unknown";
}

nlohmann::json to_json(const gnc::CommandAck& a) {
  return {{"event", "ack"}, {"t_s", a.header().stamp().t_s()}, {"command_id", text(a.command_id())},
          {"state", ack_state_name(a.state())}, {"service", text(a.header().source())}, {"reason", text(a.reason())}};
}

nlohmann::json to_json(const gnc::SsvAlarm& a) {
  return {{"event", "alarm"},
          {"t_s", a.header().stamp().t_s()},
          {"alarm_id", text(a.alarm_id())},
          {"kind", alarm_kind_name(a.kind())},
          {"state", alarm_state_name(a.state())},
          {"severity", alarm_severity_name(a.severity())},
          {"clear_reason", clear_reason_name(a.clear_reason())},
          {"predicted", a.predicted()},
          {"maneuver_id", text(a.maneuver_id())},
          {"raised_t_s", a.raised_t_s()},
          {"cleared_t_s", a.cleared_t_s()},
          {"acknowledged_t_s", a.acknowledged_t_s()},
          {"window_start_t_s", a.window_start_t_s()},
          {"window_end_t_s", a.window_end_t_s()},
          {"value", a.value()},
          {"threshold", a.threshold()},
          {"direction_B", vec(a.direction_B())},
          {"message", text(a.message())}};
}

nlohmann::json to_json(const gnc::ThermalStatus& s) {
  return {{"event", "thermal"},
          {"t_s", s.header().stamp().t_s()},
          {"tick", s.header().stamp().tick()},
          {"maneuver_id", text(s.maneuver_id())},
          {"sunlit", s.sunlit()},
          {"sun_rate_deg_per_min", s.sun_rate_deg_per_min()},
          {"window_defined", s.window_defined()},
          {"window_avg_rate_deg_per_min", s.window_avg_rate_deg_per_min()},
          {"min_window_avg_rate_deg_per_min", s.min_window_avg_rate_deg_per_min()},
          {"projection_defined", s.projection_defined()},
          {"projected_window_avg_rate_deg_per_min", s.projected_window_avg_rate_deg_per_min()},
          {"max_cone_dwell_min", s.max_cone_dwell_min()},
          {"rate_ssv", s.rate_ssv()},
          {"dwell_ssv", s.dwell_ssv()},
          {"active_alarms", s.active_alarms()},
          {"missed_ticks", s.missed_ticks()},
          {"rebuilt", s.rebuilt()}};
}

nlohmann::json to_json(const gnc::ManeuverPlan& p, bool with_samples) {
  nlohmann::json j{{"event", "plan"},
                   {"t_s", p.header().stamp().t_s()},
                   {"plan_id", text(p.plan_id())},
                   {"algorithm", text(p.algorithm())},
                   {"from", text(p.from_attitude())},
                   {"to", text(p.to_attitude())},
                   {"start_t_s", p.start_t_s()},
                   {"duration_s", p.duration_s()},
                   {"predicted_propellant_kg", p.predicted_propellant_kg()},
                   {"eigenaxis_propellant_kg", p.eigenaxis_propellant_kg()},
                   {"min_sunlit_avg_rate_deg_per_min", p.min_sunlit_avg_rate_deg_per_min()},
                   {"rate_ssv", p.rate_ssv()},
                   {"max_cone_dwell_min", p.max_cone_dwell_min()},
                   {"dwell_ssv", p.dwell_ssv()},
                   {"screening", text(p.screening())},
                   {"samples", p.samples().size()}};
  if (with_samples) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& s : p.samples())
      rows.push_back({{"t_s", s.t_s()}, {"q_B_I", {s.q_B_I().w(), s.q_B_I().x(), s.q_B_I().y(), s.q_B_I().z()}},
                      {"w_B", vec(s.w_B())}, {"tau_B", vec(s.tau_B())}, {"sunlit", s.sunlit()}});
    j["sample_rows"] = rows;
  }
  return j;
}

nlohmann::json to_json(const gnc::ServiceHealth& h) {
  nlohmann::json refusals = nlohmann::json::array();
  for (const auto& r : h.refusals()) refusals.push_back({{"topic", text(r.topic())}, {"reason", text(r.reason())}, {"count", r.count()}});
  return {{"event", "health"}, {"t_s", h.last_tick_t_s()}, {"service", text(h.service())}, {"state", text(h.state())},
          {"ticks", h.ticks()}, {"commands_accepted", h.commands_accepted()}, {"commands_rejected", h.commands_rejected()},
          {"errors", h.errors()}, {"deadline_misses", h.deadline_misses()}, {"events_dropped", h.events_dropped()},
          {"duplicates_ignored", h.duplicates_ignored()}, {"restored", h.restored()}, {"writer_instances", h.writer_instances()}, {"pid", h.pid()}, {"detail", text(h.detail())},
          {"samples_refused", h.samples_refused()}, {"refusals", refusals}, {"peers_refused", h.peers_refused()}};
}

nlohmann::json to_json(const gnc::AttitudeState& s) {
  return {{"event", "attitude"}, {"t_s", s.header().stamp().t_s()}, {"tick", s.header().stamp().tick()},
          {"yaw_deg", s.yaw_deg()}, {"pitch_deg", s.pitch_deg()}, {"roll_deg", s.roll_deg()},
          {"propellant_kg", s.propellant_kg()}, {"mode", text(s.mode())}, {"command_id", text(s.command_id())},
          {"attitude_error_deg", s.attitude_error_deg()}};
}

nlohmann::json to_json(const gnc::AttitudeCommand& c) {
  const auto& q = c.q_B_I();
  return {{"event", "command"}, {"t_s", c.header().stamp().t_s()}, {"tick", c.header().stamp().tick()},
          {"command_id", text(c.command_id())}, {"mode", c.mode() == gnc::COMMAND_MANEUVER ? "MANEUVER" : "HOLD"},
          {"streaming", c.streaming()}, {"q_B_I", {q.w(), q.x(), q.y(), q.z()}}, {"w_B", vec(c.w_B())},
          {"w_dot_B", vec(c.w_dot_B())}, {"tau_ff_B", vec(c.tau_ff_B())}};
}

nlohmann::json to_json(const gnc::EphemerisState& e) {
  const auto& q = e.q_L_I();
  return {{"event", "ephemeris"}, {"t_s", e.header().stamp().t_s()}, {"tick", e.header().stamp().tick()},
          {"time_scale", e.time_scale()}, {"r_I", vec(e.r_I())}, {"v_I", vec(e.v_I())}, {"q_L_I", {q.w(), q.x(), q.y(), q.z()}},
          {"sun_I", vec(e.sun_I())}, {"beta_deg", e.beta_deg()}, {"sunlit", e.sunlit()},
          {"orbit_angle_from_noon_deg", e.orbit_angle_from_noon_deg()}, {"orbit_noon_t_s", e.orbit_noon_t_s()},
          {"has_eclipse", e.has_eclipse()}, {"eclipse_entry_t_s", e.eclipse_entry_t_s()}, {"eclipse_exit_t_s", e.eclipse_exit_t_s()}};
}

nlohmann::json to_json(const gnc::GroundCommand& c) {
  return {{"event", "ground_command"}, {"command_id", text(c.command_id())}, {"kind", static_cast<int>(c.kind())},
          {"from", text(c.from_attitude())}, {"to", text(c.to_attitude())}, {"algorithm", text(c.algorithm())},
          {"duration_min", c.duration_min()}, {"start", text(c.start())}, {"alarm_id", text(c.alarm_id())},
          {"ack_all", c.ack_all()}, {"time_scale", c.time_scale()}};
}

std::string line(const gnc::CommandAck& a) {
  std::string out = stamp(a.header().stamp().t_s()) + " ACK    " + text(a.command_id()) + "  " + ack_state_name(a.state()) +
                    "  (" + text(a.header().source()) + ")";
  if (!text(a.reason()).empty()) out += ": " + text(a.reason());
  return out;
}

std::string line(const gnc::SsvAlarm& a) {
  const bool warning = a.severity() == gnc::ALARM_WARNING;
  std::string out = stamp(a.header().stamp().t_s()) + (warning ? " WARN   " : " ALARM  ") + (a.predicted() ? "PREDICTED " : "") +
                    alarm_state_name(a.state()) + "  " + text(a.alarm_id()) + "  " + alarm_severity_name(a.severity()) + " " +
                    alarm_kind_name(a.kind()) + ": ";
  // The value is the alarm's worst so far; the same one the `alarms` list and the log show.
  const bool open = a.state() == gnc::ALARM_RAISED && !a.predicted();
  if (a.kind() == gnc::ALARM_RATE)
    out += std::string(warning && !a.predicted() ? "20-min average projected " : "20-min sunlit average ") +
           (open ? "worst so far " : a.predicted() ? "" : "worst ") + fmt("%.2f", a.value()) + " < " + fmt("%.2f", a.threshold()) +
           " deg/min" +
           (a.window_end_t_s() > a.window_start_t_s()
                ? " (window " + fmt("%.0f", a.window_start_t_s()) + "-" + fmt("%.0f", a.window_end_t_s()) + " s)"
                : std::string(a.predicted() ? " (along the plan)" : ""));
  else
    out += "dwell " + std::string(open ? "so far " : "") + fmt("%.1f", a.value()) + (warning ? " min, limit " : " >= ") +
           fmt("%.1f", a.threshold()) + " min in one 16.7 deg cone";
  if (a.state() == gnc::ALARM_CLEARED || a.clear_reason() != gnc::CLEAR_NONE)
    out += std::string("; cleared at t=") + fmt("%.0f", a.cleared_t_s()) + " s: " + clear_reason_name(a.clear_reason());
  return out;
}

std::string line(const gnc::ThermalStatus& s) {
  std::string out = stamp(s.header().stamp().t_s()) + " THERM  " + (s.sunlit() ? "sun " : "dark") + "  rate " +
                    fmt("%5.2f", s.sun_rate_deg_per_min()) + " deg/min  20-min avg ";
  out += s.window_defined() ? fmt("%5.2f", s.window_avg_rate_deg_per_min()) : std::string("  -- ");
  out += "  projected " + (s.projection_defined() ? fmt("%5.2f", s.projected_window_avg_rate_deg_per_min()) : std::string("  -- "));
  out += "  max dwell " + fmt("%5.1f", s.max_cone_dwell_min()) + " min  SSV " + (s.rate_ssv() ? "RATE " : "") +
         (s.dwell_ssv() ? "DWELL " : "") + (!s.rate_ssv() && !s.dwell_ssv() ? "none" : "") + "  alarms " +
         std::to_string(s.active_alarms());
  if (s.rebuilt()) out += "  REBUILT (" + std::to_string(s.missed_ticks()) + " ticks missed)";
  return out;
}

std::string line(const gnc::ManeuverPlan& p) {
  return stamp(p.header().stamp().t_s()) + " PLAN   " + text(p.plan_id()) + "  " + text(p.algorithm()) + " " +
         text(p.from_attitude()) + " -> " + text(p.to_attitude()) + "  start t=" + fmt("%.1f", p.start_t_s()) + " s, " +
         fmt("%.1f", p.duration_s() / 60.0) + " min, propellant " + fmt("%.2f", p.predicted_propellant_kg()) + " kg; " +
         text(p.screening());
}

std::string line(const gnc::ServiceHealth& h) {
  return stamp(h.last_tick_t_s()) + " HEALTH " + text(h.service()) + "  " + text(h.state()) + "  ticks " +
         std::to_string(h.ticks()) + ", accepted " + std::to_string(h.commands_accepted()) + ", rejected " +
         std::to_string(h.commands_rejected()) + ", errors " + std::to_string(h.errors()) +
         (h.deadline_misses() ? ", deadline misses " + std::to_string(h.deadline_misses()) : "") +
         (h.events_dropped() ? ", dropped " + std::to_string(h.events_dropped()) : "") +
         (h.samples_refused() ? ", refused " + std::to_string(h.samples_refused()) + refusal_summary(h) : "") +
         (h.peers_refused() ? ", peers refused " + std::to_string(h.peers_refused()) : "") + (h.restored() ? ", restored" : "") +
         (text(h.detail()).empty() ? "" : "  " + text(h.detail()));
}

ManeuverProgress maneuver_progress(double t_s, double start_t_s, double duration_s) {
  if (!(duration_s > 0.0)) return {};
  const double elapsed_s = std::clamp(t_s - start_t_s, 0.0, duration_s);
  return {elapsed_s, duration_s - elapsed_s, 100.0 * elapsed_s / duration_s};
}

nlohmann::json progress_json(const gnc::AttitudeState& s, const gnc::ManeuverPlan& p, double propellant0_kg) {
  const double t = s.header().stamp().t_s();
  const auto progress = maneuver_progress(t, p.start_t_s(), p.duration_s());
  return {{"event", "progress"},
          {"t_s", t},
          {"command_id", text(s.command_id())},
          {"percent", progress.percent},
          {"elapsed_min", progress.elapsed_s / 60.0},
          {"remaining_min", progress.remaining_s / 60.0},
          {"attitude_error_deg", s.attitude_error_deg()},
          {"propellant_used_kg", s.propellant_kg() - propellant0_kg},
          {"predicted_propellant_kg", p.predicted_propellant_kg()}};
}

std::string progress_line(const gnc::AttitudeState& s, const gnc::ManeuverPlan& p, double propellant0_kg) {
  const nlohmann::json j = progress_json(s, p, propellant0_kg);
  return stamp(s.header().stamp().t_s()) + " PROGR  " + text(s.command_id()) + "  " + fmt("%3.0f", j["percent"].get<double>()) +
         " %  " + fmt("%.1f", j["elapsed_min"].get<double>()) + " of " + fmt("%.1f", p.duration_s() / 60.0) + " min, " +
         fmt("%.1f", j["remaining_min"].get<double>()) + " min left  err " + fmt("%.3f", s.attitude_error_deg()) +
         " deg  propellant " + fmt("%.2f", j["propellant_used_kg"].get<double>()) + " of " +
         fmt("%.2f", p.predicted_propellant_kg()) + " kg predicted";
}

std::string iso_utc(std::int64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string line(const gnc::AttitudeState& s) {
  return stamp(s.header().stamp().t_s()) + " ATT    ypr " + fmt("%7.2f", s.yaw_deg()) + " " + fmt("%7.2f", s.pitch_deg()) + " " +
         fmt("%7.2f", s.roll_deg()) + " deg  err " + fmt("%.3f", s.attitude_error_deg()) + " deg  propellant " +
         fmt("%.3f", s.propellant_kg()) + " kg  " + text(s.mode()) + " " + text(s.command_id());
}

}  // namespace gnc::ground
