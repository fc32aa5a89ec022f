#pragma once
// The orchestration of a rendezvous case (seed 002, docs/design.md §10): κ, base strategy (search over windows, the
// given points, or the reference as printed), optional split of the first maneuver and α sweep, optional
// constrained optimum, equation residual and the validation by propagation. Shared by `gnc-analyze rendezvous`
// and gnc-rendezvous-planner so that both give the same strategy and the same JSON (case_plan_json).
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rendezvous/bounds.hpp"
#include "rendezvous/case_file.hpp"
#include "rendezvous/optimum.hpp"
#include "rendezvous/propagate.hpp"
#include "rendezvous/retarget.hpp"
#include "rendezvous/split.hpp"

namespace gnc::rendezvous {

struct CasePlanOptions {
  std::optional<double> split_alpha;   // split the first maneuver with this weight
  std::string split_form;              // "11", "15", "16" or empty (case / mode default)
  int alpha_sweep = 0;                 // > 0: also sweep α over N + 1 values in [0, 1]
  bool optimal = false;                // constrained optimum over the case's grid
  std::optional<double> cap_per_burn_mps;        // overrides the case's cap (with optimal)
  std::optional<double> cap_per_revolution_mps;  // overrides the case's cap (with optimal)
  std::optional<double> min_altitude_m;          // overrides the case's floor (with optimal); < 0: none
  std::string kappa;                   // override: zero | j2 | fitted | a number; empty: the case's
  bool propagate = true;               // validation by propagation (if the case asks for it)
  bool finite_burns = true;            // the chosen strategy as finite burns of the case's vehicle
  std::optional<RetargetPredictor> retarget;  // also fly the finite burns re-targeted before each (retarget.hpp)
};

struct CasePlanSearch {
  std::uint64_t combinations = 0;
  std::uint64_t singular = 0;
  double grid_step_deg = 0.0;
};

struct CasePlanReference {
  Strategy strategy;
  EquationResidual residual;
  std::optional<double> printed_total_dv_mps;
};

struct CasePlanSplit {
  double alpha = 0.0;
  std::string form;  // "11", "15", "16"
  double first_part_mps = 0.0;
  double second_part_mps = 0.0;
  double first_psi_rad = 0.0;
  double second_psi_rad = 0.0;
};

struct CasePlanSweep {
  std::string form;
  std::vector<AlphaSweepPoint> points;
};

struct CasePlanOptimum {
  std::string components;
  OptimumResult result;
  std::optional<double> cap_per_burn_mps;
  std::optional<double> cap_per_revolution_mps;
  std::optional<double> min_altitude_m;  // the altitude floor applied, if any
};

// The chosen strategy flown with finite burns (finite_burn.hpp): its linear-model plan and, when the case is
// propagated, the nonlinear flights of the impulses' Δv uncorrected and of the corrected burns.
struct CasePlanFinite {
  Vehicle vehicle;
  std::optional<FiniteBurnPlan> plan;
  std::optional<FiniteFlightResult> flown_impulsive;
  std::optional<FiniteFlightResult> flown_corrected;
  std::string error;  // why there is no plan (burns that overlap, the mass spent), else empty
  std::optional<RetargetedFlight> retargeted;  // with CasePlanOptions::retarget and propagation
  std::string retarget_error;                  // why the re-targeted flight could not be flown, else empty
};

struct CasePlanResult {
  std::string case_name;
  std::string source;
  std::string mode;
  std::string kappa_mode;  // the override text, else the case's mode
  double kappa = 0.0;
  DeviationVector b;
  std::optional<RendezvousPoint> rendezvous;
  LowerBound lower_bound;
  std::optional<CasePlanSearch> search;
  std::optional<CasePlanReference> reference;
  Strategy base;  // before split / optimum
  std::optional<CasePlanSplit> split;
  std::optional<CasePlanSweep> sweep;
  std::optional<CasePlanOptimum> optimum;
  std::string method;  // search | points_<kind> | reference | split | optimal
  Strategy chosen;
  EquationResidual residual;  // of the chosen strategy
  std::optional<PropagationResult> propagation;  // of the chosen strategy
  // Of every strategy of the run, by method name ("reference", "search", "points_…", "split", "optimal").
  std::vector<std::pair<std::string, PropagationResult>> propagations;
  std::optional<CasePlanFinite> finite;
  bool propagation_j2 = true;
  std::vector<std::string> messages;  // notes for the reader (one line each)
};

// Plan a parsed case. Throws CaseFileError with a one-line message ("<source>: <what>", or "--kappa: …" /
// "--split-form …" for bad options) for anything the inputs make impossible: no points to split, infeasible
// caps, invalid values reported by the core.
CasePlanResult plan_case(const RendezvousCase& c, const CasePlanOptions& options);

// The JSON of `gnc-analyze rendezvous --json` (without its "file" key).
nlohmann::json case_plan_json(const CasePlanResult& r);

}  // namespace gnc::rendezvous
