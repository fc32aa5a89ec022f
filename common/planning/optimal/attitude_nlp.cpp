#include "planning/optimal/attitude_nlp.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "planning/optimal/autodiff.hpp"

namespace gnc::planning::optimal {

using Ipopt::Index;
using Ipopt::Number;

namespace {

constexpr double kInf = 2e19;

// One constraint row's entries on one point's variables, accumulated then emitted in column order (so the
// structure does not depend on the values and no (row, col) pair repeats).
struct PointRow {
  std::array<double, kTcopmVarsPerPoint> value{};
  std::array<bool, kTcopmVarsPerPoint> used{};
  void add(int c, double v) {
    value[static_cast<std::size_t>(c)] += v;
    used[static_cast<std::size_t>(c)] = true;
  }
};

Eigen::Matrix<double, 7, 1> qw_of(const Transcription& tr, const double* x, int j) {
  Eigen::Matrix<double, 7, 1> qw;
  for (int i = 0; i < 7; ++i) qw(i) = x[tr.var(j, i)];
  return qw;
}

// Jacobian of point_function over (q, ŵ), one first-order forward pass.
Eigen::Matrix<double, kPointOutputs, 7> point_jacobian(const Transcription& tr, const double* x, int j) {
  Eigen::Matrix<Ad1, 7, 1> z;
  for (int i = 0; i < 7; ++i) z(i) = Ad1(x[tr.var(j, i)], Grad::Unit(i));
  const Eigen::Matrix<Ad1, kPointOutputs, 1> g = tr.point_function<Ad1>(j, z);
  Eigen::Matrix<double, kPointOutputs, 7> d;
  for (int r = 0; r < kPointOutputs; ++r) d.row(r) = g(r).derivatives().transpose();
  return d;
}

// Hessian over (q, ŵ) of μᵀ point_function, one nested forward pass.
Eigen::Matrix<double, 7, 7> point_hessian(const Transcription& tr, const double* x, int j,
                                          const Eigen::Matrix<double, kPointOutputs, 1>& mu) {
  Eigen::Matrix<Ad2, 7, 1> z;
  for (int i = 0; i < 7; ++i) {
    z(i).value() = Ad1(x[tr.var(j, i)], Grad::Unit(i));
    z(i).derivatives() = Ad1Vec::Unit(i);
  }
  const Eigen::Matrix<Ad2, kPointOutputs, 1> g = tr.point_function<Ad2>(j, z);
  Ad2 s = Ad2(0.0);
  for (int r = 0; r < kPointOutputs; ++r)
    if (mu(r) != 0.0) s += mu(r) * g(r);
  Eigen::Matrix<double, 7, 7> h = Eigen::Matrix<double, 7, 7>::Zero();
  if (s.derivatives().size() == 7)
    for (int r = 0; r < 7; ++r)
      if (s.derivatives()(r).derivatives().size() == 7) h.row(r) = s.derivatives()(r).derivatives().transpose();
  return h;
}

}  // namespace

AttitudeNlp::AttitudeNlp(const Transcription& tr, std::vector<SunlitWindow> windows, double threshold_rad,
                         PrimalDual start, const std::atomic<bool>* cancel, const std::atomic<bool>* stop)
    : tr_(tr),
      windows_(std::move(windows)),
      threshold_rad_(threshold_rad),
      start_(std::move(start)),
      cancel_(cancel),
      stop_(stop) {
  const PlanRequest& rq = tr.request();
  tilt_on_ = rq.envelope.max_nadir_tilt_deg < 180.0;
  cos_tilt_ = std::cos(math::deg_to_rad(rq.envelope.max_nadir_tilt_deg));
  const double wmax = math::deg_to_rad(rq.envelope.max_rate_rel_lvlh_deg_per_s) / tr.w_ref_rad_per_s();
  rel_rate_max_sq_ = wmax * wmax;
  const int P = tr.points();
  int row = tr.segments() * 2 * tr.states();
  tilt_row_.assign(static_cast<std::size_t>(P), -1);
  rel_row_.assign(static_cast<std::size_t>(P), -1);
  sun_row_.assign(static_cast<std::size_t>(P), -1);
  for (int j = 0; j < P; ++j) {
    if (j > 0 && tilt_on_) tilt_row_[static_cast<std::size_t>(j)] = row++;
    if (j > 0) rel_row_[static_cast<std::size_t>(j)] = row++;
    if (tr.thermal()) sun_row_[static_cast<std::size_t>(j)] = row++;
  }
  final_row_ = row;
  row += 3;
  window_row_ = row;
  if (tr.thermal()) {
    for (const SunlitWindow& w : windows_) {
      std::map<int, double> c = sun_integral_coefficients(w.t_end_s);
      for (const auto& [col, v] : sun_integral_coefficients(w.t_start_s)) c[col] -= v;
      window_coeffs_.push_back(std::move(c));
    }
    row += static_cast<int>(window_coeffs_.size());
  }
  control_row_ = row;
  control_rows_ = rq.nonnegative_control_interpolant ? 6 * tr.segments() : 0;
  row += control_rows_;
  m_ = row;
  // vec(q_f⁻¹ ⊗ q_N) = a q_v − q0 b − b × q_v for q_f = (a, b).
  const math::Quat& qf = tr.qf_B_I();
  const Eigen::Vector3d b(qf.x(), qf.y(), qf.z());
  final_map_.col(0) = -b;
  final_map_.rightCols<3>() = qf.w() * Eigen::Matrix3d::Identity() - math::skew(b);

  // Structures.
  std::vector<double> x0 = start_.x;
  jacobian(x0.data(), [&](int r, int c, double) {
    jac_rows_.push_back(r);
    jac_cols_.push_back(c);
  });
  for (int j = 0; j < P; ++j) {
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c <= r; ++c) {
        hess_rows_.push_back(tr.var(j, r));
        hess_cols_.push_back(tr.var(j, c));
      }
    if (tr.thermal()) {
      hess_rows_.push_back(tr.var(j, kRho));
      hess_cols_.push_back(tr.var(j, kRho));
    }
  }
}

