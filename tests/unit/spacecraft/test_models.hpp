#pragma once
// Models shared by the spacecraft tests: the repository's default ISS parameters (deploy/config/iss.json),
// and variants with the environment switched off or a simple diagonal inertia for closed forms.
#include "config/iss_config.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::spacecraft::test {

inline const config::IssConfig& iss_config() {
  static const config::IssConfig c = config::load_config(config::default_config_path());
  return c;
}

inline SpacecraftModel iss_model() { return make_spacecraft_model(iss_config()); }

// No gravity gradient, no drag: the rigid body's torque-free motion.
inline SpacecraftModel torque_free(SpacecraftModel m) {
  m.environment.mu_m3_per_s2 = 0.0;
  m.environment.aero.rho0_kg_per_m3 = 0.0;
  return m;
}

inline SpacecraftModel with_inertia(SpacecraftModel m, const Mat3& J) {
  m.inertia_kg_m2 = J;
  m.inverse_inertia = J.inverse();
  return m;
}

inline ephem::EphemerisModel beta0_ephemeris() {
  return ephem::EphemerisModel::synthetic_beta(0.0, iss_config().orbit);
}

}  // namespace gnc::spacecraft::test
