#pragma once
// Constrained optimum (beyond seed 002, docs/design.md §10): minimise F = Σ |Δv_j| over a dense grid of application
// points subject to the linear equations, a cap on each burn and a cap on each revolution's total:
//   min Σ_j |Δv_j|   s.t.   Σ_j A(ψ_j) Δv_j = B,   |Δv_j| ≤ c,   Σ_{j ∈ rev k} |Δv_j| ≤ C  (every k).
// The impulse at point j is written as Σ_c m_c u_c, magnitudes m_c ≥ 0 along unit directions u_c of its
// component space, so that Σ m_c is an epigraph variable of ‖Δv_j‖ (exact at the optimum, where the
// directions at a point coincide). Tangential-only impulses need just u = ±T: a linear programme. With N
// and/or W components the directions are generated: column generation over (point, direction) pairs, each
// restricted problem an LP (COIN-OR Clp's simplex, warm-started from the last basis), and the pricing of every grid point with the LP duals y —
// best direction A_jᵀ y / ‖A_jᵀ y‖, reduced cost 1 + μ_rev + π_j − ‖A_jᵀ y‖ (primer-vector condition) —
// until no reduced cost is negative: then the restricted optimum is the optimum of the full grid problem,
// Euclidean norm included. The strategy is finally purified to a vertex with the burn directions fixed (Clp's LP
// solution already is one; the Euclidean phase's interior point is not; never increasing F) and its free magnitudes re-solved from the equations, so that the strategy has few
// impulses and satisfies the equations to round-off. Pricing tolerances: 1e-7 of the unit price for the LP,
// 1e-5 in the Euclidean phase (its smoothed cone makes the duals that much less sharp), i.e. F within about
// 1e-5 · F of the grid optimum.
//
// Altitude floor (optional, AltitudeFloor): in the linear theory the chaser's radial offset from the
// station's circular reference orbit at time-to-go ψ is −d₁(ψ)/n, with d₁ the first row of the deviation
// d(ψ) = free_drift(B, ψ) − Σ_{ψ_j ≥ ψ} A(ψ_j − ψ) Δv_j (linear_model.hpp) — affine in the impulses. So
//   h(ψ) = h_ref − d₁(ψ)/n ≥ h_min   ⇔   −Σ_{ψ_j ≥ ψ} A₁(ψ_j − ψ) Δv_j ≤ n (h_ref − h_min) − free₁(ψ),
// A₁ = (2(1 − cos θ), sin θ, 0) for (T, N, W), θ = (ψ_j − ψ)(1 − κ): one linear inequality per sampled time.
// Samples every kAltitudeSampleStepRad from the grid's first point to rendezvous (between samples d₁ is a
// sum of sinusoids of period 2π/(1 − κ) and amplitude |E| ≤ ~500 m/s: the continuous minimum is at most
// |E| (1 − cos(step/2)) ≈ 5e-6 |E| below the samples, < 3 m of altitude). The rows are generated lazily
// (cutting planes): the problem is solved, the strategy's altitude evaluated at every sample, the local
// minima below the floor added as rows (with their duals in the pricing of the column generation:
// best direction A_jᵀ y − Σ_r λ_r g_rj), until no sample is below the floor by more than 1 m. Each round adds
// every local minimum below the floor and, for every revolution whose mean altitude is below it, the average
// of that revolution's sample rows (valid, and it carries the secular part: a revolution's along-track drift
// is −3π times its mean radial offset), so that an infeasible floor shows in a few rounds as non-zero
// artificial variables; at most 8 rounds ("Altitude_Round_Limit"). At the grid's first point the position
// does not depend on the impulses: a floor above it is reported at once, without an LP.
//
// Built in parts: optimum_problem (validation, the row-scaled grid columns, the altitude rows), optimum_solvers
// (the restricted LP on Clp, optimum_clp, or Ipopt; the Euclidean phase on Ipopt), optimum_purify (the vertex with the
// directions fixed), optimum_altitude (samples, the check of a strategy, its cutting planes) and optimum.cpp (the
// driver: column generation, the Euclidean phase, the altitude rounds).
#include <optional>
#include <string>
#include <vector>

#include "rendezvous/application_points.hpp"
#include "rendezvous/case_types.hpp"
#include "rendezvous/linear_model.hpp"
#include "rendezvous/reference_orbit.hpp"