std::map<int, double> AttitudeNlp::sun_integral_coefficients(double t_s) const {
  const int N = tr_.segments();
  const double tau = std::clamp((t_s - tr_.t0_s()) / tr_.duration_s(), 0.0, 1.0);
  const int k = std::min(N - 1, static_cast<int>(std::floor(tau * N)));
  const double s = tau * N - k;
  const Eigen::Vector3d L = quadratic_basis_integral(s) * (tr_.h() * tr_.sun_integral_gain());
  std::map<int, double> c;
  c[tr_.var(2 * k, kS)] += 1.0;
  for (int a = 0; a < 3; ++a) c[tr_.var(2 * k + a, kRho)] += L(a);
  return c;
}

PrimalDual AttitudeNlp::lift_point(const AttitudeNlp& from, const PrimalDual& pd, std::vector<double> x) const {
  const Transcription& f = from.tr_;
  PrimalDual out;
  out.x = std::move(x);
  out.z_L.assign(static_cast<std::size_t>(tr_.n_vars()), 0.0);
  out.z_U.assign(static_cast<std::size_t>(tr_.n_vars()), 0.0);
  out.lambda.assign(static_cast<std::size_t>(m_), 0.0);
  if (!pd.has_duals() || f.points() != tr_.points()) return out;
  const int nv = std::min(f.vars_per_point(), tr_.vars_per_point());
  for (int j = 0; j < tr_.points(); ++j)
    for (int c = 0; c < nv; ++c) {
      out.z_L[static_cast<std::size_t>(tr_.var(j, c))] = pd.z_L[static_cast<std::size_t>(f.var(j, c))];
      out.z_U[static_cast<std::size_t>(tr_.var(j, c))] = pd.z_U[static_cast<std::size_t>(f.var(j, c))];
    }
  const auto copy = [&](int to_row, int from_row) {
    if (to_row >= 0 && from_row >= 0)
      out.lambda[static_cast<std::size_t>(to_row)] = pd.lambda[static_cast<std::size_t>(from_row)];
  };
  const int ns = std::min(f.states(), tr_.states());
  for (int k = 0; k < tr_.segments(); ++k)
    for (int type = 0; type < 2; ++type)
      for (int i = 0; i < ns; ++i) copy(seg_row(k, type, i), from.seg_row(k, type, i));
  for (std::size_t j = 0; j < tilt_row_.size(); ++j) {
    copy(tilt_row_[j], from.tilt_row_[j]);
    copy(rel_row_[j], from.rel_row_[j]);
    copy(sun_row_[j], from.sun_row_[j]);
  }
  for (int r = 0; r < 3; ++r) copy(final_row_ + r, from.final_row_ + r);
  if (control_rows_ == from.control_rows_)
    for (int r = 0; r < control_rows_; ++r) copy(control_row_ + r, from.control_row_ + r);
  return out;
}

