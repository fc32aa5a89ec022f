#pragma once
// The time-tagged reference the planner streams each control cycle (docs/design.md §3, §8 output, §9): a q_B_I-based
// reference — attitude, inertial body rate, its derivative and the feed-forward torque — so the simulator
// needs no knowledge of how the plan was made (eigenaxis, OPM, hold) and can extrapolate it across a late
// tick with the rate and acceleration.
#include <optional>
#include <string>

#include "math/rotation.hpp"

namespace gnc::spacecraft {

struct AttitudeCommand {
  double t_s = 0.0;                         // the tick the command answers
  math::Quat q_B_I = math::Quat::Identity();  // reference attitude at t_s
  math::Vec3 w_B = math::Vec3::Zero();       // reference body rate w.r.t. ECI, reference body axes, rad/s
  math::Vec3 wdot_B = math::Vec3::Zero();    // its time derivative, rad/s²
  math::Vec3 tau_ff_B = math::Vec3::Zero();  // feed-forward control torque, N·m (includes J ẇ)
};

// Sanity bounds for a command. The ISS's operational envelope is ≤ 0.2°/s relative to LVLH (docs/design.md §8) and
// its couples give ≤ 1e-4 rad/s²; the bounds are an order of magnitude above, to catch garbage, not to police
// plans.
struct CommandLimits {
  double unit_norm_tolerance = 1e-6;
  double max_rate_rad_per_s = math::deg_to_rad(2.0);
  double max_accel_rad_per_s2 = math::deg_to_rad(0.1);
};

// Why the command is unusable on its own (non-finite field, non-unit quaternion, rate or acceleration out of
// bounds), or nothing. Time ordering against other commands is the simulator's check.
std::optional<std::string> command_content_error(const AttitudeCommand& command, const CommandLimits& limits);

}  // namespace gnc::spacecraft
