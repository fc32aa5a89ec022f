#include "thermal_monitor_service.hpp"

#include <cmath>

#include "bus/convert.hpp"
#include "bus/shutdown.hpp"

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

// Ticks older than this are dropped if their partner never arrives (a restart, a lost peer).
constexpr std::uint64_t kPairingHorizonTicks = 200;

}  // namespace

ThermalMonitorService::ThermalMonitorService(bus::Bus& bus, const config::IssConfig& config)
    : bus_(bus), thresholds_(config.thermal), monitor_(config.thermal), alarms_(config.thermal) {
  health_ = std::make_unique<bus::HealthReporter>(bus_, "gnc-thermal-monitor");
  status_writer_ = std::make_unique<bus::Writer<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>>(bus_, bus::kThermalStatus);
  alarm_writer_ = std::make_unique<bus::Writer<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>>(bus_, bus::kThermalAlarm);
  acks_ = std::make_unique<bus::AckPublisher>(bus_, "gnc-thermal-monitor");
  ephemeris_reader_ = std::make_unique<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>>(
      bus_, bus::kEphemerisState, [this](const gnc::EphemerisState& e, const auto&) { events_.post([this, e] { on_ephemeris(e); }); });
  attitude_reader_ = std::make_unique<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>>(
      bus_, bus::kAttitudeState, [this](const gnc::AttitudeState& a, const auto&) { events_.post([this, a] { on_attitude(a); }); });
  plan_reader_ = std::make_unique<bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>>(
      bus_, bus::kPlanManeuver, [this](const gnc::ManeuverPlan& p, const auto&) { events_.post([this, p] { on_plan(p); }); });
  ground_reader_ = std::make_unique<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(
      bus_, bus::kGroundCommand, [this](const gnc::GroundCommand& c, const auto&) { events_.post([this, c] { on_ground_command(c); }); });
}

void ThermalMonitorService::on_ephemeris(const gnc::EphemerisState& e) {
  ++counters_.samples_in;
  ephemeris_by_tick_[e.header().stamp().tick()] = e;
  process_ready_ticks();
}

void ThermalMonitorService::on_attitude(const gnc::AttitudeState& a) {
  ++counters_.samples_in;
  attitude_by_tick_[a.header().stamp().tick()] = a;
  process_ready_ticks();
}

void ThermalMonitorService::process_ready_ticks() {
  while (!ephemeris_by_tick_.empty() && !attitude_by_tick_.empty()) {
    const auto e = ephemeris_by_tick_.begin();
    const auto a = attitude_by_tick_.begin();
    if (e->first == a->first) {
      process(e->second, a->second);
      ephemeris_by_tick_.erase(e);
      attitude_by_tick_.erase(a);
    } else if (e->first < a->first) {
      // No attitude will come for this tick any more only if a later one already has; keep it briefly otherwise.
      if (a->first - e->first > kPairingHorizonTicks || attitude_by_tick_.size() > 1) ephemeris_by_tick_.erase(e); else break;
    } else {
      if (e->first - a->first > kPairingHorizonTicks || ephemeris_by_tick_.size() > 1) attitude_by_tick_.erase(a); else break;
    }
  }
}

void ThermalMonitorService::publish(const thermal::Alarm& alarm, double t_s) {
  gnc::SsvAlarm m;
  m.alarm_id(bus::bounded(alarm.id, 64, "alarm_id"));
  m.header(bus::make_header("gnc-thermal-monitor", ++alarm_seq_, t_s, 0));
  m.kind(to_wire(alarm.kind));
  m.state(to_wire(alarm.state));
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
  alarm_writer_->write(m);
  const char* state = alarm.state == thermal::AlarmState::kRaised ? "RAISED" : alarm.state == thermal::AlarmState::kCleared ? "CLEARED" : "ACKNOWLEDGED";
  log_.info(std::string(alarm.predicted ? "predicted alarm " : "alarm ") + alarm.id + " " + state + ": " + alarm.message);
}

