#pragma once
// Shared helpers of the OPM/TCOPM tests: requests on the default model, an independent open-loop
// re-integration of a plan's controls, and envelope measurements along a trajectory.
#include <cmath>

#include "../planning_test_models.hpp"
#include "planning/optimal/plan_screening.hpp"
#include "spacecraft/integrator.hpp"
#include "spacecraft/orbit_sampler.hpp"

namespace gnc::planning::test {

inline optimal::PlanRequest yaw_flip_request(optimal::Algorithm algorithm, int segments, int perturbed_per_direction) {
  optimal::PlanRequest rq;
  rq.algorithm = algorithm;
  rq.q_B_L0 = plus_xvv();
  rq.q_B_Lf = minus_xvv();
  rq.segments = segments;
  rq.solver.perturbed_starts_per_direction = perturbed_per_direction;
  return rq;
}

inline ephem::EphemerisModel beta_deg(double b) {
  return ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(b), iss_config().orbit);
}

// The plan's controls flown open loop by the spacecraft library's RK4 (fixed 1 s substeps, split at every
// segment boundary where the quadratic control interpolant may kink), from the plan's start state. Independent
// of the collocation: nothing of the transcription but its control history is used.
inline trajectory::Trajectory reintegrate_open_loop(const optimal::OptimalPlan& plan,
                                                    const spacecraft::SpacecraftModel& model,
                                                    const ephem::EphemerisModel& eph, double max_substep_s = 1.0) {
  const spacecraft::OrbitSampler orbit_at = spacecraft::orbit_sampler(eph);
  const ReferencePoint r0 = plan.at(plan.t0_s());
  spacecraft::AttitudeState s{r0.q_B_I, r0.w_B};
  const int N = plan.transcription().segments();
  const double h = (plan.tf_s() - plan.t0_s()) / N;
  trajectory::Trajectory out;
  const auto record = [&](double t) {
    const ephem::EphemerisSnapshot e = eph.at(t);
    out.push_back({t, s.q_B_I, s.w_B, plan.control_torque_B(t), e.orbit.r_I, e.orbit.v_I, e.sun_I, e.sunlit});
  };
  record(plan.t0_s());
  for (int k = 0; k < N; ++k) {
    const double ta = plan.t0_s() + k * h;
    // Evaluate the control strictly inside segment k (the interpolant of segment k on its closed interval).
    const auto tau = [&](double t) {
      return plan.control_torque_B(std::clamp(t, ta + 1e-9 * h, ta + h - 1e-9 * h));
    };
    s = spacecraft::propagate_attitude_with_control(model, s, ta, h, tau, orbit_at, max_substep_s);
    record(ta + h);
  }
  return out;
}

inline double nadir_tilt_deg(const trajectory::TrajectorySample& x) {
  const math::Vec3 nadir_B = x.q_B_I * math::Vec3(-x.r_I.normalized());
  return math::rad_to_deg(std::acos(std::clamp(nadir_B.z(), -1.0, 1.0)));
}

inline double rate_rel_lvlh_deg_per_s(const trajectory::TrajectorySample& x, const ephem::EphemerisModel& eph) {
  return math::rad_to_deg((x.w_B - x.q_B_I * eph.lvlh_rate_I(x.t_s)).norm());
}

inline math::Quat q_B_L_of(const trajectory::TrajectorySample& x) {
  return x.q_B_I * spacecraft::q_L_I_of({x.r_I, x.v_I}).conjugate();
}

}  // namespace gnc::planning::test
