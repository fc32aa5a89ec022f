#include "rendezvous/optimum_clp.hpp"

#include <ClpSimplex.hpp>

#include <algorithm>
#include <string>

namespace gnc::rendezvous::detail {
namespace {

// The cost of an artificial variable: far above any dual price of the scaled rows (optimum_solvers.hpp).
constexpr double kArtificialCost = 1e4;
constexpr double kTolerance = 1e-10;

const char* status_text(int status) {
  switch (status) {
    case 0: return "Clp: optimal";
    case 1: return "Clp: primal infeasible";
    case 2: return "Clp: dual infeasible";
    case 3: return "Clp: stopped on iterations or time";
    case 4: return "Clp: stopped due to errors";
  }
  return "Clp: unknown status";
}

}  // namespace

ClpRestrictedLp::ClpRestrictedLp() = default;
ClpRestrictedLp::~ClpRestrictedLp() = default;

void ClpRestrictedLp::add_rows(const Problem& p, const std::vector<Column>& cols) {
  if (!model_) {
    model_ = std::make_unique<ClpSimplex>();
    model_->setLogLevel(0);
    model_->setPrimalTolerance(kTolerance);
    model_->setDualTolerance(kTolerance);
    for (int r = 0; r < p.rows; ++r) model_->addRow(0, nullptr, nullptr, p.b_scaled[r], p.b_scaled[r]);
    for (int r = 0; r < p.rows; ++r) {
      for (double sign : {1.0, -1.0}) {
        eq_artificial_.push_back(model_->numberColumns());
        model_->addColumn(1, &r, &sign, 0.0, COIN_DBL_MAX, kArtificialCost);
      }
    }
  }
  // Altitude rows generated since the last solve, over the columns already in.
  for (int r = int(alt_row_.size()); r < p.alt_rows(); ++r) {
    std::vector<int> index;
    std::vector<double> value;
    for (std::size_t i = 0; i < column_.size(); ++i) {
      const double v = p.alt_coef(r, cols[i].point).dot(cols[i].u);
      if (v != 0.0) index.push_back(column_[i]), value.push_back(v);
    }
    const int row = model_->numberRows();
    model_->addRow(int(index.size()), index.data(), value.data(), -COIN_DBL_MAX,
                   p.alt_h[std::size_t(r)] / p.alt_scale[std::size_t(r)]);
    alt_row_.push_back(row);
    const double minus_one = -1.0;
    alt_artificial_.push_back(model_->numberColumns());
    model_->addColumn(1, &row, &minus_one, 0.0, COIN_DBL_MAX, kArtificialCost);
    rows_added_ = true;
  }
}

void ClpRestrictedLp::add_columns(const Problem& p, const std::vector<Column>& cols) {
  for (std::size_t i = column_.size(); i < cols.size(); ++i) {
    const Column& col = cols[i];
    std::vector<int> index;
    std::vector<double> value;
    for (int r = 0; r < p.rows; ++r) index.push_back(r), value.push_back(col.a[r]);
    // A burn's cap (its columns at one point share it) and its revolution's: rows made when a first column
    // arrives there (empty rows: the basis stays feasible).
    if (p.burn_cap < kIpoptInfinity) {
      auto [it, inserted] = point_row_.try_emplace(col.point, model_->numberRows());
      if (inserted) model_->addRow(0, nullptr, nullptr, -COIN_DBL_MAX, p.burn_cap);
      index.push_back(it->second), value.push_back(1.0);
    }
    if (const int rev = p.revolution_index[std::size_t(col.point)]; rev >= 0) {
      auto [it, inserted] = rev_row_.try_emplace(rev, model_->numberRows());
      if (inserted) model_->addRow(0, nullptr, nullptr, -COIN_DBL_MAX, p.revolution_cap);
      index.push_back(it->second), value.push_back(1.0);
    }
    for (int r = 0; r < p.alt_rows(); ++r) {
      const double v = p.alt_coef(r, col.point).dot(col.u);
      if (v != 0.0) index.push_back(alt_row_[std::size_t(r)]), value.push_back(v);
    }
    column_.push_back(model_->numberColumns());
    model_->addColumn(int(index.size()), index.data(), value.data(), 0.0,
                      p.burn_cap < kIpoptInfinity ? p.burn_cap : COIN_DBL_MAX, 1.0);
  }
}

LpSolution ClpRestrictedLp::solve(const Problem& p, const std::vector<Column>& cols) {
  add_rows(p, cols);
  add_columns(p, cols);
  // New rows keep the last basis dual feasible, new columns keep it primal feasible.
  if (rows_added_) {
    model_->dual();
  } else {
    model_->primal();
  }
  rows_added_ = false;
  LpSolution s;
  s.solver_return = status_text(model_->status());
  s.iterations = model_->numberIterations();  // of this solve
  s.ok = model_->status() == 0;
  if (!s.ok) return s;
  const double* x = model_->primalColumnSolution();
  const double* dual = model_->dualRowSolution();
  s.magnitude.resize(Eigen::Index(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) s.magnitude[Eigen::Index(i)] = std::max(0.0, x[column_[i]]);
  s.eq_artificial.resize(p.rows);
  for (int r = 0; r < p.rows; ++r) {
    const double plus = x[eq_artificial_[std::size_t(2 * r)]];
    const double minus = x[eq_artificial_[std::size_t(2 * r + 1)]];
    s.eq_artificial[r] = plus - minus;
    s.eq_artificial_sum += plus + minus;
  }
  s.alt_artificial.resize(p.alt_rows());
  for (int r = 0; r < p.alt_rows(); ++r) s.alt_artificial[r] = x[alt_artificial_[std::size_t(r)]];
  // Clp's row duals y (reduced cost c − Aᵀ y): free on the equations, ≤ 0 on a binding ≤ row, whose price is −y.
  s.y.resize(p.rows);
  for (int r = 0; r < p.rows; ++r) s.y[r] = dual[r];
  s.lam_alt.resize(p.alt_rows());
  for (int r = 0; r < p.alt_rows(); ++r) s.lam_alt[r] = std::max(0.0, -dual[alt_row_[std::size_t(r)]]);
  for (const auto& [j, row] : point_row_) s.point_cap_price[j] = std::max(0.0, -dual[row]);
  for (const auto& [rev, row] : rev_row_) s.rev_cap_price[rev] = std::max(0.0, -dual[row]);
  return s;
}

}  // namespace gnc::rendezvous::detail
