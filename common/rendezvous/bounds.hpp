#pragma once
// Lower bounds on F = Σ |Δv_i| for any strategy that satisfies the equations (any points, any κ).
// From the standard form (docs/design.md §10):
//   rows 1 + 3:               Σ T = B₁ + B₃                        ⇒ Σ |Δv| ≥ |B₁ + B₃|        (Δa term)
//   2·(row 1 + row 3) − row 1, row 2:
//     Σ (2T cos θ − N sin θ, 2T sin θ + N cos θ) = (B₁ + 2B₃, B₂)   and each term has length √(4T² + N²)
//     ≤ 2 |Δv|                                                      ⇒ Σ |Δv| ≥ ½ |(B₁ + 2B₃, B₂)|  (e-vector term)
//   rows 5, 6:                Σ W (sin ψ, cos ψ) = (B₅, B₆)        ⇒ Σ |W| ≥ |(B₅, B₆)|        (plane term)
// and by Minkowski's inequality F ≥ √(max(Δa, e)² + plane²).
#include "rendezvous/case_types.hpp"

namespace gnc::rendezvous {

struct LowerBound {
  double delta_a_mps = 0.0;
  double eccentricity_mps = 0.0;
  double out_of_plane_mps = 0.0;
  double total_mps = 0.0;
};

LowerBound lower_bound(const DeviationVector& b);

}  // namespace gnc::rendezvous
