#pragma once
// One instant of a planned attitude reference (docs/design.md §8 output): what the planner streams as
// `attitude/command` (attitude, rate, acceleration, feed-forward torque) plus the LVLH-relative view.
// Shared by every planner (eigenaxis here; OPM/TCOPM interpolate their transcription into the same shape).
#include "math/rotation.hpp"
#include "spacecraft/attitude_command.hpp"

namespace gnc::planning {

struct ReferencePoint {
  double t_s = 0.0;
  math::Quat q_B_L = math::Quat::Identity();
  math::Quat q_B_I = math::Quat::Identity();
  math::Vec3 w_BL_B = math::Vec3::Zero();      // rate relative to LVLH, body axes
  math::Vec3 w_B = math::Vec3::Zero();         // rate relative to ECI, body axes
  math::Vec3 wdot_B = math::Vec3::Zero();      // d w_B / dt (body components)
  math::Vec3 tau_env_B = math::Vec3::Zero();   // gravity gradient + aero on the reference attitude
  math::Vec3 tau_ctrl_B = math::Vec3::Zero();  // inverse dynamics: J ẇ + w × J w − τ_env
};

inline spacecraft::AttitudeCommand to_command(const ReferencePoint& p) {
  return {p.t_s, math::canonical(p.q_B_I), p.w_B, p.wdot_B, p.tau_ctrl_B};
}

}  // namespace gnc::planning
