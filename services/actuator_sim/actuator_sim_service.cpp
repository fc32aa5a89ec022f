#include "actuator_sim_service.hpp"

#include <cmath>

#include "bus/cdr_codec.hpp"
#include "frames/attitude_arg.hpp"
#include "spacecraft/actuator_sim_snapshot.hpp"
#include "spacecraft/environment_torques.hpp"
#include "spacecraft/orbit_sampler.hpp"

namespace gnc::services {
namespace {

// Ticks received ahead of the one the sim can step to (it waits for a command): more means the clock master is
// not waiting for us, and the oldest are dropped (counted as errors).
constexpr std::size_t kMaxPendingTicks = 1000;
constexpr std::size_t kRememberedCommandIds = 64;  // id changes

}  // namespace

ActuatorSimService::ActuatorSimService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const ActuatorSimServiceOptions& options)
    : rt_(rt), config_(config), options_(options) {
  core_ = std::make_unique<spacecraft::ActuatorSimCore>(spacecraft::make_spacecraft_model(config_));
  if (const auto& saved = rt_.restored_state()) restore(*saved);
  state_writer_ = rt_.writer<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(bus::kAttitudeState);
  ephemeris_reader_ = rt_.reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(
      bus::kEphemerisState, [this](const gnc::EphemerisState& e) { on_ephemeris(e); });
  command_reader_ = rt_.reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(
      bus::kAttitudeCommand, [this](const gnc::AttitudeCommand& c) { on_command(c); },
      [this](const bus::LivelinessChange& c) { on_planner_liveliness(c); });
}

void ActuatorSimService::on_planner_liveliness(const bus::LivelinessChange& c) {
  planner_alive_ = c.alive_count;
  if (c.alive_count == 0 && planner_streaming_) {
    planner_streaming_ = false;
    rt_.log().warn("planner's attitude/command writer lost liveliness: not waiting for commands");
  }
  if (waiting_) advance();
}

bool ActuatorSimService::planner_present() const {
  return planner_alive_ > 0 || (planner_alive_ < 0 && command_reader_ && command_reader_->matched() > 0);
}

void ActuatorSimService::remember_command_id(double t_s, const std::string& id) {
  // Only where the id changes: a maneuver streams one id for thousands of ticks, and this map is checkpointed
  // every tick. The id of a command at t is the entry at or before t.
  const auto after = command_ids_.upper_bound(t_s);
  if (after != command_ids_.begin() && std::prev(after)->second == id) return;
  command_ids_[t_s] = id;
  while (command_ids_.size() > kRememberedCommandIds) command_ids_.erase(command_ids_.begin());
}

void ActuatorSimService::on_command(const gnc::AttitudeCommand& c) {
  ++rt_.counters().samples_in;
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
    ++rt_.counters().commands_accepted;
    remember_command_id(cmd.t_s, c.command_id().to_string());
  } else if (!last_ephemeris_ || tick > last_ephemeris_->header().stamp().tick()) {
    // A command older than the accepted ones is the history a restarted reader receives again: not an error.
    ++rt_.counters().commands_rejected;
    last_rejection_ = "command for tick " + std::to_string(tick) + " rejected: " + verdict.reason;
    rt_.log().warn(last_rejection_);
  }
  advance();
}

void ActuatorSimService::on_ephemeris(const gnc::EphemerisState& e) {
  ++rt_.counters().samples_in;
  const std::uint64_t k = e.header().stamp().tick();
  if (last_ephemeris_ && k == last_ephemeris_->header().stamp().tick() && last_answer_) {
    // The tick we are at, sent again (our restart, or the clock master's): answer it again, unchanged.
    if (state_writer_->write(*last_answer_)) ++rt_.counters().samples_out; else ++rt_.counters().errors;
    return;
  }
  pending_[k] = e;
  while (pending_.size() > kMaxPendingTicks) {
    pending_.erase(pending_.begin());
    ++rt_.counters().errors;
  }
  advance();
}

void ActuatorSimService::answer(std::uint64_t tick, const spacecraft::ActuatorTick& r) {
  gnc::AttitudeState s;
  s.header(bus::make_header(rt_.name(), ++seq_, r.t_s, tick));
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
  last_answer_ = s;
  // Persist before answering: whatever the clock master has seen answered survives a crash.
  rt_.checkpoint(snapshot());
  if (state_writer_->write(s)) ++rt_.counters().samples_out; else ++rt_.counters().errors;
}

void ActuatorSimService::start_at(const gnc::EphemerisState& e) {
  // First tick without a checkpoint: the vehicle starts holding the initial attitude in LVLH.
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
  rt_.set_sim_time(snap.t_s);
  rt_.log().info("initial attitude " + options_.initial_attitude + " at tick " + std::to_string(e.header().stamp().tick()));
  last_ephemeris_ = e;
  answer(e.header().stamp().tick(), initial);
}

