#include "spacecraft/actuator_sim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gnc::spacecraft {

namespace {

std::string seconds(double t_s) {
  std::ostringstream s;
  s.precision(12);
  s << t_s << " s";
  return s.str();
}

}  // namespace

std::string_view to_string(ActuatorMode mode) {
  return mode == ActuatorMode::kTracking ? "TRACKING" : "SAFE_HOLD";
}

AttitudeState lvlh_hold_state(const ephem::EphemerisSnapshot& at, const Quat& q_B_L) {
  AttitudeState s;
  s.q_B_I = (q_B_L.normalized() * at.q_L_I).normalized();
  s.w_B = s.q_B_I * at.w_LI_I;
  return s;
}

ActuatorSimCore::ActuatorSimCore(const SpacecraftModel& model, const ActuatorSimOptions& options)
    : model_(model), options_(options), gains_(design_controller(model, options.controller)) {
  if (!std::isfinite(options.command_timeout_s) || !(options.command_timeout_s > 0.0))
    throw std::invalid_argument("actuator sim: command timeout must be positive");
  if (!std::isfinite(options.max_substep_s) || !(options.max_substep_s > 0.0))
    throw std::invalid_argument("actuator sim: max substep must be positive");
  if (options.max_queued_commands == 0) throw std::invalid_argument("actuator sim: command queue must hold >= 1");
}

void ActuatorSimCore::reset(double t_s, const Quat& q_B_I, const Vec3& w_B, double propellant_used_kg) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("actuator sim reset: time is not finite");
  if (!math::is_unit_quaternion(q_B_I.w(), q_B_I.x(), q_B_I.y(), q_B_I.z(), 1e-6))
    throw std::invalid_argument("actuator sim reset: q_B_I must be a finite unit quaternion (within 1e-6)");
  if (!w_B.allFinite()) throw std::invalid_argument("actuator sim reset: w_B is not finite");
  if (!std::isfinite(propellant_used_kg) || propellant_used_kg < 0.0)
    throw std::invalid_argument("actuator sim reset: propellant used must be >= 0");
  state_ = ActuatorSimState{};
  state_.t_s = t_s;
  state_.q_B_I = math::canonical(q_B_I);
  state_.w_B = w_B;
  state_.propellant_used_kg = propellant_used_kg;
  queued_.clear();
  any_accepted_ = false;
  latest_accepted_t_s_ = 0.0;
}

std::optional<double> ActuatorSimCore::latest_accepted_t_s() const {
  return any_accepted_ ? std::optional<double>(latest_accepted_t_s_) : std::nullopt;
}

void ActuatorSimCore::restore(const ActuatorSimState& state, const std::deque<AttitudeCommand>& queued,
                              std::optional<double> latest_accepted_t_s) {
  const auto refuse = [](const std::string& why) { throw std::invalid_argument("actuator sim restore: " + why); };
  if (!std::isfinite(state.t_s)) refuse("time is not finite");
  if (!math::is_unit_quaternion(state.q_B_I.w(), state.q_B_I.x(), state.q_B_I.y(), state.q_B_I.z(), 1e-6))
    refuse("q_B_I must be a finite unit quaternion (within 1e-6)");
  if (!state.w_B.allFinite()) refuse("w_B is not finite");
  if (!std::isfinite(state.propellant_used_kg) || state.propellant_used_kg < 0.0) refuse("propellant used must be >= 0");
  if (state.hold_q_B_L && !math::is_unit_quaternion(state.hold_q_B_L->w(), state.hold_q_B_L->x(), state.hold_q_B_L->y(),
                                                    state.hold_q_B_L->z(), 1e-6))
    refuse("latched hold attitude must be a unit quaternion");
  if (state.mode == ActuatorMode::kTracking && !state.active_command) refuse("TRACKING without an active command");
  if (state.active_command)
    if (auto error = command_content_error(*state.active_command, options_.limits)) refuse("active command: " + *error);
  if (queued.size() > options_.max_queued_commands) refuse("more queued commands than the queue holds");
  for (std::size_t i = 0; i < queued.size(); ++i) {
    if (auto error = command_content_error(queued[i], options_.limits)) refuse("queued command: " + *error);
    if (i > 0 && !(queued[i].t_s > queued[i - 1].t_s)) refuse("queued commands out of time order");
  }
  if (!queued.empty() && state.active_command && queued.front().t_s < state.active_command->t_s)
    refuse("queued command older than the active one");
  if ((state.active_command || !queued.empty()) && !latest_accepted_t_s) refuse("commands but no latest accepted time");
  if (latest_accepted_t_s && (!std::isfinite(*latest_accepted_t_s) || (!queued.empty() && *latest_accepted_t_s < queued.back().t_s)))
    refuse("latest accepted time older than the queued commands");
  state_ = state;
  queued_ = queued;
  any_accepted_ = latest_accepted_t_s.has_value();
  latest_accepted_t_s_ = latest_accepted_t_s.value_or(0.0);
}