namespace gnc::rendezvous {

// Sampling step of the altitude constraint (0.5°).
inline constexpr double kAltitudeSampleStepRad = 0.5 * 3.14159265358979323846 / 180.0;
// A sample is below the floor when it is below by more than this (m).
inline constexpr double kAltitudeToleranceM = 1.0;

struct AltitudeFloor {
  double min_altitude_m = 200e3;      // h_min, above the Earth's equatorial radius
  double reference_altitude_m = 0.0;  // h_ref: the station's circular reference orbit
  double mean_motion_rad_per_s = 0.0; // n of that orbit
};

// The floor h_min over the station's circular reference orbit (h_ref and n taken from it).
AltitudeFloor altitude_floor_over(const ReferenceOrbit& orbit, double min_altitude_m);

// Lowest chaser altitude of a strategy in the linear theory, sampled every step from ψ_from to rendezvous
// (and at every impulse), with the time-to-go where it occurs.
struct LinearAltitude {
  double min_altitude_m = 0.0;
  double psi_rad = 0.0;
};
LinearAltitude linear_lowest_altitude(const LinearModel& model, const DeviationVector& b, const Strategy& strategy,
                                      const AltitudeFloor& floor, double psi_from_rad,
                                      double step_rad = kAltitudeSampleStepRad);

// The restricted LP's solver: COIN-OR Clp's simplex (vertices, warm starts), or Ipopt's interior point (the first
// implementation, kept to compare against).
enum class LpSolver { clp, ipopt };

struct OptimumOptions {
  Components components{};                      // T only → LP
  LpSolver lp_solver = LpSolver::clp;
  std::optional<double> cap_per_burn_mps;       // c
  std::optional<double> cap_per_revolution_mps; // C
  double tolerance = 1e-9;                      // Ipopt tol (the Euclidean phase, and the LP with LpSolver::ipopt)
  int max_iterations = 1000;
  int print_level = 0;                          // Ipopt print_level (0: silent)
  std::optional<AltitudeFloor> altitude_floor;  // lowest chaser altitude from the grid's first point on
  int initial_points = 150;  // points of the first restricted LP, evenly spread (≥ grid size: every point)
};

// How the constrained optimum ended.
enum class OptimumStatus {
  solved,                         // a strategy satisfying the equations within the caps (and the floor)
  infeasible_caps,                // the LP's artificial variables stayed non-zero: the caps cannot be met on this grid
  infeasible_altitude,            // no strategy on this grid keeps the floor (above the chaser at the grid's first
                                  // point, or the equations / floor rows cannot be met once the rows are in; detail)
  column_generation_round_limit,  // pricing still found columns after the round limit
  altitude_round_limit,           // the altitude rows did not converge in 8 rounds
  solver_failed,                  // the restricted LP's solver failed (solver_return says how)
  caps_violated,                  // the final check found a cap exceeded (strategy emptied)
  equations_not_met,              // the final check found the equations missed by > 1e-6 relative (strategy emptied)
};
// "Solved", "Infeasible_Caps", "Infeasible_Altitude", "Column_Generation_Round_Limit", "Altitude_Round_Limit",
// "Solver_Failed", "Caps_Violated", "Equations_Not_Met".
const char* to_string(OptimumStatus status);

struct OptimumResult {
  Strategy strategy;
  EquationResidual residual;
  OptimumStatus status = OptimumStatus::solver_failed;
  std::string solver_return;  // the last solver's own word for how it ended (Ipopt: "Solve_Succeeded", ...)
  bool lp_directions_only = false;  // the Euclidean phase did not finish: the LP phase's strategy is kept
  std::string detail;   // when not solved for the altitude floor: why, in words (where, by how much)
  bool solved = false;  // status == solved: a strategy satisfying the equations within the caps; else it is empty
  int iterations = 0;                  // solver iterations (simplex pivots and Ipopt iterations), all rounds
  int rounds = 0;                      // column-generation rounds (restricted LPs solved)
  double interior_total_dv_mps = 0.0;  // F of the last restricted problem, before purification
  std::size_t grid_points = 0;  // distinct application times (grid entries within 1e-9 rad are one point)
  double max_burn_mps = 0.0;
  double max_revolution_total_mps = 0.0;
  bool caps_respected = true;  // within 1e-6 relative of each cap
  int altitude_rows = 0;       // altitude-floor rows generated
  int altitude_rounds = 0;     // restricted problems solved with a new set of altitude rows (≤ 8)
  std::optional<double> min_linear_altitude_m;  // with a floor: the strategy's lowest linear altitude
};

// Throws std::invalid_argument for invalid inputs (empty grid, ψ < 0, non-positive caps, lateral components
// with a 4-row B, T-only impulses with out-of-plane rows of B that are not zero) and for caps that cannot
// reach the lower bound of bounds.hpp (too few points or revolutions for the needed Δv). A solver failure
// (e.g. infeasible caps) is reported in the result with solved = false. Grid entries at one time are one
// application point (one burn under the burn cap); at one time in two revolutions they throw.
OptimumResult constrained_optimum(const LinearModel& model, const std::vector<GridPoint>& grid,
                                  const DeviationVector& b, const OptimumOptions& options);

}  // namespace gnc::rendezvous
