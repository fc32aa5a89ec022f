#pragma once
// Impulses as finite burns (docs/rendezvous.md, "Finite burns"). Each impulse becomes a burn of the vehicle's
// constant thrust, centred in time on the impulse's application point, its thrust held along the impulse's
// direction in the chaser's local frame (T, N, W) and the mass falling at F / c. Burns are taken in order, each
// starting from the mass the previous ones left. A burn that would run past rendezvous ends there instead.
//
// In the linear model a burn over the arc [ψ_end, ψ_start] acts through the impulse's influence columns averaged
// over the arc, weighted by the acceleration F / m(t). The periodic rows see a smeared impulse (for a short arc θ
// their effect falls as sinc(θ / 2)); the secular ones see the burn's mean time-to-go. The finite-burn plan re-solves
// the strategy's burns with those columns so that they restore A X = B, starting from the impulsive Δv (the
// durations follow the Δv, so the problem is nonlinear). Its extra Δv over the impulses is the finite-burn loss.
#include <Eigen/Dense>

#include <vector>

#include "rendezvous/case_types.hpp"
#include "rendezvous/linear_model.hpp"
#include "rendezvous/vehicle.hpp"

namespace gnc::rendezvous {

struct FiniteBurn {
  double psi_rad = 0.0;                                   // the impulse's application point
  Eigen::Vector3d dv_tnw_mps = Eigen::Vector3d::Zero();  // T, N, W: direction and rocket-equation Δv
  double dv_mps = 0.0;                                    // |dv_tnw_mps|
  double duration_s = 0.0;
  double start_psi_rad = 0.0;  // ignition (time-to-go, ≥ end_psi_rad)
  double end_psi_rad = 0.0;    // cut-off, ≥ 0
  double mass_before_kg = 0.0;
  double mass_after_kg = 0.0;
  bool ends_at_rendezvous = false;  // moved from centred to end at ψ = 0

  double arc_rad() const { return start_psi_rad - end_psi_rad; }
};

// The burns of a strategy (by decreasing ψ) with mean motion `n`, the first from the vehicle's mass. Throws
// std::invalid_argument for an invalid vehicle or strategy, a burn that would spend the remaining mass, or two burns
// that overlap in time ("burns 2 and 3 overlap: …"): one engine cannot fly both.
std::vector<FiniteBurn> burn_schedule(const Strategy& strategy, const Vehicle& vehicle, double mean_motion_rad_per_s);

// Impulses whose burns would overlap in time become one burn: an optimum over a dense grid spreads one long burn
// over neighbouring points, and one engine flies them as one. The merged impulse carries the sum of their
// components at their Δv-weighted mean time-to-go; merging repeats until no burns overlap. Impulses of zero Δv
// are dropped. `sources[i]` lists the (0-based, normalized-order) impulses of merged impulse i.
struct MergedImpulses {
  Strategy strategy;
  std::vector<std::vector<int>> sources;
};
MergedImpulses merge_overlapping_impulses(const Strategy& strategy, const Vehicle& vehicle, double mean_motion_rad_per_s);

// The linear model's column of a unit Δv along `axis` spread over the burn's arc (its impulse column if the burn
// has no duration).
InfluenceColumn finite_influence(const LinearModel& model, Axis axis, const FiniteBurn& burn, const Vehicle& vehicle,
                                 double mean_motion_rad_per_s);

// A X − B of burns flown finite, in the linear model.
EquationResidual finite_residual(const LinearModel& model, const std::vector<FiniteBurn>& burns,
                                 const DeviationVector& b, const Vehicle& vehicle, double mean_motion_rad_per_s);

struct FiniteBurnPlan {
  Strategy impulsive;
  Strategy merged;                          // the impulses, overlapping ones merged (merge_overlapping_impulses)
  std::vector<std::vector<int>> sources;    // impulses of `impulsive` behind each merged one
  std::vector<FiniteBurn> impulsive_burns;  // the merged impulses' Δv flown as finite burns, uncorrected
  EquationResidual impulsive_residual;      // what they leave of B in the linear model
  Strategy corrected;                       // re-solved for the finite arcs (the merged points and components)
  std::vector<FiniteBurn> burns;            // its schedule
  EquationResidual residual;                // of the corrected burns
  bool solved = false;                      // the corrected burns satisfy the finite equations (to 1e-10 |B|)
  int iterations = 0;

  double loss_mps() const { return corrected.total_dv_mps() - impulsive.total_dv_mps(); }
};

// Gauss-Newton on the finite equations from the merged impulses, with minimum-norm steps (the least change when the
// burns outnumber the rows; with fewer burns than rows it stops at the least-squares point, see `residual`).
// Components below 10⁻³ of the largest are held at their value.
// Throws std::invalid_argument as burn_schedule does (for the corrected burns, which may grow into each other), for a
// strategy without any burn, or if Gauss-Newton does not converge.
FiniteBurnPlan plan_finite_burns(const LinearModel& model, const Strategy& impulsive, const DeviationVector& b,
                                 const Vehicle& vehicle, double mean_motion_rad_per_s);

}  // namespace gnc::rendezvous
