#include "spacecraft/integrator.hpp"

namespace gnc::spacecraft {

AttitudeState propagate_attitude(const SpacecraftModel& model, const AttitudeState& s, double t0_s, double duration_s,
                                 const Vec3& tau_ctrl_B, const OrbitSampler& orbit_at, double max_substep_s) {
  const auto constant = [&tau_ctrl_B](double) { return tau_ctrl_B; };
  return propagate_attitude_with_control(model, s, t0_s, duration_s, constant, orbit_at, max_substep_s);
}

}  // namespace gnc::spacecraft
