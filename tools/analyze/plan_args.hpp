#pragma once
// What `plan`, `beta-sweep` and `montecarlo` share (docs/design.md §12): the maneuver's options, the plan made from
// them whichever the algorithm, and the model description printed with the results.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "config/iss_config.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "planning/optimal/planner.hpp"
#include "planning/optimal/plan_screening.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::analyze {

class MpiBatch;

struct PlanArgs {
  std::string algorithm = "opm", from = "+XVV", to = "-XVV", start = "orbit-noon", trajectory_out;
  double duration_min = 93.0, beta_deg = 0.0, max_tilt_deg = 45.0, max_rate_deg_per_s = 0.2, margin_deg = 1.0;
  int nodes = 93;
  bool no_mesh_check = false;
  bool mpi = false;  // beta-sweep, montecarlo: cases spread over the ranks of an MPI job
  double beta_min = -75.0, beta_max = 75.0, step = 5.0;
};

// One planned maneuver, whichever algorithm, with what the outputs need.
struct Planned {
  std::string status = "Solve_Succeeded";
  bool converged = true;
  double propellant_kg = 0.0, solve_time_s = 0.0, t0_s = 0.0, tf_s = 0.0;
  int iterations = 0, starts = 1, starts_agreed = 1;
  std::string best_start;
  planning::optimal::ReferenceSource reference;
  std::shared_ptr<const void> keep_alive;
  planning::optimal::PlanResult result;  // optimal only
  planning::optimal::PlanRequest request;
};

double start_time(const std::string& s, const ephem::EphemerisModel& eph);

// The OPM/TCOPM request of the options (throws InputError for an unknown algorithm).
planning::optimal::PlanRequest plan_request(const PlanArgs& a, const ephem::EphemerisModel& eph);

Planned make_plan(const PlanArgs& a, const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph);

// make_plan on rank 0 of an MPI job (or alone), the same plan on every other rank: rank 0 solves and broadcasts its
// solution vector; the others rebuild the plan from it on the same grid. Throws InputError when it did not converge.
Planned plan_on_ranks(const PlanArgs& a, const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph,
                      const MpiBatch* mpi);

nlohmann::json model_json(const config::IssConfig& cfg, const spacecraft::SpacecraftModel& m,
                          const ephem::EphemerisModel& eph, double beta_deg);

// --algorithm, --from, --to, --duration-min, --start, --beta-deg, --nodes and the envelope options.
void add_common(CLI::App* sub, PlanArgs& a);

}  // namespace gnc::analyze
