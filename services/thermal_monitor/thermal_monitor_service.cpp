#include "thermal_monitor_service.hpp"

#include <cmath>

#include "bus/convert.hpp"
#include "thermal/alarm_tracker_snapshot.hpp"
#include "thermal/ssv_monitor_snapshot.hpp"

namespace gnc::services {
namespace {

gnc::AlarmKind to_wire(thermal::AlarmKind k) { return k == thermal::AlarmKind::kRate ? gnc::ALARM_RATE : gnc::ALARM_DWELL; }

gnc::AlarmState to_wire(thermal::AlarmState s) {
  switch (s) {
    case thermal::AlarmState::kRaised: return gnc::ALARM_RAISED;
    case thermal::AlarmState::kCleared: return gnc::ALARM_CLEARED;
    case thermal::AlarmState::kAcknowledged: return gnc::ALARM_ACKNOWLEDGED;
  }
  return gnc::ALARM_RAISED;
}

gnc::AlarmSeverity to_wire(thermal::AlarmSeverity s) {
  return s == thermal::AlarmSeverity::kWarning ? gnc::ALARM_WARNING : gnc::ALARM_CRITICAL;
}

gnc::AlarmClearReason to_wire(thermal::ClearReason r) {
  switch (r) {
    case thermal::ClearReason::kNone: return gnc::CLEAR_NONE;
    case thermal::ClearReason::kEclipse: return gnc::CLEAR_ECLIPSE;
    case thermal::ClearReason::kRateRecovered: return gnc::CLEAR_RATE_RECOVERED;
    case thermal::ClearReason::kManeuverEnded: return gnc::CLEAR_MANEUVER_ENDED;
    case thermal::ClearReason::kEscalated: return gnc::CLEAR_ESCALATED;
  }
  return gnc::CLEAR_NONE;
}

const char* state_name(thermal::AlarmState s) {
  return s == thermal::AlarmState::kRaised ? "RAISED" : s == thermal::AlarmState::kCleared ? "CLEARED" : "ACKNOWLEDGED";
}

// The window and dwell state is large (a 20-min window at 10 Hz): saved at most once a wall second, plus on
// every alarm change (alarms must never be lost).
constexpr auto kSavePeriod = std::chrono::seconds(1);

}  // namespace

ThermalMonitorService::ThermalMonitorService(runtime::ServiceRuntime& rt, const config::IssConfig& config)
    : rt_(rt), config_(config), thresholds_(config.thermal), monitor_(config.thermal), alarms_(config.thermal) {
  if (const auto& saved = rt_.restored_state()) restore(*saved);
  status_writer_ = rt_.writer<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(bus::kThermalStatus);
  alarm_writer_ = rt_.writer<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>(bus::kThermalAlarm);
  ephemeris_reader_ = rt_.reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(bus::kEphemerisState, [this](const gnc::EphemerisState& e) {
    ++rt_.counters().samples_in;
    on_pairs(pairing_.push_a(e.header().stamp().tick(), e));
  });
  attitude_reader_ = rt_.reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(bus::kAttitudeState, [this](const gnc::AttitudeState& a) {
    ++rt_.counters().samples_in;
    on_pairs(pairing_.push_b(a.header().stamp().tick(), a));
  });
  plan_reader_ = rt_.reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(bus::kPlanManeuver, [this](const gnc::ManeuverPlan& p) { on_plan(p); });
  rt_.on_ground_commands({gnc::GROUND_ACK_ALARM}, [this](const gnc::GroundCommand& c) { on_ground_command(c); });
  // A restarted monitor republishes every alarm it knows (the transient-local history died with its writer).
  for (const auto& [id, alarm] : alarms_.alarms()) publish(alarm, rt_.sim_time());
}

void ThermalMonitorService::on_pairs(const std::vector<Pairing::Pair>& pairs) {
  for (const auto& p : pairs) {
    if (p.skipped_before > 0 && have_context_) {
      missed_ticks_ += p.skipped_before;
      rt_.log().warn(std::to_string(p.skipped_before) + " ticks missed before tick " + std::to_string(p.tick) +
                     ": SSV metrics continue across the gap (rebuilt)");
      rebuilt_ = true;
    }
    process(p.a, p.b);
  }
}

void ThermalMonitorService::publish(const thermal::Alarm& alarm, double t_s) {
  gnc::SsvAlarm m;
  m.alarm_id(bus::bounded(alarm.id, 64, "alarm_id"));
  m.header(bus::make_header(rt_.name(), ++alarm_seq_, t_s, 0));
  m.kind(to_wire(alarm.kind));
  m.state(to_wire(alarm.state));
  m.severity(to_wire(alarm.severity));
  m.clear_reason(to_wire(alarm.clear_reason));
  m.predicted(alarm.predicted);
  m.maneuver_id(alarm.maneuver_id.substr(0, 48));
  m.raised_t_s(alarm.raised_t_s);
  m.cleared_t_s(alarm.cleared_t_s);
  m.acknowledged_t_s(alarm.acknowledged_t_s);
  m.window_start_t_s(alarm.window_start_t_s);
  m.window_end_t_s(alarm.window_end_t_s);
  m.value(alarm.value);
  m.threshold(alarm.threshold);
  m.direction_B(bus::to_wire(alarm.direction_B));
  m.message(alarm.message.substr(0, 160));
  if (!alarm_writer_->write(m)) ++rt_.counters().errors;
  alarms_on_bus_.insert(alarm.id);
  std::string line = std::string(thermal::severity_name(alarm.severity)) + (alarm.predicted ? " predicted alarm " : " alarm ") + alarm.id +
                     " " + state_name(alarm.state) + ": " + alarm.message;
  if (alarm.state == thermal::AlarmState::kCleared) line += std::string("; cleared: ") + thermal::clear_reason_name(alarm.clear_reason);
  rt_.log().info(line);
  dirty_ = true;
}

void ThermalMonitorService::process(const gnc::EphemerisState& e, const gnc::AttitudeState& a) {
  const double t = e.header().stamp().t_s();
  rt_.set_sim_time(t);
  last_tick_ = e.header().stamp().tick();
  ++rt_.counters().ticks;
  std::size_t changed = 0;
  const auto emit = [&](const std::vector<thermal::Alarm>& list) {
    for (const auto& alarm : list) publish(alarm, t);
    changed += list.size();
  };
  const std::string context = a.command_id().to_string();
  if (!have_context_ || context != maneuver_id_) {
    // A new maneuver or hold: dwell is accumulated from its start.
    emit(alarms_.on_maneuver_change(t));
    monitor_.reset();
    maneuver_id_ = context;
    have_context_ = true;
    min_window_avg_ = -1.0;
    missed_ticks_ = 0;
    rebuilt_ = false;
  }
  if (!bus::is_valid_unit(a.q_B_I()) || !bus::is_finite(e.sun_I())) {
    ++rt_.counters().errors;
    rt_.log().warn("tick " + std::to_string(last_tick_) + ": invalid attitude or sun vector, sample skipped");
    return;
  }
  gnc::ThermalStatus status;
  status.maneuver_id(maneuver_id_.substr(0, 48));
  status.window_defined(false);
  status.window_start_t_s(0.0);
  status.window_avg_rate_deg_per_min(0.0);
  try {
    const auto sample = thermal::make_sun_sample(t, bus::from_wire(a.q_B_I()), bus::from_wire(e.sun_I()), e.sunlit());
    for (const auto& done : monitor_.push(sample)) {
      emit(alarms_.on_window(t, done.t_start_s, done.avg_rate_deg_per_min, maneuver_id_));
      status.window_defined(done.avg_rate_deg_per_min.has_value());
      status.window_start_t_s(done.t_start_s);
      status.window_avg_rate_deg_per_min(done.avg_rate_deg_per_min.value_or(0.0));
      if (done.avg_rate_deg_per_min && (min_window_avg_ < 0 || *done.avg_rate_deg_per_min < min_window_avg_))
        min_window_avg_ = *done.avg_rate_deg_per_min;
    }
    status.sun_B(bus::to_wire(sample.sun_B));
  } catch (const std::invalid_argument& err) {
    ++rt_.counters().errors;
    rt_.log().warn(std::string("sample rejected: ") + err.what());
  }
  const auto projected = monitor_.projected_window_avg(thermal::kRateWarningLookaheadMin);
  emit(alarms_.on_projection(t, projected, maneuver_id_));
  status.projection_defined(projected.has_value());
  status.projected_window_avg_rate_deg_per_min(projected.value_or(0.0));
  const thermal::SsvReport r = monitor_.report();
  emit(alarms_.on_dwell(t, r.max_cone_dwell_min, r.max_cone_dwell_dir_B, maneuver_id_));
  status.header(bus::make_header(rt_.name(), ++seq_, t, last_tick_));
  status.sunlit(e.sunlit());
  status.sun_rate_deg_per_min(monitor_.last_sun_rate_deg_per_min().value_or(0.0));
  status.min_window_avg_rate_deg_per_min(min_window_avg_);
  status.max_cone_dwell_min(r.max_cone_dwell_min);
  status.max_cone_dwell_dir_B(bus::to_wire(r.max_cone_dwell_dir_B));
  status.axis_dwell_min(r.axis_dwell_min);
  status.rate_ssv(r.rate_ssv);
  status.dwell_ssv(r.dwell_ssv);
  status.active_alarms(static_cast<std::uint32_t>(alarms_.active_count()));
  status.missed_ticks(missed_ticks_);
  status.rebuilt(rebuilt_);
  if (changed > 0) save();  // alarms are never lost: saved before the status that counts them goes out
  if (status_writer_->write(status)) ++rt_.counters().samples_out; else ++rt_.counters().errors;
}

void ThermalMonitorService::on_plan(const gnc::ManeuverPlan& p) {
  const std::string id = p.plan_id().to_string();
  for (const auto& alarm : alarms_.on_prediction(rt_.sim_time(), id, p.rate_ssv(), p.min_sunlit_avg_rate_deg_per_min(), p.dwell_ssv(),
                                                 p.max_cone_dwell_min()))
    publish(alarm, rt_.sim_time());
  save();
}

void ThermalMonitorService::on_ground_command(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  try {
    std::vector<thermal::Alarm> acked;
    if (c.ack_all()) acked = alarms_.acknowledge_all(rt_.sim_time());
    else acked.push_back(alarms_.acknowledge(c.alarm_id().to_string(), rt_.sim_time()));
    ++rt_.counters().commands_accepted;
    rt_.ack(id, gnc::ACK_ACCEPTED);
    for (const auto& alarm : acked) publish(alarm, rt_.sim_time());
    unregister_pruned_alarms();
    save();
    rt_.ack(id, gnc::ACK_COMPLETED, std::to_string(acked.size()) + " alarm(s) acknowledged");
  } catch (const std::invalid_argument& e) {
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, e.what());
  }
}

