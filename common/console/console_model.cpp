#include "console/console_model.hpp"

#include <algorithm>
#include <cmath>

#include "bus/wire_math.hpp"
#include "frames/euler.hpp"
#include "ground_format/format.hpp"
#include "thermal/ssv_batch.hpp"
#include "thermal/sun_sample.hpp"

namespace gnc::console {
namespace {

using ground::text;
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(); }
json time_or_null(double t_s) { return std::isfinite(t_s) && t_s >= 0.0 ? json(t_s) : json(); }

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

json alarm_json(const gnc::SsvAlarm& a) {
  const std::string reason = ground::clear_reason_name(a.clear_reason());
  return {{"alarm_id", text(a.alarm_id())},
          {"kind", upper(ground::alarm_kind_name(a.kind()))},
          {"state", ground::alarm_state_name(a.state())},
          {"severity", ground::alarm_severity_name(a.severity())},
          {"predicted", a.predicted()},
          {"maneuver_id", text(a.maneuver_id())},
          {"raised_t_s", time_or_null(a.raised_t_s())},
          {"cleared_t_s", time_or_null(a.cleared_t_s())},
          {"acknowledged_t_s", time_or_null(a.acknowledged_t_s())},
          {"value", number_or_null(a.value())},
          {"threshold", number_or_null(a.threshold())},
          {"clear_reason", reason.empty() ? std::string("NONE") : upper(reason)},
          {"message", text(a.message())}};
}

// One line for the history table: what the command asks for.
std::string summary_of(const gnc::GroundCommand& c) {
  switch (c.kind()) {
    case gnc::GROUND_MANEUVER: {
      char duration[32];
      std::snprintf(duration, sizeof duration, "%g", c.duration_min());
      return "to " + text(c.to_attitude()) + " " + text(c.algorithm()) + " " + duration + " min, start " + text(c.start()) +
             (c.accept_ssv() ? ", SSV accepted" : "");
    }
    case gnc::GROUND_HOLD: return "hold " + (c.to_attitude().size() == 0 ? std::string("current attitude") : text(c.to_attitude()));
    case gnc::GROUND_ABORT: return "abort the maneuver in flight";
    case gnc::GROUND_ACK_ALARM: return c.ack_all() ? std::string("acknowledge all alarms") : "acknowledge " + text(c.alarm_id());
    case gnc::GROUND_SET_TIME_SCALE: {
      char scale[32];
      std::snprintf(scale, sizeof scale, "%g", c.time_scale());
      return std::string("time scale ") + scale;
    }
  }
  return "";
}

// The ack states in the order a command goes through them: the furthest one reached names the command's state.
int progress_rank(const std::string& state) {
  static const char* order[] = {"RECEIVED", "ACCEPTED", "PLANNING", "PLAN_READY", "EXECUTING", "COMPLETED", "ABORTED", "REJECTED", "FAILED"};
  for (int i = 0; i < 9; ++i)
    if (state == order[i]) return i;
  return -1;
}

}  // namespace

ConsoleModel::ConsoleModel(thermal::SsvThresholds thresholds, ModelLimits limits)
    : thresholds_(thresholds), limits_(limits), series_(limits.series_bin_s, limits.series_max_wall_s, limits.series_capacity) {}

void ConsoleModel::on_ephemeris(const gnc::EphemerisState& s, double wall_s) {
  const auto tick = s.header().stamp().tick();
  // The lockstep rate over at least a wall second; a clock that went back (restart, replay) starts over.
  if (!rate_anchor_ || tick < rate_anchor_->second) {
    rate_anchor_ = {wall_s, tick};
  } else if (wall_s - rate_anchor_->first >= 1.0) {
    ticks_per_s_ = static_cast<double>(tick - rate_anchor_->second) / (wall_s - rate_anchor_->first);
    rate_anchor_ = {wall_s, tick};
  }
  const bool first_sun = !ephemeris_.has_value();
  ephemeris_ = s;
  if (first_sun && !plan_samples_.empty()) compute_predicted();
}

void ConsoleModel::on_attitude(const gnc::AttitudeState& s) {
  // The propellant on board when the plan's maneuver starts: its use is what flows from then on.
  // A console that joins (or restarts) after the start never saw it: the use is unknown (null), not guessed.
  if (plan_ && s.header().stamp().t_s() <= plan_->start_t_s()) propellant_at_start_kg_ = s.propellant_kg();
  attitude_ = s;
}

void ConsoleModel::on_attitude_command(const gnc::AttitudeCommand& c) { reference_ = c; }