void ThermalMonitorService::process(const gnc::EphemerisState& e, const gnc::AttitudeState& a) {
  const double t = e.header().stamp().t_s();
  t_now_ = t;
  log_.set_sim_time(t);
  ++counters_.ticks;
  const std::string context = a.command_id().to_string();
  if (!have_context_ || context != maneuver_id_) {
    // A new maneuver or hold: dwell is accumulated from its start (DESIGN §6 item 3).
    for (const auto& alarm : alarms_.on_maneuver_change(t)) publish(alarm, t);
    monitor_.reset();
    maneuver_id_ = context;
    have_context_ = true;
    min_window_avg_ = -1.0;
  }
  const math::Quat q_B_I = bus::from_wire(a.q_B_I());
  const math::Vec3 sun_I = bus::from_wire(e.sun_I());
  if (!bus::is_valid_unit(a.q_B_I()) || !bus::is_finite(e.sun_I())) {
    ++counters_.errors;
    log_.warn("tick " + std::to_string(e.header().stamp().tick()) + ": invalid attitude or sun vector, sample skipped");
    return;
  }
  gnc::ThermalStatus status;
  status.maneuver_id(maneuver_id_.substr(0, 48));
  status.window_defined(false);
  status.window_start_t_s(0.0);
  status.window_avg_rate_deg_per_min(0.0);
  try {
    const auto sample = thermal::make_sun_sample(t, q_B_I, sun_I, e.sunlit());
    for (const auto& done : monitor_.push(sample)) {
      for (const auto& alarm : alarms_.on_window(t, done.t_start_s, done.avg_rate_deg_per_min, maneuver_id_)) publish(alarm, t);
      status.window_defined(done.avg_rate_deg_per_min.has_value());
      status.window_start_t_s(done.t_start_s);
      status.window_avg_rate_deg_per_min(done.avg_rate_deg_per_min.value_or(0.0));
      if (done.avg_rate_deg_per_min && (min_window_avg_ < 0 || *done.avg_rate_deg_per_min < min_window_avg_))
        min_window_avg_ = *done.avg_rate_deg_per_min;
    }
    status.sun_B(bus::to_wire(sample.sun_B));
  } catch (const std::invalid_argument& err) {
    ++counters_.errors;
    log_.warn(std::string("sample rejected: ") + err.what());
  }
  const thermal::SsvReport r = monitor_.report();
  for (const auto& alarm : alarms_.on_dwell(t, r.max_cone_dwell_min, r.max_cone_dwell_dir_B, maneuver_id_)) publish(alarm, t);
  status.header(bus::make_header("gnc-thermal-monitor", ++seq_, t, e.header().stamp().tick()));
  status.sunlit(e.sunlit());
  status.sun_rate_deg_per_min(monitor_.last_sun_rate_deg_per_min().value_or(0.0));
  status.min_window_avg_rate_deg_per_min(min_window_avg_);
  status.max_cone_dwell_min(r.max_cone_dwell_min);
  status.max_cone_dwell_dir_B(bus::to_wire(r.max_cone_dwell_dir_B));
  status.axis_dwell_min(r.axis_dwell_min);
  status.rate_ssv(r.rate_ssv);
  status.dwell_ssv(r.dwell_ssv);
  status.active_alarms(static_cast<std::uint32_t>(alarms_.active_count()));
  if (status_writer_->write(status)) ++counters_.samples_out; else ++counters_.errors;
}

void ThermalMonitorService::on_plan(const gnc::ManeuverPlan& p) {
  const std::string id = p.plan_id().to_string();
  for (const auto& alarm : alarms_.on_prediction(t_now_, id, p.rate_ssv(), p.min_sunlit_avg_rate_deg_per_min(), p.dwell_ssv(),
                                                 p.max_cone_dwell_min()))
    publish(alarm, t_now_);
}

void ThermalMonitorService::ack(const std::string& id, gnc::AckState state, const std::string& reason) {
  acks_->publish(id, state, t_now_, reason);
}

void ThermalMonitorService::on_ground_command(const gnc::GroundCommand& c) {
  if (c.kind() != gnc::GROUND_ACK_ALARM) return;
  const std::string id = c.command_id().to_string();
  if (id.empty() || !seen_commands_.insert(id).second) return;
  ack(id, gnc::ACK_RECEIVED);
  try {
    std::vector<thermal::Alarm> acked;
    if (c.ack_all()) acked = alarms_.acknowledge_all(t_now_);
    else acked.push_back(alarms_.acknowledge(c.alarm_id().to_string(), t_now_));
    ++counters_.commands_accepted;
    ack(id, gnc::ACK_ACCEPTED);
    for (const auto& alarm : acked) publish(alarm, t_now_);
    ack(id, gnc::ACK_COMPLETED, std::to_string(acked.size()) + " alarm(s) acknowledged");
  } catch (const std::invalid_argument& e) {
    ++counters_.commands_rejected;
    ack(id, gnc::ACK_REJECTED, e.what());
  }
}

int ThermalMonitorService::run() {
  log_.info("domain " + std::to_string(bus_.domain_id()) + ", cone " + std::to_string(thresholds_.cone_half_angle_deg) +
            " deg, window " + std::to_string(thresholds_.window_min) + " min");
  while (!bus::shutdown_requested()) {
    events_.run_for(std::chrono::milliseconds(20));
    health_->update("RUNNING", t_now_, counters_, maneuver_id_.empty() ? "idle" : "monitoring " + maneuver_id_);
  }
  log_.info("shutting down");
  return 0;
}

}  // namespace gnc::services
