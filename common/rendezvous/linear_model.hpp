#pragma once
// Kuzmak's six linearised rendezvous equations in the standard form of docs/design.md §10 (seed 002 eq. 1 with
// φ = −ψ and its transcription defects corrected). For impulses (T, N, W) at time-to-go ψ ≥ 0:
//
//   n·Δr  = Σ [ 2T(1 − cos θ) + N sin θ ]
//   ΔV_r  = Σ [ 2T sin θ + N cos θ ]
//   ΔV_τ  = Σ [ T(2 cos θ − 1) − N sin θ ]          (polar transversal velocity ẏ + n x)
//   n·Δτ  = Σ [ T(4 sin θ − 3ψ) − 2N(1 − cos θ) ]   (phase equation, seed eq. 9)
//   n·Δz  = Σ W sin ψ
//   ΔV_z  = Σ W cos ψ
//
// with θ = ψ (1 − κ) in the in-plane periodic terms only; the secular −3ψ and the out-of-plane rows keep ψ.
// κ models J2 apsidal motion (κ = 0: Kuzmak's Keplerian model).
#include <Eigen/Dense>

#include "rendezvous/case_types.hpp"

namespace gnc::rendezvous {

using InfluenceColumn = Eigen::Matrix<double, kAllRows, 1>;

class LinearModel {
 public:
  // Throws std::invalid_argument unless κ is finite and |κ| < 0.1 (the model is first order in κ ψ-rates).
  explicit LinearModel(double kappa = 0.0);

  double kappa() const { return kappa_; }

  // Column of the influence matrix A (seed eq. 4) of a unit impulse component at time-to-go ψ.
  InfluenceColumn influence(Axis axis, double psi_rad) const;

  // A X: the deviation (first `rows` rows, 4 or 6) that a strategy corrects.
  Eigen::VectorXd produced_deviation(const Strategy& strategy, int rows) const;

  // A X − B for a strategy against a deviation vector (4 or 6 rows, from B).
  EquationResidual residual(const Strategy& strategy, const DeviationVector& b) const;

  // Free-drift deviation (station minus vehicle, same units as B) at time-to-go ψ of the relative motion
  // whose deviation at rendezvous is `b` — the homogeneous solution of the same linear theory, written with
  // the constants a = B₁ + B₃ (Δa term), E = (B₁ + 2B₃, B₂) (eccentricity-vector term), L = B₄ − 2B₂ and
  // Z = (B₆, B₅):
  //   b₁ = 2a − (E_x cos θ + E_y sin θ),  b₂ = E_y cos θ − E_x sin θ,  b₃ = E_x cos θ + E_y sin θ − a,
  //   b₄ = 2 b₂ + L + 3 a ψ,  b₅ = Z_y cos ψ − Z_x sin ψ,  b₆ = Z_x cos ψ + Z_y sin ψ.
  // At ψ = 0 it returns b; an impulse added at ψ_i ≥ ψ moves it by its influence column evaluated at ψ_i − ψ.
  DeviationVector free_drift_deviation(const DeviationVector& b, double psi_rad) const;

 private:
  double kappa_;
};

}  // namespace gnc::rendezvous
