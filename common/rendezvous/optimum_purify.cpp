#include "rendezvous/optimum_purify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gnc::rendezvous::detail {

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

}  // namespace gnc::rendezvous::detail
