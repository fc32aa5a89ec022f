#pragma once
// One Ipopt solve of one transcription (docs/design.md §8 options: MUMPS, adaptive μ, exact Hessian).
#include <atomic>
#include <string>

#include "planning/optimal/attitude_nlp.hpp"

namespace gnc::planning::optimal {

enum class StartMode {
  kCold,        // primal guess, Ipopt's default pushes
  kPrimal,      // primal guess from a solution: small bound_push so controls on their bounds stay there
  kPrimalDual,  // primal + dual warm start (warm_start_init_point, pushes and μ_init 1e-6)
};

struct NlpSolve {
  NlpOutcome outcome;
  bool converged = false;
  std::string status;  // Ipopt's return, e.g. "Solve_Succeeded"
  double seconds = 0.0;
};

NlpSolve solve_nlp(const Transcription& tr, const std::vector<SunlitWindow>& windows, double threshold_rad,
                   PrimalDual start, StartMode mode, const SolverSettings& settings,
                   const std::atomic<bool>* cancel, const std::atomic<bool>* stop = nullptr);

const char* status_name(Ipopt::SolverReturn status);

}  // namespace gnc::planning::optimal