void ActuatorSimService::advance() {
  while (!pending_.empty()) {
    auto it = pending_.begin();
    const gnc::EphemerisState e = it->second;
    const std::uint64_t k = it->first;
    if (!last_ephemeris_) {
      pending_.erase(it);
      start_at(e);
      continue;
    }
    const std::uint64_t prev = last_ephemeris_->header().stamp().tick();
    if (k <= prev) {  // history already stepped over
      pending_.erase(it);
      continue;
    }
    // The command answering tick prev must be in before stepping over [t_prev, t_k]. In lockstep the clock publishes
    // tick k only once the planner (a required peer) answered k-1, so that command exists and is waited for whatever
    // the planner's liveliness says: a restarted planner's writer may be matched by the clock before it is by us,
    // and stepping on without it put the vehicle in safe hold for ~230 ticks. Paced, it is waited for only while
    // a live planner streams.
    const bool lockstep = e.time_scale() == 0.0;
    const bool need_command =
        (lockstep || (planner_streaming_ && planner_present())) && (!last_command_tick_ || *last_command_tick_ < prev);
    if (need_command) {
      if (!waiting_) {
        waiting_ = true;
        waiting_since_ = std::chrono::steady_clock::now();
        return;
      }
      if (std::chrono::steady_clock::now() - waiting_since_ < std::chrono::duration<double>(options_.command_wait_s)) return;
      rt_.log().warn("no command for tick " + std::to_string(prev) + " after " + std::to_string(options_.command_wait_s) + " s; stepping without it");
      ++rt_.counters().errors;
    }
    waiting_ = false;
    const auto snap_prev = bus::from_wire(*last_ephemeris_);
    const double dt = e.header().stamp().t_s() - snap_prev.t_s;
    pending_.erase(it);
    try {
      const auto result = core_->step(snap_prev, spacecraft::orbit_sampler(*model_), std::nullopt, dt);
      if (const auto& active = core_->state().active_command) {
        const auto after = command_ids_.upper_bound(active->t_s);
        if (after != command_ids_.begin()) active_command_id_ = std::prev(after)->second;
      }
      rt_.set_sim_time(result.t_s);
      last_ephemeris_ = e;
      answer(k, result);
      ++rt_.counters().ticks;
    } catch (const std::invalid_argument& err) {
      // A tick the core cannot step to (e.g. not after the state's time): refused, the vehicle state is kept.
      ++rt_.counters().errors;
      rt_.log().error("tick " + std::to_string(k) + " refused: " + err.what());
    }
  }
}

nlohmann::json ActuatorSimService::snapshot() const {
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& [t, id] : command_ids_) ids.push_back({t, id});
  return {{"core", spacecraft::snapshot(*core_)},
          {"ephemeris", bus::encode_sample<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(*last_ephemeris_)},
          {"answer", bus::encode_sample<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(*last_answer_)},
          {"last_command_tick", last_command_tick_ ? nlohmann::json(*last_command_tick_) : nlohmann::json()},
          {"planner_streaming", planner_streaming_},
          {"command_ids", ids},
          {"active_command_id", active_command_id_},
          {"seq", seq_}};
}

void ActuatorSimService::restore(const nlohmann::json& s) {
  try {
    auto core = std::make_unique<spacecraft::ActuatorSimCore>(spacecraft::make_spacecraft_model(config_));
    spacecraft::restore(*core, s.at("core"));
    const auto e = bus::decode_sample<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(s.at("ephemeris").get<std::string>());
    const auto a = bus::decode_sample<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(s.at("answer").get<std::string>());
    std::map<double, std::string> ids;
    for (const auto& pair : s.at("command_ids")) ids[pair.at(0).get<double>()] = pair.at(1).get<std::string>();
    core_ = std::move(core);
    model_ = bus::make_ephemeris_model(config_.orbit, bus::scenario_of(e));
    last_ephemeris_ = e;
    last_answer_ = a;
    if (!s.at("last_command_tick").is_null()) last_command_tick_ = s.at("last_command_tick").get<std::uint64_t>();
    planner_streaming_ = s.at("planner_streaming").get<bool>();
    command_ids_ = std::move(ids);
    active_command_id_ = s.at("active_command_id").get<std::string>();
    seq_ = s.at("seq").get<std::uint64_t>();
    rt_.counters().restored = true;
    rt_.set_sim_time(core_->state().t_s);
    rt_.log().info("resumed at tick " + std::to_string(e.header().stamp().tick()) + ": propellant used " +
                   std::to_string(core_->state().propellant_used_kg) + " kg, " + std::string(spacecraft::to_string(core_->state().mode)));
  } catch (const std::exception& err) {
    // A checkpoint this build cannot read is not fatal: the vehicle starts over from the initial attitude, loudly.
    ++rt_.counters().errors;
    rt_.log().error(std::string("checkpoint unusable (") + err.what() + "); starting from the initial attitude");
  }
}

int ActuatorSimService::run() {
  rt_.log().info("domain " + std::to_string(rt_.bus().domain_id()) +
                 (last_ephemeris_ ? std::string(", resuming from the checkpoint") : ", initial attitude " + options_.initial_attitude));
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [this] {
    if (waiting_) advance();
  };
  loop.wait = [this] { return std::chrono::milliseconds(waiting_ ? 5 : 20); };
  loop.state = [this] { return core_->state().mode == spacecraft::ActuatorMode::kSafeHold ? std::string("DEGRADED") : std::string("RUNNING"); };
  loop.detail = [this] {
    const auto& st = core_->state();
    std::string detail = std::string(spacecraft::to_string(st.mode)) +
                         (st.mode == spacecraft::ActuatorMode::kSafeHold ? " (" + st.safe_hold_reason + ")" : "");
    if (!last_rejection_.empty()) detail += "; last rejection: " + last_rejection_;
    return detail;
  };
  return rt_.run(loop);
}

}  // namespace gnc::services
