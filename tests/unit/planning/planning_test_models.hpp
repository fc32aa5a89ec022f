#pragma once
// The default ISS model (deploy/config/iss.json) and the β = 0 synthetic geometry whose t = 0 is orbit noon.
#include "config/iss_config.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "frames/euler.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::planning::test {

inline const config::IssConfig& iss_config() {
  static const config::IssConfig c = config::load_config(config::default_config_path());
  return c;
}
inline spacecraft::SpacecraftModel iss_model() { return spacecraft::make_spacecraft_model(iss_config()); }
inline ephem::EphemerisModel beta0() { return ephem::EphemerisModel::synthetic_beta(0.0, iss_config().orbit); }
inline math::Quat plus_xvv() { return math::Quat::Identity(); }
inline math::Quat minus_xvv() { return frames::q_B_L_from_ypr({180.0, 0.0, 0.0}); }

}  // namespace gnc::planning::test
