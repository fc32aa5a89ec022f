#include "rendezvous/optimum.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "rendezvous/bounds.hpp"

namespace gnc::rendezvous {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 2e19;
constexpr std::array<Axis, 3> kAxes{Axis::tangential, Axis::radial, Axis::lateral};

// The discretised problem: every grid point j may carry an impulse in the component space (k components);
// rows are scaled to unit largest coefficient so that the restricted LPs are well conditioned.
struct Problem {
  int rows = 0;                       // equations used (4 or 6)
  int points = 0;                     // J
  int comps = 0;                      // k components per point
  std::vector<Axis> axes;             // the k components
  Eigen::MatrixXd columns;            // rows × (J k), unscaled: column of component c at point j is j k + c
  Eigen::VectorXd row_scale;          // rows
  Eigen::MatrixXd scaled;             // columns with row r divided by row_scale[r]
  Eigen::VectorXd b;                  // unscaled
  Eigen::VectorXd b_scaled;
  std::vector<int> revolution_index;  // per point: index of its revolution-cap constraint, or −1
  int revolution_caps = 0;            // R
  double burn_cap = kIpoptInfinity;
  double revolution_cap = kIpoptInfinity;
  // Altitude-floor rows (optimum.hpp): row r reads Σ_j g_rjᵀ Δv_j ≤ alt_h[r] (m/s), g_rj = −A₁(ψ_j − ψ_r) over
  // the k components, zero for ψ_j < ψ_r (impulses after the sampled time).
  std::vector<double> psi;               // per point
  double kappa = 0.0;
  std::vector<double> alt_psi;           // the sample's ψ, or the first ψ of an averaged window
  std::vector<double> alt_psi_end;       // = alt_psi for a sample row; the window's last ψ for an averaged row
  std::vector<Eigen::VectorXd> alt_g;    // J k each, unscaled
  std::vector<double> alt_h;             // unscaled
  std::vector<double> alt_scale;         // max |coefficient| of the row
  int alt_rows() const { return int(alt_psi.size()); }
  // Coefficients of row r on the components at point j, scaled by the row's scale.
  Eigen::VectorXd alt_coef(int r, int j) const {
    return alt_g[std::size_t(r)].segment(Eigen::Index(j) * comps, comps) / alt_scale[std::size_t(r)];
  }
  void add_row(double psi_first, double psi_last, Eigen::VectorXd g, double rhs) {
    alt_psi.push_back(psi_first);
    alt_psi_end.push_back(psi_last);
    alt_scale.push_back(std::max(1e-12, g.cwiseAbs().maxCoeff()));
    alt_g.push_back(std::move(g));
    alt_h.push_back(rhs);
  }
  // Row of one sample: Σ_{ψ_j ≥ ψ_s} −A₁(ψ_j − ψ_s) Δv_j ≤ rhs.
  void add_altitude_row(double psi_s, double rhs) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(Eigen::Index(points) * comps);
    for (int j = 0; j < points && psi[std::size_t(j)] >= psi_s; ++j) {
      const double th = (psi[std::size_t(j)] - psi_s) * (1.0 - kappa);
      for (int c = 0; c < comps; ++c) {
        const Axis a = axes[std::size_t(c)];
        g[Eigen::Index(j) * comps + c] =
            a == Axis::tangential ? -2.0 * (1.0 - std::cos(th)) : a == Axis::radial ? -std::sin(th) : 0.0;
      }
    }
    add_row(psi_s, psi_s, std::move(g), rhs);
  }
  // Mean of the sample rows of samples [first, last] (ψ decreasing with the index): a valid inequality (an
  // average of valid ones) that holds the revolution's mean altitude above the floor — the secular part of the
  // constraint (the along-track drift of a revolution is −3π times its mean radial offset), which the rows of
  // single samples only reach after many rounds. Coefficients in closed form with sums of cos φ_s and sin φ_s
  // (φ = ψ (1 − κ)): Σ_s 2(1 − cos(φ_j − φ_s)) = 2 N − 2 (cos φ_j Σ cos φ_s + sin φ_j Σ sin φ_s),
  // Σ_s sin(φ_j − φ_s) = sin φ_j Σ cos φ_s − cos φ_j Σ sin φ_s, over the window's samples with ψ_s ≤ ψ_j.
  void add_window_row(const std::vector<double>& sample_psi, std::size_t first, std::size_t last, double rhs) {
    const double k1 = 1.0 - kappa;
    std::vector<double> cum_cos(last - first + 2, 0.0);  // suffix sums from sample i to last
    std::vector<double> cum_sin(last - first + 2, 0.0);
    for (std::size_t i = last + 1; i-- > first;) {
      cum_cos[i - first] = cum_cos[i - first + 1] + std::cos(sample_psi[i] * k1);
      cum_sin[i - first] = cum_sin[i - first + 1] + std::sin(sample_psi[i] * k1);
    }
    const double count = double(last - first + 1);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(Eigen::Index(points) * comps);
    for (int j = 0; j < points; ++j) {
      const double pj = psi[std::size_t(j)];
      if (pj < sample_psi[last]) break;  // grid by decreasing ψ: the remaining points come after the window
      // First sample of the window at or after the impulse (ψ_s ≤ ψ_j).
      const auto it = std::partition_point(sample_psi.begin() + std::ptrdiff_t(first),
                                           sample_psi.begin() + std::ptrdiff_t(last + 1),
                                           [&](double ps) { return ps > pj; });
      const std::size_t i0 = std::size_t(it - sample_psi.begin());
      const double n_in = double(last + 1 - i0);
      const double sc = cum_cos[i0 - first];
      const double ss = cum_sin[i0 - first];
      const double cj = std::cos(pj * k1);
      const double sj = std::sin(pj * k1);
      for (int c = 0; c < comps; ++c) {
        const Axis a = axes[std::size_t(c)];
        const double sum = a == Axis::tangential ? -2.0 * (n_in - (cj * sc + sj * ss))
                           : a == Axis::radial   ? -(sj * sc - cj * ss)
                                                 : 0.0;
        g[Eigen::Index(j) * comps + c] = sum / count;
      }
    }
    add_row(sample_psi[first], sample_psi[last], std::move(g), rhs);
  }
};

