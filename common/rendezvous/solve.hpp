#pragma once
// Solve a strategy for given application points (seed: "for each fixed set {φ_i}, maneuver components are
// obtained resolving the equations of system (1)"): square systems exactly, over-determined ones in least
// squares, under-determined ones with the minimum-norm solution; the equation residual is always reported.
#include <vector>

#include "rendezvous/case_types.hpp"
#include "rendezvous/linear_model.hpp"

namespace gnc::rendezvous {

enum class SolveKind { exact, least_squares, minimum_norm };
const char* to_string(SolveKind kind);

struct Solution {
  Strategy strategy;  // one maneuver per distinct application point, by decreasing ψ
  EquationResidual residual;
  SolveKind kind = SolveKind::exact;
  int unknowns = 0;
  int equations = 0;
};

// The unknowns are the components each point allows; the equations are the rows of B (4 or 6).
// Throws std::invalid_argument for invalid inputs (empty point list, ψ < 0, lateral components with a
// 4-row B, a point without components) and for a singular square system (e.g. two points with the same
// components at the same ψ).
Solution solve_strategy(const LinearModel& model, const std::vector<ApplicationPoint>& points,
                        const DeviationVector& b);

// Strategy with the given points' layout and the unknowns vector x (same order as solve_strategy uses:
// points in the given order, T then N then W within a point).
Strategy strategy_from_unknowns(const std::vector<ApplicationPoint>& points, const Eigen::VectorXd& x);

// The influence matrix A (rows of B × unknowns) of a point layout.
Eigen::MatrixXd influence_matrix(const LinearModel& model, const std::vector<ApplicationPoint>& points, int rows);

}  // namespace gnc::rendezvous
