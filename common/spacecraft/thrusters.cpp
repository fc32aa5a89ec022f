#include "spacecraft/thrusters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gnc::spacecraft {

ThrusterFiring pulse_width_modulate(const Vec3& tau_cmd_B, const Vec3& tau_max_B, double cycle_s,
                                    double min_on_time_s) {
  if (!tau_cmd_B.allFinite()) throw std::invalid_argument("PWM: commanded torque is not finite");
  if (!tau_max_B.allFinite() || !(tau_max_B.minCoeff() > 0.0))
    throw std::invalid_argument("PWM: thruster torques must be positive");
  if (!std::isfinite(cycle_s) || !(cycle_s > 0.0)) throw std::invalid_argument("PWM: cycle must be positive");
  if (!std::isfinite(min_on_time_s) || min_on_time_s < 0.0)
    throw std::invalid_argument("PWM: minimum on-time must be >= 0");
  if (cycle_s < min_on_time_s)
    throw std::invalid_argument("PWM: control cycle " + std::to_string(cycle_s) +
                                " s is shorter than the minimum on-time " + std::to_string(min_on_time_s) +
                                " s, so no pulse could fire inside a cycle; use a lower control rate");
  ThrusterFiring f;
  for (int i = 0; i < 3; ++i) {
    const double on = std::min(cycle_s, std::abs(tau_cmd_B(i)) / tau_max_B(i) * cycle_s);
    if (on < min_on_time_s || on <= 0.0) continue;
    f.on_time_s(i) = on;
    f.direction(i) = tau_cmd_B(i) > 0.0 ? 1.0 : -1.0;
  }
  return f;
}

Vec3 firing_torque_B(const ThrusterFiring& f, const Vec3& tau_max_B, double since_start_s) {
  Vec3 tau = Vec3::Zero();
  for (int i = 0; i < 3; ++i)
    if (since_start_s < f.on_time_s(i)) tau(i) = f.direction(i) * tau_max_B(i);
  return tau;
}

Vec3 cycle_average_torque_B(const ThrusterFiring& f, const Vec3& tau_max_B, double cycle_s) {
  return f.direction.cwiseProduct(tau_max_B).cwiseProduct(f.on_time_s) / cycle_s;
}

double firing_propellant_kg(const ThrusterFiring& f, const SpacecraftModel& model) {
  return model.firing_mass_flow_kg_per_s() * f.on_time_s.sum();
}

double ideal_propellant_rate_kg_per_s(const Vec3& tau_B, const SpacecraftModel& model) {
  return tau_B.cwiseAbs().dot(model.propellant_per_torque_impulse_kg_per_nms());
}

}  // namespace gnc::spacecraft
