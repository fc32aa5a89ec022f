#pragma once
// Kinematic attitude profiles relative to LVLH, sampled over an ephemeris. They carry no dynamics (the
// torque column is zero): they are the reference geometry for screening holds and simple rotations.
#include <functional>

#include "ephemeris/ephemeris_model.hpp"
#include "trajectory/ephemeris_sampling.hpp"

namespace gnc::trajectory {

// Attitude relative to LVLH at time t, and the body rate relative to LVLH (body components).
struct RelativeAttitude {
  math::Quat q_B_L;
  math::Vec3 w_BL_B;
};
using AttitudeProfile = std::function<RelativeAttitude(double t_s)>;

// Fixed attitude in LVLH.
AttitudeProfile lvlh_hold(const math::Quat& q_B_L);

// Rotation at a constant rate about a body-fixed axis, starting from q_B_L0 at t0.
AttitudeProfile constant_rate_rotation(const math::Quat& q_B_L0, const math::Vec3& axis_B, double rate_rad_per_s,
                                       double t0_s);

// Samples [t0, t0 + duration] every dt (the end included). w_B = w_BL_B + R_B_I ω_L/I (ω_L/I including the
// nodal regression).
// Throws std::invalid_argument for a non-positive duration or step.
Trajectory sample_profile(const ephem::EphemerisModel& ephemeris, const AttitudeProfile& profile, double t0_s,
                          double duration_s, double dt_s);

}  // namespace gnc::trajectory