CommandVerdict ActuatorSimCore::submit(const AttitudeCommand& command) {
  if (auto error = command_content_error(command, options_.limits)) return {false, *error};
  if (any_accepted_ && command.t_s < latest_accepted_t_s_)
    return {false, "command time " + seconds(command.t_s) + " is older than the latest accepted command (" +
                       seconds(latest_accepted_t_s_) + ")"};
  if (command.t_s > state_.t_s + options_.command_timeout_s)
    return {false, "command time " + seconds(command.t_s) + " is more than the timeout (" +
                       seconds(options_.command_timeout_s) + ") ahead of the simulator time " + seconds(state_.t_s)};
  if (queued_.size() >= options_.max_queued_commands) return {false, "command queue is full"};
  AttitudeCommand accepted = command;
  accepted.q_B_I = math::canonical(command.q_B_I);
  // A command with the same time replaces the queued one (a re-plan answering the same tick).
  if (!queued_.empty() && queued_.back().t_s == accepted.t_s) queued_.back() = accepted;
  else queued_.push_back(accepted);
  latest_accepted_t_s_ = accepted.t_s;
  any_accepted_ = true;
  return {true, {}};
}

void ActuatorSimCore::update_mode(const ephem::EphemerisSnapshot& at) {
  // Tick times are sums of dt and carry rounding: compare with a 1 ns tolerance.
  constexpr double kTimeTolerance_s = 1e-9;
  const double t = state_.t_s;
  while (!queued_.empty() && queued_.front().t_s <= t + kTimeTolerance_s) {
    state_.active_command = queued_.front();
    queued_.pop_front();
  }
  const bool fresh = state_.active_command && t - state_.active_command->t_s <= options_.command_timeout_s + kTimeTolerance_s;
  if (fresh) {
    state_.mode = ActuatorMode::kTracking;
    state_.safe_hold_reason.clear();
    state_.hold_q_B_L.reset();
    return;
  }
  if (state_.mode == ActuatorMode::kTracking || !state_.hold_q_B_L) {
    // Entering safe hold (or first step after reset): hold the attitude the body has now, in LVLH.
    state_.hold_q_B_L = math::canonical(state_.q_B_I * at.q_L_I.conjugate());
    if (state_.active_command)
      state_.safe_hold_reason = "command timeout: last command at " + seconds(state_.active_command->t_s) +
                                ", no command for more than " + seconds(options_.command_timeout_s);
  }
  state_.mode = ActuatorMode::kSafeHold;
}

AttitudeReference ActuatorSimCore::reference_at(const ephem::EphemerisSnapshot& at) {
  AttitudeReference ref;
  if (state_.mode == ActuatorMode::kTracking) {
    const AttitudeCommand& c = *state_.active_command;
    const double dt = std::max(0.0, state_.t_s - c.t_s);  // in [0, timeout]
    // Second-order extrapolation: mean rate over the gap, rate advanced by the commanded acceleration.
    ref.q_B_I = math::propagate_constant_rate(c.q_B_I, c.w_B + 0.5 * dt * c.wdot_B, dt);
    ref.w_B = c.w_B + dt * c.wdot_B;
    ref.tau_ff_B = c.tau_ff_B;
    return ref;
  }
  // LVLH hold: the reference body is fixed in LVLH, so it turns with w_LI_I; its rate derivative
  // R_R_I ẇ_LI_I (≈ 1.4e-9 rad/s², ≤ 0.08 N·m through J) is neglected.
  const AttitudeState hold = lvlh_hold_state(at, *state_.hold_q_B_L);
  ref.q_B_I = hold.q_B_I;
  ref.w_B = hold.w_B;
  ref.tau_ff_B = inverse_dynamics_torque_B(model_, hold.q_B_I, hold.w_B, Vec3::Zero(),
                                           OrbitSample{at.orbit.r_I, at.orbit.v_I});
  return ref;
}

