#include "rendezvous/finite_burn.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace gnc::rendezvous {
namespace {

constexpr int kSimpsonIntervals = 64;  // arcs ≤ ~2 rad of sines and cosines: quadrature error < 1e-9 relative
constexpr int kMaxIterations = 30;
constexpr double kSettledRelative = 1e-10;  // of |B| on every row: above the rounding of its ~3ψT terms (1e-11)
constexpr double kSettledStepMps = 1e-9;
constexpr int kMaxHalvings = 30;
constexpr double kHeldFraction = 1e-3;

std::string fixed1(double v) {
  const long tenths = std::lround(v * 10.0);
  return std::to_string(tenths / 10) + "." + std::to_string(std::abs(tenths % 10));
}

// The unknowns of a re-solve: each burn's non-zero components.
struct Unknown {
  std::size_t burn;
  Axis axis;
};

std::vector<Unknown> unknowns_of(const Strategy& s) {
  std::vector<Unknown> out;
  for (std::size_t i = 0; i < s.maneuvers.size(); ++i) {
    for (Axis axis : {Axis::tangential, Axis::radial, Axis::lateral}) {
      if (s.maneuvers[i].component(axis) != 0.0) out.push_back({i, axis});
    }
  }
  return out;
}

Strategy with_unknowns(Strategy s, const std::vector<Unknown>& unknowns, const Eigen::VectorXd& x) {
  for (auto& m : s.maneuvers) m.t_mps = m.n_mps = m.w_mps = 0.0;
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    Maneuver& m = s.maneuvers[unknowns[k].burn];
    const double v = x[Eigen::Index(k)];
    switch (unknowns[k].axis) {
      case Axis::tangential: m.t_mps = v; break;
      case Axis::radial: m.n_mps = v; break;
      case Axis::lateral: m.w_mps = v; break;
    }
  }
  return s;
}

// The burns' arcs and masses, without the overlap check.
std::vector<FiniteBurn> arcs_of(const Strategy& strategy, const Vehicle& vehicle, double n) {
  std::vector<FiniteBurn> burns;
  double mass = vehicle.mass_kg;
  for (std::size_t i = 0; i < strategy.maneuvers.size(); ++i) {
    const Maneuver& m = strategy.maneuvers[i];
    FiniteBurn b;
    b.psi_rad = m.psi_rad;
    b.dv_tnw_mps = Eigen::Vector3d(m.t_mps, m.n_mps, m.w_mps);
    b.dv_mps = m.dv_mps();
    b.mass_before_kg = mass;
    const double spent = propellant_for_kg(vehicle, mass, b.dv_mps);
    if (spent >= mass) {
      throw std::invalid_argument("finite burns: burn " + std::to_string(i + 1) + " would spend the vehicle's whole mass");
    }
    mass -= spent;
    b.mass_after_kg = mass;
    b.duration_s = spent / vehicle.mass_flow_kg_per_s();
    const double half_arc = 0.5 * n * b.duration_s;
    b.start_psi_rad = m.psi_rad + half_arc;
    b.end_psi_rad = m.psi_rad - half_arc;
    if (b.end_psi_rad < 0.0) {
      b.ends_at_rendezvous = true;
      b.start_psi_rad -= b.end_psi_rad;
      b.end_psi_rad = 0.0;
    }
    burns.push_back(b);
  }
  return burns;
}

// Index of the first burn that overlaps the next one, or −1.
int first_overlap(const std::vector<FiniteBurn>& burns) {
  for (std::size_t i = 1; i < burns.size(); ++i) {
    if (burns[i - 1].end_psi_rad < burns[i].start_psi_rad) return int(i - 1);
  }
  return -1;
}

void check_inputs(const Strategy& strategy, const Vehicle& vehicle, double n) {
  validate_vehicle(vehicle);
  validate_strategy(strategy);
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("finite burns: mean motion must be > 0");
}

}  // namespace

