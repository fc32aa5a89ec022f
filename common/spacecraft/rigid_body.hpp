#pragma once
// Rigid-body attitude dynamics (docs/design.md §5): J ẇ = τ_env + τ_ctrl − w × (J w), dq_B_I/dt = −½ (0, w_B) ⊗ q_B_I.
// Templated on the scalar: the simulator integrates them (integrator.hpp), the OPM/TCOPM planners will use
// them as collocation defects with AutoDiff (docs/design.md §8).
#include "spacecraft/environment_torques.hpp"

namespace gnc::spacecraft {

// ẇ_B for a total external torque (environment + control) — Euler's equation solved with the cached J⁻¹.
template <class T>
Vec3T<T> angular_acceleration_B(const SpacecraftModel& model, const Vec3T<T>& w_B, const Vec3T<T>& tau_total_B) {
  const Mat3T<T> J = model.inertia_kg_m2.template cast<T>();
  return model.inverse_inertia.template cast<T>() * (tau_total_B - w_B.cross(J * w_B));
}

// ẋ for x = (q_B_I, w_B) under control torque τ_ctrl (body axes) at the orbit point `orbit`.
template <class T>
AttitudeStateVectorT<T> attitude_state_derivative(const SpacecraftModel& model, const AttitudeStateVectorT<T>& x,
                                                  const Vec3T<T>& tau_ctrl_B, const OrbitSample& orbit) {
  const QuatWxyzT<T> q = x.template head<4>();
  const Vec3T<T> w = x.template tail<3>();
  AttitudeStateVectorT<T> dx;
  dx.template head<4>() = quat_derivative(q, w);
  dx.template tail<3>() = angular_acceleration_B(model, w, Vec3T<T>(environment_torque_B(model, q, orbit) + tau_ctrl_B));
  return dx;
}

// Inverse dynamics: the control torque that produces ẇ_B at (q_B_I, w_B): τ_ctrl = J ẇ + w × J w − τ_env.
template <class T>
Vec3T<T> inverse_dynamics_torque_B(const SpacecraftModel& model, const QuatWxyzT<T>& q_B_I, const Vec3T<T>& w_B,
                                   const Vec3T<T>& wdot_B, const OrbitSample& orbit) {
  const Mat3T<T> J = model.inertia_kg_m2.template cast<T>();
  return J * wdot_B + w_B.cross(J * w_B) - environment_torque_B(model, q_B_I, orbit);
}

inline Vec3 inverse_dynamics_torque_B(const SpacecraftModel& model, const Quat& q_B_I, const Vec3& w_B,
                                      const Vec3& wdot_B, const OrbitSample& orbit) {
  return inverse_dynamics_torque_B<double>(model, to_wxyz(q_B_I), w_B, wdot_B, orbit);
}

// Angular momentum in ECI components, H_I = R_B_Iᵀ J w_B, and rotational kinetic energy ½ wᵀ J w: the
// invariants of torque-free motion (tests of the integrator, docs/design.md §14).
inline Vec3 angular_momentum_I(const SpacecraftModel& model, const Quat& q_B_I, const Vec3& w_B) {
  return q_B_I.normalized().conjugate() * (model.inertia_kg_m2 * w_B);
}
inline double rotational_energy_j(const SpacecraftModel& model, const Vec3& w_B) {
  return 0.5 * w_B.dot(model.inertia_kg_m2 * w_B);
}

}  // namespace gnc::spacecraft
