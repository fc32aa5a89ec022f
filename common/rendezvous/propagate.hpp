#pragma once
// Validation of a strategy by nonlinear propagation (docs/design.md §10): the station on its circular reference orbit
// and the chaser are integrated with two-body + J2 gravity (RK4), from the time of the first impulse to the
// rendezvous, the chaser receiving the impulses in its own local frame (T along ĥ × r̂, N along r̂, W along ĥ).
//
// Initial relative state: the free drift of the linear model (LinearModel::free_drift_deviation) evaluated
// at the first impulse's time-to-go gives the station-minus-vehicle deviation there; it is placed around the
// station in polar form — radius r_s − Δr, along-track angle −Δτ / r_s, radial and transversal velocities
// shifted by −ΔV_r and −ΔV_τ, normal offset −Δz and velocity −ΔV_z. Time-to-go ψ is mapped to time by the
// station's own argument of latitude (ψ = u_RDV − u(t), unwrapped), which with J2 includes the drift of u.
//
// The linear theory is first order in the deviations: the miss distance is the open-loop error of the linear
// strategy, of relative order e + |Δa|/a of the chaser's initial orbit in the along-track distance it corrects.
#include <Eigen/Dense>

#include <vector>

#include "rendezvous/case_types.hpp"
#include "rendezvous/finite_burn.hpp"
#include "rendezvous/linear_model.hpp"
#include "rendezvous/reference_orbit.hpp"

namespace gnc::rendezvous {

using OrbitalState = Eigen::Matrix<double, 6, 1>;  // ECI position (m) and velocity (m/s)

struct PropagationOptions {
  bool j2 = true;
  double max_step_s = 10.0;  // RK4 step, ≤ 600 s
};

struct PropagationResult {
  double miss_distance_m = 0.0;      // |r_chaser − r_station| at rendezvous
  double relative_speed_mps = 0.0;   // |v_chaser − v_station| at rendezvous, inertial (after an impulse at ψ = 0)
  Eigen::Vector3d miss_rtn_m;        // chaser minus station in the station's (r̂, ĥ × r̂, ĥ) axes
  Eigen::Vector3d relative_velocity_rtn_mps;
  // Chaser minus station velocity components each in its own local frame (radial, transversal; normal in the
  // station's ĥ): the model's ΔV_r, ΔV_τ, ΔV_z. The inertial difference above also holds the rotation of the
  // frame over the along-track miss (≈ v · miss / r), which this one does not.
  Eigen::Vector3d relative_velocity_local_mps;
  double relative_speed_local_mps = 0.0;
  double min_chaser_altitude_m = 0.0;  // lowest |r| − R_E of the chaser along the propagation
  double start_psi_rad = 0.0;          // time-to-go of the first impulse
  double start_time_s = 0.0;           // its time, relative to rendezvous (≤ 0)
  double initial_phase_rad = 0.0;      // chaser minus station along-track angle at the start
};

// Throws std::invalid_argument for an empty or invalid strategy, invalid B, or a step outside (0, 600] s.
PropagationResult propagate_strategy(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                     const Strategy& strategy, const LinearModel& model,
                                     const PropagationOptions& options = {});

struct FiniteFlightResult {
  PropagationResult propagation;
  std::vector<double> spent_dv_mps;  // ∫ F / m dt of each burn, integrated along the flight
  double final_mass_kg = 0.0;
};

// The same validation with finite burns (finite_burn.hpp): the chaser's orbit is the one propagate_strategy starts
// from at the first impulse, coasted back to the first ignition; each burn ignites half its duration before its impulse's time (or its duration before rendezvous if it ends there) and
// thrusts along its direction in the chaser's local frame, integrated with the mass by RK4 in ≥ 20 steps per burn.
// Throws std::invalid_argument for no burns, an invalid vehicle or burns that overlap in time.
FiniteFlightResult propagate_finite_burns(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                          const std::vector<FiniteBurn>& burns, const Vehicle& vehicle,
                                          const LinearModel& model, const PropagationOptions& options = {});

// One RK4 step of two-body (+ J2) gravity, exposed for tests.
OrbitalState rk4_step(const OrbitalState& state, double dt_s, const EarthModel& earth, bool j2);

// Circular-orbit state (RAAN 0) at argument of latitude u.
OrbitalState circular_state(const ReferenceOrbit& orbit, double u_rad);

}  // namespace gnc::rendezvous
