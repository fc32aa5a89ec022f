#pragma once
// The splitting method of seed 002 (eqs 5–16): the system A X = B is split into two subsystems
//   A₁ X₁ = Π B,   A₂ X₂ = (I − Π) B,   Π = diag(Π_i), Π_i ∈ [0, 1]        (eq. 5)
// whose application-point sets differ only in the first maneuver: the second part of the first burn sits
// at ψ₁ − 2π (eq. 10 applied to the tables' positive time-to-go: one revolution later in time, revolution 2
// in Tables 2, 4, 6, 7). Maneuvers at common points add (the assembly of eqs 7 and 13), so the new strategy
// has one more maneuver and F is that of the assembled strategy (eqs 8 and 14).
#include <vector>

#include "math/units.hpp"
#include "rendezvous/case_types.hpp"
#include "rendezvous/linear_model.hpp"
#include "rendezvous/solve.hpp"

namespace gnc::rendezvous {

enum class WeightForm {
  uniform,           // Π = α I: form (11) with 4 rows, form (15) with 6 rows (lateral split too)
  lateral_in_first,  // Π = diag(α, α, α, α, 1, 1): form (16), the lateral correction stays in subsystem 1
};

// Diagonal of Π for a form, α ∈ [0, 1] and 4 or 6 rows. Throws std::invalid_argument (α outside [0, 1],
// form (16) with 4 rows).
Eigen::VectorXd weight_diagonal(WeightForm form, double alpha, int rows);

struct SplitLayouts {
  std::vector<ApplicationPoint> first;   // {φ_i}₁: the reference points
  std::vector<ApplicationPoint> second;  // {φ_i}₂: the first point moved to ψ₁ + offset
};

// The seed's layouts from a reference layout: subsystem 2 has the reference's first (largest-ψ) point moved
// by `offset_rad` (default −2π, eq. 10); lateral components of the other reference points move, in order of
// decreasing ψ, to the reference points that carry none (eq. 13: W at ψ₁, ψ₂ in subsystem 1 and at the split
// point, ψ₃ in subsystem 2), so that form (15) spreads the lateral correction over up to four maneuvers.
// Throws std::invalid_argument if the moved point has ψ < 0 or coincides with another point.
SplitLayouts seed_split_layouts(const std::vector<ApplicationPoint>& reference,
                                double offset_rad = -math::kTwoPi);

struct SplitResult {
  Strategy strategy;  // assembled (eqs 7, 13), by decreasing ψ
  Solution first_subsystem;
  Solution second_subsystem;
  Eigen::VectorXd weights;    // diagonal of Π
  EquationResidual residual;  // of the assembled strategy against B
  double first_psi_rad = 0.0;
  double second_psi_rad = 0.0;
  double first_part_mps = 0.0;   // |Δv| at the first point
  double second_part_mps = 0.0;  // |Δv| at the split point
};

// Solve both subsystems (eq. 5) for given layouts and Π diagonal (size of B, entries in [0, 1]).
SplitResult solve_split(const LinearModel& model, const SplitLayouts& layouts, const Eigen::VectorXd& weights,
                        const DeviationVector& b);

struct SplitOptions {
  double alpha = 0.5;
  WeightForm form = WeightForm::uniform;
  double offset_rad = -math::kTwoPi;
};

// Split the first maneuver of a reference layout (the seed's use of eq. 5).
SplitResult split_first_maneuver(const LinearModel& model, const std::vector<ApplicationPoint>& reference,
                                 const DeviationVector& b, const SplitOptions& options);

struct AlphaSweepPoint {
  double alpha = 0.0;
  double first_part_mps = 0.0;
  double second_part_mps = 0.0;
  double total_dv_mps = 0.0;
};

// First-modulus splitting and total cost against α (seed Figs 1–3).
std::vector<AlphaSweepPoint> alpha_sweep(const LinearModel& model, const std::vector<ApplicationPoint>& reference,
                                         const DeviationVector& b, WeightForm form, const std::vector<double>& alphas,
                                         double offset_rad = -math::kTwoPi);

}  // namespace gnc::rendezvous
