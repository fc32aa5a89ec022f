#include "actuator_sim_service.hpp"

#include <cmath>
#include <sstream>

#include "bus/shutdown.hpp"
#include "frames/attitude_arg.hpp"
#include "spacecraft/environment_torques.hpp"
#include "spacecraft/orbit_sampler.hpp"

namespace gnc::services {

ActuatorSimService::ActuatorSimService(bus::Bus& bus, const config::IssConfig& config, const ActuatorSimServiceOptions& options)
    : bus_(bus), config_(config), options_(options) {
  frames::parse_attitude(options_.initial_attitude);  // fail at start on a bad option
  core_ = std::make_unique<spacecraft::ActuatorSimCore>(spacecraft::make_spacecraft_model(config_));
  health_ = std::make_unique<bus::HealthReporter>(bus_, "gnc-actuator-sim");
  state_writer_ = std::make_unique<bus::Writer<gnc::AttitudeState, gnc::AttitudeStatePubSubType>>(bus_, bus::kAttitudeState);
  ephemeris_reader_ = std::make_unique<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>>(
      bus_, bus::kEphemerisState, [this](const gnc::EphemerisState& e, const auto&) { events_.post([this, e] { on_ephemeris(e); }); });
  command_reader_ = std::make_unique<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>>(
      bus_, bus::kAttitudeCommand, [this](const gnc::AttitudeCommand& c, const auto&) { events_.post([this, c] { on_command(c); }); },
      [this](const bus::LivelinessChange& c) {
        events_.post([this, c] {
          planner_alive_ = c.alive_count;
          if (c.alive_count == 0 && planner_streaming_) {
            planner_streaming_ = false;
            log_.warn("planner's attitude/command writer lost liveliness: not waiting for commands");
          }
        });
      });
}

void ActuatorSimService::on_command(const gnc::AttitudeCommand& c) {
  ++counters_.samples_in;
  const std::uint64_t tick = c.header().stamp().tick();
  last_command_tick_ = last_command_tick_ ? std::max(*last_command_tick_, tick) : tick;
  planner_streaming_ = c.streaming();
  spacecraft::AttitudeCommand cmd;
  cmd.t_s = c.header().stamp().t_s();
  cmd.q_B_I = bus::from_wire(c.q_B_I());
  cmd.w_B = bus::from_wire(c.w_B());
  cmd.wdot_B = bus::from_wire(c.w_dot_B());
  cmd.tau_ff_B = bus::from_wire(c.tau_ff_B());
  const auto verdict = core_->submit(cmd);
  if (verdict.accepted) {
    ++counters_.commands_accepted;
    command_ids_[cmd.t_s] = c.command_id().to_string();
    while (command_ids_.size() > 64) command_ids_.erase(command_ids_.begin());
  } else {
    ++counters_.commands_rejected;
    last_rejection_ = "command for tick " + std::to_string(tick) + " rejected: " + verdict.reason;
    log_.warn(last_rejection_);
  }
  advance();
}

void ActuatorSimService::on_ephemeris(const gnc::EphemerisState& e) {
  ++counters_.samples_in;
  pending_[e.header().stamp().tick()] = e;
  advance();
}

void ActuatorSimService::publish_state(std::uint64_t tick, const spacecraft::ActuatorTick& r) {
  gnc::AttitudeState s;
  s.header(bus::make_header("gnc-actuator-sim", ++seq_, r.t_s, tick));
  s.q_B_I(bus::to_wire(r.q_B_I));
  s.q_B_L(bus::to_wire(r.q_B_L));
  s.yaw_deg(r.ypr.yaw_deg);
  s.pitch_deg(r.ypr.pitch_deg);
  s.roll_deg(r.ypr.roll_deg);
  s.w_B(bus::to_wire(r.w_B));
  s.tau_cmd_B(bus::to_wire(r.tau_cmd_B));
  s.tau_applied_B(bus::to_wire(r.tau_applied_B));
  if (model_) {
    const auto orbit = spacecraft::orbit_sampler(*model_)(r.t_s);
    s.tau_env_B(bus::to_wire(spacecraft::environment_torque_B(core_->model(), r.q_B_I, orbit)));
  }
  s.propellant_kg(r.propellant_used_kg);
  s.mode(std::string(spacecraft::to_string(r.mode)));
  s.command_id(r.mode == spacecraft::ActuatorMode::kTracking ? active_command_id_.substr(0, 48) : std::string());
  s.attitude_error_deg(math::rad_to_deg(r.attitude_error_rad));
  if (state_writer_->write(s)) ++counters_.samples_out; else ++counters_.errors;
}

void ActuatorSimService::advance() {
  while (!pending_.empty()) {
    auto it = pending_.begin();
    const gnc::EphemerisState& e = it->second;
    const std::uint64_t k = it->first;
    if (!last_ephemeris_) {
      // First tick: the vehicle starts holding the initial attitude in LVLH.
      model_ = bus::make_ephemeris_model(config_.orbit, bus::scenario_of(e));
      const auto snap = bus::from_wire(e);
      const auto hold = spacecraft::lvlh_hold_state(snap, frames::parse_attitude(options_.initial_attitude).q_B_L());
      core_->reset(snap.t_s, hold.q_B_I, hold.w_B);
      spacecraft::ActuatorTick initial;
      initial.t_s = snap.t_s;
      initial.q_B_I = hold.q_B_I;
      initial.q_B_L = math::canonical(hold.q_B_I * snap.q_L_I.conjugate());
      initial.ypr = frames::ypr_from_q_B_L(initial.q_B_L);
      initial.w_B = hold.w_B;
      initial.mode = core_->state().mode;
      log_.set_sim_time(snap.t_s);
      log_.info("initial attitude " + options_.initial_attitude + " at tick " + std::to_string(k));
      publish_state(k, initial);
      last_ephemeris_ = e;
      pending_.erase(it);
      continue;
    }
    const std::uint64_t prev = last_ephemeris_->header().stamp().tick();
    if (k <= prev) {  // duplicate or stale
      pending_.erase(it);
      continue;
    }
    // The command answering tick prev must be in before stepping over [t_prev, t_k] (while the planner streams).
    const bool need_command = planner_streaming_ && planner_alive_ > 0 && (!last_command_tick_ || *last_command_tick_ < prev);
    if (need_command) {
      if (!waiting_) {
        waiting_ = true;
        waiting_since_ = std::chrono::steady_clock::now();
        return;
      }
      if (std::chrono::steady_clock::now() - waiting_since_ < std::chrono::duration<double>(options_.command_wait_s)) return;
      log_.warn("no command for tick " + std::to_string(prev) + " after " + std::to_string(options_.command_wait_s) + " s; stepping without it");
      ++counters_.errors;
    }
    waiting_ = false;
    const auto snap_prev = bus::from_wire(*last_ephemeris_);
    const double dt = e.header().stamp().t_s() - snap_prev.t_s;
    try {
      const auto result = core_->step(snap_prev, spacecraft::orbit_sampler(*model_), std::nullopt, dt);
      if (const auto& active = core_->state().active_command) {
        const auto id = command_ids_.find(active->t_s);
        if (id != command_ids_.end()) active_command_id_ = id->second;
      }
      log_.set_sim_time(result.t_s);
      publish_state(k, result);
      ++counters_.ticks;
    } catch (const std::invalid_argument& err) {
      ++counters_.errors;
      log_.error(std::string("step failed: ") + err.what() + "; re-initialising at tick " + std::to_string(k));
      last_ephemeris_.reset();
      continue;  // re-run this tick as a first tick
    }
    last_ephemeris_ = e;
    pending_.erase(it);
  }
}

int ActuatorSimService::run() {
  log_.info("domain " + std::to_string(bus_.domain_id()) + ", initial attitude " + options_.initial_attitude);
  auto wait = std::chrono::milliseconds(20);
  while (!bus::shutdown_requested()) {
    events_.run_for(wait);
    if (waiting_) advance();
    wait = std::chrono::milliseconds(waiting_ ? 5 : 20);
    const auto& st = core_->state();
    std::string detail = std::string(spacecraft::to_string(st.mode)) +
                         (st.mode == spacecraft::ActuatorMode::kSafeHold ? " (" + st.safe_hold_reason + ")" : "");
    if (!last_rejection_.empty()) detail += "; last rejection: " + last_rejection_;
    health_->update(st.mode == spacecraft::ActuatorMode::kSafeHold ? "DEGRADED" : "RUNNING", st.t_s, counters_, detail);
  }
  log_.info("shutting down");
  return 0;
}

}  // namespace gnc::services
