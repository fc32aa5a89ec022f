#include "rendezvous/optimum_problem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "rendezvous/bounds.hpp"

namespace gnc::rendezvous::detail {
namespace {

constexpr std::array<Axis, 3> kAxes{Axis::tangential, Axis::radial, Axis::lateral};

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

}  // namespace

void Problem::add_row(double psi_first, double psi_last, Eigen::VectorXd g, double rhs) {
  alt_psi.push_back(psi_first);
  alt_psi_end.push_back(psi_last);
  alt_scale.push_back(std::max(1e-12, g.cwiseAbs().maxCoeff()));
  alt_g.push_back(std::move(g));
  alt_h.push_back(rhs);
}

// Row of one sample: Σ_{ψ_j ≥ ψ_s} −A₁(ψ_j − ψ_s) Δv_j ≤ rhs.
void Problem::add_altitude_row(double psi_s, double rhs) {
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

// Mean of the sample rows of samples [first, last]: see the declaration.
void Problem::add_window_row(const std::vector<double>& sample_psi, std::size_t first, std::size_t last, double rhs) {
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

Problem make_problem(const LinearModel& model, const std::vector<GridPoint>& grid_in, const DeviationVector& b,
                     const OptimumOptions& options, std::vector<GridPoint>& grid) {
  validate_deviation(b);
  if (grid_in.empty()) throw std::invalid_argument("constrained optimum: empty grid");
  for (const auto& g : grid_in) validate_psi(g.psi_rad, "grid point");
  grid = distinct_times(grid_in);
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
  return p;
}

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

Eigen::VectorXd price(const Problem& p, int j, const Eigen::VectorXd& y, const Eigen::VectorXd& lam_alt) {
  Eigen::VectorXd g = p.scaled.middleCols(Eigen::Index(j) * p.comps, p.comps).transpose() * y;
  for (int r = 0; r < p.alt_rows(); ++r) {
    if (lam_alt[r] > 0.0) g -= lam_alt[r] * p.alt_coef(r, j);
  }
  return g;
}

}  // namespace gnc::rendezvous::detail