void ConsoleModel::on_thermal(const gnc::ThermalStatus& s, double wall_s) {
  thermal_ = s;
  SeriesPoint p;
  p.t_s = s.header().stamp().t_s();
  p.sun_rate_deg_per_min = s.sun_rate_deg_per_min();
  if (s.window_defined()) p.window_avg_deg_per_min = s.window_avg_rate_deg_per_min();
  p.max_cone_dwell_min = s.max_cone_dwell_min();
  p.sunlit = s.sunlit();
  if (std::isfinite(p.t_s) && std::isfinite(p.sun_rate_deg_per_min) && std::isfinite(p.max_cone_dwell_min)) series_.add(p, wall_s);
}

void ConsoleModel::on_alarm(const gnc::SsvAlarm& a) {
  const std::string id = text(a.alarm_id());
  if (alarms_.insert_or_assign(id, a).second) alarm_order_.push_back(id);
  // Bounded: the oldest alarms that are no longer raised go first.
  while (alarm_order_.size() > limits_.alarms) {
    auto victim = std::find_if(alarm_order_.begin(), alarm_order_.end(),
                               [&](const std::string& k) { return alarms_.at(k).state() != gnc::ALARM_RAISED; });
    if (victim == alarm_order_.end()) victim = alarm_order_.begin();
    alarms_.erase(*victim);
    alarm_order_.erase(victim);
  }
}

void ConsoleModel::on_plan(const gnc::ManeuverPlan& p) {
  // The same plan again (the durable history after the recording, or a reconnect) keeps what was learnt about it.
  const bool same = plan_ && plan_->plan_id() == p.plan_id() && plan_->start_t_s() == p.start_t_s();
  const auto propellant_at_start = propellant_at_start_kg_;
  plan_ = p;
  plan_samples_.assign(p.samples().begin(), p.samples().end());
  plan_->samples().clear();
  plan_sun_I_.reset();
  propellant_at_start_kg_.reset();
  if (attitude_ && attitude_->header().stamp().t_s() <= p.start_t_s()) propellant_at_start_kg_ = attitude_->propellant_kg();
  if (same && !propellant_at_start_kg_) propellant_at_start_kg_ = propellant_at_start;
  compute_predicted();
}

void ConsoleModel::compute_predicted() {
  predicted_.clear();
  predicted_min_avg_ = plan_ ? plan_->min_sunlit_avg_rate_deg_per_min() : -1.0;
  predicted_max_dwell_ = plan_ ? plan_->max_cone_dwell_min() : 0.0;
  ++predicted_version_;
  if (!ephemeris_ || plan_samples_.size() < 2) return;
  const math::Vec3 sun_I = bus::from_wire(ephemeris_->sun_I());
  std::vector<thermal::SunSample> sun;
  sun.reserve(plan_samples_.size());
  try {
    for (const auto& s : plan_samples_) {
      if (!sun.empty() && s.t_s() <= sun.back().t_s) continue;  // the batch metrics need increasing times
      sun.push_back(thermal::make_sun_sample(s.t_s(), bus::from_wire(s.q_B_I()), sun_I, s.sunlit()));
    }
  } catch (const std::invalid_argument&) {
    return;  // a plan with a non-finite sample: no curve (the planner never sends one; a forged plan might)
  }
  if (sun.size() < 2) return;
  const auto windows = thermal::forward_average_windows(sun, thresholds_);
  const double window_s = thresholds_.window_min * 60.0;
  std::size_t w = 0;
  const std::size_t stride = std::max<std::size_t>(1, sun.size() / limits_.predicted_points);
  for (std::size_t i = 1; i < sun.size(); i += stride) {
    PredictedPoint p;
    p.t_s = sun[i].t_s;
    p.sun_rate_deg_per_min = thermal::sun_rate_deg_per_min(sun[i - 1], sun[i]);
    p.sunlit = sun[i].sunlit;
    // The forward window that ends here (the latest one ending by now, within this point's stride), drawn where
    // the live "window ending now" average is.
    while (w + 1 < windows.size() && windows[w + 1].t_start_s + window_s <= p.t_s + 1e-6) ++w;
    const double end_s = w < windows.size() ? windows[w].t_start_s + window_s : INFINITY;
    if (end_s <= p.t_s + 1e-6 && end_s >= sun[i - std::min(i, stride)].t_s - 1e-6) p.window_avg_deg_per_min = windows[w].avg_rate_deg_per_min;
    predicted_.push_back(p);
  }
}

ConsoleModel::CommandView& ConsoleModel::command(const std::string& id) {
  auto [it, inserted] = commands_.try_emplace(id);
  if (inserted) {
    it->second.id = id;
    command_order_.push_back(id);
    while (command_order_.size() > limits_.commands) {
      commands_.erase(command_order_.front());
      command_order_.erase(command_order_.begin());
    }
  }
  return commands_.at(id);
}