std::vector<FiniteBurn> burn_schedule(const Strategy& strategy_in, const Vehicle& vehicle, double n) {
  check_inputs(strategy_in, vehicle, n);
  const std::vector<FiniteBurn> burns = arcs_of(normalized(strategy_in), vehicle, n);
  if (const int i = first_overlap(burns); i >= 0) {
    const FiniteBurn& a = burns[std::size_t(i)];
    const FiniteBurn& b = burns[std::size_t(i) + 1];
    throw std::invalid_argument("finite burns: burns " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
                                " overlap: burn " + std::to_string(i + 1) + " lasts " + fixed1(a.duration_s) +
                                " s to psi " + std::to_string(a.end_psi_rad) + " rad, burn " + std::to_string(i + 2) +
                                " would start at psi " + std::to_string(b.start_psi_rad) + " rad");
  }
  return burns;
}

MergedImpulses merge_overlapping_impulses(const Strategy& strategy_in, const Vehicle& vehicle, double n) {
  check_inputs(strategy_in, vehicle, n);
  MergedImpulses out;
  const Strategy strategy = normalized(strategy_in);
  for (std::size_t i = 0; i < strategy.maneuvers.size(); ++i) {
    if (strategy.maneuvers[i].dv_mps() == 0.0) continue;  // no burn
    out.strategy.maneuvers.push_back(strategy.maneuvers[i]);
    out.sources.push_back({int(i)});
  }
  for (int i; (i = first_overlap(arcs_of(out.strategy, vehicle, n))) >= 0;) {
    auto& ms = out.strategy.maneuvers;
    Maneuver& a = ms[std::size_t(i)];
    const Maneuver& b = ms[std::size_t(i) + 1];
    a.psi_rad = (a.dv_mps() * a.psi_rad + b.dv_mps() * b.psi_rad) / (a.dv_mps() + b.dv_mps());
    a.t_mps += b.t_mps;
    a.n_mps += b.n_mps;
    a.w_mps += b.w_mps;
    ms.erase(ms.begin() + i + 1);
    auto& from = out.sources[std::size_t(i)];
    from.insert(from.end(), out.sources[std::size_t(i) + 1].begin(), out.sources[std::size_t(i) + 1].end());
    out.sources.erase(out.sources.begin() + i + 1);
  }
  return out;
}

