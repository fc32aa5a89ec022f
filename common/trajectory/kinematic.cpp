#include "trajectory/kinematic.hpp"

#include <cmath>
#include <stdexcept>


namespace gnc::trajectory {

AttitudeProfile lvlh_hold(const math::Quat& q_B_L) {
  const math::Quat q = q_B_L.normalized();
  return [q](double) { return RelativeAttitude{q, math::Vec3::Zero()}; };
}

AttitudeProfile constant_rate_rotation(const math::Quat& q_B_L0, const math::Vec3& axis_B, double rate_rad_per_s,
                                       double t0_s) {
  if (!(axis_B.norm() > 0.0)) throw std::invalid_argument("rotation axis must be non-zero");
  const math::Vec3 w_BL_B = axis_B.normalized() * rate_rad_per_s;
  const math::Quat q0 = q_B_L0.normalized();
  return [=](double t) {
    return RelativeAttitude{math::propagate_constant_rate(q0, w_BL_B, t - t0_s), w_BL_B};
  };
}

Trajectory sample_profile(const ephem::EphemerisModel& ephemeris, const AttitudeProfile& profile, double t0_s,
                          double duration_s, double dt_s) {
  if (!(duration_s > 0.0) || !(dt_s > 0.0) || !std::isfinite(duration_s) || !std::isfinite(t0_s))
    throw std::invalid_argument("trajectory duration and step must be positive and finite");
  return sample_over_ephemeris(ephemeris, t0_s, t0_s + duration_s, dt_s,
                               [&profile](double t, const ephem::EphemerisSnapshot& e) {
                                 const RelativeAttitude rel = profile(t);
                                 const math::Quat q_B_I = math::canonical(rel.q_B_L * e.q_L_I);
                                 return AttitudeColumns{q_B_I, rel.w_BL_B + q_B_I * e.w_LI_I, math::Vec3::Zero()};
                               });
}

}  // namespace gnc::trajectory
