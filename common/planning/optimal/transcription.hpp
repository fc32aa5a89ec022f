#pragma once
// Hermite–Simpson transcription of the OPM/TCOPM (docs/design.md §8), separated form.
//
// Time is scaled, τ = (t − t0)/T ∈ [0, 1], N segments of width h = 1/N; points j = 0..2N alternate node, midpoint,
// node. Per point the variables are
//   q_B_I (w, x, y, z) | ŵ = w_B / w_ref | u⁺ (3) | u⁻ (3) | [TCOPM: S (rad), ρ̂ = ρ / w_ref]
// with the control torque τ_ctrl = τ_b ∘ (u⁺ − u⁻), u± ∈ [0, 1], τ_b the per-axis torque bound, and
// w_ref = the orbit rate (so ŵ ≈ 1 in LVLH hold). The scaled state derivative at a point is
//   dq/dτ = T q̇(q, w),  dŵ/dτ = (T / w_ref) [J⁻¹ (τ_env(q) − w × J w) + J⁻¹ τ_ctrl],  dS/dτ = T w_ref ρ̂,
// the first two from the spacecraft library's templated dynamics (the code the actuator simulator integrates).
// Segment k (points 2k, 2k+1, 2k+2) contributes the two Hermite–Simpson defects
//   x_m − (x_k + x_{k+1})/2 − h/8 (f_k − f_{k+1}) = 0,     x_{k+1} − x_k − h/6 (f_k + 4 f_m + f_{k+1}) = 0.
// Everything that is nonlinear in the variables is in point_function(): the (q, ŵ)-dependent part of the
// dynamics and the path functions (nadir tilt cosine, squared scaled rate relative to LVLH, squared scaled sun
// rate in the body |ŵ × s_B|²). The control enters linearly through control_matrix().
#include <vector>

#include "planning/optimal/optimal_request.hpp"
#include "spacecraft/environment_torques.hpp"
#include "spacecraft/rigid_body.hpp"

namespace gnc::planning::optimal {

// Offsets inside one point's variables.
inline constexpr int kQ = 0, kW = 4, kUp = 7, kUm = 10, kS = 13, kRho = 14;
inline constexpr int kOpmVarsPerPoint = 13, kTcopmVarsPerPoint = 15;
// Outputs of point_function().
inline constexpr int kOutQdot = 0, kOutWdot = 4, kOutTilt = 7, kOutRelRate = 8, kOutSunRate = 9, kPointOutputs = 10;

// The known environment at a collocation point (the orbit is a fixed function of time in a fixed-duration plan).
struct PointEnvironment {
  double t_s = 0.0;
  spacecraft::OrbitSample orbit;
  math::Vec3 nadir_I = math::Vec3::Zero();
  math::Vec3 w_LI_I = math::Vec3::Zero();
  math::Vec3 sun_I = math::Vec3::UnitX();
  bool sunlit = true;
};

class Transcription {
 public:
  // Builds the grid and the environment at every point. `request` must be valid (validate_request).
  Transcription(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                const ephem::EphemerisModel& ephemeris);

  int segments() const { return segments_; }
  int points() const { return 2 * segments_ + 1; }
  bool thermal() const { return thermal_; }
  int vars_per_point() const { return thermal_ ? kTcopmVarsPerPoint : kOpmVarsPerPoint; }
  int states() const { return thermal_ ? 8 : 7; }
  int n_vars() const { return points() * vars_per_point(); }
  int var(int point, int offset) const { return point * vars_per_point() + offset; }

  double t0_s() const { return t0_s_; }
  double duration_s() const { return duration_s_; }
  double tf_s() const { return t0_s_ + duration_s_; }
  double h() const { return 1.0 / segments_; }  // scaled segment width
  double time_s(int point) const { return t0_s_ + duration_s_ * point / (2.0 * segments_); }
  const PointEnvironment& environment(int point) const { return env_[static_cast<std::size_t>(point)]; }
  double w_ref_rad_per_s() const { return w_ref_; }
  const math::Vec3& torque_bound_nm() const { return tau_b_; }
  const spacecraft::SpacecraftModel& model() const { return model_; }
  const PlanRequest& request() const { return request_; }

