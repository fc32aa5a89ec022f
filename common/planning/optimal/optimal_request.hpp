#pragma once
// What the fuel-optimal planners (OPM, TCOPM; docs/design.md §8) are asked to do: the request struct of the
// library's API. Plain values, validated by validate_request() (a bad request throws std::invalid_argument
// with one line naming what is wrong).
#include <atomic>
#include <optional>

#include "ephemeris/ephemeris_model.hpp"
#include "math/rotation.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::planning::optimal {

enum class Algorithm { kOpm, kTcopm };
const char* to_string(Algorithm algorithm);  // "opm", "tcopm"

// The operational attitude envelope (docs/design.md §8). Both limits apply at every collocation point.
struct AttitudeEnvelope {
  double max_nadir_tilt_deg = 45.0;               // angle between body +z and nadir; ≥ 180 disables
  double max_rate_rel_lvlh_deg_per_s = 0.2;       // |w_B − R_B_I w_LI_I|
};

// TCOPM thermal constraint (seed 000; docs/design.md §6, §8): over every fully sunlit window of `window_min`, the sun
// must turn in the body by at least `min_angle_deg` + `margin_deg`.
struct ThermalConstraint {
  double window_min = 20.0;
  double min_angle_deg = 33.4;       // = 1.67 deg/min × 20 min
  double margin_deg = 1.0;           // covers the transcription/interpolation error of the sun-rate integral
  // Threshold continuation from the OPM's worst window to the target: steps of at most continuation_step_deg, at
  // most continuation_steps of them (issue 5: a 0.3° deficit closed in 4 equal steps took 68 iterations, in one 30).
  int continuation_steps = 4;
  double continuation_step_deg = 20.0;
  int chains_per_direction = 1;      // TCOPM chains start from this many distinct OPM optima of each direction
  bool warm_start_from_opm_duals = true;  // first continuation step from the OPM's primal + dual point
  // Stop the other continuation chains once one ends within SolverSettings::agreement_fraction of the best OPM
  // (the relaxed problem's optimum, a lower bound of every TCOPM).
  bool stop_at_opm_bound = true;
};

// When the maneuver starts: the first orbit noon at or after `t_s` (docs/design.md §8 default), or exactly `t_s`.
struct StartTime {
  enum class Kind { kOrbitNoon, kAt };
  Kind kind = Kind::kOrbitNoon;
  double t_s = 0.0;
};

struct SolverSettings {
  double tolerance = 1e-7;                 // Ipopt `tol` (scaled NLP)
  double acceptable_tolerance = 1e-5;
  int max_iterations = 1500;
  int threads = 2;                         // parallel starts (docs/design.md §8: "on the available cores")
  int perturbed_starts_per_direction = 1;  // besides the two eigenaxis starts
  double perturbation_deg = 20.0;          // amplitude of the perturbed guesses' roll/pitch excursion
  double agreement_fraction = 0.01;        // starts within 1 % of the best propellant "agree"
  int print_level = 0;
};

struct PlanRequest {
  Algorithm algorithm = Algorithm::kOpm;
  math::Quat q_B_L0 = math::Quat::Identity();  // attitude held in LVLH at the start
  math::Quat q_B_Lf = math::Quat::Identity();  // attitude held in LVLH at the end
  StartTime start;
  double duration_s = 93.0 * 60.0;             // fixed; ≤ one orbit
  int segments = 93;                           // Hermite–Simpson segments
  std::optional<math::Vec3> torque_bound_nm;   // per axis; default the thruster couples F·L_i
  AttitudeEnvelope envelope;
  ThermalConstraint thermal;
  SolverSettings solver;
  // Keep the quadratic interpolant of each of u⁺, u⁻ non-negative over every segment (Bernstein form:
  // 4 u_mid ≥ u_k + u_{k+1}, linear). Then Simpson's rule on u⁺ + u⁻ — the L1 cost — is the exact integral of
  // the streamed control, which is the quadratic through the node and midpoint values. Without it the NLP puts
  // impulses on nodes (u = 1, 0, 0), whose interpolant swings to the opposite sign inside the segment: the cost
  // counts h/6 per side while the torque the plan streams (and the cubic state follows) has ∫|τ| 1.5× that — the
  // default OPM yaw flip "cost" 1.16 kg but its own control history 1.55 kg, and flew for 1.87 kg.
  bool nonnegative_control_interpolant = true;
  const std::atomic<bool>* cancel = nullptr;   // set to true to stop every running solve at its next iteration
};

// Throws std::invalid_argument for: non-finite or zero quaternions, duration ≤ 0 or longer than one orbit (plus
// 60 s: the starting design's default of 93 min is the 92.87-min period rounded to the minute),
// fewer than 4 segments, non-positive or non-finite torque bounds, an envelope that the boundary attitudes
// violate or that cannot be met (negative tilt, rate limit ≤ 0), thermal windows longer than the maneuver, a
// non-positive thread count.
void validate_request(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                      const ephem::EphemerisModel& ephemeris);

// The resolved start time of the request.
double start_time_s(const PlanRequest& request, const ephem::EphemerisModel& ephemeris);

}  // namespace gnc::planning::optimal
