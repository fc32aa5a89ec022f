#pragma once
// Closed-loop re-targeting (docs/rendezvous.md, "Re-targeting"): the strategy is flown with finite burns through the
// nonlinear two-body + J2 flight, and before each burn the remaining burns are re-solved from the state the flight
// has reached, with the linear model's finite-burn columns (finite_burn.hpp) as the sensitivity of the arrival to
// each burn's T, N and W components. Every component of a remaining burn may change, so a burn planned tangential
// may gain a radial part: the least change is taken in a metric where turning a burn (which costs Δv only to second
// order) is cheaper for a large burn than growing it.
//
// Two predictors of where the remaining burns arrive, the only difference between the modes:
//   linear  the measured deviation now is mapped to its deviation at rendezvous by the linear free drift (the same
//           model that planned the strategy), and the remaining burns are re-solved against it;
//   flown   the remaining burns are flown from the current state to rendezvous (the same integrator) and the
//           deviation they leave there is corrected through the linear columns, iterated to convergence: a
//           predictor-corrector with the linear model as its Jacobian.
// The linear predictor inherits the linear theory's error over the remaining coast (first order in the chaser's
// orbit deviation, hundreds of kilometres over ~46 revolutions for the seed cases); the flown predictor removes
// it, so the re-targeted flight meets the rendezvous to integration accuracy with nothing but the planned burns.
#include <string>
#include <vector>

#include "rendezvous/finite_burn.hpp"
#include "rendezvous/propagate.hpp"

namespace gnc::rendezvous {

enum class RetargetPredictor { linear, flown };
const char* to_string(RetargetPredictor p);
// "linear" | "flown"; throws std::invalid_argument otherwise.
RetargetPredictor retarget_predictor_from(const std::string& text);

struct RetargetOptions {
  RetargetPredictor predictor = RetargetPredictor::flown;
  int max_iterations = 20;                 // corrector iterations per re-target (flown)
  double tolerance_mps = 1e-4;             // largest row of the predicted deviation at rendezvous (n·Δr ≈ 0.1 m)
};

// One re-target, before burn `burn` (0-based).
struct RetargetStep {
  int burn = 0;
  double psi_rad = 0.0;                // the burn's point
  double predicted_before_mps = 0.0;   // largest row of the predicted deviation at rendezvous, burns as last planned
  double predicted_after_mps = 0.0;    // the same after the re-solve
  double predicted_miss_before_m = 0.0;  // flown predictor only: the predicted miss distance, burns as last planned
  double change_mps = 0.0;             // Σ |Δv change| of the remaining burns
  int iterations = 0;
};

struct RetargetedFlight {
  RetargetPredictor predictor = RetargetPredictor::flown;
  std::vector<RetargetStep> steps;
  std::vector<FiniteBurn> flown;        // each burn as flown: its last re-solve
  std::vector<double> spent_dv_mps;     // ∫ F / m dt of each, along the flight
  PropagationResult arrival;
  double planned_dv_mps = 0.0;          // the plan's Σ Δv
  double total_dv_mps = 0.0;            // Σ spent
  double final_mass_kg = 0.0;

  double dv_increase_fraction() const { return planned_dv_mps > 0.0 ? total_dv_mps / planned_dv_mps - 1.0 : 0.0; }
};

// Flies `plan` (a burn schedule, finite_burn.hpp) re-targeted before each burn, on all six rows (T, N and W of every
// remaining burn may change), also for a coplanar case: J2 turns the planes apart. A re-solved burn that would ignite
// before the previous one ended ignites at its cut-off. Throws std::invalid_argument for no burns, an invalid
// vehicle or options, and when the remaining burns as planned cannot be scheduled (they would spend the mass).
RetargetedFlight fly_retargeted(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                const std::vector<FiniteBurn>& plan, const Vehicle& vehicle, const LinearModel& model,
                                const PropagationOptions& propagation = {}, const RetargetOptions& options = {});

}  // namespace gnc::rendezvous
