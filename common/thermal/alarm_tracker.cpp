#include "thermal/alarm_tracker.hpp"

#include <cstdio>
#include <set>
#include <stdexcept>

namespace gnc::thermal {
namespace {

std::string stamp_id(const char* kind, const std::string& maneuver_id, double t_s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "-t%.0f", t_s);
  return std::string(kind) + "-" + (maneuver_id.empty() ? std::string("idle") : maneuver_id.substr(0, 40)) + buf;
}

std::string text(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

Alarm& AlarmTracker::raise(AlarmKind kind, bool predicted, const std::string& id, const std::string& maneuver_id, double t_s) {
  Alarm a;
  a.id = id;
  a.kind = kind;
  a.predicted = predicted;
  a.maneuver_id = maneuver_id;
  a.raised_t_s = t_s;
  a.threshold = kind == AlarmKind::kRate ? thresholds_.min_avg_rate_deg_per_min : thresholds_.dwell_limit_min;
  return alarms_[id] = a;
}

std::vector<Alarm> AlarmTracker::on_window(double t_s, double window_start_t_s, std::optional<double> avg,
                                           const std::string& maneuver_id) {
  const bool violating = avg && *avg < thresholds_.min_avg_rate_deg_per_min;
  if (violating && !open_rate_) {
    std::string id = stamp_id("rate", maneuver_id, t_s);
    while (alarms_.count(id)) id += "+";
    Alarm& a = raise(AlarmKind::kRate, false, id, maneuver_id, t_s);
    a.window_start_t_s = window_start_t_s;
    a.window_end_t_s = t_s;
    a.value = *avg;
    a.message = text("sunlit 20-min average sun rate %.2f deg/min below %.2f deg/min", *avg, a.threshold);
    open_rate_ = id;
    return {a};
  }
  if (violating) {
    Alarm& a = alarms_.at(*open_rate_);
    if (*avg < a.value && a.state != AlarmState::kAcknowledged) {
      a.value = *avg;
      a.window_start_t_s = window_start_t_s;
      a.window_end_t_s = t_s;
    }
    return {};
  }
  if (!open_rate_) return {};
  Alarm& a = alarms_.at(*open_rate_);
  open_rate_.reset();
  if (a.state != AlarmState::kRaised) return {};
  a.state = AlarmState::kCleared;
  a.cleared_t_s = t_s;
  return {a};
}

std::vector<Alarm> AlarmTracker::on_dwell(double t_s, double dwell_min, const math::Vec3& dir, const std::string& maneuver_id) {
  if (open_dwell_ || !(dwell_min >= thresholds_.dwell_limit_min)) return {};
  std::string id = stamp_id("dwell", maneuver_id, t_s);
  while (alarms_.count(id)) id += "+";
  Alarm& a = raise(AlarmKind::kDwell, false, id, maneuver_id, t_s);
  a.value = dwell_min;
  a.direction_B = dir;
  a.window_end_t_s = t_s;
  a.message = text("sun within one body cone for %.1f min (limit %.1f min)", dwell_min, a.threshold);
  open_dwell_ = id;
  return {a};
}

std::vector<Alarm> AlarmTracker::on_maneuver_change(double t_s) {
  std::vector<Alarm> changed;
  for (auto* open : {&open_rate_, &open_dwell_}) {
    if (!*open) continue;
    Alarm& a = alarms_.at(**open);
    if (a.state == AlarmState::kRaised) {
      a.state = AlarmState::kCleared;
      a.cleared_t_s = t_s;
      changed.push_back(a);
    }
    open->reset();
  }
  return changed;
}

std::vector<Alarm> AlarmTracker::on_prediction(double t_s, const std::string& plan_id, bool rate_ssv, double min_avg,
                                               bool dwell_ssv, double max_dwell) {
  std::vector<Alarm> out;
  if (rate_ssv && !alarms_.count("pred-rate-" + plan_id)) {
    Alarm& a = raise(AlarmKind::kRate, true, "pred-rate-" + plan_id, plan_id, t_s);
    a.value = min_avg;
    a.message = text("plan predicts a sunlit 20-min average of %.2f deg/min (< %.2f)", min_avg, a.threshold);
    out.push_back(a);
  }
  if (dwell_ssv && !alarms_.count("pred-dwell-" + plan_id)) {
    Alarm& a = raise(AlarmKind::kDwell, true, "pred-dwell-" + plan_id, plan_id, t_s);
    a.value = max_dwell;
    a.message = text("plan predicts %.1f min of sun in one body cone (limit %.1f)", max_dwell, a.threshold);
    out.push_back(a);
  }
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

void AlarmTracker::prune_acknowledged() {
  // An open alarm (acknowledged while its condition lasts) is still referred to by the window stream: it stays
  // until closed and does not count against the retention (so at most two extra).
  const auto is_open = [this](const std::string& id) { return id == open_rate_ || id == open_dwell_; };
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

void AlarmTracker::restore(std::map<std::string, Alarm> alarms, std::deque<std::string> acknowledged_order,
                           std::optional<std::string> open_rate_id, std::optional<std::string> open_dwell_id) {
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
  for (const auto& [open, kind] : {std::pair{&open_rate_id, AlarmKind::kRate}, std::pair{&open_dwell_id, AlarmKind::kDwell}}) {
    if (!*open) continue;
    const auto it = alarms.find(**open);
    if (it == alarms.end() || it->second.kind != kind || it->second.predicted)
      refuse("open alarm '" + **open + "' is not a measured alarm of its kind");
  }
  alarms_ = std::move(alarms);
  acknowledged_ = std::move(acknowledged_order);
  open_rate_ = std::move(open_rate_id);
  open_dwell_ = std::move(open_dwell_id);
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
