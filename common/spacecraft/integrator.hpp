#pragma once
// Fixed-step RK4 for the attitude state with substeps (docs/design.md §5 "RK4 or better", §9). The quaternion is
// renormalised after every substep: RK4 does not preserve |q| = 1 and the drift would otherwise grow
// linearly over an orbit's 10⁵ substeps.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/rigid_body.hpp"

namespace gnc::spacecraft {

struct AttitudeState {
  Quat q_B_I = Quat::Identity();
  Vec3 w_B = Vec3::Zero();
};

inline AttitudeStateVectorT<double> to_vector(const AttitudeState& s) {
  AttitudeStateVectorT<double> x;
  x << s.q_B_I.w(), s.q_B_I.x(), s.q_B_I.y(), s.q_B_I.z(), s.w_B;
  return x;
}
inline AttitudeState to_state(const AttitudeStateVectorT<double>& x) {
  return {to_quat(x.head<4>()).normalized(), x.tail<3>()};
}

// One classical RK4 step of size h_s from t_s. `tau_ctrl_B(t)` gives the control torque (body axes).
template <class ControlTorque>
AttitudeState rk4_step(const SpacecraftModel& model, const AttitudeState& s, double t_s, double h_s,
                       const ControlTorque& tau_ctrl_B, const OrbitSampler& orbit_at) {
  const auto f = [&](double t, const AttitudeStateVectorT<double>& x) {
    return attitude_state_derivative<double>(model, x, Vec3(tau_ctrl_B(t)), orbit_at(t));
  };
  const AttitudeStateVectorT<double> x0 = to_vector(s);
  const double h2 = 0.5 * h_s;
  const AttitudeStateVectorT<double> k1 = f(t_s, x0);
  const AttitudeStateVectorT<double> k2 = f(t_s + h2, x0 + h2 * k1);
  const AttitudeStateVectorT<double> k3 = f(t_s + h2, x0 + h2 * k2);
  const AttitudeStateVectorT<double> k4 = f(t_s + h_s, x0 + h_s * k3);
  return to_state(x0 + (h_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

// Integrates over [t0, t0 + duration] with the fewest equal substeps no longer than max_substep_s.
// Throws std::invalid_argument for a negative or non-finite duration or a non-positive substep.
// `tau_ctrl_B(t)` may vary within a substep (e.g. a planner's inverse-dynamics torque) but must be smooth on
// the interval: RK4 samples it at both ends, so split the interval where the torque steps.
template <class ControlTorque>
AttitudeState propagate_attitude_with_control(const SpacecraftModel& model, AttitudeState s, double t0_s,
                                              double duration_s, const ControlTorque& tau_ctrl_B,
                                              const OrbitSampler& orbit_at, double max_substep_s) {
  if (!std::isfinite(duration_s) || duration_s < 0.0)
    throw std::invalid_argument("propagate_attitude: duration must be finite and >= 0");
  if (!std::isfinite(max_substep_s) || !(max_substep_s > 0.0))
    throw std::invalid_argument("propagate_attitude: max substep must be positive");
  if (duration_s == 0.0) return s;
  const int n = std::max(1, static_cast<int>(std::ceil(duration_s / max_substep_s - 1e-9)));
  const double h = duration_s / n;
  for (int k = 0; k < n; ++k) s = rk4_step(model, s, t0_s + k * h, h, tau_ctrl_B, orbit_at);
  return s;
}

// Constant control torque over the interval (one thruster segment of a PWM cycle).
AttitudeState propagate_attitude(const SpacecraftModel& model, const AttitudeState& s, double t0_s, double duration_s,
                                 const Vec3& tau_ctrl_B, const OrbitSampler& orbit_at, double max_substep_s);

}  // namespace gnc::spacecraft
