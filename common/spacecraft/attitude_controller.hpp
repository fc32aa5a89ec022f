#pragma once
// Attitude controller of the actuator simulator (docs/design.md §9): feed-forward torque + PD on the attitude error
// (small-angle rotation vector of the body relative to the reference) and the rate error, saturated per axis
// at the thruster torque τ_max,i = F L_i.
//
// Gains from the inertia, per body axis: τ_pd,i = −J_ii (ωn² θ_i + 2ζωn Δw_i), i.e. Kp = ωn² diag(J),
// Kd = 2ζωn diag(J). The loops are per axis because the thrusters' deadband is per axis: with the full J
// (products of inertia) in the gains, a pitch error parked inside the pitch deadband (0.1°) projects
// J_xy ωn² θ_y ≈ 225 N·m into the roll demand — more than the 2.5 m roll couple's correction authority — and
// roll drifted 2.7° away during the 93-min eigenaxis. With diag(J) the linearised closed loop
// θ̈ = −J⁻¹ diag(J) (ωn² θ + 2ζωn θ̇) has modes ωn √λ_k, ζ √λ_k with λ_k the eigenvalues of the SPD-similar
// J⁻¹ diag(J) (≈ 0.8–1.3 for the ISS), all stable; the products of inertia act as a bounded coupling.
//
// Default ωn = 0.15 rad/s (0.024 Hz), ζ = 0.7 — why:
//  * the minimum on-time makes the PWM a deadband: at 10 Hz no torque below t_min/T · τ_max = 40 % of τ_max
//    is delivered, so the error coasts up to θ_db,i ≈ 0.4 τ_max,i / (ωn² J_ii) before a pulse. At 0.15 rad/s
//    that is 0.013° (roll), 0.10° (pitch), 0.07° (yaw): well inside the 0.5° end-of-maneuver requirement
//    (issue 3, 6a). At the ISS's orbit-rate-like bandwidths (1e-2 rad/s) it would be 20× larger (2°);
//  * it stays a factor ≳ 4 below the ~0.1 Hz class of the ISS's first structural modes (not modelled: rigid
//    body), and ωn·T = 0.015 at 10 Hz, so the zero-order hold costs < 1° of phase.
// Because J-scaled gains at this bandwidth saturate the weak roll couples (2.5 m arm) beyond 0.03° of error,
// the attitude term is written as a rate demand w_corr = −(ωn/2ζ) θ, limited per axis to
// w_max,i = ζ a_i / ωn with a_i = τ_max,i / J_ii: from that rate a quarter of the couple's authority brakes the
// body within θ_s = (2ζ/ωn) w_max, the error at which the loop is linear again (w²/(2 · a/4) = θ_s). Inside
// the limit the law is exactly the PD above; outside it slews at w_max instead of overshooting by many degrees
// (a saturated high-gain PD on a double integrator overshoots by ~θ0 per swing and wastes propellant).
#include "spacecraft/integrator.hpp"

namespace gnc::spacecraft {

struct ControllerDesign {
  double bandwidth_rad_per_s = 0.15;
  double damping_ratio = 0.7;
};

struct ControllerGains {
  Mat3 kd_nm_s_per_rad = Mat3::Zero();             // 2ζωn diag(J)
  double rate_demand_per_error_per_s = 0.0;        // ωn / 2ζ (so Kp = Kd · this = ωn² diag(J))
  Vec3 max_correction_rate_rad_per_s = Vec3::Zero();
  Vec3 tau_max_nm = Vec3::Zero();

  Mat3 kp_nm_per_rad() const { return rate_demand_per_error_per_s * kd_nm_s_per_rad; }
};

// Throws std::invalid_argument for a non-positive or non-finite bandwidth or damping ratio.
ControllerGains design_controller(const SpacecraftModel& model, const ControllerDesign& design = {});

// The reference at the control instant: attitude q_B_I of the reference body, its inertial rate in reference
// body axes, and the feed-forward torque (reference body axes; the planner's inverse dynamics, which already
// contain J ẇ).
struct AttitudeReference {
  Quat q_B_I = Quat::Identity();
  Vec3 w_B = Vec3::Zero();
  Vec3 tau_ff_B = Vec3::Zero();
};

struct ControlOutput {
  Vec3 attitude_error_B_rad = Vec3::Zero();  // θ: rotation of the body relative to the reference
  Vec3 rate_error_B_rad_per_s = Vec3::Zero();  // w_B − R_B_R w_ref
  Vec3 tau_demand_B = Vec3::Zero();          // feed-forward + PD before saturation
  Vec3 tau_cmd_B = Vec3::Zero();             // saturated per axis at ±τ_max,i
};

ControlOutput attitude_control(const ControllerGains& gains, const AttitudeReference& reference,
                               const AttitudeState& state);

// θ_db,i = (t_min / T) τ_max,i / Kp_ii: the attitude error below which the PD demand stays under the minimum
// pulse and nothing fires (the min-on-time deadband of the PWM at control cycle T).
Vec3 min_on_time_deadband_rad(const ControllerGains& gains, double min_on_time_s, double cycle_s);

}  // namespace gnc::spacecraft
