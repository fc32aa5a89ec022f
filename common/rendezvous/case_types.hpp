#pragma once
// Value types of the rendezvous strategy planner (seed 002, docs/design.md §10).
//
// Conventions (contract for every file in common/rendezvous):
// - ψ (`psi_rad`) is the time-to-go of an impulse in radians of the reference orbit, ψ = n (t_RDV − t) ≥ 0.
//   The seed's φ (its eq. 2, "long argument of latitude counted from the rendezvous point") is −ψ.
// - An impulse has components T (tangential, along the orbital motion), N (radial, outward) and W (lateral,
//   along the orbit normal r × v), all in m/s.
// - The deviation vector B (the left side of seed eq. 1 in standard form) is the free-drift deviation at
//   rendezvous, station minus vehicle, in m/s: (n·Δr, ΔV_r, ΔV_τ, n·Δτ[, n·Δz, ΔV_z]), 4 rows for a coplanar
//   case, 6 with the out-of-plane rows.
#include <Eigen/Dense>

#include <string>
#include <string_view>
#include <vector>

namespace gnc::rendezvous {

inline constexpr int kCoplanarRows = 4;
inline constexpr int kAllRows = 6;

// Row indices of B.
enum class Row : int { n_dr = 0, dv_r = 1, dv_tau = 2, n_dtau = 3, n_dz = 4, dv_z = 5 };
// Printable row names, in row order: "n_dr", "dv_r", "dv_tau", "n_dtau", "n_dz", "dv_z".
std::string_view row_name(int row);

using DeviationVector = Eigen::VectorXd;

enum class Axis : int { tangential = 0, radial = 1, lateral = 2 };

// Which components an impulse may carry.
struct Components {
  bool tangential = true;
  bool radial = false;
  bool lateral = false;

  int count() const { return int(tangential) + int(radial) + int(lateral); }
  bool has(Axis axis) const;
  friend bool operator==(const Components&, const Components&) = default;
};
// "T", "TN", "TW", "TNW" (any order, case-insensitive, at least one letter). Throws std::invalid_argument.
Components parse_components(std::string_view text);
std::string to_string(const Components& components);

// One impulse of a strategy.
struct Maneuver {
  double psi_rad = 0.0;
  double t_mps = 0.0;
  double n_mps = 0.0;
  double w_mps = 0.0;

  double component(Axis axis) const;
  double dv_mps() const;  // |Δv| = √(T² + N² + W²)
};

// A strategy: impulses ordered by decreasing ψ (chronological order).
struct Strategy {
  std::vector<Maneuver> maneuvers;

  // F = Σ |Δv_i| (seed eq. 3).
  double total_dv_mps() const;
  double max_burn_mps() const;
};

// Where an impulse may be applied and with which components.
struct ApplicationPoint {
  double psi_rad = 0.0;
  Components components{};
};

// Residual A X − B of the equations, row by row (m/s), its largest magnitude and ‖A X − B‖ / ‖B‖.
struct EquationResidual {
  Eigen::VectorXd rows_mps;
  double max_abs_mps = 0.0;
  double relative = 0.0;
};

// Input checks shared by every entry point; all throw std::invalid_argument with a one-line message.
// B must have 4 or 6 finite components.
void validate_deviation(const DeviationVector& b);
// ψ must be finite and ≥ 0.
void validate_psi(double psi_rad, std::string_view what);
void validate_strategy(const Strategy& strategy);

// Sort by decreasing ψ and merge impulses whose ψ differ by less than `merge_tolerance_rad` (components add,
// as in the maneuver assembly of seed eqs 7 and 13).
Strategy normalized(Strategy strategy, double merge_tolerance_rad = 1e-9);

}  // namespace gnc::rendezvous