double AttitudeNlp::objective_kg(const double* x) const {
  const int P = tr_.points();
  const double base = tr_.duration_s() / (6.0 * tr_.segments());
  const math::Vec3& c = tr_.propellant_weight_kg_per_s();
  double total = 0.0;
  for (int j = 0; j < P; ++j) {
    const double wj = base * ((j == 0 || j == P - 1) ? 1.0 : (j % 2 ? 4.0 : 2.0));
    for (int a = 0; a < 3; ++a) total += wj * c(a) * (x[tr_.var(j, kUp + a)] + x[tr_.var(j, kUm + a)]);
  }
  return total;
}

bool AttitudeNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) {
  n = tr_.n_vars();
  m = m_;
  nnz_jac_g = static_cast<Index>(jac_rows_.size());
  nnz_h_lag = static_cast<Index>(hess_rows_.size());
  style = C_STYLE;
  return true;
}

bool AttitudeNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  const int P = tr_.points();
  for (Index i = 0; i < n; ++i) {
    x_l[i] = -kInf;
    x_u[i] = kInf;
  }
  for (int j = 0; j < P; ++j) {
    for (int i = 0; i < 4; ++i) {
      x_l[tr_.var(j, kQ + i)] = -1.5;
      x_u[tr_.var(j, kQ + i)] = 1.5;
    }
    for (int i = 0; i < 3; ++i) {
      x_l[tr_.var(j, kW + i)] = -50.0;
      x_u[tr_.var(j, kW + i)] = 50.0;
    }
    for (int i = 0; i < 6; ++i) {
      x_l[tr_.var(j, kUp + i)] = 0.0;
      x_u[tr_.var(j, kUp + i)] = 1.0;
    }
    if (tr_.thermal()) {
      x_l[tr_.var(j, kS)] = 0.0;
      x_l[tr_.var(j, kRho)] = 0.0;
    }
  }
  const Eigen::Vector4d q0(tr_.q0_B_I().w(), tr_.q0_B_I().x(), tr_.q0_B_I().y(), tr_.q0_B_I().z());
  const math::Vec3 w0 = tr_.w0_B() / tr_.w_ref_rad_per_s(), wf = tr_.wf_B() / tr_.w_ref_rad_per_s();
  for (int i = 0; i < 4; ++i) x_l[tr_.var(0, kQ + i)] = x_u[tr_.var(0, kQ + i)] = q0(i);
  for (int i = 0; i < 3; ++i) {
    x_l[tr_.var(0, kW + i)] = x_u[tr_.var(0, kW + i)] = w0(i);
    x_l[tr_.var(P - 1, kW + i)] = x_u[tr_.var(P - 1, kW + i)] = wf(i);
  }
  if (tr_.thermal()) x_l[tr_.var(0, kS)] = x_u[tr_.var(0, kS)] = 0.0;

  for (Index r = 0; r < m; ++r) g_l[r] = g_u[r] = 0.0;
  for (int j = 0; j < P; ++j) {
    if (const int r = tilt_row_[static_cast<std::size_t>(j)]; r >= 0) {
      g_l[r] = cos_tilt_;
      g_u[r] = kInf;
    }
    if (const int r = rel_row_[static_cast<std::size_t>(j)]; r >= 0) {
      g_l[r] = -kInf;
      g_u[r] = rel_rate_max_sq_;
    }
    if (const int r = sun_row_[static_cast<std::size_t>(j)]; r >= 0) {
      g_l[r] = -kInf;
      g_u[r] = 0.0;
    }
  }
  for (std::size_t w = 0; w < window_coeffs_.size(); ++w) {
    g_l[window_row_ + static_cast<int>(w)] = threshold_rad_;
    g_u[window_row_ + static_cast<int>(w)] = kInf;
  }
  for (int r = 0; r < control_rows_; ++r) {
    g_l[control_row_ + r] = 0.0;
    g_u[control_row_ + r] = kInf;
  }
  return true;
}