void ConsoleModel::on_command(const gnc::GroundCommand& c, const std::string& sender, const std::string& wall_text) {
  auto& view = command(text(c.command_id()));
  if (!view.kind.empty()) return;  // a resend of the same id
  view.kind = ground::command_kind_name(c.kind());
  const std::string source = text(c.header().source());
  view.sender = sender.empty() || sender == source ? source : source + " (" + sender + ")";
  view.summary = summary_of(c);
  view.wall_text = wall_text;
  if (ephemeris_) view.sent_t_s = ephemeris_->header().stamp().t_s();  // the ground has no sim clock: ours when it came
}

void ConsoleModel::on_ack(const gnc::CommandAck& a) {
  auto& view = command(text(a.command_id()));
  AckView ack{text(a.header().source()), ground::ack_state_name(a.state()), text(a.reason()), a.header().stamp().t_s()};
  // Transient-local acks come again after a reconnect: keep each (service, state) once.
  for (const auto& seen : view.acks)
    if (seen.service == ack.service && seen.state == ack.state) return;
  if (!view.sent_t_s && view.acks.empty()) view.sent_t_s = ack.t_s;  // a recorded command: when a service received it
  view.acks.push_back(std::move(ack));
}

void ConsoleModel::on_health(const gnc::ServiceHealth& h, const std::string& writer_key, double wall_s) {
  auto& view = services_[text(h.service())];
  view.last = h;
  view.writer_key = writer_key;
  view.alive = true;
  view.wall_s = wall_s;
}

void ConsoleModel::on_health_writer_lost(const std::string& writer_key) {
  for (auto& [name, view] : services_)
    if (view.writer_key == writer_key) view.alive = false;
}

void ConsoleModel::set_commanding(bool commanding, std::string why_not) {
  commanding_ = commanding;
  why_not_ = std::move(why_not);
}

json ConsoleModel::to_json(const SeriesPoint& p) {
  return json::array({p.t_s, p.sun_rate_deg_per_min, p.window_avg_deg_per_min ? json(*p.window_avg_deg_per_min) : json(),
                      p.max_cone_dwell_min, p.sunlit ? 1 : 0});
}

json ConsoleModel::predicted() const {
  if (!plan_) return nullptr;
  json points = json::array();
  for (const auto& p : predicted_)
    points.push_back(json::array({p.t_s, p.sun_rate_deg_per_min, p.window_avg_deg_per_min ? json(*p.window_avg_deg_per_min) : json(),
                                  p.sunlit ? 1 : 0}));
  return {{"plan_id", text(plan_->plan_id())},
          {"points", std::move(points)},
          {"min_avg_deg_per_min", predicted_min_avg_ >= 0.0 ? json(predicted_min_avg_) : json()},
          {"max_dwell_min", predicted_max_dwell_}};
}

json ConsoleModel::maneuver_json() const {
  if (!plan_) return nullptr;
  const std::string id = text(plan_->plan_id());
  std::string phase = "PLANNED";
  if (const auto it = commands_.find(id); it != commands_.end()) {
    int rank = -1;
    for (const auto& a : it->second.acks)
      if (progress_rank(a.state) > rank && progress_rank(a.state) >= progress_rank("EXECUTING")) {
        rank = progress_rank(a.state);
        phase = a.state;
      }
  }
  const double now = ephemeris_ ? ephemeris_->header().stamp().t_s() : 0.0;
  const double duration = plan_->duration_s();
  const auto progress = ground::maneuver_progress(now, plan_->start_t_s(), duration);
  json used = nullptr;
  if (attitude_ && propellant_at_start_kg_ && now >= plan_->start_t_s()) used = attitude_->propellant_kg() - *propellant_at_start_kg_;
  return {{"id", id},
          {"algorithm", text(plan_->algorithm())},
          {"from", text(plan_->from_attitude())},
          {"to", text(plan_->to_attitude())},
          {"phase", phase},
          {"start_t_s", plan_->start_t_s()},
          {"duration_s", duration},
          {"elapsed_s", progress.elapsed_s},
          {"remaining_s", progress.remaining_s},
          {"percent", progress.percent},
          {"propellant_used_kg", used},
          {"propellant_predicted_kg", plan_->predicted_propellant_kg()},
          {"screening", text(plan_->screening())},
          {"predicted_rate_ssv", plan_->rate_ssv()},
          {"predicted_dwell_ssv", plan_->dwell_ssv()}};
}

