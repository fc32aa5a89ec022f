#pragma once
// The actuator simulator's core (docs/design.md §3, §9): one control cycle at a time, no DDS, no clock.
//
// step(t_k → t_k + dt):
//   1. an optional command is validated (finite, unit q_B_I within 1e-6, rate/acceleration bounds, time not
//      older than the latest accepted command nor more than the timeout ahead of t_k) and queued, or rejected
//      with a reason and no change of state;
//   2. the latest queued command with time ≤ t_k becomes active; with no active command younger than the
//      timeout the simulator is in SAFE_HOLD: it latches the LVLH attitude it has at that moment and holds it
//      with zero rate relative to LVLH (feed-forward from the same inverse dynamics the planner uses);
//   3. the controller (attitude_controller.hpp) computes one saturated torque demand from the reference at
//      t_k (the active command extrapolated from its time with its rate and acceleration);
//   4. the thrusters pulse-width modulate it (thrusters.hpp); the dynamics are integrated with RK4 in
//      segments aligned to the pulse ends, each with substeps ≤ max_substep_s, under the environment torques
//      of the actual orbit at the substep times;
//   5. propellant is counted from the actual on-times.
// After reset() the simulator is in SAFE_HOLD (no command yet) until the first command arrives.
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "ephemeris/ephemeris_model.hpp"
#include "frames/euler.hpp"
#include "spacecraft/attitude_command.hpp"
#include "spacecraft/attitude_controller.hpp"
#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/thrusters.hpp"

namespace gnc::spacecraft {

enum class ActuatorMode { kTracking, kSafeHold };
std::string_view to_string(ActuatorMode mode);  // "TRACKING", "SAFE_HOLD"

struct ActuatorSimOptions {
  double command_timeout_s = 1.0;  // 10 cycles at 10 Hz: a missed tick or two is tolerated, a dead planner is not
  CommandLimits limits;
  double max_substep_s = 0.05;     // RK4 error at ISS rates (≤ 1e-2 rad/s) is ~ (w h)⁵ ≈ 1e-16 per substep
  ControllerDesign controller;
  std::size_t max_queued_commands = 1000;
};

struct CommandVerdict {
  bool accepted = false;
  std::string reason;  // empty when accepted
};

struct ActuatorSimState {
  double t_s = 0.0;
  Quat q_B_I = Quat::Identity();
  Vec3 w_B = Vec3::Zero();
  double propellant_used_kg = 0.0;  // since reset, from actual on-times
  ActuatorMode mode = ActuatorMode::kSafeHold;
  std::string safe_hold_reason = "no command yet";
  std::optional<Quat> hold_q_B_L;  // latched LVLH attitude while in SAFE_HOLD
  std::optional<AttitudeCommand> active_command;
};

// What one step reports: the state at the end of the cycle, what the controller asked for and what the
// thrusters delivered during it.
struct ActuatorTick {
  double t_s = 0.0;  // t_{k+1}
  Quat q_B_I = Quat::Identity();
  Quat q_B_L = Quat::Identity();
  frames::YawPitchRollDeg ypr;  // LVLH-referenced 3-2-1
  Vec3 w_B = Vec3::Zero();
  Vec3 tau_cmd_B = Vec3::Zero();      // saturated controller torque, held over the cycle
  Vec3 tau_applied_B = Vec3::Zero();  // cycle average of the thruster torque the body felt
  Vec3 on_time_s = Vec3::Zero();      // per-axis couple on-time in the cycle
  double propellant_tick_kg = 0.0;
  double propellant_used_kg = 0.0;
  ActuatorMode mode = ActuatorMode::kSafeHold;
  std::string safe_hold_reason;       // empty in TRACKING
  double attitude_error_rad = 0.0;    // |θ| against the reference at t_k
  double rate_error_rad_per_s = 0.0;  // |Δw| at t_k
  std::optional<CommandVerdict> command_verdict;  // for the command passed to this step
};

class ActuatorSimCore {
 public:
  // Throws std::invalid_argument for a non-positive timeout or substep.
  explicit ActuatorSimCore(const SpacecraftModel& model, const ActuatorSimOptions& options = {});

  // Throws std::invalid_argument for a non-finite time or rate, a quaternion that is not unit within 1e-6, or
  // a negative propellant count.
  void reset(double t_s, const Quat& q_B_I, const Vec3& w_B, double propellant_used_kg = 0.0);

  // Validates and queues a command; state is unchanged when it is rejected.
  CommandVerdict submit(const AttitudeCommand& command);

  // Advances from at_t_k.t_s (must equal the state's time within 1 µs) by dt_s. `orbit_at` gives r, v at the
  // substep times. Throws std::invalid_argument for a mismatched time or a non-positive / too short dt.
  ActuatorTick step(const ephem::EphemerisSnapshot& at_t_k, const OrbitSampler& orbit_at,
                    const std::optional<AttitudeCommand>& command, double dt_s);
  // Same, propagating the snapshot's orbit across the cycle (what the DDS service has).
  ActuatorTick step(const ephem::EphemerisSnapshot& at_t_k, const std::optional<AttitudeCommand>& command,
                    double dt_s);

  // The current state as telemetry at the snapshot's time (which must match), without stepping: e.g. the
  // attitude/state of tick 0 right after reset. Torques, on-times and the tick's propellant are zero.
  ActuatorTick report(const ephem::EphemerisSnapshot& at) const;

  const ActuatorSimState& state() const { return state_; }
  // The rest of what carries over between steps (checkpoints): accepted commands not yet active, in time
  // order, and the time of the latest accepted command (nothing before the first since reset()).
  const std::deque<AttitudeCommand>& queued_commands() const { return queued_; }
  std::optional<double> latest_accepted_t_s() const;
  // Replaces everything that carries over between steps, e.g. from a checkpoint. The controller, thrusters
  // and model keep no other state (PWM pulses start at each cycle start). Throws std::invalid_argument, with
  // the core unchanged, for a state reset() would refuse, a non-unit latched hold attitude, TRACKING without
  // an active command, a queue out of time order, longer than the options allow, older than the active
  // command or holding a command submit() would refuse, or a latest accepted time older than the queue.
  void restore(const ActuatorSimState& state, const std::deque<AttitudeCommand>& queued,
               std::optional<double> latest_accepted_t_s);
  const SpacecraftModel& model() const { return model_; }
  const ControllerGains& gains() const { return gains_; }
  const ActuatorSimOptions& options() const { return options_; }

 private:
  AttitudeReference reference_at(const ephem::EphemerisSnapshot& at_t_k);
  void update_mode(const ephem::EphemerisSnapshot& at_t_k);

  SpacecraftModel model_;
  ActuatorSimOptions options_;
  ControllerGains gains_;
  ActuatorSimState state_;
  std::deque<AttitudeCommand> queued_;  // accepted, time-ordered, not yet active
  double latest_accepted_t_s_ = 0.0;
  bool any_accepted_ = false;
};

// Body state for an attitude q_B_L held in LVLH at the snapshot: q_B_I = q_B_L q_L_I, w_B = R_B_I w_LI_I.
AttitudeState lvlh_hold_state(const ephem::EphemerisSnapshot& at, const Quat& q_B_L);

}  // namespace gnc::spacecraft
