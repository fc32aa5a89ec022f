#pragma once
// An LVLH-hold reference built independently of the simulator's own safe-hold code: q_B_I = q_B_L q_L_I,
// w_B = R_B_I w_LI_I, ẇ_B = R_B_I ẇ_LI_I (w_BL = 0), feed-forward by inverse dynamics.
#include "spacecraft/attitude_command.hpp"
#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/rigid_body.hpp"

namespace gnc::spacecraft::test {

inline AttitudeCommand lvlh_hold_command(const ephem::EphemerisModel& eph, const SpacecraftModel& model,
                                         const Quat& q_B_L, double t_s) {
  const LvlhMotion lvlh = lvlh_motion(eph, t_s);
  const ephem::OrbitState o = eph.orbit().state(t_s);
  AttitudeCommand c;
  c.t_s = t_s;
  c.q_B_I = math::canonical(q_B_L * lvlh.q_L_I);
  c.w_B = c.q_B_I * lvlh.w_LI_I;
  c.wdot_B = c.q_B_I * lvlh.wdot_LI_I;
  c.tau_ff_B = inverse_dynamics_torque_B(model, c.q_B_I, c.w_B, c.wdot_B, OrbitSample{o.r_I, o.v_I});
  return c;
}

}  // namespace gnc::spacecraft::test