InfluenceColumn finite_influence(const LinearModel& model, Axis axis, const FiniteBurn& burn, const Vehicle& vehicle,
                                 double n) {
  if (burn.duration_s <= 0.0) return model.influence(axis, burn.psi_rad);
  // Simpson over s ∈ [0, τ] from ignition: weight a(s) / Δv with a = F / (m₀ − ṁ s), ψ(s) = ψ_start − n s.
  const double tau = burn.duration_s;
  const double h = tau / kSimpsonIntervals;
  InfluenceColumn sum = InfluenceColumn::Zero();
  double weight_sum = 0.0;
  for (int k = 0; k <= kSimpsonIntervals; ++k) {
    const double s = k * h;
    const double a = vehicle.thrust_n / (burn.mass_before_kg - vehicle.mass_flow_kg_per_s() * s);
    const double w = (k == 0 || k == kSimpsonIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    const double psi = std::max(0.0, burn.start_psi_rad - n * s);
    sum += w * a * model.influence(axis, psi);
    weight_sum += w * a;
  }
  return sum / weight_sum;
}

EquationResidual finite_residual(const LinearModel& model, const std::vector<FiniteBurn>& burns,
                                 const DeviationVector& b, const Vehicle& vehicle, double n) {
  validate_deviation(b);
  InfluenceColumn produced = InfluenceColumn::Zero();
  for (const auto& burn : burns) {
    for (Axis axis : {Axis::tangential, Axis::radial, Axis::lateral}) {
      const double v = burn.dv_tnw_mps[int(axis)];
      if (v != 0.0) produced += v * finite_influence(model, axis, burn, vehicle, n);
    }
  }
  EquationResidual r;
  r.rows_mps = produced.head(b.size()) - b;
  r.max_abs_mps = r.rows_mps.cwiseAbs().maxCoeff();
  r.relative = b.norm() > 0.0 ? r.rows_mps.norm() / b.norm() : r.rows_mps.norm();
  return r;
}

FiniteBurnPlan plan_finite_burns(const LinearModel& model, const Strategy& impulsive_in, const DeviationVector& b,
                                 const Vehicle& vehicle, double n) {
  validate_deviation(b);
  FiniteBurnPlan plan;
  plan.impulsive = normalized(impulsive_in);
  MergedImpulses merged = merge_overlapping_impulses(plan.impulsive, vehicle, n);
  if (merged.strategy.maneuvers.empty()) throw std::invalid_argument("finite burns: the strategy has no burn");
  plan.merged = std::move(merged.strategy);
  plan.sources = std::move(merged.sources);
  plan.impulsive_burns = burn_schedule(plan.merged, vehicle, n);
  plan.impulsive_residual = finite_residual(model, plan.impulsive_burns, b, vehicle, n);

  const std::vector<Unknown> unknowns = unknowns_of(plan.merged);
  const int rows = int(b.size());
  Eigen::VectorXd x_impulsive(Eigen::Index(unknowns.size()));
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    x_impulsive[Eigen::Index(k)] = plan.merged.maneuvers[unknowns[k].burn].component(unknowns[k].axis);
  }
  // Gauss-Newton on g(X) = Ā(X) X = B from the impulses. The arcs follow the Δv, so g is not linear; its Jacobian by
  // forward differences.
  // g(X) − B, or nothing where the burns cannot be flown (they overlap or spend the whole mass).
  const auto produced = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    try {
      return finite_residual(model, burn_schedule(with_unknowns(plan.merged, unknowns, x), vehicle, n), b, vehicle, n)
          .rows_mps;
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  };
  Eigen::VectorXd x = x_impulsive;
  Eigen::VectorXd r = *produced(x);  // the merged impulses fly (burn_schedule above)
  // Minimum-norm steps: the least change when the burns outnumber the rows. Components far below the largest burn
  // (an interior-point optimum's residue) are held: free, a near-zero burn could absorb any correction.
  const double largest = x_impulsive.cwiseAbs().maxCoeff();
  const Eigen::VectorXd scale = x_impulsive.unaryExpr([&](double v) { return std::abs(v) < kHeldFraction * largest ? 0.0 : 1.0; });
  const double tolerance = kSettledRelative * std::max(1.0, b.norm());
  for (plan.iterations = 0; r.cwiseAbs().maxCoeff() > tolerance; ++plan.iterations) {
    if (plan.iterations == kMaxIterations) {
      throw std::invalid_argument("finite burns: the burns did not converge on the equations in " +
                                  std::to_string(kMaxIterations) + " Gauss-Newton steps");
    }
    Eigen::MatrixXd jacobian(rows, x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      Eigen::VectorXd xk = x;
      const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
      xk[k] -= std::copysign(h, x[k]);  // towards zero: a shorter burn flies if this one does
      const auto rk = produced(xk);
      if (!rk) throw std::invalid_argument("finite burns: no flyable burns near the re-solve's iterate");
      jacobian.col(k) = (*rk - r) / (xk[k] - x[k]);
    }
    Eigen::VectorXd step =
        scale.asDiagonal() * (jacobian * scale.asDiagonal()).completeOrthogonalDecomposition().solve(r);
    // Backtrack while the step does not reduce the residual (a burn's duration has a kink where its Δv changes sign)
    // or leads to burns that cannot be flown.
    Eigen::VectorXd x_next = x - step;
    std::optional<Eigen::VectorXd> r_next = produced(x_next);
    for (int halvings = 0; (!r_next || r_next->norm() >= r.norm()) && halvings < kMaxHalvings; ++halvings) {
      step *= 0.5;
      x_next = x - step;
      r_next = produced(x_next);
    }
    if (!r_next || r_next->norm() >= r.norm()) break;  // no descent left: the least-squares point of these burns
    x = x_next;
    r = *r_next;
    if (step.cwiseAbs().maxCoeff() < kSettledStepMps) break;  // fewer burns than rows: the least-squares point
  }
  plan.corrected = with_unknowns(plan.merged, unknowns, x);
  plan.burns = burn_schedule(plan.corrected, vehicle, n);
  plan.residual = finite_residual(model, plan.burns, b, vehicle, n);
  plan.solved = plan.residual.max_abs_mps <= tolerance;
  return plan;
}

}  // namespace gnc::rendezvous
