#pragma once
// Screening after every solve (docs/design.md §8, issue 5 item 2): the plan flown closed loop through the actuator
// simulator's core (PWM thrusters, controller, same dynamics), both SSV metrics along the planned and the flown
// path, the β sweep −75°..75° (seed Figs 9–10: the same LVLH-relative attitude history under each β's sun), and
// the mesh check (re-solved at twice the segments; propellant must move < 1 %).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planning/optimal/planner.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "spacecraft/integrator.hpp"
#include "thermal/ssv_report.hpp"
#include "thermal/ssv_thresholds.hpp"
#include "trajectory/sample.hpp"

namespace gnc::planning::optimal {

struct ClosedLoopFlight {
  trajectory::Trajectory flown;          // actual states every sample_dt_s, tau_B = torque the body felt
  double propellant_kg = 0.0;            // from actual thruster on-times
  double final_attitude_error_deg = 0.0; // against the plan's end attitude (LVLH) at tf
  double max_tracking_error_deg = 0.0;
  double rms_tracking_error_deg = 0.0;   // over the control ticks
  // Where the propellant goes (ideal L1, Σ_i |τ_i| / (L_i Isp g0) dt over the ticks): of the streamed feed-forward
  // alone, of the saturated controller demand (feed-forward + feedback) before the PWM quantises it, and of the
  // feedback alone (demand − feed-forward: what the controller adds on top of the plan).
  double feedforward_ideal_kg = 0.0;
  double command_ideal_kg = 0.0;
  double feedback_ideal_kg = 0.0;
  bool tracked_throughout = true;        // never left TRACKING mode
};

using ReferenceSource = std::function<ReferencePoint(double t_s)>;

// Flies [t0, tf] at `control_rate_hz` from the plan's start state (or `initial`, e.g. a dispersed one), one
// command per tick. `model` is the truth the simulator integrates (the plan may have used another);
// `sim_options` the simulator's (controller design, limits), the service defaults unless given.
ClosedLoopFlight fly_closed_loop(const ReferenceSource& reference, double t0_s, double tf_s,
                                 const math::Quat& q_B_Lf, const spacecraft::SpacecraftModel& model,
                                 const ephem::EphemerisModel& ephemeris, double control_rate_hz = 10.0,
                                 double sample_dt_s = 1.0,
                                 const std::optional<spacecraft::AttitudeState>& initial = std::nullopt,
                                 const spacecraft::ActuatorSimOptions& sim_options = {});

struct BetaSweepRow {
  double beta_deg = 0.0;
  std::optional<double> min_avg_rate_deg_per_min;  // absent when no window is fully sunlit
  bool rate_ssv = false;
  double max_cone_dwell_min = 0.0;
  bool dwell_ssv = false;
  std::size_t sunlit_windows = 0;
};

struct BetaSweepRange {
  double min_deg = -75.0, max_deg = 75.0, step_deg = 5.0;
};

// The LVLH-relative attitude history q_B_L(t), t ∈ [t0, tf], re-flown from the same orbit-noon offset in the
// synthetic geometry of each β (docs/design.md §7), sampled every dt_s.
std::vector<BetaSweepRow> beta_sweep(const std::function<math::Quat(double t_s)>& q_B_L_at, double t0_s, double tf_s,
                                     const ephem::EphemerisModel& ephemeris, const thermal::SsvThresholds& thresholds,
                                     const BetaSweepRange& range = {}, double dt_s = 10.0);

struct MeshCheck {
  int segments = 0, doubled_segments = 0;
  double propellant_kg = 0.0, doubled_propellant_kg = 0.0;
  double relative_change = 0.0;
  bool doubled_converged = false;
  bool passed = false;  // converged and |Δ| < 1 %
  std::string status;
};

// Re-solves the request at 2N segments from the plan interpolated onto the finer grid.
MeshCheck mesh_check(const PlanRequest& request, const PlanResult& result, const spacecraft::SpacecraftModel& model,
                     const ephem::EphemerisModel& ephemeris);

struct ScreeningOptions {
  thermal::SsvThresholds thresholds;
  double control_rate_hz = 10.0;
  double sample_dt_s = 1.0;
  bool beta_sweep = true;
  BetaSweepRange sweep;
  bool mesh_check = true;
};

struct PlanScreening {
  thermal::SsvReport planned_ssv;  // along the planned reference
  ClosedLoopFlight closed_loop;
  thermal::SsvReport flown_ssv;    // along the closed-loop flight
  std::vector<BetaSweepRow> beta_sweep;
  std::optional<MeshCheck> mesh;
  double eigenaxis_propellant_kg = 0.0;  // same request flown eigenaxis (short way), predicted
  bool passed = false;                   // flown: no SSV (rate or dwell) and (when run) the mesh check passed
  std::string verdict;                   // one line
};

PlanScreening screen_plan(const PlanRequest& request, const PlanResult& result,
                          const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris,
                          const ScreeningOptions& options = {});

// SSV metrics of a trajectory (its sun columns).
thermal::SsvReport ssv_of(const trajectory::Trajectory& trajectory, const thermal::SsvThresholds& thresholds);

}  // namespace gnc::planning::optimal
