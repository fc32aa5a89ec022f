#include "planning/optimal/solve_nlp.hpp"

#include <IpIpoptApplication.hpp>

#include <chrono>

#include "planning/optimal/mumps_guard.hpp"

namespace gnc::planning::optimal {

const char* status_name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "Solve_Succeeded";
    case Ipopt::MAXITER_EXCEEDED: return "Maximum_Iterations_Exceeded";
    case Ipopt::CPUTIME_EXCEEDED: return "Maximum_CpuTime_Exceeded";
    case Ipopt::STOP_AT_TINY_STEP: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "Solved_To_Acceptable_Level";
    case Ipopt::LOCAL_INFEASIBILITY: return "Infeasible_Problem_Detected";
    case Ipopt::USER_REQUESTED_STOP: return "User_Requested_Stop";
    case Ipopt::FEASIBLE_POINT_FOUND: return "Feasible_Point_Found";
    case Ipopt::DIVERGING_ITERATES: return "Diverging_Iterates";
    case Ipopt::RESTORATION_FAILURE: return "Restoration_Failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "Error_In_Step_Computation";
    case Ipopt::INVALID_NUMBER_DETECTED: return "Invalid_Number_Detected";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::INVALID_OPTION: return "Invalid_Option";
    case Ipopt::OUT_OF_MEMORY: return "Insufficient_Memory";
    default: return "Internal_Error";
  }
}

NlpSolve solve_nlp(const Transcription& tr, const std::vector<SunlitWindow>& windows, double threshold_rad,
                   PrimalDual start, StartMode mode, const SolverSettings& settings,
                   const std::atomic<bool>* cancel, const std::atomic<bool>* stop) {
  const auto t_begin = std::chrono::steady_clock::now();
  if (mode != StartMode::kPrimalDual) start.z_L.clear(), start.z_U.clear(), start.lambda.clear();
  Ipopt::SmartPtr<AttitudeNlp> nlp = new AttitudeNlp(tr, windows, threshold_rad, std::move(start), cancel, stop);
  if (mode == StartMode::kPrimalDual && !(static_cast<int>(nlp->n_constraints()) > 0)) mode = StartMode::kPrimal;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("linear_solver", "mumps");
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetStringValue("hessian_approximation", "exact");
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", settings.print_level);
  o.SetNumericValue("tol", settings.tolerance);
  o.SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
  o.SetIntegerValue("acceptable_iter", 10);
  o.SetIntegerValue("max_iter", settings.max_iterations);
  if (mode == StartMode::kPrimal) {
    o.SetNumericValue("bound_push", 1e-5);
    o.SetNumericValue("bound_frac", 1e-5);
  } else if (mode == StartMode::kPrimalDual) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    o.SetNumericValue("mu_init", 1e-6);
  }
  NlpSolve out;
  if (!mumps_guard_active()) {
    out.status = "MUMPS_Guard_Unavailable";
    return out;
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "Ipopt_Initialization_Failed";
    return out;
  }
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.outcome = nlp->outcome();
  out.converged = out.outcome.status == Ipopt::SUCCESS || out.outcome.status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  out.status = status_name(out.outcome.status);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  return out;
}

}  // namespace gnc::planning::optimal