bool AttitudeNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                                     bool init_lambda, Number* lambda) {
  if (init_x) std::copy(start_.x.begin(), start_.x.begin() + n, x);
  if (init_z || init_lambda) {
    if (!start_.has_duals() || static_cast<Index>(start_.lambda.size()) != m) return false;
    if (init_z) {
      std::copy(start_.z_L.begin(), start_.z_L.end(), z_L);
      std::copy(start_.z_U.begin(), start_.z_U.end(), z_U);
    }
    if (init_lambda) std::copy(start_.lambda.begin(), start_.lambda.end(), lambda);
  }
  return true;
}

bool AttitudeNlp::eval_f(Index, const Number* x, bool, Number& obj) {
  obj = objective_kg(x);
  return true;
}

bool AttitudeNlp::eval_grad_f(Index n, const Number*, bool, Number* grad) {
  std::fill(grad, grad + n, 0.0);
  const int P = tr_.points();
  const double base = tr_.duration_s() / (6.0 * tr_.segments());
  const math::Vec3& c = tr_.propellant_weight_kg_per_s();
  for (int j = 0; j < P; ++j) {
    const double wj = base * ((j == 0 || j == P - 1) ? 1.0 : (j % 2 ? 4.0 : 2.0));
    for (int a = 0; a < 3; ++a) grad[tr_.var(j, kUp + a)] = grad[tr_.var(j, kUm + a)] = wj * c(a);
  }
  return true;
}

bool AttitudeNlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  const int P = tr_.points(), N = tr_.segments(), ns = tr_.states();
  const double h = tr_.h();
  std::vector<Eigen::VectorXd> f(static_cast<std::size_t>(P));
  std::vector<Eigen::Matrix<double, kPointOutputs, 1>> G(static_cast<std::size_t>(P));
  for (int j = 0; j < P; ++j) {
    const double* z = x + tr_.var(j, 0);
    f[static_cast<std::size_t>(j)] = tr_.state_derivative(j, z);
    G[static_cast<std::size_t>(j)] = tr_.point_function<double>(j, qw_of(tr_, x, j));
  }
  const auto state = [&](int j, int i) { return x[tr_.var(j, i < 7 ? i : kS)]; };
  for (int k = 0; k < N; ++k) {
    const int a = 2 * k, mid = a + 1, b = a + 2;
    const auto ua = static_cast<std::size_t>(a), um = static_cast<std::size_t>(mid), ub = static_cast<std::size_t>(b);
    for (int i = 0; i < ns; ++i) {
      g[seg_row(k, 0, i)] = state(mid, i) - 0.5 * (state(a, i) + state(b, i)) - h / 8.0 * (f[ua](i) - f[ub](i));
      g[seg_row(k, 1, i)] = state(b, i) - state(a, i) - h / 6.0 * (f[ua](i) + 4.0 * f[um](i) + f[ub](i));
    }
  }
  for (int j = 0; j < P; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (tilt_row_[uj] >= 0) g[tilt_row_[uj]] = G[uj](kOutTilt);
    if (rel_row_[uj] >= 0) g[rel_row_[uj]] = G[uj](kOutRelRate);
    if (sun_row_[uj] >= 0) {
      const double rho = x[tr_.var(j, kRho)];
      g[sun_row_[uj]] = rho * rho - G[uj](kOutSunRate);
    }
  }
  const Eigen::Vector4d qN(x[tr_.var(P - 1, 0)], x[tr_.var(P - 1, 1)], x[tr_.var(P - 1, 2)], x[tr_.var(P - 1, 3)]);
  const Eigen::Vector3d e = final_map_ * qN;
  for (int r = 0; r < 3; ++r) g[final_row_ + r] = e(r);
  for (std::size_t w = 0; w < window_coeffs_.size(); ++w) {
    double v = 0.0;
    for (const auto& [col, c] : window_coeffs_[w]) v += c * x[col];
    g[window_row_ + static_cast<int>(w)] = v;
  }
  for (int k = 0; k < control_rows_ / 6; ++k)
    for (int c = 0; c < 6; ++c)
      g[control_row_ + 6 * k + c] =
          4.0 * x[tr_.var(2 * k + 1, kUp + c)] - x[tr_.var(2 * k, kUp + c)] - x[tr_.var(2 * k + 2, kUp + c)];
  return true;
}