json ConsoleModel::state(double wall_s) const {
  json sim = {{"t_s", nullptr}, {"tick", nullptr}, {"time_scale", nullptr}, {"mode", "waiting"}, {"ticks_per_s", nullptr}};
  if (ephemeris_) {
    const auto& e = *ephemeris_;
    sim = {{"t_s", e.header().stamp().t_s()},
           {"tick", e.header().stamp().tick()},
           {"time_scale", e.time_scale()},
           {"mode", e.time_scale() == 0.0 ? "lockstep" : "paced"},
           {"ticks_per_s", ticks_per_s_ ? json(*ticks_per_s_) : json()},
           {"beta_deg", e.beta_deg()},
           {"sunlit", e.sunlit()},
           {"orbit_angle_from_noon_deg", e.orbit_angle_from_noon_deg()},
           {"has_eclipse", e.has_eclipse()},
           {"eclipse_entry_t_s", e.has_eclipse() ? json(e.eclipse_entry_t_s()) : json()},
           {"eclipse_exit_t_s", e.has_eclipse() ? json(e.eclipse_exit_t_s()) : json()}};
  }
  json services = json::array();
  for (const auto& [name, v] : services_)
    services.push_back({{"service", name},
                        {"state", text(v.last.state())},
                        {"alive", v.alive},
                        {"pid", v.last.pid()},
                        {"detail", text(v.last.detail())},
                        {"errors", v.last.errors()},
                        {"samples_refused", v.last.samples_refused()},
                        {"age_s", wall_s - v.wall_s}});
  json attitude = nullptr;
  if (attitude_) {
    const auto& a = *attitude_;
    json ref = nullptr;
    if (reference_ && bus::is_valid_unit(reference_->q_B_L())) {
      const auto ypr = frames::ypr_from_q_B_L(bus::from_wire(reference_->q_B_L()));
      ref = {ypr.yaw_deg, ypr.pitch_deg, ypr.roll_deg};
    }
    attitude = {{"t_s", a.header().stamp().t_s()}, {"mode", text(a.mode())}, {"command_id", text(a.command_id())},
                {"ypr_deg", {a.yaw_deg(), a.pitch_deg(), a.roll_deg()}}, {"ref_ypr_deg", ref},
                {"error_deg", number_or_null(a.attitude_error_deg())}, {"propellant_kg", number_or_null(a.propellant_kg())}};
  }
  json ssv = nullptr;
  if (thermal_) {
    const auto& s = *thermal_;
    ssv = {{"t_s", s.header().stamp().t_s()},
           {"sunlit", s.sunlit()},
           {"sun_rate_deg_per_min", number_or_null(s.sun_rate_deg_per_min())},
           {"window_defined", s.window_defined()},
           {"window_avg_deg_per_min", s.window_defined() ? number_or_null(s.window_avg_rate_deg_per_min()) : json()},
           {"min_window_avg_deg_per_min", s.min_window_avg_rate_deg_per_min() >= 0.0 ? number_or_null(s.min_window_avg_rate_deg_per_min()) : json()},
           {"projection_defined", s.projection_defined()},
           {"projected_avg_deg_per_min", s.projection_defined() ? number_or_null(s.projected_window_avg_rate_deg_per_min()) : json()},
           {"max_cone_dwell_min", number_or_null(s.max_cone_dwell_min())},
           {"rate_ssv", s.rate_ssv()},
           {"dwell_ssv", s.dwell_ssv()},
           {"rate_threshold_deg_per_min", thresholds_.min_avg_rate_deg_per_min},
           {"dwell_limit_min", thresholds_.dwell_limit_min},
           {"window_min", thresholds_.window_min}};
  }
  json alarms = json::array();
  for (const auto& id : alarm_order_) alarms.push_back(alarm_json(alarms_.at(id)));
  json commands = json::array();
  for (const auto& id : command_order_) {
    const auto& c = commands_.at(id);
    json acks = json::array();
    std::string latest = c.acks.empty() ? std::string("SENT") : c.acks.front().state;
    for (const auto& a : c.acks) {
      acks.push_back({{"service", a.service}, {"state", a.state}, {"reason", a.reason}, {"t_s", number_or_null(a.t_s)}});
      if (progress_rank(a.state) > progress_rank(latest)) latest = a.state;
    }
    commands.push_back({{"command_id", c.id}, {"kind", c.kind.empty() ? std::string("?") : c.kind}, {"sender", c.sender},
                        {"summary", c.summary}, {"sent_wall", c.wall_text},
                        {"sent_t_s", c.sent_t_s ? json(*c.sent_t_s) : json()}, {"state", latest}, {"acks", std::move(acks)}});
  }
  return {{"sim", std::move(sim)},       {"services", std::move(services)}, {"maneuver", maneuver_json()},
          {"attitude", std::move(attitude)}, {"ssv", std::move(ssv)},       {"alarms", std::move(alarms)},
          {"commands", std::move(commands)}, {"console", {{"commanding", commanding_}, {"why_not", why_not_}}}};
}

}  // namespace gnc::console
