#pragma once
// The fuel-optimal planners' entry points (docs/design.md §8): a PlanRequest in, a PlanResult out.
//
// OPM: solved from every standard start (eigenaxis both ways round + perturbed guesses) in parallel threads;
// the cheapest converged solution is kept, and the result says how many starts reached it (within
// SolverSettings::agreement_fraction).
// TCOPM: the OPM first; then, from the best OPM solution of each direction (the mirror paths; more with
// ThermalConstraint::chains_per_direction), the thermal windows are tightened by continuation from that OPM's worst
// window to 33.4° + margin in steps of at most continuation_step_deg, each step warm-started (primal + dual) from the
// previous. Chains run in parallel, the one whose OPM misses the threshold by least first; once a chain ends within
// agreement_fraction of the best OPM (no TCOPM can be cheaper) the others are stopped. The cheapest converged end
// of a chain is kept.
// replan(): one solve warm-started (primal + dual) from a previous result of the same shape (algorithm,
// segments, windows), e.g. after the start attitude or time moved a little.
#include <memory>
#include <string>
#include <vector>

#include "planning/optimal/optimal_plan.hpp"
#include "planning/optimal/solve_nlp.hpp"

namespace gnc::planning::optimal {

// One solve of a TCOPM continuation chain.
struct ContinuationStep {
  double threshold_deg = 0.0;  // right-hand side of every window row in this solve
  std::string status;
  int iterations = 0;
  double propellant_kg = 0.0;
  double solve_time_s = 0.0;
};

struct StartReport {
  std::string name;
  bool converged = false;
  std::string status;
  int iterations = 0;
  double propellant_kg = 0.0;
  double solve_time_s = 0.0;
  std::shared_ptr<const OptimalPlan> plan;  // this start's local optimum (null unless converged)
  std::vector<ContinuationStep> steps;       // TCOPM chains: each continuation solve
};

// What a re-plan needs from a previous solve (opaque to callers).
struct WarmStart {
  Algorithm algorithm = Algorithm::kOpm;
  int segments = 0;
  std::size_t windows = 0;
  double threshold_rad = 0.0;
  PrimalDual point;
  bool valid() const { return !point.x.empty(); }
};

struct ThermalSummary {
  std::size_t windows = 0;                 // fully sunlit windows constrained
  double threshold_deg = 0.0;              // 33.4 + margin
  double min_window_angle_deg = 0.0;       // of the kept plan's S interpolant
  double opm_min_window_angle_deg = 0.0;   // of the best OPM, before the constraint
  double opm_propellant_kg = 0.0;          // the OPM the TCOPM started from
  int continuation_solves = 0;
};

struct PlanResult {
  Algorithm algorithm = Algorithm::kOpm;
  bool converged = false;
  std::string status;                 // Ipopt status of the kept solve, or why nothing was kept
  int iterations = 0;                 // of the kept solution (TCOPM: its continuation chain)
  double solve_time_s = 0.0;          // wall clock of the whole call
  double propellant_kg = 0.0;         // kept plan, L1 cost
  int starts = 0, starts_converged = 0, starts_agreed = 0;
  std::string best_start;
  std::vector<StartReport> start_reports;  // OPM starts, then (TCOPM) continuation chains
  std::optional<ThermalSummary> thermal;
  std::shared_ptr<const OptimalPlan> plan;  // null when nothing converged
  WarmStart warm_start;
};

// Validates the request (throws std::invalid_argument, see validate_request) and plans.
PlanResult plan(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                const ephem::EphemerisModel& ephemeris);

// One solve of `request` from `warm` (primal + dual). Throws std::invalid_argument when `warm` does not match
// the request's shape (algorithm, segments, number of windows).
PlanResult replan(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                  const ephem::EphemerisModel& ephemeris, const WarmStart& warm);

// A single cold solve from one named standard start (for comparisons, tests and benchmarks).
PlanResult solve_single_start(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                              const ephem::EphemerisModel& ephemeris, std::size_t start_index);

// The TCOPM's windows for a request (empty for OPM).
std::vector<SunlitWindow> thermal_windows(const Transcription& tr, const ephem::EphemerisModel& ephemeris);

}  // namespace gnc::planning::optimal
