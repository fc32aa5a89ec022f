#include "rendezvous/optimum_solvers.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <stdexcept>

#include "rendezvous/optimum_clp.hpp"

namespace gnc::rendezvous::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// An Ipopt problem that keeps its final primal point and constraint multipliers.
class SolvedTnlp : public Ipopt::TNLP {
 public:
  Eigen::VectorXd x_final;
  Eigen::VectorXd lambda_final;

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_final = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }
};

// Fills Ipopt's sparse Jacobian in one order: its structure on the first call (values null), its values after.
struct SparseFill {
  Index* i_row;
  Index* j_col;
  Number* values;
  Index count = 0;
  void operator()(Index row, Index var, double v) {
    if (values == nullptr) {
      i_row[count] = row;
      j_col[count] = var;
    } else {
      values[count] = v;
    }
    ++count;
  }
};

// Restricted LP:  min Σ m_c + M Σ (a⁺ + a⁻)
//   s.t. Σ_c a_c m_c + a⁺ − a⁻ = B (scaled rows), Σ_{c at j} m_c ≤ c (points with columns),
//        Σ_{c in rev k} m_c ≤ C (revolutions with columns), m, a± ≥ 0.
// The artificial variables a± keep every restricted problem feasible; their cost M is far above any dual
// price of the scaled rows, so they vanish whenever the grid problem is feasible.
class RestrictedLp final : public SolvedTnlp {
 public:
  static constexpr double kArtificialCost = 1e4;