template <class Put>
void AttitudeNlp::jacobian(const double* x, Put&& put) const {
  const int P = tr_.points(), N = tr_.segments(), ns = tr_.states(), nv = tr_.vars_per_point();
  const double h = tr_.h();
  std::vector<Eigen::Matrix<double, kPointOutputs, 7>> dG(static_cast<std::size_t>(P));
  for (int j = 0; j < P; ++j) dG[static_cast<std::size_t>(j)] = point_jacobian(tr_, x, j);
  const math::Mat3& B = tr_.control_matrix();
  const double gain = tr_.sun_integral_gain();
  // scale · ∂f_i/∂z_j into the row accumulator.
  const auto add_df = [&](PointRow& row, int j, int i, double scale) {
    const auto& d = dG[static_cast<std::size_t>(j)];
    if (i < 7) {
      for (int c = 0; c < 7; ++c) row.add(c, scale * d(i, c));
      if (i >= 4)
        for (int a = 0; a < 3; ++a) {
          row.add(kUp + a, scale * B(i - 4, a));
          row.add(kUm + a, -scale * B(i - 4, a));
        }
    } else {
      row.add(kRho, scale * gain);
    }
  };
  const auto state_col = [](int i) { return i < 7 ? i : kS; };
  const auto flush = [&](int r, int j, const PointRow& row) {
    for (int c = 0; c < nv; ++c)
      if (row.used[static_cast<std::size_t>(c)]) put(r, tr_.var(j, c), row.value[static_cast<std::size_t>(c)]);
  };
  for (int k = 0; k < N; ++k) {
    const int a = 2 * k, mid = a + 1, b = a + 2;
    for (int i = 0; i < ns; ++i) {
      {  // interpolation defect
        PointRow ra, rm, rb;
        ra.add(state_col(i), -0.5);
        add_df(ra, a, i, -h / 8.0);
        rm.add(state_col(i), 1.0);
        rb.add(state_col(i), -0.5);
        add_df(rb, b, i, h / 8.0);
        const int r = seg_row(k, 0, i);
        flush(r, a, ra);
        flush(r, mid, rm);
        flush(r, b, rb);
      }
      {  // Simpson defect
        PointRow ra, rm, rb;
        ra.add(state_col(i), -1.0);
        add_df(ra, a, i, -h / 6.0);
        add_df(rm, mid, i, -4.0 * h / 6.0);
        rb.add(state_col(i), 1.0);
        add_df(rb, b, i, -h / 6.0);
        const int r = seg_row(k, 1, i);
        flush(r, a, ra);
        flush(r, mid, rm);
        flush(r, b, rb);
      }
    }
  }
  for (int j = 0; j < P; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const auto& d = dG[uj];
    if (tilt_row_[uj] >= 0)
      for (int c = 0; c < 7; ++c) put(tilt_row_[uj], tr_.var(j, c), d(kOutTilt, c));
    if (rel_row_[uj] >= 0)
      for (int c = 0; c < 7; ++c) put(rel_row_[uj], tr_.var(j, c), d(kOutRelRate, c));
    if (sun_row_[uj] >= 0) {
      for (int c = 0; c < 7; ++c) put(sun_row_[uj], tr_.var(j, c), -d(kOutSunRate, c));
      put(sun_row_[uj], tr_.var(j, kRho), 2.0 * x[tr_.var(j, kRho)]);
    }
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(final_row_ + r, tr_.var(P - 1, c), final_map_(r, c));
  for (std::size_t w = 0; w < window_coeffs_.size(); ++w)
    for (const auto& [col, c] : window_coeffs_[w]) put(window_row_ + static_cast<int>(w), col, c);
  for (int k = 0; k < control_rows_ / 6; ++k)
    for (int c = 0; c < 6; ++c) {
      const int r = control_row_ + 6 * k + c;
      put(r, tr_.var(2 * k, kUp + c), -1.0);
      put(r, tr_.var(2 * k + 1, kUp + c), 4.0);
      put(r, tr_.var(2 * k + 2, kUp + c), -1.0);
    }
}

bool AttitudeNlp::eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                             Number* values) {
  if (values == nullptr) {
    std::copy(jac_rows_.begin(), jac_rows_.end(), iRow);
    std::copy(jac_cols_.begin(), jac_cols_.end(), jCol);
    return true;
  }
  Index k = 0;
  jacobian(x, [&](int, int, double v) { values[k++] = v; });
  return k == nele;
}

