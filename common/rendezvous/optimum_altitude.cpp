#include "rendezvous/optimum_altitude.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gnc::rendezvous {
namespace detail {

std::optional<std::string> altitude_samples(const LinearModel& model, const DeviationVector& b, const Problem& p,
                                            const AltitudeFloor& floor, AltitudeSamples& out,
                                            double& start_altitude_m) {
  const AltitudeFloor& fl = floor;
  if (!std::isfinite(fl.min_altitude_m) || !std::isfinite(fl.reference_altitude_m) ||
      !(std::isfinite(fl.mean_motion_rad_per_s) && fl.mean_motion_rad_per_s > 0.0)) {
    throw std::invalid_argument("constrained optimum: altitude floor values must be finite, n positive");
  }
  if (fl.min_altitude_m >= fl.reference_altitude_m) {
    throw std::invalid_argument("constrained optimum: the minimum altitude (" + std::to_string(fl.min_altitude_m / 1e3) +
                                " km) must be below the reference orbit's altitude (" +
                                std::to_string(fl.reference_altitude_m / 1e3) + " km)");
  }
  out.bound = fl.mean_motion_rad_per_s * (fl.reference_altitude_m - fl.min_altitude_m);
  out.mean_motion_rad_per_s = fl.mean_motion_rad_per_s;
  // At the grid's first point the position does not depend on the strategy (an impulse changes the velocity, not
  // the position): the chaser's altitude there is h_ref − free₁(ψ₀)/n whatever the impulses. Below the floor, no
  // strategy on this grid can hold it — reported at once, without any LP.
  start_altitude_m = fl.reference_altitude_m - model.free_drift_deviation(b, p.psi.front())[0] / fl.mean_motion_rad_per_s;
  if (start_altitude_m < fl.min_altitude_m - kAltitudeToleranceM) {
    return "the chaser is at " + std::to_string(start_altitude_m / 1e3) + " km at the grid's first point (psi = " +
           std::to_string(p.psi.front()) + " rad), below the " + std::to_string(fl.min_altitude_m / 1e3) +
           " km floor whatever the impulses";
  }
  for (double psi_s = p.psi.front() - kAltitudeSampleStepRad; psi_s > 0.0; psi_s -= kAltitudeSampleStepRad) {
    out.psi.push_back(psi_s);
    out.free.push_back(model.free_drift_deviation(b, psi_s)[0]);
  }
  return std::nullopt;
}

AltitudeCheck check_altitude(const Problem& p, const AltitudeSamples& samples, const AltitudeFloor& floor,
                             const FixedDirections& f) {
  const std::vector<double>& sample_psi = samples.psi;
  const std::vector<double>& sample_free = samples.free;
  const double alt_bound = samples.bound;
  AltitudeCheck out;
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
  const double fl_n = floor.mean_motion_rad_per_s;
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
  out.min_linear_altitude_m = floor.min_altitude_m - worst / fl_n;
  out.cuts = std::move(cuts);
  out.excess = std::move(excess);
  return out;
}

int add_altitude_rows(Problem& p, const AltitudeSamples& samples, const AltitudeCheck& check,
                      std::set<std::size_t>& windows_added) {
  const std::vector<double>& sample_psi = samples.psi;
  const std::vector<double>& sample_free = samples.free;
  const std::vector<double>& excess = check.excess;
  const double alt_bound = samples.bound;
  const double tol_excess = samples.mean_motion_rad_per_s * kAltitudeToleranceM;
  const int rows_before = p.alt_rows();
  for (int s : check.cuts) {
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
  return p.alt_rows() - rows_before;
}

}  // namespace detail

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
