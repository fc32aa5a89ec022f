#include "planning/optimal/optimal_request.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spacecraft/orbit_sampler.hpp"

namespace gnc::planning::optimal {

namespace {

[[noreturn]] void reject(const std::string& why) { throw std::invalid_argument("optimal planner: " + why); }

constexpr double kOrbitRoundingSlack_s = 60.0;

void check_quat(const math::Quat& q, const char* name) {
  if (!q.coeffs().allFinite() || !(q.norm() > 1e-6)) reject(std::string(name) + " must be a finite, non-zero quaternion");
}

// Nadir tilt of an attitude held in LVLH: angle between body +z and z_L (= nadir).
double nadir_tilt_deg(const math::Quat& q_B_L) {
  const math::Vec3 nadir_B = q_B_L.normalized() * math::Vec3::UnitZ();
  return math::rad_to_deg(std::acos(std::clamp(nadir_B.z(), -1.0, 1.0)));
}

}  // namespace

const char* to_string(Algorithm a) { return a == Algorithm::kOpm ? "opm" : "tcopm"; }

double start_time_s(const PlanRequest& r, const ephem::EphemerisModel& ephemeris) {
  return r.start.kind == StartTime::Kind::kAt ? r.start.t_s : ephemeris.next_orbit_noon(r.start.t_s);
}

void validate_request(const PlanRequest& r, const spacecraft::SpacecraftModel& model,
                      const ephem::EphemerisModel& ephemeris) {
  check_quat(r.q_B_L0, "start attitude q_B_L0");
  check_quat(r.q_B_Lf, "end attitude q_B_Lf");
  if (!std::isfinite(r.start.t_s)) reject("start time must be finite");
  const double period = ephemeris.orbit().period_s();
  if (!std::isfinite(r.duration_s) || !(r.duration_s > 0.0)) reject("duration must be positive and finite");
  // docs/design.md §8: "≤ one orbit (default 93 min)" — the 93 min default is the 92.87-min period rounded to the
  // minute, so the limit is one orbit plus that rounding (60 s).
  if (r.duration_s > period + kOrbitRoundingSlack_s)
    reject("duration " + std::to_string(r.duration_s / 60.0) + " min is longer than one orbit (" +
           std::to_string(period / 60.0) + " min)");
  if (r.segments < 4 || r.segments > 2000) reject("segments must be in [4, 2000]");
  if (r.torque_bound_nm) {
    if (!r.torque_bound_nm->allFinite() || !(r.torque_bound_nm->minCoeff() > 0.0))
      reject("torque bounds must be positive and finite on every axis");
  }
  if (!(model.isp_s > 0.0) || !(model.thruster_arm_m.minCoeff() > 0.0)) reject("thruster model must have positive Isp and arms");
  const AttitudeEnvelope& e = r.envelope;
  if (!std::isfinite(e.max_nadir_tilt_deg) || e.max_nadir_tilt_deg < 0.0)
    reject("envelope: nadir tilt limit must be finite and >= 0 deg");
  if (!std::isfinite(e.max_rate_rel_lvlh_deg_per_s) || !(e.max_rate_rel_lvlh_deg_per_s > 0.0))
    reject("envelope: rate limit relative to LVLH must be positive (deg/s)");
  if (e.max_nadir_tilt_deg < 180.0) {
    const double tilt0 = nadir_tilt_deg(r.q_B_L0), tiltf = nadir_tilt_deg(r.q_B_Lf);
    if (tilt0 > e.max_nadir_tilt_deg + 1e-9 || tiltf > e.max_nadir_tilt_deg + 1e-9)
      reject("envelope infeasible: boundary attitudes tilt " + std::to_string(tilt0) + " / " + std::to_string(tiltf) +
             " deg from nadir, limit " + std::to_string(e.max_nadir_tilt_deg) + " deg");
  }
  if (r.algorithm == Algorithm::kTcopm) {
    const ThermalConstraint& t = r.thermal;
    if (!std::isfinite(t.window_min) || !(t.window_min > 0.0) || t.window_min * 60.0 > r.duration_s)
      reject("thermal window must be positive and no longer than the maneuver");
    if (!std::isfinite(t.min_angle_deg) || t.min_angle_deg < 0.0 || !std::isfinite(t.margin_deg) || t.margin_deg < 0.0)
      reject("thermal threshold and margin must be finite and >= 0");
    if (t.continuation_steps < 1) reject("thermal continuation needs at least one step");
    if (!(t.continuation_step_deg > 0.0) || !std::isfinite(t.continuation_step_deg))
      reject("thermal continuation step must be a positive angle");
    if (t.chains_per_direction < 1) reject("thermal continuation needs at least one chain per direction");
    // The sun cannot turn faster in the body than the envelope's rate plus the LVLH rate allow.
    const double max_rate = math::deg_to_rad(e.max_rate_rel_lvlh_deg_per_s) + ephemeris.orbit().mean_motion_rad_per_s();
    if (math::deg_to_rad(t.min_angle_deg + t.margin_deg) > max_rate * t.window_min * 60.0)
      reject("thermal threshold unreachable within the envelope's rate limit");
  }
  if (r.solver.threads < 1) reject("threads must be >= 1");
  if (r.solver.perturbed_starts_per_direction < 0) reject("perturbed starts must be >= 0");
  if (!(r.solver.tolerance > 0.0) || r.solver.max_iterations < 1) reject("solver tolerance and iteration limit must be positive");
}

}  // namespace gnc::planning::optimal
