#pragma once
// Environment torques in body axes (docs/design.md §5), templated on the scalar of the attitude so that AutoDiff
// can differentiate them with respect to q_B_I. The orbit (r_I, v_I) enters as plain doubles: in the
// simulator and in the fixed-duration collocation it is a known function of time, not a variable.
#include <cmath>

#include "spacecraft/atmosphere.hpp"
#include "spacecraft/quaternion_ops.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::spacecraft {

// Where the ISS is when the torques act: ECI position (m) and velocity (m/s).
struct OrbitSample {
  Vec3 r_I = Vec3::Zero();
  Vec3 v_I = Vec3::Zero();
};

// Gravity gradient τ_gg = 3 μ/|r|³ ĉ × (J ĉ), ĉ = nadir unit vector in body axes (= −r̂ rotated into the body;
// the sign of ĉ cancels). For a circular orbit μ/|r|³ = n², the 3n² form of docs/design.md §5.
template <class T>
Vec3T<T> gravity_gradient_torque_B(const Mat3& J, double mu_m3_per_s2, const QuatWxyzT<T>& q_B_I, const Vec3& r_I) {
  const double r = r_I.norm();
  const Vec3 nadir_I = -r_I / r;
  const Vec3T<T> c_B = rotate_to_body(q_B_I, nadir_I);
  const double k = 3.0 * mu_m3_per_s2 / (r * r * r);
  return T(k) * c_B.cross(J.template cast<T>() * c_B);
}

// Aerodynamic τ_a = r_cp × F_D, F_D = −½ ρ C_D A |v| v in body axes. The velocity is the inertial one: the
// co-rotating atmosphere (ω_E × r, ≤ 0.49 km/s against 7.66 km/s, i.e. ≤ 6.5 % in speed and ≤ 3.7° in
// direction at 51.6°) is neglected, well inside the low confidence of ρ and A (docs/design.md §5). A constant
// projected area A is used, as docs/design.md §5 specifies.
template <class T>
Vec3T<T> aero_torque_B(const EnvironmentParams& env, const QuatWxyzT<T>& q_B_I, const OrbitSample& orbit) {
  const config::AeroParams& aero = env.aero;
  const double rho = atmosphere_density_kg_per_m3(orbit.r_I.norm() - env.earth_radius_m, aero);
  const Vec3T<T> v_B = rotate_to_body(q_B_I, orbit.v_I);
  const double k = -0.5 * rho * aero.drag_coefficient * aero.area_m2 * orbit.v_I.norm();
  const Vec3T<T> drag_B = T(k) * v_B;
  return aero.r_cp_m.template cast<T>().cross(drag_B);
}

// τ_env = τ_gg + τ_a.
template <class T>
Vec3T<T> environment_torque_B(const SpacecraftModel& model, const QuatWxyzT<T>& q_B_I, const OrbitSample& orbit) {
  return gravity_gradient_torque_B(model.inertia_kg_m2, model.environment.mu_m3_per_s2, q_B_I, orbit.r_I) +
         aero_torque_B(model.environment, q_B_I, orbit);
}

inline Vec3 environment_torque_B(const SpacecraftModel& model, const Quat& q_B_I, const OrbitSample& orbit) {
  return environment_torque_B<double>(model, to_wxyz(q_B_I), orbit);
}

}  // namespace gnc::spacecraft