// The tracker keeps the newest acknowledged alarms only; an alarm it pruned is unregistered from the transient-
// local writer too, so neither the tracker nor the writer's instances grow in a long run.
void ThermalMonitorService::unregister_pruned_alarms() {
  for (auto it = alarms_on_bus_.begin(); it != alarms_on_bus_.end();) {
    if (alarms_.alarms().count(*it)) {
      ++it;
      continue;
    }
    gnc::SsvAlarm key;
    key.alarm_id(*it);
    if (!alarm_writer_->unregister(key)) rt_.log().warn("could not unregister pruned alarm " + *it);
    it = alarms_on_bus_.erase(it);
  }
}

void ThermalMonitorService::save() {
  nlohmann::json s{{"alarms", thermal::snapshot(alarms_)},
                   {"monitor", thermal::snapshot(monitor_)},
                   {"maneuver_id", maneuver_id_},
                   {"have_context", have_context_},
                   {"last_tick", last_tick_},
                   {"missed_ticks", missed_ticks_},
                   {"rebuilt", rebuilt_},
                   {"min_window_avg", min_window_avg_},
                   {"t_s", rt_.sim_time()},
                   {"seq", seq_},
                   {"alarm_seq", alarm_seq_}};
  rt_.checkpoint(std::move(s));
  dirty_ = false;
  last_save_ = std::chrono::steady_clock::now();
}