// A column of the restricted LP: a unit direction u at grid point j (coefficients A_j u); its variable is
// the magnitude of the impulse along u.
struct Column {
  int point = 0;
  Eigen::VectorXd u;  // k
  Eigen::VectorXd a;  // scaled rows
};

// Restricted LP:  min Σ m_c + M Σ (a⁺ + a⁻)
//   s.t. Σ_c a_c m_c + a⁺ − a⁻ = B (scaled rows), Σ_{c at j} m_c ≤ c (points with columns),
//        Σ_{c in rev k} m_c ≤ C (revolutions with columns), m, a± ≥ 0.
// The artificial variables a± keep every restricted problem feasible; their cost M is far above any dual
// price of the scaled rows, so they vanish whenever the grid problem is feasible.
class RestrictedLp final : public Ipopt::TNLP {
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

  Eigen::VectorXd x_final;
  Eigen::VectorXd lambda_final;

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
    Index e = 0;
    auto put = [&](Index row, Index var, double v) {
      if (values == nullptr) {
        i_row[e] = row;
        j_col[e] = var;
      } else {
        values[e] = v;
      }
      ++e;
    };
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
    return e == nele;
  }

  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index nele, Index*, Index*,
              Number*) override {
    return nele == 0;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_final = Eigen::Map<const Eigen::VectorXd>(lambda, m);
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
class ConicNlp final : public Ipopt::TNLP {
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

  Eigen::VectorXd x_final;
  Eigen::VectorXd lambda_final;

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
    Index e = 0;
    auto put = [&](Index row, Index var, double v) {
      if (values == nullptr) {
        i_row[e] = row;
        j_col[e] = var;
      } else {
        values[e] = v;
      }
      ++e;
    };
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
    return e == nele;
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

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_final = Eigen::Map<const Eigen::VectorXd>(lambda, m);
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

// Impulses with fixed unit directions: magnitudes m_j ≥ 0 along columns d_j = A_j u_j.
struct FixedDirections {
  std::vector<int> point;          // grid point of each kept impulse
  std::vector<Eigen::VectorXd> u;  // unit direction in component space (k)
  Eigen::MatrixXd d;               // rows × count
  Eigen::VectorXd mag;             // magnitudes
};

// Purification: move along null directions of the active constraints (never increasing Σ m) until a vertex
// of {A m = B, 0 ≤ m ≤ c, revolution totals ≤ C} is reached, then re-solve the free magnitudes from the
// active constraints.
void purify(const Problem& p, FixedDirections& f) {
  const double cap = p.burn_cap;
  const double rcap = p.revolution_cap;
  const int count = int(f.mag.size());
  const double scale = std::max(1.0, f.mag.maxCoeff());
  const double zero_tol = 1e-12 * scale;
  auto at_cap = [&](int i) { return cap < kIpoptInfinity && f.mag[i] >= cap * (1.0 - 1e-10); };
  auto rev_total = [&](int k) {
    double t = 0.0;
    for (int i = 0; i < count; ++i) {
      if (p.revolution_index[std::size_t(f.point[std::size_t(i)])] == k) t += f.mag[i];
    }
    return t;
  };
  auto rev_active = [&](int k) { return rcap < kIpoptInfinity && rev_total(k) >= rcap * (1.0 - 1e-10); };
  // Altitude rows: coefficient of each impulse's magnitude (unscaled), active when within 1e-9 of the bound.
  Eigen::MatrixXd galt(p.alt_rows(), count);
  for (int r = 0; r < p.alt_rows(); ++r) {
    for (int i = 0; i < count; ++i) {
      galt(r, i) = p.alt_g[std::size_t(r)].segment(Eigen::Index(f.point[std::size_t(i)]) * p.comps, p.comps)
                       .dot(f.u[std::size_t(i)]);
    }
  }
  auto alt_slack = [&](int r) { return p.alt_h[std::size_t(r)] - galt.row(r).dot(f.mag); };
  auto active_alts = [&]() {
    std::vector<int> out;
    for (int r = 0; r < p.alt_rows(); ++r) {
      if (alt_slack(r) <= 1e-9 * std::max(1.0, std::abs(p.alt_h[std::size_t(r)]))) out.push_back(r);
    }
    return out;
  };

  // Rows of the active-constraint matrix for a set of impulses, each row scaled to unit max.
  auto active_matrix = [&](const std::vector<int>& set, const std::vector<int>& revs, const std::vector<int>& alts) {
    Eigen::MatrixXd m(p.rows + int(revs.size() + alts.size()), int(set.size()));
    for (std::size_t c = 0; c < set.size(); ++c) {
      m.block(0, Eigen::Index(c), p.rows, 1) = f.d.col(set[c]);
      for (std::size_t k = 0; k < revs.size(); ++k) {
        m(p.rows + Eigen::Index(k), Eigen::Index(c)) =
            p.revolution_index[std::size_t(f.point[std::size_t(set[c])])] == revs[k] ? 1.0 : 0.0;
      }
      for (std::size_t k = 0; k < alts.size(); ++k) {
        m(p.rows + Eigen::Index(revs.size() + k), Eigen::Index(c)) = galt(alts[k], set[c]);
      }
    }
    return m;
  };

  for (int guard = 0; guard < 20 * count + 100; ++guard) {
    std::vector<int> free;
    for (int i = 0; i < count; ++i) {
      if (f.mag[i] > zero_tol && !at_cap(i)) free.push_back(i);
    }
    std::vector<int> revs;
    for (int k = 0; k < p.revolution_caps; ++k) {
      if (rev_active(k)) revs.push_back(k);
    }
    const std::vector<int> alts = active_alts();
    const std::size_t rows_m = std::size_t(p.rows) + revs.size() + alts.size();
    if (free.empty()) break;
    std::vector<int> sub = free;
    if (sub.size() > rows_m) {
      std::partial_sort(sub.begin(), sub.begin() + Eigen::Index(rows_m + 1), sub.end(),
                        [&](int a, int b) { return f.mag[a] < f.mag[b]; });
      sub.resize(rows_m + 1);
    }
    Eigen::MatrixXd m = active_matrix(sub, revs, alts);
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      const double s = m.row(r).cwiseAbs().maxCoeff();
      if (s > 0.0) m.row(r) /= s;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
    lu.setThreshold(1e-10);
    if (lu.rank() == Eigen::Index(sub.size())) break;  // vertex: free columns independent
    Eigen::VectorXd z = lu.kernel().col(0);
    if (z.sum() > 0.0) z = -z;
    double t = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < sub.size(); ++c) {
      const double mi = f.mag[sub[c]];
      if (z[Eigen::Index(c)] < 0.0) t = std::min(t, mi / -z[Eigen::Index(c)]);
      if (z[Eigen::Index(c)] > 0.0 && cap < kIpoptInfinity) t = std::min(t, (cap - mi) / z[Eigen::Index(c)]);
    }
    if (rcap < kIpoptInfinity) {
      std::map<int, double> dz;
      for (std::size_t c = 0; c < sub.size(); ++c) {
        dz[p.revolution_index[std::size_t(f.point[std::size_t(sub[c])])]] += z[Eigen::Index(c)];
      }
      for (const auto& [k, v] : dz) {
        if (k >= 0 && v > 0.0 && std::find(revs.begin(), revs.end(), k) == revs.end()) {
          t = std::min(t, std::max(0.0, rcap - rev_total(k)) / v);
        }
      }
    }
    for (int r = 0; r < p.alt_rows(); ++r) {
      if (std::find(alts.begin(), alts.end(), r) != alts.end()) continue;
      double dz = 0.0;
      for (std::size_t c = 0; c < sub.size(); ++c) dz += galt(r, sub[c]) * z[Eigen::Index(c)];
      if (dz > 0.0) t = std::min(t, std::max(0.0, alt_slack(r)) / dz);
    }
    if (!std::isfinite(t)) break;
    for (std::size_t c = 0; c < sub.size(); ++c) {
      double& mi = f.mag[sub[c]];
      mi += t * z[Eigen::Index(c)];
      if (mi < zero_tol) mi = 0.0;
      if (cap < kIpoptInfinity && mi > cap) mi = cap;
    }
  }

  // Re-solve the free magnitudes from the active constraints (capped ones fixed at the cap).
  std::vector<int> free;
  Eigen::VectorXd rhs_eq = p.b.head(p.rows);
  for (int i = 0; i < count; ++i) {
    if (f.mag[i] <= zero_tol) {
      f.mag[i] = 0.0;
    } else if (at_cap(i)) {
      f.mag[i] = cap;
      rhs_eq -= cap * f.d.col(i);
    } else {
      free.push_back(i);
    }
  }
  if (free.empty()) return;
  std::vector<int> revs;
  for (int k = 0; k < p.revolution_caps; ++k) {
    if (rev_active(k)) revs.push_back(k);
  }
  const std::vector<int> alts = active_alts();
  const Eigen::MatrixXd m = active_matrix(free, revs, alts);
  Eigen::VectorXd rhs(m.rows());
  rhs.head(p.rows) = rhs_eq;
  for (std::size_t k = 0; k < revs.size(); ++k) {
    double fixed = 0.0;
    for (int i = 0; i < count; ++i) {
      if (at_cap(i) && p.revolution_index[std::size_t(f.point[std::size_t(i)])] == revs[k]) fixed += cap;
    }
    rhs[p.rows + Eigen::Index(k)] = rcap - fixed;
  }
  for (std::size_t k = 0; k < alts.size(); ++k) {
    double fixed = 0.0;
    for (int i = 0; i < count; ++i) {
      if (at_cap(i)) fixed += galt(alts[k], i) * cap;
    }
    rhs[p.rows + Eigen::Index(revs.size() + k)] = p.alt_h[std::size_t(alts[k])] - fixed;
  }
  const Eigen::VectorXd y = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(m).solve(rhs);
  bool ok = y.allFinite();
  for (Eigen::Index c = 0; ok && c < y.size(); ++c) {
    ok = y[c] >= -1e-9 * scale && (cap >= kIpoptInfinity || y[c] <= cap * (1.0 + 1e-9));
    ok = ok && std::abs(y[c] - f.mag[free[std::size_t(c)]]) <= 1e-3 * scale;
  }
  if (ok) {
    for (std::size_t c = 0; c < free.size(); ++c) f.mag[free[c]] = std::max(0.0, y[Eigen::Index(c)]);
  }
}

// Grid points whose reduced cost is below −tolerance and a local minimum along the grid (the peaks of the
// primer-vector norm), most negative first; if the local minima are all above −tolerance, every violating
// point instead.
std::vector<std::pair<double, int>> most_negative_local_minima(const std::vector<double>& rc, double tolerance) {
  std::vector<std::pair<double, int>> out;
  const std::size_t n = rc.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!(rc[j] < -tolerance)) continue;
    const bool left = j == 0 || rc[j] <= rc[j - 1];
    const bool right = j + 1 == n || rc[j] <= rc[j + 1];
    if (left && right) out.push_back({rc[j], int(j)});
  }
  if (out.empty()) {
    for (std::size_t j = 0; j < n; ++j) {
      if (rc[j] < -tolerance) out.push_back({rc[j], int(j)});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The grid as distinct application times, by decreasing ψ: entries closer than kSameTimeRad are one point
// (one burn under one cap; normalized() would merge their burns). Contradictory revolutions throw.
constexpr double kSameTimeRad = 1e-9;
std::vector<GridPoint> distinct_times(std::vector<GridPoint> grid) {
  std::stable_sort(grid.begin(), grid.end(), [](const GridPoint& a, const GridPoint& b) { return a.psi_rad > b.psi_rad; });
  std::vector<GridPoint> out;
  out.reserve(grid.size());
  for (const auto& g : grid) {
    if (!out.empty() && out.back().psi_rad - g.psi_rad < kSameTimeRad) {
      if (out.back().revolution != g.revolution) {
        throw std::invalid_argument("constrained optimum: grid points at psi = " + std::to_string(g.psi_rad) +
                                    " rad are given in two revolutions");
      }
      continue;
    }
    out.push_back(g);
  }
  return out;
}

// Impulses with fixed directions from one vector per point (negligible ones dropped, magnitudes capped).
FixedDirections fixed_directions(const Problem& p, const std::map<int, Eigen::VectorXd>& per_point) {
  double largest = 0.0;
  for (const auto& [j, v] : per_point) largest = std::max(largest, v.norm());
  const double keep = 1e-9 * std::max(largest, 1e-3);
  FixedDirections f;
  std::vector<double> mags;
  for (const auto& [j, v] : per_point) {
    const double n = v.norm();
    if (n <= keep) continue;
    f.point.push_back(j);
    f.u.push_back(v / n);
    mags.push_back(std::min(n, p.burn_cap));
  }
  f.mag = Eigen::Map<const Eigen::VectorXd>(mags.data(), Eigen::Index(mags.size()));
  f.d.resize(p.rows, Eigen::Index(mags.size()));
  for (std::size_t i = 0; i < mags.size(); ++i) {
    f.d.col(Eigen::Index(i)) = p.columns.middleCols(Eigen::Index(f.point[i]) * p.comps, p.comps) * f.u[i];
  }
  return f;
}

}  // namespace

OptimumResult constrained_optimum(const LinearModel& model, const std::vector<GridPoint>& grid_in,
                                  const DeviationVector& b, const OptimumOptions& options) {
  validate_deviation(b);
  if (grid_in.empty()) throw std::invalid_argument("constrained optimum: empty grid");
  for (const auto& g : grid_in) validate_psi(g.psi_rad, "grid point");
  const std::vector<GridPoint> grid = distinct_times(grid_in);
  const Components comps = options.components;
  if (comps.count() == 0) throw std::invalid_argument("constrained optimum: no impulse components");
  if (comps.lateral && b.size() == kCoplanarRows) {
    throw std::invalid_argument("constrained optimum: lateral (W) components need a 6-row B");
  }
  Problem p;
  p.rows = int(b.size());
  if (!comps.lateral && b.size() == kAllRows) {
    if (b[4] != 0.0 || b[5] != 0.0) {
      throw std::invalid_argument(
          "constrained optimum: B has out-of-plane deviations but the impulses have no W component");
    }
    p.rows = kCoplanarRows;
  }
  p.b = b.head(p.rows);
  for (Axis a : kAxes) {
    if (comps.has(a)) p.axes.push_back(a);
  }
  p.comps = int(p.axes.size());
  p.points = int(grid.size());
  auto check_cap = [](const std::optional<double>& c, const char* what) {
    if (c && !(std::isfinite(*c) && *c > 0.0)) {
      throw std::invalid_argument(std::string("constrained optimum: ") + what + " must be positive and finite");
    }
  };
  check_cap(options.cap_per_burn_mps, "cap per burn");
  check_cap(options.cap_per_revolution_mps, "cap per revolution");
  if (!std::isfinite(options.tolerance) || options.tolerance <= 0.0 || options.max_iterations <= 0) {
    throw std::invalid_argument("constrained optimum: tolerance and iteration limit must be positive");
  }
  if (options.cap_per_burn_mps) p.burn_cap = *options.cap_per_burn_mps;
  std::map<int, int> rev_ids;
  p.revolution_index.assign(grid.size(), -1);
  if (options.cap_per_revolution_mps) {
    p.revolution_cap = *options.cap_per_revolution_mps;
    for (std::size_t j = 0; j < grid.size(); ++j) {
      auto [it, inserted] = rev_ids.try_emplace(grid[j].revolution, int(rev_ids.size()));
      static_cast<void>(inserted);
      p.revolution_index[j] = it->second;
    }
    p.revolution_caps = int(rev_ids.size());
  }
  const LowerBound lb = lower_bound(DeviationVector(p.b));
  if (options.cap_per_burn_mps && *options.cap_per_burn_mps * double(grid.size()) < lb.total_mps) {
    throw std::invalid_argument("constrained optimum: the burn cap times the number of grid points is below the "
                                "lower bound of " + std::to_string(lb.total_mps) + " m/s");
  }
  if (options.cap_per_revolution_mps && *options.cap_per_revolution_mps * double(p.revolution_caps) < lb.total_mps) {
    throw std::invalid_argument("constrained optimum: the revolution cap times the number of revolutions is below "
                                "the lower bound of " + std::to_string(lb.total_mps) + " m/s");
  }
  p.columns.resize(p.rows, Eigen::Index(p.points) * p.comps);
  for (int j = 0; j < p.points; ++j) {
    for (int c = 0; c < p.comps; ++c) {
      p.columns.col(Eigen::Index(j) * p.comps + c) =
          model.influence(p.axes[std::size_t(c)], grid[std::size_t(j)].psi_rad).head(p.rows);
    }
  }
  p.row_scale = p.columns.cwiseAbs().rowwise().maxCoeff().cwiseMax(1e-12);
  p.scaled = p.row_scale.cwiseInverse().asDiagonal() * p.columns;
  p.b_scaled = p.b.cwiseQuotient(p.row_scale);
  p.kappa = model.kappa();
  for (const auto& g : grid) p.psi.push_back(g.psi_rad);

  // Altitude floor: samples from the grid's first point to rendezvous, their free drift d₁ and bound.
  std::vector<double> sample_psi;
  std::vector<double> sample_free;
  double alt_bound = 0.0;  // n (h_ref − h_min), m/s
  if (const auto& fl = options.altitude_floor) {
    if (!std::isfinite(fl->min_altitude_m) || !std::isfinite(fl->reference_altitude_m) ||
        !(std::isfinite(fl->mean_motion_rad_per_s) && fl->mean_motion_rad_per_s > 0.0)) {
      throw std::invalid_argument("constrained optimum: altitude floor values must be finite, n positive");
    }
    if (fl->min_altitude_m >= fl->reference_altitude_m) {
      throw std::invalid_argument("constrained optimum: the minimum altitude (" +
                                  std::to_string(fl->min_altitude_m / 1e3) +
                                  " km) must be below the reference orbit's altitude (" +
                                  std::to_string(fl->reference_altitude_m / 1e3) + " km)");
    }
    alt_bound = fl->mean_motion_rad_per_s * (fl->reference_altitude_m - fl->min_altitude_m);
    // At the grid's first point the position does not depend on the strategy (an impulse changes the velocity,
    // not the position): the chaser's altitude there is h_ref − free₁(ψ₀)/n whatever the impulses. Below the
    // floor, no strategy on this grid can hold it — reported at once, without any LP.
    const double h_start = fl->reference_altitude_m -
                           model.free_drift_deviation(b, p.psi.front())[0] / fl->mean_motion_rad_per_s;
    if (h_start < fl->min_altitude_m - kAltitudeToleranceM) {
      OptimumResult r;
      r.grid_points = grid.size();
      r.solver_status = "Infeasible_Altitude";
      r.min_linear_altitude_m = h_start;
      r.detail = "the chaser is at " + std::to_string(h_start / 1e3) + " km at the grid's first point (psi = " +
                 std::to_string(p.psi.front()) + " rad), below the " + std::to_string(fl->min_altitude_m / 1e3) +
                 " km floor whatever the impulses";
      return r;
    }
    for (double psi_s = p.psi.front() - kAltitudeSampleStepRad; psi_s > 0.0; psi_s -= kAltitudeSampleStepRad) {
      sample_psi.push_back(psi_s);
      sample_free.push_back(model.free_drift_deviation(b, psi_s)[0]);
    }
  }

  // Column generation over (point, direction) pairs (module comment in optimum.hpp): start from a coarse
  // subset with the ± axis directions; after each restricted LP, price every grid point with the duals —
  // the best direction at j is u = A_jᵀ y / ‖A_jᵀ y‖ and its reduced cost 1 + μ_rev + π_j − ‖A_jᵀ y‖ —
  // and add the most negative ones, until none is negative: then the restricted optimum is the grid optimum.
  std::vector<Column> cols;
  std::map<int, std::vector<std::size_t>> cols_at;
  auto add_column = [&](int j, const Eigen::VectorXd& u) {
    for (std::size_t c : cols_at[j]) {
      if (cols[c].u.dot(u) > 1.0 - 1e-10) return false;
    }
    cols_at[j].push_back(cols.size());
    cols.push_back({j, u, p.scaled.middleCols(Eigen::Index(j) * p.comps, p.comps) * u});
    return true;
  };
  const int stride = std::max(1, p.points / std::max(1, options.initial_points));
  for (int j = 0; j < p.points; j += stride) {
    // ± each axis, and with several components also the ± diagonals of each pair of axes.
    for (int c = 0; c < p.comps; ++c) {
      Eigen::VectorXd u = Eigen::VectorXd::Zero(p.comps);
      u[c] = 1.0;
      add_column(j, u);
      add_column(j, -u);
      for (int d = c + 1; d < p.comps; ++d) {
        for (double sign : {1.0, -1.0}) {
          Eigen::VectorXd w = Eigen::VectorXd::Zero(p.comps);
          w[c] = std::sqrt(0.5);
          w[d] = sign * std::sqrt(0.5);
          add_column(j, w);
          add_column(j, -w);
        }
      }
    }
  }

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto opts = app->Options();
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
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("hessian_constant", "yes");
  opts->SetStringValue("mehrotra_algorithm", "yes");  // LP phase: predictor-corrector, fewer iterations
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");

  OptimumResult result;
  result.grid_points = grid.size();
  constexpr double kPriceTolerance = 1e-7;
  constexpr double kConicPriceTolerance = 1e-5;

  
  // With N/W components the LP phase only needs the support approximately; the conic phase finishes it.
  const double lp_tolerance = p.comps == 1 ? kPriceTolerance : 1e-2;
  constexpr int kMaxRounds = 300;
  constexpr std::size_t kColumnsPerRound = 48;
  constexpr std::size_t kPointsPerConicRound = 48;
  constexpr int kMaxAltitudeRounds = 8;
  // Best direction (unnormalised) at point j for the duals y of the equations and λ of the altitude rows.
  auto price = [&](int j, const Eigen::VectorXd& y, const Eigen::VectorXd& lam_alt) {
    Eigen::VectorXd g = p.scaled.middleCols(Eigen::Index(j) * p.comps, p.comps).transpose() * y;
    for (int r = 0; r < p.alt_rows(); ++r) {
      if (lam_alt[r] > 0.0) g -= lam_alt[r] * p.alt_coef(r, j);
    }
    return g;
  };
  FixedDirections f;
  std::set<std::size_t> windows_added;  // first samples of the averaged rows
  for (int alt_round = 0;; ++alt_round) {
  result.altitude_rounds = alt_round + 1;
  opts->SetStringValue("mehrotra_algorithm", "yes");
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("hessian_constant", "yes");
  if (alt_round > 0 && app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt failed to initialise");
  }
  result.solved = false;
  Ipopt::SmartPtr<RestrictedLp> nlp;
  for (int round = 0; round < kMaxRounds; ++round) {
    nlp = new RestrictedLp(p, cols);
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
    result.solver_status = status_name(st);
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
      result.iterations += stats->IterationCount();
    }
    ++result.rounds;
    if (st != Ipopt::Solve_Succeeded && st != Ipopt::Solved_To_Acceptable_Level) return result;
    // Duals (Ipopt: ∇f + ∇g λ − z = 0, so the price of the equality rows is y = −λ; inequality rows at their
    // upper bound carry λ ≥ 0).
    const Eigen::VectorXd y = -nlp->lambda_final.head(p.rows);
    Eigen::VectorXd lam_alt(p.alt_rows());
    for (int r = 0; r < p.alt_rows(); ++r) lam_alt[r] = nlp->lambda_final[nlp->alt_row(r)];
    std::vector<double> reduced(std::size_t(p.points), 0.0);
    for (int j = 0; j < p.points; ++j) {
      const Eigen::VectorXd g = price(j, y, lam_alt);
      double threshold = 1.0;
      if (const int row = nlp->point_cap_row(j); row >= 0) threshold += std::max(0.0, nlp->lambda_final[row]);
      if (const int rev = p.revolution_index[std::size_t(j)]; rev >= 0) {
        if (const int row = nlp->rev_cap_row(rev); row >= 0) threshold += std::max(0.0, nlp->lambda_final[row]);
      }
      reduced[std::size_t(j)] = threshold - g.norm();
    }
    const auto candidates = most_negative_local_minima(reduced, lp_tolerance);
    std::size_t added = 0;
    for (const auto& [rc, j] : candidates) {
      if (added >= kColumnsPerRound) break;
      const Eigen::VectorXd g = price(j, y, lam_alt);
      if (add_column(j, g / g.norm())) ++added;
    }
    if (added == 0) {
      result.solved = true;
      break;
    }
  }
  if (!result.solved) {
    result.solver_status = "Column_Generation_Round_Limit";
    return result;
  }
  const Eigen::VectorXd& x = nlp->x_final;
  const Index ncols = nlp->column_count();
  if (x.segment(ncols, 2 * p.rows).sum() > 1e-6 * std::max(1.0, p.b_scaled.norm())) {
    // The equations cannot be met. Without altitude rows (first round) that is the caps; with them, the caps
    // were met in the first round, so it is the floor (with the caps, if any) that the equations cannot meet.
    result.solved = false;
    if (p.alt_rows() == 0) {
      result.solver_status = "Infeasible_Caps";
    } else {
      result.solver_status = "Infeasible_Altitude";
      const Eigen::VectorXd art = (x.segment(ncols, 2 * p.rows).reshaped(2, p.rows).row(0) -
                                   x.segment(ncols, 2 * p.rows).reshaped(2, p.rows).row(1)).transpose();
      result.detail = "no strategy on this grid" +
                      std::string(p.burn_cap < kIpoptInfinity || p.revolution_cap < kIpoptInfinity ? " within the caps"
                                                                                                     : "") +
                      " holds the floor and meets the equations: with the floor, B is missed by " +
                      std::to_string(art.cwiseProduct(p.row_scale).norm()) + " m/s (" +
                      std::to_string(p.alt_rows()) + " altitude rows)";
    }
    return result;
  }
  if (p.alt_rows() > 0) {
    // The artificial variable of an altitude row is its shortfall (scaled): non-zero at the grid optimum means
    // that no strategy on this grid, within the caps, holds the floor at that sample.
    Eigen::Index worst_row = 0;
    const double worst_art = x.tail(p.alt_rows()).maxCoeff(&worst_row);
    if (worst_art > 1e-6 * std::max(1.0, alt_bound)) {
      result.solved = false;
      result.solver_status = "Infeasible_Altitude";
      const double short_m = worst_art * p.alt_scale[std::size_t(worst_row)] / options.altitude_floor->mean_motion_rad_per_s;
      const std::size_t wr = std::size_t(worst_row);
      const bool window = p.alt_psi_end[wr] != p.alt_psi[wr];
      result.detail =
          "no strategy on this grid" +
          std::string(p.burn_cap < kIpoptInfinity || p.revolution_cap < kIpoptInfinity ? " within the caps" : "") +
          " holds the floor: " + std::to_string(short_m / 1e3) + " km short" +
          (window ? " on average over the revolution psi = " + std::to_string(p.alt_psi[wr]) + " to " +
                        std::to_string(p.alt_psi_end[wr]) + " rad"
                  : " at psi = " + std::to_string(p.alt_psi[wr]) + " rad");
      return result;
    }
  }

  // One impulse per point (columns at a common point add), then purification with the directions fixed.
  std::map<int, Eigen::VectorXd> per_point;
  for (Index i = 0; i < ncols; ++i) {
    const Column& col = cols[std::size_t(i)];
    auto [it, inserted] = per_point.try_emplace(col.point, Eigen::VectorXd::Zero(p.comps));
    static_cast<void>(inserted);
    it->second += x[i] * col.u;
    result.interior_total_dv_mps += x[i];
  }
  if (p.comps > 1) {
    // Conic phase: the exact Euclidean problem on the LP's support, priced over the whole grid with its duals
    // (a point j enters when ‖A_jᵀ y‖ > 1 + μ_rev), until no point is missing.
    std::vector<int> pts;
    std::vector<Eigen::VectorXd> start;
    FixedDirections lp = fixed_directions(p, per_point);
    if (lp.mag.size() > 0) purify(p, lp);
    for (std::size_t i = 0; i < lp.point.size(); ++i) {
      if (lp.mag[Eigen::Index(i)] > 0.0) {
        pts.push_back(lp.point[i]);
        start.push_back(lp.mag[Eigen::Index(i)] * lp.u[i]);
      }
    }
    opts->SetStringValue("mehrotra_algorithm", "no");
    opts->SetStringValue("jac_d_constant", "no");
    opts->SetStringValue("hessian_constant", "no");
    if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    bool priced_out = false;
    Ipopt::SmartPtr<ConicNlp> conic;
    for (int round = 0; round < kMaxRounds && !priced_out; ++round) {
      conic = new ConicNlp(p, pts, start);
      const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(conic);
      result.solver_status = status_name(st);
      if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
        result.iterations += stats->IterationCount();
      }
      ++result.rounds;
      if (st != Ipopt::Solve_Succeeded && st != Ipopt::Solved_To_Acceptable_Level) break;
      const Eigen::VectorXd& xc = conic->x_final;
      for (std::size_t q = 0; q < pts.size(); ++q) start[q] = xc.segment(Eigen::Index(q) * (1 + p.comps) + 1, p.comps);
      const Eigen::VectorXd y = -conic->lambda_final.head(p.rows);
      Eigen::VectorXd lam_alt(p.alt_rows());
      for (int r = 0; r < p.alt_rows(); ++r) lam_alt[r] = conic->lambda_final[conic->alt_row(r)];
      std::vector<char> in_support(std::size_t(p.points), 0);
      for (int j : pts) in_support[std::size_t(j)] = 1;
      std::vector<double> reduced(std::size_t(p.points), 0.0);
      for (int j = 0; j < p.points; ++j) {
        if (in_support[std::size_t(j)]) continue;
        double threshold = 1.0;
        if (const int rev = p.revolution_index[std::size_t(j)]; rev >= 0) {
          if (const int row = conic->rev_cap_row(rev); row >= 0) threshold += std::max(0.0, conic->lambda_final[row]);
        }
        reduced[std::size_t(j)] = threshold - price(j, y, lam_alt).norm();
      }
      auto candidates = most_negative_local_minima(reduced, kConicPriceTolerance);
      if (candidates.size() > kPointsPerConicRound) candidates.resize(kPointsPerConicRound);
      for (const auto& [rc, j] : candidates) {
        pts.push_back(j);
        start.push_back(Eigen::VectorXd::Zero(p.comps));
      }
      priced_out = candidates.empty();
    }
    per_point.clear();
    result.interior_total_dv_mps = 0.0;
    if (priced_out) {
      for (std::size_t q = 0; q < pts.size(); ++q) {
        per_point[pts[q]] = start[q];
        result.interior_total_dv_mps += start[q].norm();
      }
    } else {
      // The Euclidean phase did not finish: keep the LP phase's strategy (feasible, exact norm, optimal over
      // the directions generated so far) and say so.
      result.solver_status = "LP_Directions_Only(" + result.solver_status + ")";
      for (std::size_t i = 0; i < lp.point.size(); ++i) {
        if (lp.mag[Eigen::Index(i)] > 0.0) per_point[lp.point[i]] = lp.mag[Eigen::Index(i)] * lp.u[i];
        result.interior_total_dv_mps += lp.mag[Eigen::Index(i)];
      }
    }
  }
  f = fixed_directions(p, per_point);
  if (f.mag.size() > 0) purify(p, f);
  if (!options.altitude_floor) break;
  // Altitude check of the strategy at every sample: the local maxima of d₁ − n (h_ref − h_min) above 1 m of
  // altitude become rows (cutting planes), the most violated first.
  std::vector<double> excess(sample_psi.size());
  for (std::size_t s = 0; s < sample_psi.size(); ++s) {
    double d1 = sample_free[s];
    for (std::size_t i = 0; i < f.point.size(); ++i) {
      const double psi_j = p.psi[std::size_t(f.point[i])];
      if (psi_j < sample_psi[s] || f.mag[Eigen::Index(i)] <= 0.0) continue;
      const double th = (psi_j - sample_psi[s]) * (1.0 - p.kappa);
      for (int c = 0; c < p.comps; ++c) {
        const double v = f.mag[Eigen::Index(i)] * f.u[i][c];
        const Axis a = p.axes[std::size_t(c)];
        d1 -= a == Axis::tangential ? 2.0 * (1.0 - std::cos(th)) * v : a == Axis::radial ? std::sin(th) * v : 0.0;
      }
    }
    excess[s] = d1 - alt_bound;
  }
  const double fl_n = options.altitude_floor->mean_motion_rad_per_s;
  const double tol_excess = fl_n * kAltitudeToleranceM;
  // Every sample below the floor by more than the tolerance that is a local minimum of the altitude (one per
  // dip: at most a few per revolution) becomes a row, all in one round: the dips of the next round are then
  // the ones the new strategy creates elsewhere, so that a few rounds suffice.
  std::vector<int> cuts;
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < excess.size(); ++s) {
    worst = std::max(worst, excess[s]);
    if (!(excess[s] > tol_excess)) continue;
    if ((s == 0 || excess[s] >= excess[s - 1]) && (s + 1 == excess.size() || excess[s] >= excess[s + 1])) {
      cuts.push_back(int(s));
    }
  }
  result.min_linear_altitude_m = options.altitude_floor->min_altitude_m - worst / fl_n;
  if (cuts.empty()) break;
  if (alt_round + 1 >= kMaxAltitudeRounds) {
    result.solved = false;
    result.solver_status = "Altitude_Round_Limit";
    result.detail = "the altitude rows did not converge in " + std::to_string(kMaxAltitudeRounds) +
                    " rounds (lowest linear altitude " + std::to_string(*result.min_linear_altitude_m / 1e3) +
                    " km after " + std::to_string(p.alt_rows()) + " rows)";
    return result;
  }
  const int rows_before = p.alt_rows();
  for (int s : cuts) {
    if (std::find(p.alt_psi.begin(), p.alt_psi.end(), sample_psi[std::size_t(s)]) != p.alt_psi.end()) continue;
    p.add_altitude_row(sample_psi[std::size_t(s)], alt_bound - sample_free[std::size_t(s)]);
  }
  // Revolutions (windows of 2π from the first sample) whose mean altitude is below the floor: their averaged
  // row too (Problem::add_window_row), once per window.
  const std::size_t per_window = std::size_t(std::lround(2.0 * std::numbers::pi / kAltitudeSampleStepRad));
  for (std::size_t w0 = 0; w0 < excess.size(); w0 += per_window) {
    const std::size_t w1 = std::min(excess.size(), w0 + per_window) - 1;
    double mean_excess = 0.0;
    for (std::size_t s = w0; s <= w1; ++s) mean_excess += excess[s];
    mean_excess /= double(w1 - w0 + 1);
    if (!(mean_excess > tol_excess) || windows_added.count(w0) > 0) continue;
    windows_added.insert(w0);
    double rhs = 0.0;
    for (std::size_t s = w0; s <= w1; ++s) rhs += alt_bound - sample_free[s];
    p.add_window_row(sample_psi, w0, w1, rhs / double(w1 - w0 + 1));
  }
  result.altitude_rows = p.alt_rows();
  if (p.alt_rows() == rows_before) break;  // violated rows already present: the solver's tolerance, reported
  }  // altitude rounds

  Strategy s;
  std::map<int, double> rev_totals;
  for (std::size_t i = 0; i < f.point.size(); ++i) {
    if (f.mag[Eigen::Index(i)] <= 0.0) continue;
    Maneuver m;
    m.psi_rad = grid[std::size_t(f.point[i])].psi_rad;
    for (int c = 0; c < p.comps; ++c) {
      const double v = f.mag[Eigen::Index(i)] * f.u[i][c];
      switch (p.axes[std::size_t(c)]) {
        case Axis::tangential: m.t_mps = v; break;
        case Axis::radial: m.n_mps = v; break;
        case Axis::lateral: m.w_mps = v; break;
      }
    }
    s.maneuvers.push_back(m);
    rev_totals[grid[std::size_t(f.point[i])].revolution] += m.dv_mps();
  }
  result.strategy = normalized(std::move(s), 1e-12);
  result.residual = model.residual(result.strategy, b);
  result.max_burn_mps = result.strategy.max_burn_mps();
  for (const auto& [rev, total] : rev_totals) {
    result.max_revolution_total_mps = std::max(result.max_revolution_total_mps, total);
  }
  // Burns leave the purification clipped at the cap; revolution totals are within Ipopt's tolerance (tol on
  // the scaled problem, ≪ 1e-6 of a cap); the equations hold to round-off after the re-solve, to Ipopt's
  // tolerance without it. Anything beyond is a failure, never a strategy.
  result.caps_respected =
      (!options.cap_per_burn_mps || result.max_burn_mps <= *options.cap_per_burn_mps * (1.0 + 1e-6)) &&
      (!options.cap_per_revolution_mps ||
       result.max_revolution_total_mps <= *options.cap_per_revolution_mps * (1.0 + 1e-6));
  const bool equations_met = result.residual.relative <= 1e-6;
  if (!result.caps_respected || !equations_met) {
    result.solved = false;
    result.solver_status = std::string(result.caps_respected ? "Equations_Not_Met(" : "Caps_Violated(") +
                           result.solver_status + ")";
    result.strategy = Strategy{};
    result.residual = EquationResidual{};
  }
  return result;
}

