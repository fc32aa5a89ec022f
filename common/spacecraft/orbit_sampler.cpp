#include "spacecraft/orbit_sampler.hpp"

#include <cmath>
#include <stdexcept>

#include "frames/lvlh.hpp"

namespace gnc::spacecraft {

OrbitSampler orbit_sampler(const ephem::EphemerisModel& ephemeris) {
  const ephem::CircularOrbit orbit = ephemeris.orbit();
  return [orbit](double t_s) {
    const ephem::OrbitState s = orbit.state(t_s);
    return OrbitSample{s.r_I, s.v_I};
  };
}

OrbitSampler orbit_sampler(const ephem::EphemerisSnapshot& at) {
  if (!at.orbit.r_I.allFinite() || !at.orbit.v_I.allFinite() || !at.w_LI_I.allFinite() || !std::isfinite(at.t_s))
    throw std::invalid_argument("orbit sampler: ephemeris snapshot is not finite");
  const double rate = at.w_LI_I.norm();
  const Vec3 axis_I = rate > 0.0 ? Vec3(at.w_LI_I / rate) : Vec3::UnitZ();
  const double t0 = at.t_s;
  const Vec3 r0 = at.orbit.r_I, v0 = at.orbit.v_I;
  return [=](double t_s) {
    // Active rotation of the vectors about the LVLH rate axis by the angle the frame turns in t − t_k.
    const Eigen::AngleAxisd turn(rate * (t_s - t0), axis_I);
    return OrbitSample{turn * r0, turn * v0};
  };
}

LvlhMotion lvlh_motion(const ephem::EphemerisModel& ephemeris, double t_s) {
  const ephem::CircularOrbit& orbit = ephemeris.orbit();
  const ephem::OrbitState s = orbit.state(t_s);
  LvlhMotion m;
  m.q_L_I = frames::q_L_I_from_rv(s.r_I, s.v_I);
  m.w_LI_I = ephemeris.lvlh_rate_I(t_s);
  m.wdot_LI_I = orbit.mean_motion_rad_per_s() * orbit.raan_rate_rad_per_s() *
                Vec3::UnitZ().cross(orbit.orbit_normal_I(t_s));
  return m;
}

Quat q_L_I_of(const OrbitSample& orbit) { return frames::q_L_I_from_rv(orbit.r_I, orbit.v_I); }

}  // namespace gnc::spacecraft