  // Boundary values: q_B_I and w_B of the LVLH holds at t0 and tf.
  const math::Quat& q0_B_I() const { return q0_; }
  const math::Quat& qf_B_I() const { return qf_; }
  const math::Vec3& w0_B() const { return w0_; }
  const math::Vec3& wf_B() const { return wf_; }

  // d(dŵ/dτ)/d(u⁺) = (T / w_ref) J⁻¹ diag(τ_b); d/d(u⁻) is its negative.
  const math::Mat3& control_matrix() const { return control_matrix_; }
  // Propellant (kg) per unit of u± per second on each axis: τ_b,i / (L_i Isp g0).
  const math::Vec3& propellant_weight_kg_per_s() const { return prop_weight_; }
  // dS/dτ per unit ρ̂.
  double sun_integral_gain() const { return duration_s_ * w_ref_; }

  // The nonlinear part at a point, templated for double / first- / second-order AutoDiff.
  template <class T>
  Eigen::Matrix<T, kPointOutputs, 1> point_function(int point, const Eigen::Matrix<T, 7, 1>& qw) const {
    using spacecraft::Vec3T;
    const PointEnvironment& e = environment(point);
    const spacecraft::QuatWxyzT<T> q = qw.template head<4>();
    const Vec3T<T> wh = qw.template tail<3>();
    const Vec3T<T> w = T(w_ref_) * wh;
    Eigen::Matrix<T, kPointOutputs, 1> out;
    out.template segment<4>(kOutQdot) = T(duration_s_) * spacecraft::quat_derivative(q, w);
    const Vec3T<T> tau_env = spacecraft::environment_torque_B(model_, q, e.orbit);
    out.template segment<3>(kOutWdot) =
        T(duration_s_ / w_ref_) * spacecraft::angular_acceleration_B(model_, w, tau_env);
    const Vec3T<T> nadir_B = spacecraft::rotate_to_body(q, e.nadir_I);
    out(kOutTilt) = nadir_B(2);
    const Vec3T<T> w_rel = wh - spacecraft::rotate_to_body(q, math::Vec3(e.w_LI_I / w_ref_));
    out(kOutRelRate) = w_rel.squaredNorm();
    const Vec3T<T> sun_B = spacecraft::rotate_to_body(q, e.sun_I);
    out(kOutSunRate) = wh.cross(sun_B).squaredNorm();
    return out;
  }

  // Scaled state derivative f at a point from its variables z (vars_per_point() values).
  Eigen::VectorXd state_derivative(int point, const double* z) const;

 private:
  PlanRequest request_;
  spacecraft::SpacecraftModel model_;
  int segments_ = 0;
  bool thermal_ = false;
  double t0_s_ = 0.0, duration_s_ = 0.0, w_ref_ = 0.0;
  math::Vec3 tau_b_ = math::Vec3::Zero();
  math::Mat3 control_matrix_ = math::Mat3::Zero();
  math::Vec3 prop_weight_ = math::Vec3::Zero();
  math::Quat q0_, qf_;
  math::Vec3 w0_ = math::Vec3::Zero(), wf_ = math::Vec3::Zero();
  std::vector<PointEnvironment> env_;
};

// Quadratic Lagrange basis on s ∈ [0, 1] through s = 0, ½, 1 (the Hermite–Simpson control interpolant) and its
// integral from 0 (the interpolant of a state whose derivative is a control, e.g. S with Ṡ = ρ).
Eigen::Vector3d quadratic_basis(double s);
Eigen::Vector3d quadratic_basis_integral(double s);

}  // namespace gnc::planning::optimal
