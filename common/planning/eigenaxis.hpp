#pragma once
// Eigenaxis baseline maneuver (docs/design.md §8): a rotation relative to LVLH about the fixed body axis of the
// attitude change from q_B_L,0 to q_B_L,f, with an accelerate–coast–decelerate rate profile over the given
// duration; the control torque comes from inverse dynamics on the actual orbit. The start time is the
// caller's (orbit noon is a caller's choice).
//
// Convention (docs/design.md §4, composition follows the matrices): the attitude change is q_Bf_B0 = q_B_L,f q_B_L,0⁻¹
// (the starting design's "q_B_L,0⁻¹ q_B_L,f" written in this repository's matrix order). Its axis has the same
// components in B0 and Bf; the body turns by θ(t) about it: R_B_L(t) = R_e(θ(t)) R_B_L,0 with R_e(θ) the
// frame rotation by θ about e, so w_BL_B = θ̇ e and ẇ_BL_B = θ̈ e.
//
// Outside [t0, t0 + duration] the reference holds the end attitudes in LVLH.
#include "ephemeris/ephemeris_model.hpp"
#include "planning/maneuver_profile.hpp"
#include "planning/reference_point.hpp"
#include "spacecraft/spacecraft_model.hpp"
#include "trajectory/sample.hpp"

namespace gnc::planning {

// kShortWay: the rotation of angle ≤ 180°; kLongWay: the same end attitude reached the other way round
// (angle 360° − θ about −e). For a 180° change (+XVV → −XVV) they are the two mirror-image paths the
// OPM needs as starts (docs/design.md §8, "eigenaxis both ways round").
enum class RotationDirection { kShortWay, kLongWay };

struct EigenaxisRotation {
  math::Vec3 axis_B = math::Vec3::UnitZ();  // unit; body components (same in B0 and Bf)
  double angle_rad = 0.0;                   // body turns by +angle about axis_B
};

// Throws std::invalid_argument for a non-finite or zero quaternion, or kLongWay between identical attitudes.
EigenaxisRotation eigenaxis_rotation(const math::Quat& q_B_L0, const math::Quat& q_B_Lf, RotationDirection direction);

struct EigenaxisRequest {
  math::Quat q_B_L0 = math::Quat::Identity();
  math::Quat q_B_Lf = math::Quat::Identity();
  double t0_s = 0.0;
  double duration_s = 93.0 * 60.0;
  RotationDirection direction = RotationDirection::kShortWay;
  AccelCoastDecelFractions fractions;
};

class EigenaxisManeuver {
 public:
  // Throws std::invalid_argument for a bad request (see eigenaxis_rotation, AccelCoastDecelProfile).
  EigenaxisManeuver(const EigenaxisRequest& request, const spacecraft::SpacecraftModel& model,
                    const ephem::EphemerisModel& ephemeris);

  // The reference at any t (holds before t0 and after tf).
  ReferencePoint at(double t_s) const;

  // ∫ Σ_i |τ_ctrl,i| / (L_i Isp g0) dt over the maneuver (ideal per-axis torque), composite Simpson on each
  // profile phase (the torque is smooth inside a phase) with steps ≤ max_step_s.
  double predicted_propellant_kg(double max_step_s = 1.0) const;

  // Samples [t0, tf] every dt_s, the end included; tau_B = control torque (docs/design.md §12 CSV columns).
  trajectory::Trajectory sample(double dt_s) const;

  const EigenaxisRequest& request() const { return request_; }
  const EigenaxisRotation& rotation() const { return rotation_; }
  const AccelCoastDecelProfile& profile() const { return profile_; }
  double t0_s() const { return request_.t0_s; }
  double tf_s() const { return request_.t0_s + request_.duration_s; }

 private:
  EigenaxisRequest request_;
  EigenaxisRotation rotation_;
  AccelCoastDecelProfile profile_;
  spacecraft::SpacecraftModel model_;
  ephem::EphemerisModel ephemeris_;
};

}  // namespace gnc::planning
