#include "planning/eigenaxis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/rigid_body.hpp"
#include "spacecraft/thrusters.hpp"
#include "trajectory/ephemeris_sampling.hpp"

namespace gnc::planning {

using math::Quat;
using math::Vec3;

namespace {

Quat checked(const Quat& q, const char* name) {
  if (!q.coeffs().allFinite() || !(q.norm() > 1e-6))
    throw std::invalid_argument(std::string("eigenaxis: ") + name + " must be a finite, non-zero quaternion");
  return q.normalized();
}

}  // namespace

EigenaxisRotation eigenaxis_rotation(const Quat& q_B_L0_in, const Quat& q_B_Lf_in, RotationDirection direction) {
  const Quat q0 = checked(q_B_L0_in, "q_B_L0"), qf = checked(q_B_Lf_in, "q_B_Lf");
  // q_B_Lf = exp(φ) q_B_L0 with exp(φ) the active rotation by φ; the body itself turns by −φ.
  const Vec3 phi = math::rotation_vector(q0, qf);
  EigenaxisRotation r;
  r.angle_rad = phi.norm();
  if (r.angle_rad > 0.0) r.axis_B = -phi / r.angle_rad;
  if (direction == RotationDirection::kLongWay) {
    if (r.angle_rad == 0.0)
      throw std::invalid_argument("eigenaxis: the long way round is undefined between identical attitudes");
    r.angle_rad = math::kTwoPi - r.angle_rad;
    r.axis_B = -r.axis_B;
  }
  return r;
}

EigenaxisManeuver::EigenaxisManeuver(const EigenaxisRequest& request, const spacecraft::SpacecraftModel& model,
                                     const ephem::EphemerisModel& ephemeris)
    : request_(request),
      rotation_(eigenaxis_rotation(request.q_B_L0, request.q_B_Lf, request.direction)),
      profile_(rotation_.angle_rad, request.duration_s, request.fractions),
      model_(model),
      ephemeris_(ephemeris) {
  if (!std::isfinite(request.t0_s)) throw std::invalid_argument("eigenaxis: start time must be finite");
  request_.q_B_L0 = request.q_B_L0.normalized();
  request_.q_B_Lf = request.q_B_Lf.normalized();
}

ReferencePoint EigenaxisManeuver::at(double t_s) const {
  const ProfilePoint p = profile_.at(t_s - request_.t0_s);
  const Vec3& e = rotation_.axis_B;
  const spacecraft::LvlhMotion lvlh = spacecraft::lvlh_motion(ephemeris_, t_s);
  const ephem::OrbitState orbit = ephemeris_.orbit().state(t_s);
  ReferencePoint r;
  r.t_s = t_s;
  r.q_B_L = math::canonical(Quat(Eigen::AngleAxisd(-p.angle_rad, e)) * request_.q_B_L0);
  r.q_B_I = math::canonical(r.q_B_L * lvlh.q_L_I);
  r.w_BL_B = p.rate_rad_per_s * e;
  r.w_B = r.w_BL_B + r.q_B_I * lvlh.w_LI_I;
  // d/dt (R_B_I w_LI_I) = −w_B × (w_B − w_BL_B) + R_B_I ẇ_LI_I = w_B × w_BL_B + R_B_I ẇ_LI_I.
  r.wdot_B = p.accel_rad_per_s2 * e + r.w_B.cross(r.w_BL_B) + r.q_B_I * lvlh.wdot_LI_I;
  const spacecraft::OrbitSample at{orbit.r_I, orbit.v_I};
  r.tau_env_B = spacecraft::environment_torque_B(model_, r.q_B_I, at);
  r.tau_ctrl_B = spacecraft::inverse_dynamics_torque_B(model_, r.q_B_I, r.w_B, r.wdot_B, at);
  return r;
}

double EigenaxisManeuver::predicted_propellant_kg(double max_step_s) const {
  if (!std::isfinite(max_step_s) || !(max_step_s > 0.0))
    throw std::invalid_argument("eigenaxis: quadrature step must be positive");
  const double t0 = request_.t0_s;
  const double edges[4] = {t0, t0 + profile_.accelerate_end_s(), t0 + profile_.decelerate_start_s(), tf_s()};
  const auto rate = [&](double t) { return spacecraft::ideal_propellant_rate_kg_per_s(at(t).tau_ctrl_B, model_); };
  double total = 0.0;
  for (int phase = 0; phase < 3; ++phase) {
    const double a = edges[phase], b = edges[phase + 1];
    if (!(b > a)) continue;
    int n = static_cast<int>(std::ceil((b - a) / max_step_s));
    if (n % 2) ++n;
    const double h = (b - a) / n;
    // Evaluate just inside the phase at its ends: the acceleration steps there.
    const double inset = 1e-9 * (b - a);
    double sum = rate(a + inset) + rate(b - inset);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * rate(a + k * h);
    total += sum * h / 3.0;
  }
  return total;
}

trajectory::Trajectory EigenaxisManeuver::sample(double dt_s) const {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) throw std::invalid_argument("eigenaxis: sample step must be positive");
  return trajectory::sample_over_ephemeris(ephemeris_, request_.t0_s, tf_s(), dt_s, [this](double t, const auto&) {
    const ReferencePoint r = at(t);
    return trajectory::AttitudeColumns{r.q_B_I, r.w_B, r.tau_ctrl_B};
  });
}

}  // namespace gnc::planning