  RestrictedLp(const Problem& p, const std::vector<Column>& cols) : p_(p), cols_(cols) {
    col_alt_.resize(cols.size());
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const int j = cols[c].point;
      col_alt_[c].resize(p.alt_rows());
      for (int r = 0; r < p.alt_rows(); ++r) col_alt_[c][Eigen::Index(r)] = p.alt_coef(r, j).dot(cols[c].u);
      if (p.burn_cap < kIpoptInfinity) {
        auto [it, inserted] = point_row_.try_emplace(j, int(point_row_.size()));
        static_cast<void>(inserted);
      }
      const int rev = p.revolution_index[std::size_t(j)];
      if (rev >= 0) {
        auto [it, inserted] = rev_row_.try_emplace(rev, int(rev_row_.size()));
        static_cast<void>(inserted);
      }
    }
  }

  int point_cap_row(int point) const {
    const auto it = point_row_.find(point);
    return it == point_row_.end() ? -1 : p_.rows + it->second;
  }
  int rev_cap_row(int rev) const {
    const auto it = rev_row_.find(rev);
    return it == rev_row_.end() ? -1 : p_.rows + int(point_row_.size()) + it->second;
  }
  Index column_count() const { return Index(cols_.size()); }
  int alt_row(int r) const { return p_.rows + int(point_row_.size() + rev_row_.size()) + r; }
  Index alt_artificial(int r) const { return column_count() + 2 * p_.rows + r; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = column_count() + 2 * p_.rows + p_.alt_rows();
    m = p_.rows + Index(point_row_.size() + rev_row_.size()) + p_.alt_rows();
    nnz_jac_g = (column_count() + 1) * p_.alt_rows();
    for (const auto& col : cols_) {
      nnz_jac_g += p_.rows;
      if (point_cap_row(col.point) >= 0) ++nnz_jac_g;
      if (rev_cap_row(p_.revolution_index[std::size_t(col.point)]) >= 0) ++nnz_jac_g;
    }
    nnz_jac_g += 2 * p_.rows;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = 0.0;
      x_u[i] = i < column_count() ? p_.burn_cap : kIpoptInfinity;
    }
    for (int r = 0; r < p_.rows; ++r) g_l[r] = g_u[r] = p_.b_scaled[r];
    for (Index c = p_.rows; c < m; ++c) g_l[c] = -kIpoptInfinity;
    for (const auto& [j, row] : point_row_) g_u[p_.rows + row] = p_.burn_cap;
    for (const auto& [k, row] : rev_row_) g_u[p_.rows + Index(point_row_.size()) + row] = p_.revolution_cap;
    for (int r = 0; r < p_.alt_rows(); ++r) {
      g_u[alt_row(r)] = p_.alt_h[std::size_t(r)] / p_.alt_scale[std::size_t(r)];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = 0.1;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (Index i = 0; i < n; ++i) f += (i < column_count() ? 1.0 : kArtificialCost) * x[i];
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = i < column_count() ? 1.0 : kArtificialCost;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index c = 0; c < m; ++c) g[c] = 0.0;
    for (Index i = 0; i < column_count(); ++i) {
      const Column& col = cols_[std::size_t(i)];
      for (int r = 0; r < p_.rows; ++r) g[r] += col.a[r] * x[i];
      if (const int row = point_cap_row(col.point); row >= 0) g[row] += x[i];
      if (const int row = rev_cap_row(p_.revolution_index[std::size_t(col.point)]); row >= 0) g[row] += x[i];
      for (int r = 0; r < p_.alt_rows(); ++r) g[alt_row(r)] += col_alt_[std::size_t(i)][r] * x[i];
    }
    for (int r = 0; r < p_.rows; ++r) g[r] += x[column_count() + 2 * r] - x[column_count() + 2 * r + 1];
    for (int r = 0; r < p_.alt_rows(); ++r) g[alt_row(r)] -= x[alt_artificial(r)];
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index nele, Index* i_row, Index* j_col,
                  Number* values) override {
    SparseFill put{i_row, j_col, values};
    for (Index i = 0; i < column_count(); ++i) {
      const Column& col = cols_[std::size_t(i)];
      for (int r = 0; r < p_.rows; ++r) put(r, i, col.a[r]);
      if (const int row = point_cap_row(col.point); row >= 0) put(row, i, 1.0);
      if (const int row = rev_cap_row(p_.revolution_index[std::size_t(col.point)]); row >= 0) put(row, i, 1.0);
      for (int r = 0; r < p_.alt_rows(); ++r) put(alt_row(r), i, col_alt_[std::size_t(i)][r]);
    }
    for (int r = 0; r < p_.rows; ++r) {
      put(r, column_count() + 2 * r, 1.0);
      put(r, column_count() + 2 * r + 1, -1.0);
    }
    for (int r = 0; r < p_.alt_rows(); ++r) put(alt_row(r), alt_artificial(r), -1.0);
    return put.count == nele;
  }

  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index nele, Index*, Index*,
              Number*) override {
    return nele == 0;
  }

 private:
  const Problem& p_;
  const std::vector<Column>& cols_;
  std::vector<Eigen::VectorXd> col_alt_;  // per column: its coefficient in each altitude row (scaled)
  std::map<int, int> point_row_;
  std::map<int, int> rev_row_;
};

// Euclidean phase on a few points (the support found by the LP phase and the points priced in): variables
// (s_q, x_q) per point,
//   min Σ s_q  s.t.  Σ A_q x_q = B (scaled rows), s_q + δ − √(‖x_q‖² + δ²) ≥ 0, 0 ≤ s_q ≤ c,
//                    Σ_{q in rev k} s_q ≤ C.
// The smoothed cone (δ = 1e-4 m/s) keeps the constraint gradient non-zero at x_q = 0, where the plain
// s² ≥ ‖x‖² is degenerate; it under-estimates |Δv| by less than δ per burn, and the final purification uses
// the exact norm.
class ConicNlp final : public SolvedTnlp {
 public:
  static constexpr double kDelta = 1e-4;  // m/s

