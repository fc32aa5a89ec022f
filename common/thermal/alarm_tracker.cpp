#include "thermal/alarm_tracker.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace gnc::thermal {
namespace {

std::string format(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The worst moved into another reporting step: worth publishing again.
bool crossed_step(double before, double after, double step) { return std::floor(before / step) != std::floor(after / step); }

}  // namespace

const char* severity_name(AlarmSeverity s) { return s == AlarmSeverity::kWarning ? "WARNING" : "CRITICAL"; }

const char* clear_reason_name(ClearReason r) {
  switch (r) {
    case ClearReason::kNone: return "NONE";
    case ClearReason::kEclipse: return "ECLIPSE";
    case ClearReason::kRateRecovered: return "RATE_RECOVERED";
    case ClearReason::kManeuverEnded: return "MANEUVER_ENDED";
    case ClearReason::kEscalated: return "ESCALATED";
  }
  return "NONE";
}

std::string describe(const Alarm& a) {
  const bool rate = a.kind == AlarmKind::kRate;
  if (a.predicted)
    return rate ? format("plan predicts a sunlit 20-min average of %.2f deg/min (< %.2f)", a.value, a.threshold)
                : format("plan predicts %.1f min of sun in one body cone (limit %.1f)", a.value, a.threshold);
  if (a.severity == AlarmSeverity::kWarning)
    return rate ? format("20-min average projected at %.2f deg/min, below %.2f deg/min, within 10 min", a.value, a.threshold)
                : format("sun within one body cone for %.1f min, 75 %% of the %.1f-min limit", a.value, a.threshold);
  return rate ? format("sunlit 20-min average sun rate %.2f deg/min below %.2f deg/min (worst window)", a.value, a.threshold)
              : format("sun within one body cone for %.1f min (limit %.1f min)", a.value, a.threshold);
}

std::string AlarmTracker::new_id(const char* prefix, const std::string& maneuver_id, double t_s) const {
  char buf[48];
  std::snprintf(buf, sizeof buf, "-t%.0f", t_s);
  std::string id = std::string(prefix) + "-" + (maneuver_id.empty() ? std::string("idle") : maneuver_id.substr(0, 40)) + buf;
  while (alarms_.count(id)) id += "+";
  return id;
}

Alarm& AlarmTracker::raise(AlarmKind kind, AlarmSeverity severity, bool predicted, const std::string& id,
                           const std::string& maneuver_id, double t_s) {
  Alarm a;
  a.id = id;
  a.kind = kind;
  a.severity = severity;
  a.predicted = predicted;
  a.maneuver_id = maneuver_id;
  a.raised_t_s = t_s;
  a.threshold = kind == AlarmKind::kRate ? thresholds_.min_avg_rate_deg_per_min : thresholds_.dwell_limit_min;
  return alarms_[id] = a;
}

void AlarmTracker::close(std::optional<std::string>& open, double t_s, ClearReason reason, std::vector<Alarm>& out) {
  if (!open) return;
  Alarm& a = alarms_.at(*open);
  open.reset();
  if (a.state != AlarmState::kRaised) return;  // acknowledged while open: done, nothing to announce
  a.state = AlarmState::kCleared;
  a.cleared_t_s = t_s;
  a.clear_reason = reason;
  out.push_back(a);
}

std::vector<Alarm> AlarmTracker::on_window(double t_s, double window_start_t_s, std::optional<double> avg,
                                           const std::string& maneuver_id) {
  std::vector<Alarm> out;
  const bool violating = avg && *avg < thresholds_.min_avg_rate_deg_per_min;
  if (violating && !open_.rate) {
    close(open_.rate_warning, t_s, ClearReason::kEscalated, out);
    const std::string id = new_id("rate", maneuver_id, t_s);
    Alarm& a = raise(AlarmKind::kRate, AlarmSeverity::kCritical, false, id, maneuver_id, t_s);
    a.window_start_t_s = window_start_t_s;
    a.window_end_t_s = t_s;
    a.value = *avg;
    a.message = describe(a);
    open_.rate = id;
    out.push_back(a);
    return out;
  }
  if (violating) {
    Alarm& a = alarms_.at(*open_.rate);
    if (*avg < a.value) {
      const bool report = a.state == AlarmState::kRaised && crossed_step(a.value, *avg, kRateReportStep);
      a.value = *avg;
      a.window_start_t_s = window_start_t_s;
      a.window_end_t_s = t_s;
      a.message = describe(a);
      if (report) out.push_back(a);
    }
    return out;
  }
  close(open_.rate, t_s, avg ? ClearReason::kRateRecovered : ClearReason::kEclipse, out);
  return out;
}

std::vector<Alarm> AlarmTracker::on_projection(double t_s, std::optional<double> projected, const std::string& maneuver_id) {
  std::vector<Alarm> out;
  const double threshold = thresholds_.min_avg_rate_deg_per_min;
  if (open_.rate_warning) {
    if (!projected) {
      close(open_.rate_warning, t_s, ClearReason::kEclipse, out);
    } else if (*projected >= kRateWarningClearFactor * threshold) {
      close(open_.rate_warning, t_s, ClearReason::kRateRecovered, out);
    } else {
      Alarm& a = alarms_.at(*open_.rate_warning);
      if (*projected < a.value) {
        const bool report = a.state == AlarmState::kRaised && crossed_step(a.value, *projected, kRateReportStep);
        a.value = *projected;
        a.window_start_t_s = t_s - (thresholds_.window_min - kRateWarningLookaheadMin) * 60.0;
        a.window_end_t_s = a.window_start_t_s + thresholds_.window_min * 60.0;
        a.message = describe(a);
        if (report) out.push_back(a);
      }
    }
    return out;
  }
  // No warning while the SSV itself is open: the CRITICAL alarm says more.
  if (!projected || !(*projected < threshold) || open_.rate) return out;
  const std::string id = new_id("warn-rate", maneuver_id, t_s);
  Alarm& a = raise(AlarmKind::kRate, AlarmSeverity::kWarning, false, id, maneuver_id, t_s);
  a.window_start_t_s = t_s - (thresholds_.window_min - kRateWarningLookaheadMin) * 60.0;
  a.window_end_t_s = a.window_start_t_s + thresholds_.window_min * 60.0;
  a.value = *projected;
  a.message = describe(a);
  open_.rate_warning = id;
  out.push_back(a);
  return out;
}

std::vector<Alarm> AlarmTracker::on_dwell(double t_s, double dwell_min, const math::Vec3& dir, const std::string& maneuver_id) {
  std::vector<Alarm> out;
  if (!std::isfinite(dwell_min)) return out;
  const double limit = thresholds_.dwell_limit_min;
  const auto grow = [&](const std::string& id) {
    Alarm& a = alarms_.at(id);
    if (!(dwell_min > a.value)) return;
    const bool report = a.state == AlarmState::kRaised && crossed_step(a.value, dwell_min, kDwellReportStep);
    a.value = dwell_min;
    a.direction_B = dir;
    a.window_end_t_s = t_s;
    a.message = describe(a);
    if (report) out.push_back(a);
  };
  if (open_.dwell) {
    grow(*open_.dwell);
    return out;
  }
  if (dwell_min >= limit) {
    close(open_.dwell_warning, t_s, ClearReason::kEscalated, out);
    const std::string id = new_id("dwell", maneuver_id, t_s);
    Alarm& a = raise(AlarmKind::kDwell, AlarmSeverity::kCritical, false, id, maneuver_id, t_s);
    a.value = dwell_min;
    a.direction_B = dir;
    a.window_end_t_s = t_s;
    a.message = describe(a);
    open_.dwell = id;
    out.push_back(a);
    return out;
  }
  if (open_.dwell_warning) {
    grow(*open_.dwell_warning);
    return out;
  }
  if (dwell_min >= kDwellWarningFraction * limit) {
    const std::string id = new_id("warn-dwell", maneuver_id, t_s);
    Alarm& a = raise(AlarmKind::kDwell, AlarmSeverity::kWarning, false, id, maneuver_id, t_s);
    a.value = dwell_min;
    a.direction_B = dir;
    a.window_end_t_s = t_s;
    a.message = describe(a);
    open_.dwell_warning = id;
    out.push_back(a);
  }
  return out;
}

std::vector<Alarm> AlarmTracker::on_maneuver_change(double t_s) {
  std::vector<Alarm> out;
  for (auto* open : {&open_.rate, &open_.dwell, &open_.rate_warning, &open_.dwell_warning})
    close(*open, t_s, ClearReason::kManeuverEnded, out);
  return out;
}

std::vector<Alarm> AlarmTracker::on_prediction(double t_s, const std::string& plan_id, bool rate_ssv, double min_avg,
                                               bool dwell_ssv, double max_dwell) {
  std::vector<Alarm> out;
  const auto predict = [&](AlarmKind kind, const std::string& id, double value) {
    if (alarms_.count(id)) return;
    Alarm& a = raise(kind, AlarmSeverity::kWarning, true, id, plan_id, t_s);
    a.value = value;
    a.message = describe(a);
    out.push_back(a);
  };
  if (rate_ssv) predict(AlarmKind::kRate, "pred-rate-" + plan_id, min_avg);
  if (dwell_ssv) predict(AlarmKind::kDwell, "pred-dwell-" + plan_id, max_dwell);
  return out;
}

Alarm AlarmTracker::acknowledge(const std::string& id, double t_s) {
  const auto it = alarms_.find(id);
  if (it == alarms_.end()) throw std::invalid_argument("no alarm '" + id + "'");
  if (it->second.state == AlarmState::kAcknowledged) throw std::invalid_argument("alarm '" + id + "' is already acknowledged");
  it->second.state = AlarmState::kAcknowledged;
  it->second.acknowledged_t_s = t_s;
  const Alarm acknowledged = it->second;
  acknowledged_.push_back(id);
  prune_acknowledged();
  return acknowledged;
}

bool AlarmTracker::is_open(const std::string& id) const {
  return id == open_.rate || id == open_.dwell || id == open_.rate_warning || id == open_.dwell_warning;
}

void AlarmTracker::prune_acknowledged() {
  // An open alarm (acknowledged while its condition lasts) is still referred to by the window stream: it stays
  // until closed and does not count against the retention (so at most four extra).
  std::size_t open = 0;
  for (const std::string& id : acknowledged_) open += is_open(id);
  auto it = acknowledged_.begin();
  while (acknowledged_.size() - open > acknowledged_retention_ && it != acknowledged_.end()) {
    if (is_open(*it)) {
      ++it;
      continue;
    }
    alarms_.erase(*it);
    it = acknowledged_.erase(it);
  }
}

void AlarmTracker::restore(std::map<std::string, Alarm> alarms, std::deque<std::string> acknowledged_order, OpenAlarms open) {
  const auto refuse = [](const std::string& why) { throw std::invalid_argument("alarm tracker restore: " + why); };
  std::size_t acknowledged = 0;
  for (const auto& [id, a] : alarms) {
    if (a.id != id) refuse("alarm listed as '" + id + "' has id '" + a.id + "'");
    acknowledged += a.state == AlarmState::kAcknowledged;
  }
  if (acknowledged != acknowledged_order.size()) refuse("acknowledged order does not list every acknowledged alarm once");
  std::set<std::string> listed;
  for (const std::string& id : acknowledged_order) {
    const auto it = alarms.find(id);
    if (it == alarms.end() || it->second.state != AlarmState::kAcknowledged || !listed.insert(id).second)
      refuse("acknowledged order names '" + id + "', not an acknowledged alarm listed once");
  }
  struct Slot {
    const std::optional<std::string>* id;
    AlarmKind kind;
    AlarmSeverity severity;
  };
  for (const Slot& s : {Slot{&open.rate, AlarmKind::kRate, AlarmSeverity::kCritical},
                        Slot{&open.dwell, AlarmKind::kDwell, AlarmSeverity::kCritical},
                        Slot{&open.rate_warning, AlarmKind::kRate, AlarmSeverity::kWarning},
                        Slot{&open.dwell_warning, AlarmKind::kDwell, AlarmSeverity::kWarning}}) {
    if (!*s.id) continue;
    const auto it = alarms.find(**s.id);
    if (it == alarms.end() || it->second.kind != s.kind || it->second.severity != s.severity || it->second.predicted)
      refuse("open alarm '" + **s.id + "' is not a measured alarm of its kind and severity");
  }
  alarms_ = std::move(alarms);
  acknowledged_ = std::move(acknowledged_order);
  open_ = std::move(open);
  prune_acknowledged();
}

std::vector<Alarm> AlarmTracker::acknowledge_all(double t_s) {
  // Ids first: each acknowledgement may prune the map.
  std::vector<std::string> ids;
  for (const auto& [id, a] : alarms_)
    if (a.state != AlarmState::kAcknowledged) ids.push_back(id);
  std::vector<Alarm> out;
  for (const std::string& id : ids) out.push_back(acknowledge(id, t_s));
  return out;
}

std::size_t AlarmTracker::active_count() const {
  std::size_t n = 0;
  for (const auto& [id, a] : alarms_) n += a.state != AlarmState::kAcknowledged;
  return n;
}

}  // namespace gnc::thermal