ActuatorTick ActuatorSimCore::report(const ephem::EphemerisSnapshot& at) const {
  if (!std::isfinite(at.t_s) || std::abs(at.t_s - state_.t_s) > 1e-6)
    throw std::invalid_argument("actuator sim report: ephemeris time " + seconds(at.t_s) +
                                " does not match the simulator time " + seconds(state_.t_s));
  ActuatorTick tick;
  tick.t_s = state_.t_s;
  tick.q_B_I = state_.q_B_I;
  tick.q_B_L = math::canonical(state_.q_B_I * at.q_L_I.conjugate());
  tick.ypr = frames::ypr_from_q_B_L(tick.q_B_L);
  tick.w_B = state_.w_B;
  tick.propellant_used_kg = state_.propellant_used_kg;
  tick.mode = state_.mode;
  tick.safe_hold_reason = state_.safe_hold_reason;
  return tick;
}

ActuatorTick ActuatorSimCore::step(const ephem::EphemerisSnapshot& at, const std::optional<AttitudeCommand>& command,
                                   double dt_s) {
  return step(at, orbit_sampler(at), command, dt_s);
}

ActuatorTick ActuatorSimCore::step(const ephem::EphemerisSnapshot& at, const OrbitSampler& orbit_at,
                                   const std::optional<AttitudeCommand>& command, double dt_s) {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) throw std::invalid_argument("actuator sim step: dt must be positive");
  if (!std::isfinite(at.t_s) || std::abs(at.t_s - state_.t_s) > 1e-6)
    throw std::invalid_argument("actuator sim step: ephemeris time " + seconds(at.t_s) +
                                " does not match the simulator time " + seconds(state_.t_s) + " (reset first)");
  if (dt_s < model_.min_on_time_s)
    throw std::invalid_argument("actuator sim step: control cycle " + seconds(dt_s) +
                                " is shorter than the thrusters' minimum on-time " + seconds(model_.min_on_time_s) +
                                "; PWM inside a cycle could never fire (use a control rate <= " +
                                std::to_string(static_cast<int>(1.0 / model_.min_on_time_s)) + " Hz)");
  ActuatorTick tick;
  if (command) tick.command_verdict = submit(*command);

  update_mode(at);
  const AttitudeReference ref = reference_at(at);
  const AttitudeState start{state_.q_B_I, state_.w_B};
  const ControlOutput control = attitude_control(gains_, ref, start);
  const ThrusterFiring firing =
      pulse_width_modulate(control.tau_cmd_B, gains_.tau_max_nm, dt_s, model_.min_on_time_s);

  // Segments between pulse ends: the torque is constant inside each, so RK4 keeps its order.
  std::array<double, 4> ends{firing.on_time_s(0), firing.on_time_s(1), firing.on_time_s(2), dt_s};
  std::sort(ends.begin(), ends.end());
  AttitudeState s = start;
  double from = 0.0;
  for (double to : ends) {
    if (!(to > from)) continue;
    const Vec3 tau = firing_torque_B(firing, gains_.tau_max_nm, 0.5 * (from + to));
    s = propagate_attitude(model_, s, state_.t_s + from, to - from, tau, orbit_at, options_.max_substep_s);
    from = to;
  }

  tick.propellant_tick_kg = firing_propellant_kg(firing, model_);
  state_.propellant_used_kg += tick.propellant_tick_kg;
  state_.t_s = at.t_s + dt_s;
  state_.q_B_I = math::canonical(s.q_B_I);
  state_.w_B = s.w_B;

  tick.t_s = state_.t_s;
  tick.q_B_I = state_.q_B_I;
  tick.q_B_L = math::canonical(state_.q_B_I * q_L_I_of(orbit_at(state_.t_s)).conjugate());
  tick.ypr = frames::ypr_from_q_B_L(tick.q_B_L);
  tick.w_B = state_.w_B;
  tick.tau_cmd_B = control.tau_cmd_B;
  tick.tau_applied_B = cycle_average_torque_B(firing, gains_.tau_max_nm, dt_s);
  tick.on_time_s = firing.on_time_s;
  tick.propellant_used_kg = state_.propellant_used_kg;
  tick.mode = state_.mode;
  tick.safe_hold_reason = state_.safe_hold_reason;
  tick.attitude_error_rad = control.attitude_error_B_rad.norm();
  tick.rate_error_rad_per_s = control.rate_error_B_rad_per_s.norm();
  return tick;
}

}  // namespace gnc::spacecraft
