// The constrained optimum's driver (optimum.hpp): column generation on the restricted LP, the Euclidean phase,
// purification and the altitude cutting planes, on the problem of optimum_problem.hpp and the solvers of
// optimum_solvers.hpp.
#include "rendezvous/optimum.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "rendezvous/optimum_altitude.hpp"
#include "rendezvous/optimum_problem.hpp"
#include "rendezvous/optimum_purify.hpp"
#include "rendezvous/optimum_solvers.hpp"

namespace gnc::rendezvous {
namespace {

using namespace detail;

constexpr double kPriceTolerance = 1e-7;
constexpr double kConicPriceTolerance = 1e-5;
constexpr int kMaxRounds = 300;
constexpr std::size_t kColumnsPerRound = 48;
constexpr std::size_t kPointsPerConicRound = 48;
constexpr int kMaxAltitudeRounds = 8;

// The restricted LP's columns, at most one per (point, direction).
class Columns {
 public:
  explicit Columns(const Problem& p) : p_(p) {}
  bool add(int j, const Eigen::VectorXd& u) {
    for (std::size_t c : at_[j]) {
      if (cols_[c].u.dot(u) > 1.0 - 1e-10) return false;
    }
    at_[j].push_back(cols_.size());
    cols_.push_back({j, u, p_.scaled.middleCols(Eigen::Index(j) * p_.comps, p_.comps) * u});
    return true;
  }
  // A coarse subset of the grid with ± each axis and, with several components, the ± diagonals of each pair.
  void add_initial(int initial_points) {
    const int stride = std::max(1, p_.points / std::max(1, initial_points));
    for (int j = 0; j < p_.points; j += stride) {
      for (int c = 0; c < p_.comps; ++c) {
        Eigen::VectorXd u = Eigen::VectorXd::Zero(p_.comps);
        u[c] = 1.0;
        add(j, u);
        add(j, -u);
        for (int d = c + 1; d < p_.comps; ++d) {
          for (double sign : {1.0, -1.0}) {
            Eigen::VectorXd w = Eigen::VectorXd::Zero(p_.comps);
            w[c] = std::sqrt(0.5);
            w[d] = sign * std::sqrt(0.5);
            add(j, w);
            add(j, -w);
          }
        }
      }
    }
  }
  const std::vector<Column>& all() const { return cols_; }

