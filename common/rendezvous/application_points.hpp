#pragma once
// Application points by revolution and argument of latitude (seed eq. 2) and admissible windows.
//   φ = u + 2π (n − 1) − u_RDV − 2π (n_RDV − 1),   ψ = −φ
// where n counts the vehicle's revolutions (1 for the first) and u is its argument of latitude.
#include <vector>

#include "rendezvous/case_types.hpp"

namespace gnc::rendezvous {

struct RendezvousPoint {
  int revolution = 1;  // n_RDV
  double u_rad = 0.0;  // u_RDV
};

// ψ of the point (revolution, u). Throws std::invalid_argument for non-finite u or a point after rendezvous.
double psi_of(const RendezvousPoint& rdv, int revolution, double u_rad);
// The revolution number of the point at time-to-go ψ (the inverse of psi_of, u in [0, 2π)).
int revolution_of(const RendezvousPoint& rdv, double psi_rad);
// The argument of latitude in [0, 2π) of the point at time-to-go ψ.
double u_of(const RendezvousPoint& rdv, double psi_rad);

// An admissible window: revolutions [revolution_first, revolution_last], u within [u_from, u_to] (radians,
// 0 ≤ u_from ≤ u_to ≤ 2π), carrying the given components.
struct OrbitWindow {
  int revolution_first = 1;
  int revolution_last = 1;
  double u_from_rad = 0.0;
  double u_to_rad = 0.0;
  Components components{};
};

// A grid point for the search and the constrained optimum.
struct GridPoint {
  double psi_rad = 0.0;
  int revolution = 0;
};

// The points of a window on a grid of `step_rad` in u (u_from, u_from + step, … ≤ u_to), keeping only ψ ≥ 0,
// by decreasing ψ. Throws std::invalid_argument for an ill-formed window, a non-positive step, or a window
// with no admissible point.
std::vector<GridPoint> window_grid(const RendezvousPoint& rdv, const OrbitWindow& window, double step_rad);

// Every point of ψ ∈ [0, ψ_max] whose argument of latitude is a multiple of `step_rad`, plus ψ = 0 (the
// rendezvous point, for a terminal impulse), by decreasing ψ, with their revolutions.
std::vector<GridPoint> uniform_grid(const RendezvousPoint& rdv, double psi_max_rad, double step_rad);

}  // namespace gnc::rendezvous
