#pragma once
// The rigid ISS as the dynamics see it (docs/design.md §5): inertia, per-axis thruster couples, and the environment
// parameters the torques need. Built once from the validated configuration; a plain value type shared by the
// actuator simulator and the planners (docs/design.md §8: the same dynamics code serves both).
#include "config/iss_config.hpp"
#include "math/rotation.hpp"

namespace gnc::spacecraft {

using math::Mat3;
using math::Quat;
using math::Vec3;

inline constexpr double kStandardGravity_m_per_s2 = 9.80665;  // g0 of the propellant law (docs/design.md §5)

struct EnvironmentParams {
  double mu_m3_per_s2 = 0.0;    // Earth's gravitational parameter
  double earth_radius_m = 0.0;  // altitude h = |r| − R_E for the atmosphere
  config::AeroParams aero;
};

struct SpacecraftModel {
  Mat3 inertia_kg_m2 = Mat3::Identity();      // body axes, products of inertia kept
  Mat3 inverse_inertia = Mat3::Identity();    // cached J⁻¹
  Vec3 thruster_arm_m = Vec3::Ones();         // effective couple arm per axis (roll, pitch, yaw)
  double jet_thrust_n = 0.0;
  double isp_s = 0.0;
  double min_on_time_s = 0.0;
  EnvironmentParams environment;

  // Torque of one couple firing on axis i: τ_max,i = F · L_i.
  Vec3 max_torque_nm() const { return jet_thrust_n * thruster_arm_m; }
  // Propellant per unit torque-time on axis i: 1 / (L_i Isp g0) (kg per N·m·s), so ṁ = Σ w_i |τ_i|.
  Vec3 propellant_per_torque_impulse_kg_per_nms() const;
  // Mass flow of a couple while it fires: F / (Isp g0) (= τ_max,i · w_i on every axis).
  double firing_mass_flow_kg_per_s() const { return jet_thrust_n / (isp_s * kStandardGravity_m_per_s2); }
};

// Throws std::invalid_argument naming the offending parameter: inertia not symmetric positive definite,
// non-positive arm, thrust or Isp, negative minimum on-time, non-finite or negative environment values.
SpacecraftModel make_spacecraft_model(const config::SpacecraftParams& spacecraft, const config::AeroParams& aero,
                                      const ephem::EarthModel& earth);
SpacecraftModel make_spacecraft_model(const config::IssConfig& config);

}  // namespace gnc::spacecraft
