#pragma once
// The restricted LP of the constrained optimum on COIN-OR Clp (optimum_solvers.hpp states the LP). One model lives
// through a whole optimum: new columns are appended and re-solved by the primal simplex from the last basis (it
// stays primal feasible), new altitude rows by the dual simplex (the basis stays dual feasible), so a round costs
// a few pivots instead of a solve from scratch, and every solution is a vertex. Internal to gnc_rendezvous.
#include <map>
#include <memory>
#include <vector>

#include "rendezvous/optimum_solvers.hpp"

class ClpSimplex;

namespace gnc::rendezvous::detail {

class ClpRestrictedLp {
 public:
  ClpRestrictedLp();
  ~ClpRestrictedLp();
  ClpRestrictedLp(const ClpRestrictedLp&) = delete;
  ClpRestrictedLp& operator=(const ClpRestrictedLp&) = delete;

  // `p` and `cols` only grow between calls (columns and altitude rows appended).
  LpSolution solve(const Problem& p, const std::vector<Column>& cols);

 private:
  void add_rows(const Problem& p, const std::vector<Column>& cols);
  void add_columns(const Problem& p, const std::vector<Column>& cols);

  std::unique_ptr<ClpSimplex> model_;
  std::vector<int> eq_artificial_;   // model columns a⁺, a⁻ of each equation row
  std::vector<int> alt_row_;         // model row of each altitude row
  std::vector<int> alt_artificial_;  // model column of each altitude row's shortfall
  std::map<int, int> point_row_;     // grid point → model row of its burn cap
  std::map<int, int> rev_row_;       // revolution index → model row of its cap
  std::vector<int> column_;          // model column of each Column
  bool rows_added_ = false;
};

}  // namespace gnc::rendezvous::detail
