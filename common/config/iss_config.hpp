#pragma once
// The mission's parameters (docs/design.md §5), loaded from one JSON file and validated at start.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "ephemeris/orbit.hpp"
#include "thermal/ssv_thresholds.hpp"

namespace gnc::config {

struct SpacecraftParams {
  math::Mat3 inertia_kg_m2;      // symmetric positive definite, products of inertia kept
  math::Vec3 thruster_arm_m;     // effective couple arms per axis (roll, pitch, yaw)
  double jet_thrust_n = 0.0;
  double isp_s = 0.0;
  double min_on_time_s = 0.0;
};

struct AeroParams {
  double rho0_kg_per_m3 = 0.0;   // exponential atmosphere: ρ = ρ0 exp(−(h − h0)/H)
  double rho0_altitude_m = 0.0;
  double scale_height_m = 0.0;
  double drag_coefficient = 0.0;
  double area_m2 = 0.0;
  math::Vec3 r_cp_m = math::Vec3::Zero();  // centre of pressure from the centre of mass, body axes
};

struct IssConfig {
  std::string source;               // file it came from
  std::string about;
  ephem::CircularOrbitParams orbit;  // includes the Earth model
  double epoch_jd_utc = 0.0;
  std::string epoch_utc;
  SpacecraftParams spacecraft;
  AeroParams aero;
  thermal::SsvThresholds thermal;
  double control_rate_hz = 10.0;
};

// "FILE: key.path: what is wrong".
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string default_config_path();  // $GNC_CONFIG if set, else <prefix>/share/iss-gnc/config/iss.json
IssConfig load_config(const std::string& path);
IssConfig parse_config(const nlohmann::json& doc, const std::string& source_name);
nlohmann::json to_json(const IssConfig& config);

}  // namespace gnc::config
