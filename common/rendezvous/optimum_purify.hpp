#pragma once
// Vertex purification of the constrained optimum's strategy (optimum.hpp). Internal to gnc_rendezvous.
#include <Eigen/Dense>

#include <map>
#include <vector>

#include "rendezvous/optimum_problem.hpp"

namespace gnc::rendezvous::detail {

// Impulses with fixed unit directions: magnitudes m_j ≥ 0 along columns d_j = A_j u_j.
struct FixedDirections {
  std::vector<int> point;          // grid point of each kept impulse
  std::vector<Eigen::VectorXd> u;  // unit direction in component space (k)
  Eigen::MatrixXd d;               // rows × count
  Eigen::VectorXd mag;             // magnitudes
};

// Purification: move along null directions of the active constraints (never increasing Σ m) until a vertex
// of {A m = B, 0 ≤ m ≤ c, revolution totals ≤ C} is reached, then re-solve the free magnitudes from the
// active constraints (`f.mag` changed in place).
void purify(const Problem& p, FixedDirections& f);

// Impulses with fixed directions from one vector per point (negligible ones dropped, magnitudes capped).
FixedDirections fixed_directions(const Problem& p, const std::map<int, Eigen::VectorXd>& per_point);

}  // namespace gnc::rendezvous::detail