void ThermalMonitorService::restore(const nlohmann::json& s) {
  try {
    thermal::AlarmTracker alarms(config_.thermal);
    thermal::restore(alarms, s.at("alarms"));
    thermal::SsvMonitor monitor(config_.thermal);
    thermal::restore(monitor, s.at("monitor"));
    alarms_ = std::move(alarms);
    monitor_ = std::move(monitor);
    maneuver_id_ = s.at("maneuver_id").get<std::string>();
    have_context_ = s.at("have_context").get<bool>();
    last_tick_ = s.at("last_tick").get<std::uint64_t>();
    missed_ticks_ = s.at("missed_ticks").get<std::uint64_t>();
    rebuilt_ = s.at("rebuilt").get<bool>();
    min_window_avg_ = s.at("min_window_avg").get<double>();
    seq_ = s.at("seq").get<std::uint64_t>();
    alarm_seq_ = s.at("alarm_seq").get<std::uint64_t>();
    rt_.set_sim_time(s.at("t_s").get<double>());
    if (have_context_) pairing_.resume_after(last_tick_);
    rt_.counters().restored = true;
    rt_.log().info("resumed after tick " + std::to_string(last_tick_) + " with " + std::to_string(alarms_.alarms().size()) + " alarm(s)");
  } catch (const std::exception& err) {
    ++rt_.counters().errors;
    rt_.log().error(std::string("checkpoint unusable (") + err.what() + "); starting with no alarms and empty windows");
  }
}

int ThermalMonitorService::run() {
  rt_.log().info("domain " + std::to_string(rt_.bus().domain_id()) + ", cone " + std::to_string(thresholds_.cone_half_angle_deg) +
                 " deg, window " + std::to_string(thresholds_.window_min) + " min");
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [this] {
    if (have_context_ && std::chrono::steady_clock::now() - last_save_ >= kSavePeriod) save();
  };
  loop.detail = [this] {
    std::string d = maneuver_id_.empty() ? std::string("idle") : "monitoring " + maneuver_id_;
    if (rebuilt_) d += "; rebuilt across " + std::to_string(missed_ticks_) + " missed ticks";
    return d;
  };
  return rt_.run(loop);
}

}  // namespace gnc::services
