#pragma once
// The constrained optimum's solvers behind one small interface (optimum.hpp): the restricted LP of the column
// generation (Clp, optimum_clp.hpp, or Ipopt) and the Euclidean (conic) phase (Ipopt). Internal to gnc_rendezvous.
#include <Eigen/Dense>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rendezvous/optimum_problem.hpp"

namespace gnc::rendezvous::detail {

// The restricted LP over `cols`:  min Σ m_c + M Σ (a⁺ + a⁻) + M Σ s_r
//   s.t. Σ_c a_c m_c + a⁺ − a⁻ = B (scaled rows), Σ_{c at j} m_c ≤ c (points with columns),
//        Σ_{c in rev k} m_c ≤ C (revolutions with columns), altitude rows − s_r ≤ h_r, m, a±, s ≥ 0.
// The artificial variables keep every restricted problem feasible; their cost M is far above any dual price of
// the scaled rows, so they vanish whenever the grid problem is feasible.
struct LpSolution {
  bool ok = false;                  // solved (to Ipopt's tolerance or its acceptable level)
  std::string solver_return;        // the solver's own word for how it ended
  int iterations = 0;
  Eigen::VectorXd magnitude;        // per column
  Eigen::VectorXd eq_artificial;    // a⁺ − a⁻ per equation row (scaled)
  double eq_artificial_sum = 0.0;   // Σ (a⁺ + a⁻)
  Eigen::VectorXd alt_artificial;   // s_r per altitude row (scaled)
  Eigen::VectorXd y;                // prices of the equation rows
  Eigen::VectorXd lam_alt;          // prices (≥ 0) of the altitude rows
  std::map<int, double> point_cap_price;  // by grid point, ≥ 0
  std::map<int, double> rev_cap_price;    // by revolution index, ≥ 0
};

// The Euclidean problem on a few points (see optimum_solvers.cpp): the impulse vector at each.
struct ConicSolution {
  bool ok = false;
  std::string solver_return;
  int iterations = 0;
  std::vector<Eigen::VectorXd> impulse;  // per point, k components
  Eigen::VectorXd y;
  Eigen::VectorXd lam_alt;
  std::map<int, double> rev_cap_price;
};

class OptimumSolvers {
 public:
  // Throws std::runtime_error if Ipopt cannot be initialised.
  explicit OptimumSolvers(const OptimumOptions& options);
  ~OptimumSolvers();
  OptimumSolvers(const OptimumSolvers&) = delete;
  OptimumSolvers& operator=(const OptimumSolvers&) = delete;

  LpSolution restricted_lp(const Problem& p, const std::vector<Column>& cols);
  // `start`: the impulse at each point to start from.
  ConicSolution conic(const Problem& p, const std::vector<int>& points, const std::vector<Eigen::VectorXd>& start);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gnc::rendezvous::detail