bool AttitudeNlp::eval_h(Index, const Number* x, bool, Number, Index, const Number* lambda, bool, Index nele,
                         Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    std::copy(hess_rows_.begin(), hess_rows_.end(), iRow);
    std::copy(hess_cols_.begin(), hess_cols_.end(), jCol);
    return true;
  }
  const int P = tr_.points(), N = tr_.segments();
  const double h = tr_.h();
  Index k = 0;
  for (int j = 0; j < P; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    Eigen::Matrix<double, kPointOutputs, 1> mu = Eigen::Matrix<double, kPointOutputs, 1>::Zero();
    for (int i = 0; i < 7; ++i) {
      double m = 0.0;
      if (j % 2 == 1) {
        m += lambda[seg_row(j / 2, 1, i)] * (-4.0 * h / 6.0);
      } else {
        const int node = j / 2;
        if (node < N) m += lambda[seg_row(node, 0, i)] * (-h / 8.0) + lambda[seg_row(node, 1, i)] * (-h / 6.0);
        if (node > 0) m += lambda[seg_row(node - 1, 0, i)] * (h / 8.0) + lambda[seg_row(node - 1, 1, i)] * (-h / 6.0);
      }
      mu(i) = m;
    }
    if (tilt_row_[uj] >= 0) mu(kOutTilt) = lambda[tilt_row_[uj]];
    if (rel_row_[uj] >= 0) mu(kOutRelRate) = lambda[rel_row_[uj]];
    if (sun_row_[uj] >= 0) mu(kOutSunRate) = -lambda[sun_row_[uj]];
    const Eigen::Matrix<double, 7, 7> H = point_hessian(tr_, x, j, mu);
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c <= r; ++c) values[k++] = H(r, c);
    if (tr_.thermal()) values[k++] = sun_row_[uj] >= 0 ? 2.0 * lambda[sun_row_[uj]] : 0.0;
  }
  return k == nele;
}

void AttitudeNlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                                    const Number* z_U, Index m, const Number*, const Number* lambda, Number obj,
                                    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  outcome_.status = status;
  outcome_.objective_kg = obj;
  outcome_.iterations = last_iter_;
  outcome_.solution.x.assign(x, x + n);
  outcome_.solution.z_L.assign(z_L, z_L + n);
  outcome_.solution.z_U.assign(z_U, z_U + n);
  outcome_.solution.lambda.assign(lambda, lambda + m);
}

bool AttitudeNlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number,
                                        Number, Number, Number, Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  last_iter_ = iter;
  return !(cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) &&
         !(stop_ != nullptr && stop_->load(std::memory_order_relaxed));
}

}  // namespace gnc::planning::optimal