  ConicNlp(const Problem& p, const std::vector<int>& points, const std::vector<Eigen::VectorXd>& start)
      : p_(p), points_(points), start_(start) {
    for (int j : points) {
      Eigen::MatrixXd a(p.alt_rows(), p.comps);
      for (int r = 0; r < p.alt_rows(); ++r) a.row(r) = p.alt_coef(r, j).transpose();
      alt_.push_back(std::move(a));
      const int rev = p.revolution_index[std::size_t(j)];
      if (rev >= 0) {
        auto [it, inserted] = rev_row_.try_emplace(rev, int(rev_row_.size()));
        static_cast<void>(inserted);
      }
    }
  }

  int rev_cap_row(int rev) const {
    const auto it = rev_row_.find(rev);
    return it == rev_row_.end() ? -1 : p_.rows + int(points_.size()) + it->second;
  }
  int alt_row(int r) const { return p_.rows + int(points_.size() + rev_row_.size()) + r; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    const Index q = Index(points_.size());
    n = q * (1 + p_.comps);
    m = p_.rows + q + Index(rev_row_.size()) + p_.alt_rows();
    nnz_jac_g = q * p_.comps * (p_.rows + p_.alt_rows()) + q * (1 + p_.comps);
    for (int j : points_) nnz_jac_g += rev_cap_row(p_.revolution_index[std::size_t(j)]) >= 0 ? 1 : 0;
    nnz_h_lag = q * p_.comps * (p_.comps + 1) / 2;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      const bool s = i % (1 + p_.comps) == 0;
      x_l[i] = s ? 0.0 : -kIpoptInfinity;
      x_u[i] = s ? p_.burn_cap : kIpoptInfinity;
    }
    for (int r = 0; r < p_.rows; ++r) g_l[r] = g_u[r] = p_.b_scaled[r];
    for (Index c = p_.rows; c < p_.rows + Index(points_.size()); ++c) {
      g_l[c] = 0.0;
      g_u[c] = kIpoptInfinity;
    }
    for (Index c = p_.rows + Index(points_.size()); c < m; ++c) {
      g_l[c] = -kIpoptInfinity;
      g_u[c] = p_.revolution_cap;
    }
    for (int r = 0; r < p_.alt_rows(); ++r) {
      g_u[alt_row(r)] = p_.alt_h[std::size_t(r)] / p_.alt_scale[std::size_t(r)];
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (std::size_t q = 0; q < points_.size(); ++q) {
      const Index base = Index(q) * (1 + p_.comps);
      const double norm = start_[q].norm();
      x[base] = std::min(norm * (1.0 + 1e-3) + 1e-3, p_.burn_cap);
      for (int c = 0; c < p_.comps; ++c) x[base + 1 + c] = start_[q][c];
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (Index i = 0; i < n; i += 1 + p_.comps) f += x[i];
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = i % (1 + p_.comps) == 0 ? 1.0 : 0.0;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index c = 0; c < m; ++c) g[c] = 0.0;
    for (std::size_t q = 0; q < points_.size(); ++q) {
      const int j = points_[q];
      const Index base = Index(q) * (1 + p_.comps);
      double norm2 = 0.0;
      for (int c = 0; c < p_.comps; ++c) {
        const double v = x[base + 1 + c];
        norm2 += v * v;
        for (int r = 0; r < p_.rows; ++r) g[r] += p_.scaled(r, Eigen::Index(j) * p_.comps + c) * v;
      }
      g[p_.rows + Index(q)] = x[base] + kDelta - std::sqrt(norm2 + kDelta * kDelta);
      if (const int row = rev_cap_row(p_.revolution_index[std::size_t(j)]); row >= 0) g[row] += x[base];
      for (int r = 0; r < p_.alt_rows(); ++r) {
        for (int c = 0; c < p_.comps; ++c) g[alt_row(r)] += alt_[q](r, c) * x[base + 1 + c];
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* i_row, Index* j_col,
                  Number* values) override {
    SparseFill put{i_row, j_col, values};
    for (std::size_t q = 0; q < points_.size(); ++q) {
      const int j = points_[q];
      const Index base = Index(q) * (1 + p_.comps);
      for (int c = 0; c < p_.comps; ++c) {
        for (int r = 0; r < p_.rows; ++r) put(r, base + 1 + c, p_.scaled(r, Eigen::Index(j) * p_.comps + c));
      }
      const double r = values ? smoothed_norm(x, base) : 1.0;
      put(p_.rows + Index(q), base, 1.0);
      for (int c = 0; c < p_.comps; ++c) put(p_.rows + Index(q), base + 1 + c, values ? -x[base + 1 + c] / r : 0.0);
      if (const int row = rev_cap_row(p_.revolution_index[std::size_t(j)]); row >= 0) put(row, base, 1.0);
      for (int ar = 0; ar < p_.alt_rows(); ++ar) {
        for (int c = 0; c < p_.comps; ++c) put(alt_row(ar), base + 1 + c, alt_[q](ar, c));
      }
    }
    return put.count == nele;
  }

  bool eval_h(Index, const Number* x, bool, Number, Index, const Number* lambda, bool, Index nele, Index* i_row,
              Index* j_col, Number* values) override {
    // Hessian of −√(‖x‖² + δ²) in x: −(I / r − x xᵀ / r³), lower triangle per point.
    Index e = 0;
    for (std::size_t q = 0; q < points_.size(); ++q) {
      const Index base = Index(q) * (1 + p_.comps);
      const double r = values ? smoothed_norm(x, base) : 1.0;
      const double l = values ? lambda[p_.rows + Index(q)] : 0.0;
      for (int c = 0; c < p_.comps; ++c) {
        for (int d = 0; d <= c; ++d) {
          if (values == nullptr) {
            i_row[e] = base + 1 + c;
            j_col[e] = base + 1 + d;
          } else {
            const double xc = x[base + 1 + c];
            const double xd = x[base + 1 + d];
            values[e] = -l * ((c == d ? 1.0 / r : 0.0) - xc * xd / (r * r * r));
          }
          ++e;
        }
      }
    }
    return e == nele;
  }

 private:
  double smoothed_norm(const Number* x, Index base) const {
    double n2 = kDelta * kDelta;
    for (int c = 0; c < p_.comps; ++c) n2 += x[base + 1 + c] * x[base + 1 + c];
    return std::sqrt(n2);
  }

  const Problem& p_;
  const std::vector<int>& points_;
  const std::vector<Eigen::VectorXd>& start_;
  std::vector<Eigen::MatrixXd> alt_;  // per point: altitude rows × components (scaled)
  std::map<int, int> rev_row_;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

}  // namespace

struct OptimumSolvers::Impl {
  enum class Mode { lp, conic };
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Mode mode = Mode::lp;
  LpSolver lp_solver = LpSolver::clp;
  ClpRestrictedLp clp;

  // LP phase: constant Jacobian and Hessian, Mehrotra's predictor-corrector (fewer iterations); conic: neither.
  void use(Mode m) {
    const bool lp = m == Mode::lp;
    auto opts = app->Options();
    opts->SetStringValue("mehrotra_algorithm", lp ? "yes" : "no");
    opts->SetStringValue("jac_d_constant", lp ? "yes" : "no");
    opts->SetStringValue("hessian_constant", lp ? "yes" : "no");
    if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    mode = m;
  }
  int iterations() {
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    return Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  }
};

OptimumSolvers::OptimumSolvers(const OptimumOptions& options) : impl_(std::make_unique<Impl>()) {
  auto opts = impl_->app->Options();
  opts->SetIntegerValue("print_level", options.print_level);
  opts->SetStringValue("sb", "yes");
  opts->SetNumericValue("tol", options.tolerance);
  opts->SetIntegerValue("max_iter", options.max_iterations);
  opts->SetStringValue("mu_strategy", "adaptive");
  opts->SetStringValue("linear_solver", "mumps");
  // AMD ordering: MUMPS' automatic choice (7) picks SCOTCH on large KKT systems, which segfaults in Debian 12's
  // libscotch 7.0 (full 1° grid LP); the KKT matrices here are a few dense rows over many columns.
  opts->SetIntegerValue("mumps_pivot_order", 0);
  opts->SetStringValue("jac_c_constant", "yes");
  impl_->lp_solver = options.lp_solver;
  impl_->use(Impl::Mode::lp);
}

OptimumSolvers::~OptimumSolvers() = default;

LpSolution OptimumSolvers::restricted_lp(const Problem& p, const std::vector<Column>& cols) {
  if (impl_->lp_solver == LpSolver::clp) return impl_->clp.solve(p, cols);
  if (impl_->mode != Impl::Mode::lp) impl_->use(Impl::Mode::lp);
  Ipopt::SmartPtr<RestrictedLp> nlp = new RestrictedLp(p, cols);
  const Ipopt::ApplicationReturnStatus st = impl_->app->OptimizeTNLP(nlp);
  LpSolution s;
  s.solver_return = status_name(st);
  s.iterations = impl_->iterations();
  s.ok = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (!s.ok) return s;
  const Eigen::VectorXd& x = nlp->x_final;
  const Index ncols = nlp->column_count();
  s.magnitude = x.head(ncols);
  s.eq_artificial.resize(p.rows);
  for (int r = 0; r < p.rows; ++r) s.eq_artificial[r] = x[ncols + 2 * r] - x[ncols + 2 * r + 1];
  s.eq_artificial_sum = x.segment(ncols, 2 * p.rows).sum();
  s.alt_artificial = x.tail(p.alt_rows());
  // Duals (Ipopt: ∇f + ∇g λ − z = 0, so the price of the equality rows is y = −λ; inequality rows at their upper
  // bound carry λ ≥ 0).
  s.y = -nlp->lambda_final.head(p.rows);
  s.lam_alt.resize(p.alt_rows());
  for (int r = 0; r < p.alt_rows(); ++r) s.lam_alt[r] = nlp->lambda_final[nlp->alt_row(r)];
  for (const auto& c : cols) {
    if (const int row = nlp->point_cap_row(c.point); row >= 0) s.point_cap_price[c.point] = std::max(0.0, nlp->lambda_final[row]);
    const int rev = p.revolution_index[std::size_t(c.point)];
    if (const int row = rev >= 0 ? nlp->rev_cap_row(rev) : -1; row >= 0) s.rev_cap_price[rev] = std::max(0.0, nlp->lambda_final[row]);
  }
  return s;
}

ConicSolution OptimumSolvers::conic(const Problem& p, const std::vector<int>& points,
                                    const std::vector<Eigen::VectorXd>& start) {
  if (impl_->mode != Impl::Mode::conic) impl_->use(Impl::Mode::conic);
  Ipopt::SmartPtr<ConicNlp> nlp = new ConicNlp(p, points, start);
  const Ipopt::ApplicationReturnStatus st = impl_->app->OptimizeTNLP(nlp);
  ConicSolution s;
  s.solver_return = status_name(st);
  s.iterations = impl_->iterations();
  s.ok = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (!s.ok) return s;
  const Eigen::VectorXd& x = nlp->x_final;
  for (std::size_t q = 0; q < points.size(); ++q) s.impulse.push_back(x.segment(Eigen::Index(q) * (1 + p.comps) + 1, p.comps));
  s.y = -nlp->lambda_final.head(p.rows);
  s.lam_alt.resize(p.alt_rows());
  for (int r = 0; r < p.alt_rows(); ++r) s.lam_alt[r] = nlp->lambda_final[nlp->alt_row(r)];
  for (int j : points) {
    const int rev = p.revolution_index[std::size_t(j)];
    if (const int row = rev >= 0 ? nlp->rev_cap_row(rev) : -1; row >= 0) s.rev_cap_price[rev] = std::max(0.0, nlp->lambda_final[row]);
  }
  return s;
}

}  // namespace gnc::rendezvous::detail
