#include "spacecraft/attitude_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::spacecraft {

ControllerGains design_controller(const SpacecraftModel& model, const ControllerDesign& design) {
  const double wn = design.bandwidth_rad_per_s, zeta = design.damping_ratio;
  if (!std::isfinite(wn) || !(wn > 0.0)) throw std::invalid_argument("controller: bandwidth must be positive");
  if (!std::isfinite(zeta) || !(zeta > 0.0)) throw std::invalid_argument("controller: damping ratio must be positive");
  ControllerGains g;
  const Mat3 J_axes = model.inertia_kg_m2.diagonal().asDiagonal();
  g.kd_nm_s_per_rad = 2.0 * zeta * wn * J_axes;
  g.rate_demand_per_error_per_s = wn / (2.0 * zeta);
  g.tau_max_nm = model.max_torque_nm();
  const Vec3 accel_rad_per_s2 = g.tau_max_nm.cwiseQuotient(model.inertia_kg_m2.diagonal());
  g.max_correction_rate_rad_per_s = zeta * accel_rad_per_s2 / wn;
  return g;
}

ControlOutput attitude_control(const ControllerGains& g, const AttitudeReference& ref, const AttitudeState& s) {
  ControlOutput out;
  // q_B_R = q_B_I q_R_I⁻¹; its rotation vector (math::rotation_vector(q_R_I, q_B_I)) is −θ in the docs/design.md §4
  // convention (R_B_R = I − [θ×] for a body turned by θ from the reference).
  const Quat q_B_R = (s.q_B_I * ref.q_B_I.conjugate()).normalized();
  out.attitude_error_B_rad = -math::rotation_vector(ref.q_B_I, s.q_B_I);
  out.rate_error_B_rad_per_s = s.w_B - q_B_R * ref.w_B;
  Vec3 w_corr = -g.rate_demand_per_error_per_s * out.attitude_error_B_rad;
  for (int i = 0; i < 3; ++i)
    w_corr(i) = std::clamp(w_corr(i), -g.max_correction_rate_rad_per_s(i), g.max_correction_rate_rad_per_s(i));
  out.tau_demand_B = q_B_R * ref.tau_ff_B + g.kd_nm_s_per_rad * (w_corr - out.rate_error_B_rad_per_s);
  for (int i = 0; i < 3; ++i) out.tau_cmd_B(i) = std::clamp(out.tau_demand_B(i), -g.tau_max_nm(i), g.tau_max_nm(i));
  return out;
}

Vec3 min_on_time_deadband_rad(const ControllerGains& g, double min_on_time_s, double cycle_s) {
  return (min_on_time_s / cycle_s) * g.tau_max_nm.cwiseQuotient(g.kp_nm_per_rad().diagonal());
}

}  // namespace gnc::spacecraft
