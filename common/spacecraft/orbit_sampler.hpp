#pragma once
// Where the ISS is at the integrator's substep times, and how LVLH moves (docs/design.md §3, §9). Two sources:
// the scenario's ephemeris model (offline analyses, planners), or the one `ephemeris/state` sample the
// actuator simulator receives per tick, propagated across the tick.
#include <functional>

#include "ephemeris/ephemeris_model.hpp"
#include "spacecraft/environment_torques.hpp"

namespace gnc::spacecraft {

using OrbitSampler = std::function<OrbitSample(double t_s)>;

// The circular orbit of the model (a copy: the sampler outlives the call).
OrbitSampler orbit_sampler(const ephem::EphemerisModel& ephemeris);

// From one snapshot at t_k: r and v are fixed in LVLH for the circular orbit (r = −|r| z_L, v = |v| x_L), so
// they turn rigidly with LVLH at w_LI_I. Across a 0.1 s tick the neglected change of w_LI_I (nodal
// regression turning the orbit normal, |ẇ| ≈ n Ω̇ ≈ 1.4e-9 rad/s²) moves r by < 1e-6 m.
OrbitSampler orbit_sampler(const ephem::EphemerisSnapshot& at_t_k);

// LVLH attitude and motion at t: q_L_I, its angular velocity w.r.t. ECI (ECI components, orbit rate + nodal
// regression) and that velocity's derivative, n Ω̇ ẑ × n̂ (the orbit normal precessing about the pole).
struct LvlhMotion {
  Quat q_L_I = Quat::Identity();
  Vec3 w_LI_I = Vec3::Zero();
  Vec3 wdot_LI_I = Vec3::Zero();
};
LvlhMotion lvlh_motion(const ephem::EphemerisModel& ephemeris, double t_s);

// q_L_I of an orbit sample (the docs/design.md §4 LVLH of r and v).
Quat q_L_I_of(const OrbitSample& orbit);

}  // namespace gnc::spacecraft
