#include "rendezvous/search.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gnc::rendezvous {
namespace {

constexpr std::array<Axis, 3> kAxes{Axis::tangential, Axis::radial, Axis::lateral};

template <int N>
SearchResult search_impl(const LinearModel& model, const std::vector<SearchWindow>& windows,
                         const DeviationVector& b) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  const std::size_t w = windows.size();
  // Columns of every candidate of every window (N × components per candidate), and their norms.
  std::vector<std::vector<Eigen::Matrix<double, N, Eigen::Dynamic>>> cols(w);
  std::vector<int> first_col(w);
  int next = 0;
  for (std::size_t i = 0; i < w; ++i) {
    first_col[i] = next;
    const int k = windows[i].components.count();
    next += k;
    for (double psi : windows[i].psi_candidates_rad) {
      Eigen::Matrix<double, N, Eigen::Dynamic> c(N, k);
      int j = 0;
      for (Axis axis : kAxes) {
        if (windows[i].components.has(axis)) c.col(j++) = model.influence(axis, psi).template head<N>();
      }
      cols[i].push_back(c);
    }
  }
  const Vec bn = b.head<N>();
  std::vector<std::size_t> idx(w, 0);
  SearchResult result;
  double best_f = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> best_idx;
  Mat a;
  for (;;) {
    for (std::size_t i = 0; i < w; ++i) a.middleCols(first_col[i], cols[i][idx[i]].cols()) = cols[i][idx[i]];
    ++result.combinations_evaluated;
    const Eigen::PartialPivLU<Mat> lu(a);
    double hadamard = 1.0;
    for (int j = 0; j < N; ++j) hadamard *= a.col(j).norm();
    if (!(std::abs(lu.determinant()) > 1e-10 * hadamard)) {
      ++result.combinations_singular;
    } else {
      const Vec x = lu.solve(bn);
      // F with impulses at a common ψ merged (windows may overlap).
      std::array<double, N> psi{};
      double f = 0.0;
      std::size_t distinct = 0;
      std::array<std::array<double, 3>, N> merged{};
      for (std::size_t i = 0; i < w; ++i) {
        const double p = windows[i].psi_candidates_rad[idx[i]];
        std::array<double, 3> v{0.0, 0.0, 0.0};
        int j = first_col[i];
        for (std::size_t ax = 0; ax < 3; ++ax) {
          if (windows[i].components.has(kAxes[ax])) v[ax] = x[j++];
        }
        std::size_t slot = distinct;
        for (std::size_t d = 0; d < distinct; ++d) {
          if (psi[d] == p) slot = d;
        }
        if (slot == distinct) {
          psi[distinct] = p;
          merged[distinct] = v;
          ++distinct;
        } else {
          for (std::size_t ax = 0; ax < 3; ++ax) merged[slot][ax] += v[ax];
        }
      }
      for (std::size_t d = 0; d < distinct; ++d) {
        f += std::sqrt(merged[d][0] * merged[d][0] + merged[d][1] * merged[d][1] + merged[d][2] * merged[d][2]);
      }
      if (std::isfinite(f) && f < best_f) {
        best_f = f;
        best_idx = idx;
      }
    }
    // Odometer over the windows.
    std::size_t i = 0;
    while (i < w && ++idx[i] == windows[i].psi_candidates_rad.size()) idx[i++] = 0;
    if (i == w) break;
  }
  if (best_idx.empty()) throw std::invalid_argument("search: every combination of points gives a singular system");
  for (std::size_t i = 0; i < w; ++i) {
    result.best_points.push_back({windows[i].psi_candidates_rad[best_idx[i]], windows[i].components});
  }
  result.best = solve_strategy(model, result.best_points, b);
  return result;
}

}  // namespace

SearchResult search_min_total_dv(const LinearModel& model, const std::vector<SearchWindow>& windows,
                                 const DeviationVector& b, std::uint64_t max_combinations) {
  validate_deviation(b);
  if (windows.empty()) throw std::invalid_argument("search: no windows given");
  int unknowns = 0;
  double combos = 1.0;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const auto what = "search window " + std::to_string(i + 1);
    if (windows[i].psi_candidates_rad.empty()) throw std::invalid_argument(what + " has no candidate points");
    if (windows[i].components.count() == 0) throw std::invalid_argument(what + " has no components");
    if (windows[i].components.lateral && b.size() == kCoplanarRows) {
      throw std::invalid_argument(what + " has a lateral (W) component but B has only the 4 in-plane rows");
    }
    for (double psi : windows[i].psi_candidates_rad) validate_psi(psi, what);
    unknowns += windows[i].components.count();
    combos *= double(windows[i].psi_candidates_rad.size());
  }
  if (unknowns != int(b.size())) {
    throw std::invalid_argument("search: the windows carry " + std::to_string(unknowns) + " unknown components but B has " +
                                std::to_string(b.size()) + " rows (the search solves square systems)");
  }
  if (combos > double(max_combinations)) {
    throw std::invalid_argument("search: " + std::to_string(static_cast<unsigned long long>(combos)) +
                                " combinations exceed the limit of " + std::to_string(max_combinations) +
                                " (narrow the windows or coarsen the grid)");
  }
  if (b.size() == kCoplanarRows) return search_impl<kCoplanarRows>(model, windows, b);
  return search_impl<kAllRows>(model, windows, b);
}

}  // namespace gnc::rendezvous
