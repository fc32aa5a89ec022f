#include "planning/optimal/transcription.hpp"

#include "spacecraft/orbit_sampler.hpp"

namespace gnc::planning::optimal {

using math::Quat;
using math::Vec3;

Transcription::Transcription(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                             const ephem::EphemerisModel& ephemeris)
    : request_(request), model_(model) {
  segments_ = request.segments;
  thermal_ = request.algorithm == Algorithm::kTcopm;
  t0_s_ = start_time_s(request, ephemeris);
  duration_s_ = request.duration_s;
  w_ref_ = ephemeris.orbit().mean_motion_rad_per_s();
  tau_b_ = request.torque_bound_nm.value_or(model.max_torque_nm());
  control_matrix_ = (duration_s_ / w_ref_) * model.inverse_inertia * tau_b_.asDiagonal();
  prop_weight_ = model.propellant_per_torque_impulse_kg_per_nms().cwiseProduct(tau_b_);

  env_.resize(static_cast<std::size_t>(points()));
  for (int j = 0; j < points(); ++j) {
    PointEnvironment& e = env_[static_cast<std::size_t>(j)];
    e.t_s = time_s(j);
    const ephem::EphemerisSnapshot snap = ephemeris.at(e.t_s);
    e.orbit = {snap.orbit.r_I, snap.orbit.v_I};
    e.nadir_I = -snap.orbit.r_I.normalized();
    e.w_LI_I = snap.w_LI_I;
    e.sun_I = snap.sun_I;
    e.sunlit = snap.sunlit;
  }
  const spacecraft::LvlhMotion l0 = spacecraft::lvlh_motion(ephemeris, t0_s_);
  const spacecraft::LvlhMotion lf = spacecraft::lvlh_motion(ephemeris, tf_s());
  q0_ = math::canonical(request.q_B_L0.normalized() * l0.q_L_I);
  qf_ = math::canonical(request.q_B_Lf.normalized() * lf.q_L_I);
  w0_ = q0_ * l0.w_LI_I;
  wf_ = qf_ * lf.w_LI_I;
}

Eigen::VectorXd Transcription::state_derivative(int point, const double* z) const {
  Eigen::Matrix<double, 7, 1> qw;
  for (int i = 0; i < 7; ++i) qw(i) = z[i];
  const Eigen::Matrix<double, kPointOutputs, 1> g = point_function<double>(point, qw);
  Eigen::VectorXd f(states());
  f.head<4>() = g.segment<4>(kOutQdot);
  const Vec3 du(z[kUp] - z[kUm], z[kUp + 1] - z[kUm + 1], z[kUp + 2] - z[kUm + 2]);
  f.segment<3>(4) = g.segment<3>(kOutWdot) + control_matrix_ * du;
  if (thermal_) f(7) = sun_integral_gain() * z[kRho];
  return f;
}

Eigen::Vector3d quadratic_basis(double s) {
  return {2.0 * s * s - 3.0 * s + 1.0, -4.0 * s * s + 4.0 * s, 2.0 * s * s - s};
}

Eigen::Vector3d quadratic_basis_integral(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2.0 * s3 / 3.0 - 1.5 * s2 + s, -4.0 * s3 / 3.0 + 2.0 * s2, 2.0 * s3 / 3.0 - 0.5 * s2};
}

}  // namespace gnc::planning::optimal
