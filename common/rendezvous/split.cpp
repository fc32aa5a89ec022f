#include "rendezvous/split.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gnc::rendezvous {
namespace {

constexpr double kSamePoint = 1e-9;

double dv_at(const Strategy& s, double psi) {
  for (const auto& m : s.maneuvers) {
    if (std::abs(m.psi_rad - psi) < kSamePoint) return m.dv_mps();
  }
  return 0.0;
}

}  // namespace

Eigen::VectorXd weight_diagonal(WeightForm form, double alpha, int rows) {
  if (!std::isfinite(alpha) || alpha < 0.0 || alpha > 1.0) {
    throw std::invalid_argument("split: alpha must be within [0, 1]");
  }
  if (rows != kCoplanarRows && rows != kAllRows) throw std::invalid_argument("split: B must have 4 or 6 rows");
  Eigen::VectorXd pi = Eigen::VectorXd::Constant(rows, alpha);
  if (form == WeightForm::lateral_in_first) {
    if (rows != kAllRows) throw std::invalid_argument("split: weight form (16) needs a 6-row (non-coplanar) B");
    pi[4] = 1.0;
    pi[5] = 1.0;
  }
  return pi;
}

SplitLayouts seed_split_layouts(const std::vector<ApplicationPoint>& reference, double offset_rad) {
  if (reference.size() < 2) throw std::invalid_argument("split: the reference needs at least two points");
  if (!std::isfinite(offset_rad) || offset_rad == 0.0) throw std::invalid_argument("split: offset must be non-zero");
  for (const auto& p : reference) validate_psi(p.psi_rad, "split reference point");
  std::vector<ApplicationPoint> ref = reference;
  std::stable_sort(ref.begin(), ref.end(),
                   [](const ApplicationPoint& a, const ApplicationPoint& b) { return a.psi_rad > b.psi_rad; });
  SplitLayouts out;
  out.first = ref;
  out.second = ref;
  const double split_psi = ref.front().psi_rad + offset_rad;
  if (split_psi < 0.0) {
    throw std::invalid_argument("split: the second part of the first burn would fall after rendezvous (psi < 0)");
  }
  for (std::size_t i = 1; i < ref.size(); ++i) {
    if (std::abs(ref[i].psi_rad - split_psi) < kSamePoint) {
      throw std::invalid_argument("split: the second part of the first burn coincides with reference point " +
                                  std::to_string(i + 1));
    }
  }
  out.second.front().psi_rad = split_psi;
  // Lateral components of points 2.. move to the points without lateral components (eq. 13).
  std::vector<std::size_t> lateral_from;
  std::vector<std::size_t> free_to;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    (ref[i].components.lateral ? lateral_from : free_to).push_back(i);
  }
  const std::size_t moves = std::min(lateral_from.size(), free_to.size());
  for (std::size_t k = 0; k < moves; ++k) {
    out.second[lateral_from[k]].components.lateral = false;
    out.second[free_to[k]].components.lateral = true;
  }
  return out;
}

SplitResult solve_split(const LinearModel& model, const SplitLayouts& layouts, const Eigen::VectorXd& weights,
                        const DeviationVector& b) {
  validate_deviation(b);
  if (weights.size() != b.size()) throw std::invalid_argument("split: weight matrix size differs from B");
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0 || weights[i] > 1.0) {
      throw std::invalid_argument("split: weights must be within [0, 1]");
    }
  }
  if (layouts.first.empty() || layouts.second.empty()) throw std::invalid_argument("split: empty layout");
  SplitResult r;
  r.weights = weights;
  const DeviationVector b1 = weights.cwiseProduct(b);
  const DeviationVector b2 = b - b1;
  r.first_subsystem = solve_strategy(model, layouts.first, b1);
  r.second_subsystem = solve_strategy(model, layouts.second, b2);
  Strategy all = r.first_subsystem.strategy;
  all.maneuvers.insert(all.maneuvers.end(), r.second_subsystem.strategy.maneuvers.begin(),
                       r.second_subsystem.strategy.maneuvers.end());
  r.strategy = normalized(std::move(all), kSamePoint);
  r.residual = model.residual(r.strategy, b);
  // The first burn's point is the layout-1 point absent from layout 2, the split point the converse.
  auto only_in = [](const std::vector<ApplicationPoint>& v, const std::vector<ApplicationPoint>& other) {
    double best = -1.0;
    for (const auto& a : v) {
      const bool shared = std::any_of(other.begin(), other.end(), [&](const ApplicationPoint& o) {
        return std::abs(o.psi_rad - a.psi_rad) < kSamePoint;
      });
      if (!shared) best = std::max(best, a.psi_rad);
    }
    return best;
  };
  r.first_psi_rad = only_in(layouts.first, layouts.second);
  r.second_psi_rad = only_in(layouts.second, layouts.first);
  r.first_part_mps = dv_at(r.strategy, r.first_psi_rad);
  r.second_part_mps = dv_at(r.strategy, r.second_psi_rad);
  return r;
}

SplitResult split_first_maneuver(const LinearModel& model, const std::vector<ApplicationPoint>& reference,
                                 const DeviationVector& b, const SplitOptions& options) {
  validate_deviation(b);
  const auto weights = weight_diagonal(options.form, options.alpha, int(b.size()));
  return solve_split(model, seed_split_layouts(reference, options.offset_rad), weights, b);
}

std::vector<AlphaSweepPoint> alpha_sweep(const LinearModel& model, const std::vector<ApplicationPoint>& reference,
                                         const DeviationVector& b, WeightForm form, const std::vector<double>& alphas,
                                         double offset_rad) {
  if (alphas.empty()) throw std::invalid_argument("alpha sweep: no alpha values");
  const auto layouts = seed_split_layouts(reference, offset_rad);
  std::vector<AlphaSweepPoint> out;
  out.reserve(alphas.size());
  for (double alpha : alphas) {
    const auto r = solve_split(model, layouts, weight_diagonal(form, alpha, int(b.size())), b);
    out.push_back({alpha, r.first_part_mps, r.second_part_mps, r.strategy.total_dv_mps()});
  }
  return out;
}

}  // namespace gnc::rendezvous