AltitudeFloor altitude_floor_over(const ReferenceOrbit& orbit, double min_altitude_m) {
  return {min_altitude_m, orbit.semi_major_axis_m - orbit.earth.radius_m, orbit.mean_motion_rad_per_s()};
}

LinearAltitude linear_lowest_altitude(const LinearModel& model, const DeviationVector& b, const Strategy& strategy,
                                      const AltitudeFloor& floor, double psi_from_rad, double step_rad) {
  validate_strategy(strategy);
  validate_psi(psi_from_rad, "altitude start");
  if (!(std::isfinite(step_rad) && step_rad > 0.0) || !(floor.mean_motion_rad_per_s > 0.0)) {
    throw std::invalid_argument("linear altitude: step and mean motion must be positive");
  }
  std::vector<double> samples;
  for (double psi = psi_from_rad; psi > 0.0; psi -= step_rad) samples.push_back(psi);
  samples.push_back(0.0);
  for (const auto& m : strategy.maneuvers) {
    if (m.psi_rad <= psi_from_rad) samples.push_back(m.psi_rad);
  }
  LinearAltitude out{std::numeric_limits<double>::infinity(), 0.0};
  for (double psi : samples) {
    double d1 = model.free_drift_deviation(b, psi)[0];
    for (const auto& m : strategy.maneuvers) {
      if (m.psi_rad < psi) continue;
      const double dpsi = m.psi_rad - psi;
      d1 -= m.t_mps * model.influence(Axis::tangential, dpsi)[0] + m.n_mps * model.influence(Axis::radial, dpsi)[0];
    }
    const double h = floor.reference_altitude_m - d1 / floor.mean_motion_rad_per_s;
    if (h < out.min_altitude_m) out = {h, psi};
  }
  return out;
}

}  // namespace gnc::rendezvous