 private:
  const Problem& p_;
  std::vector<Column> cols_;
  std::map<int, std::vector<std::size_t>> at_;
};

std::string caps_text(const Problem& p) {
  return p.burn_cap < kIpoptInfinity || p.revolution_cap < kIpoptInfinity ? " within the caps" : "";
}

// Column generation: after each restricted LP, every grid point is priced with the duals — best direction
// u = A_jᵀ y / ‖A_jᵀ y‖, reduced cost 1 + μ_rev + π_j − ‖A_jᵀ y‖ — and the most negative are added, until none is
// negative. Then the LP's artificial variables tell whether the caps (first round) or the floor cannot be met.
// Returns the impulse per point, or nothing with `result` saying why.
std::optional<std::map<int, Eigen::VectorXd>> lp_phase(const Problem& p, Columns& cols, OptimumSolvers& solvers,
                                                       OptimumResult& result) {
  const double tolerance = p.comps == 1 ? kPriceTolerance : 1e-2;  // with N/W the conic phase finishes the support
  LpSolution lp;
  bool priced_out = false;
  for (int round = 0; round < kMaxRounds && !priced_out; ++round) {
    lp = solvers.restricted_lp(p, cols.all());
    result.solver_return = lp.solver_return;
    result.iterations += lp.iterations;
    ++result.rounds;
    if (!lp.ok) {
      result.status = OptimumStatus::solver_failed;
      return std::nullopt;
    }
    std::vector<double> reduced(std::size_t(p.points), 0.0);
    for (int j = 0; j < p.points; ++j) {
      double threshold = 1.0;
      if (const auto it = lp.point_cap_price.find(j); it != lp.point_cap_price.end()) threshold += it->second;
      if (const auto it = lp.rev_cap_price.find(p.revolution_index[std::size_t(j)]); it != lp.rev_cap_price.end()) {
        threshold += it->second;
      }
      reduced[std::size_t(j)] = threshold - price(p, j, lp.y, lp.lam_alt).norm();
    }
    std::size_t added = 0;
    for (const auto& [rc, j] : most_negative_local_minima(reduced, tolerance)) {
      if (added >= kColumnsPerRound) break;
      const Eigen::VectorXd g = price(p, j, lp.y, lp.lam_alt);
      if (cols.add(j, g / g.norm())) ++added;
    }
    priced_out = added == 0;
  }
  if (!priced_out) {
    result.status = OptimumStatus::column_generation_round_limit;
    return std::nullopt;
  }
  if (lp.eq_artificial_sum > 1e-6 * std::max(1.0, p.b_scaled.norm())) {
    // Without altitude rows (first round) the caps cannot be met; with them, the caps were met in the first
    // round, so it is the floor (with the caps, if any) that the equations cannot meet.
    result.status = p.alt_rows() == 0 ? OptimumStatus::infeasible_caps : OptimumStatus::infeasible_altitude;
    if (p.alt_rows() > 0) {
      result.detail = "no strategy on this grid" + caps_text(p) + " holds the floor and meets the equations: with the " +
                      "floor, B is missed by " + std::to_string(lp.eq_artificial.cwiseProduct(p.row_scale).norm()) +
                      " m/s (" + std::to_string(p.alt_rows()) + " altitude rows)";
    }
    return std::nullopt;
  }
  std::map<int, Eigen::VectorXd> per_point;  // columns at a common point add
  for (std::size_t i = 0; i < cols.all().size(); ++i) {
    const Column& col = cols.all()[i];
    auto [it, inserted] = per_point.try_emplace(col.point, Eigen::VectorXd::Zero(p.comps));
    static_cast<void>(inserted);
    it->second += lp.magnitude[Eigen::Index(i)] * col.u;
    result.interior_total_dv_mps += lp.magnitude[Eigen::Index(i)];
  }
  if (p.alt_rows() > 0) {
    // An altitude row's artificial variable is its shortfall (scaled): non-zero at the grid optimum, no strategy on
    // this grid, within the caps, holds the floor at that sample.
    Eigen::Index worst_row = 0;
    const double worst_art = lp.alt_artificial.maxCoeff(&worst_row);
    if (worst_art > 1e-6 * std::max(1.0, p.alt_bound)) {
      result.status = OptimumStatus::infeasible_altitude;
      const std::size_t wr = std::size_t(worst_row);
      const double short_m = worst_art * p.alt_scale[wr] / p.alt_mean_motion_rad_per_s;
      result.detail = "no strategy on this grid" + caps_text(p) + " holds the floor: " + std::to_string(short_m / 1e3) +
                      " km short" +
                      (p.alt_psi_end[wr] != p.alt_psi[wr]
                           ? " on average over the revolution psi = " + std::to_string(p.alt_psi[wr]) + " to " +
                                 std::to_string(p.alt_psi_end[wr]) + " rad"
                           : " at psi = " + std::to_string(p.alt_psi[wr]) + " rad");
      return std::nullopt;
    }
  }
  return per_point;
}

// Euclidean phase (N and/or W components): the exact problem on the LP's purified support, priced over the whole
// grid with its duals (a point enters when ‖A_jᵀ y‖ > 1 + μ_rev), until no point is missing. If it does not
// finish, the LP phase's strategy stands (feasible, exact norm, optimal over the directions generated so far).
std::map<int, Eigen::VectorXd> conic_phase(const Problem& p, const std::map<int, Eigen::VectorXd>& lp_impulses,
                                           OptimumSolvers& solvers, OptimumResult& result) {
  FixedDirections lp = fixed_directions(p, lp_impulses);
  if (lp.mag.size() > 0) purify(p, lp);
  std::vector<int> pts;
  std::vector<Eigen::VectorXd> start;
  for (std::size_t i = 0; i < lp.point.size(); ++i) {
    if (lp.mag[Eigen::Index(i)] > 0.0) {
      pts.push_back(lp.point[i]);
      start.push_back(lp.mag[Eigen::Index(i)] * lp.u[i]);
    }
  }
  bool priced_out = false;
  for (int round = 0; round < kMaxRounds && !priced_out; ++round) {
    const ConicSolution s = solvers.conic(p, pts, start);
    result.solver_return = s.solver_return;
    result.iterations += s.iterations;
    ++result.rounds;
    if (!s.ok) break;
    start = s.impulse;
    std::vector<char> in_support(std::size_t(p.points), 0);
    for (int j : pts) in_support[std::size_t(j)] = 1;
    std::vector<double> reduced(std::size_t(p.points), 0.0);
    for (int j = 0; j < p.points; ++j) {
      if (in_support[std::size_t(j)]) continue;
      double threshold = 1.0;
      if (const auto it = s.rev_cap_price.find(p.revolution_index[std::size_t(j)]); it != s.rev_cap_price.end()) {
        threshold += it->second;
      }
      reduced[std::size_t(j)] = threshold - price(p, j, s.y, s.lam_alt).norm();
    }
    auto candidates = most_negative_local_minima(reduced, kConicPriceTolerance);
    if (candidates.size() > kPointsPerConicRound) candidates.resize(kPointsPerConicRound);
    for (const auto& [rc, j] : candidates) {
      pts.push_back(j);
      start.push_back(Eigen::VectorXd::Zero(p.comps));
    }
    priced_out = candidates.empty();
  }
  std::map<int, Eigen::VectorXd> per_point;
  result.interior_total_dv_mps = 0.0;
  result.lp_directions_only = !priced_out;
  if (priced_out) {
    for (std::size_t q = 0; q < pts.size(); ++q) {
      per_point[pts[q]] = start[q];
      result.interior_total_dv_mps += start[q].norm();
    }
  } else {
    for (std::size_t i = 0; i < lp.point.size(); ++i) {
      if (lp.mag[Eigen::Index(i)] > 0.0) per_point[lp.point[i]] = lp.mag[Eigen::Index(i)] * lp.u[i];
      result.interior_total_dv_mps += lp.mag[Eigen::Index(i)];
    }
  }
  return per_point;
}

// The purified strategy on the grid, checked: burns within their cap (purification clips them), revolution totals
// within the solver's tolerance (≪ 1e-6 of a cap), the equations to 1e-6 relative. Anything beyond is a failure,
// never a strategy.
void finish(const LinearModel& model, const DeviationVector& b, const std::vector<GridPoint>& grid, const Problem& p,
            const FixedDirections& f, const OptimumOptions& options, OptimumResult& result) {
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
  for (const auto& [rev, total] : rev_totals) result.max_revolution_total_mps = std::max(result.max_revolution_total_mps, total);
  result.caps_respected =
      (!options.cap_per_burn_mps || result.max_burn_mps <= *options.cap_per_burn_mps * (1.0 + 1e-6)) &&
      (!options.cap_per_revolution_mps ||
       result.max_revolution_total_mps <= *options.cap_per_revolution_mps * (1.0 + 1e-6));
  const bool equations_met = result.residual.relative <= 1e-6;
  result.status = !result.caps_respected ? OptimumStatus::caps_violated
                  : !equations_met       ? OptimumStatus::equations_not_met
                                         : OptimumStatus::solved;
  result.solved = result.status == OptimumStatus::solved;
  if (!result.solved) {
    result.strategy = Strategy{};
    result.residual = EquationResidual{};
  }
}

}  // namespace

const char* to_string(OptimumStatus s) {
  switch (s) {
    case OptimumStatus::solved: return "Solved";
    case OptimumStatus::infeasible_caps: return "Infeasible_Caps";
    case OptimumStatus::infeasible_altitude: return "Infeasible_Altitude";
    case OptimumStatus::column_generation_round_limit: return "Column_Generation_Round_Limit";
    case OptimumStatus::altitude_round_limit: return "Altitude_Round_Limit";
    case OptimumStatus::solver_failed: return "Solver_Failed";
    case OptimumStatus::caps_violated: return "Caps_Violated";
    case OptimumStatus::equations_not_met: return "Equations_Not_Met";
  }
  return "Unknown";
}

OptimumResult constrained_optimum(const LinearModel& model, const std::vector<GridPoint>& grid_in,
                                  const DeviationVector& b, const OptimumOptions& options) {
  std::vector<GridPoint> grid;
  Problem p = make_problem(model, grid_in, b, options, grid);
  OptimumResult result;
  result.grid_points = grid.size();
  AltitudeSamples samples;
  if (options.altitude_floor) {
    double start_altitude_m = 0.0;
    if (auto why = altitude_samples(model, b, p, *options.altitude_floor, samples, start_altitude_m)) {
      result.status = OptimumStatus::infeasible_altitude;
      result.min_linear_altitude_m = start_altitude_m;
      result.detail = *why;
      return result;
    }
    p.alt_bound = samples.bound;
    p.alt_mean_motion_rad_per_s = samples.mean_motion_rad_per_s;
  }
  Columns cols(p);
  cols.add_initial(options.initial_points);
  OptimumSolvers solvers(options);
  FixedDirections f;
  std::set<std::size_t> windows_added;  // first samples of the averaged altitude rows
  for (int alt_round = 0;; ++alt_round) {
    result.altitude_rounds = alt_round + 1;
    std::optional<std::map<int, Eigen::VectorXd>> impulses = lp_phase(p, cols, solvers, result);
    if (!impulses) return result;
    if (p.comps > 1) impulses = conic_phase(p, *impulses, solvers, result);
    f = fixed_directions(p, *impulses);
    if (f.mag.size() > 0) purify(p, f);
    if (!options.altitude_floor) break;
    // The strategy at every sample: its dips below the floor become rows (cutting planes) of the next round.
    const AltitudeCheck check = check_altitude(p, samples, *options.altitude_floor, f);
    result.min_linear_altitude_m = check.min_linear_altitude_m;
    if (check.cuts.empty()) break;
    if (alt_round + 1 >= kMaxAltitudeRounds) {
      result.status = OptimumStatus::altitude_round_limit;
      result.detail = "the altitude rows did not converge in " + std::to_string(kMaxAltitudeRounds) +
                      " rounds (lowest linear altitude " + std::to_string(*result.min_linear_altitude_m / 1e3) +
                      " km after " + std::to_string(p.alt_rows()) + " rows)";
      return result;
    }
    const int added = add_altitude_rows(p, samples, check, windows_added);
    result.altitude_rows = p.alt_rows();
    if (added == 0) break;  // violated rows already present: the solver's tolerance, reported
  }
  finish(model, b, grid, p, f, options, result);
  return result;
}

}  // namespace gnc::rendezvous
