#include "rendezvous/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "rendezvous/flight.hpp"

namespace gnc::rendezvous {
namespace {

using Vec3 = Eigen::Vector3d;

// The remaining burns: their points and Δv (T, N, W), re-scheduled from the current mass.
struct Remaining {
  std::vector<double> psi_rad;
  std::vector<Vec3> dv_tnw_mps;
};

std::vector<FiniteBurn> schedule(const Remaining& r, const Vehicle& vehicle, double mass_kg, double n) {
  Strategy s;
  for (std::size_t i = 0; i < r.psi_rad.size(); ++i) {
    s.maneuvers.push_back({r.psi_rad[i], r.dv_tnw_mps[i].x(), r.dv_tnw_mps[i].y(), r.dv_tnw_mps[i].z()});
  }
  Vehicle now = vehicle;
  now.mass_kg = mass_kg;
  return burn_schedule(s, now, n);
}

// Ignites `burn` (centred on its point, or ending at rendezvous) and flies it. A re-solved burn that grew into the
// previous one ignites at its cut-off instead (the engine is free then). Only the first burn of the flight may
// ignite before now: the initial orbit is defined on both sides of its point.
double fly_burn(detail::Flight& flight, const FiniteBurn& burn, const Vehicle& vehicle, double& mass_kg,
                bool may_start_earlier) {
  double ignition = burn.ends_at_rendezvous ? -burn.duration_s : flight.time_of(burn.psi_rad) - 0.5 * burn.duration_s;
  if (!may_start_earlier) ignition = std::max(ignition, flight.now_s());
  flight.coast_to(ignition);
  const Vec3 direction = burn.dv_mps > 0.0 ? Vec3(burn.dv_tnw_mps / burn.dv_mps) : Vec3::Zero();
  return flight.burn(direction, burn.duration_s, vehicle, mass_kg);
}

double largest(const DeviationVector& d) { return d.cwiseAbs().maxCoeff(); }

// The re-solve at one epoch: predictor plus Newton steps through the linear columns.
class Resolver {
 public:
  Resolver(const detail::Flight& flight, const Vehicle& vehicle, const LinearModel& model, double n, int rows,
           double mass_kg, bool first_of_flight, const RetargetOptions& options)
      : flight_(flight), vehicle_(vehicle), model_(model), n_(n), rows_(rows), mass_kg_(mass_kg),
        first_of_flight_(first_of_flight), options_(options) {
    if (options.predictor == RetargetPredictor::linear) b_remaining_ = deviation_at_rendezvous_of_now();
  }

  // The deviation the remaining burns leave at rendezvous (station minus chaser, B units), or nothing if they
  // cannot be flown (overlap, mass).
  std::optional<DeviationVector> predict(const Remaining& r, double* miss_m = nullptr) const {
    std::vector<FiniteBurn> burns;
    try {
      burns = schedule(r, vehicle_, mass_kg_, n_);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    if (options_.predictor == RetargetPredictor::linear) {
      DeviationVector d = *b_remaining_;
      for (std::size_t i = 0; i < burns.size(); ++i) {
        for (int axis = 0; axis < axes(); ++axis) {
          d -= finite_influence(model_, Axis(axis), burns[i], vehicle_, n_).head(rows_) * burns[i].dv_tnw_mps[axis];
        }
      }
      return d;
    }
    detail::Flight trial = flight_;
    double mass = mass_kg_;
    for (std::size_t i = 0; i < burns.size(); ++i) fly_burn(trial, burns[i], vehicle_, mass, i == 0 && first_of_flight_);
    const PropagationResult arrival = trial.arrive();
    if (miss_m) *miss_m = arrival.miss_distance_m;
    return trial.deviation(rows_);
  }

  // The linear columns of every free component of the remaining burns (rows × axes·burns).
  Eigen::MatrixXd jacobian(const Remaining& r) const {
    const std::vector<FiniteBurn> burns = schedule(r, vehicle_, mass_kg_, n_);
    Eigen::MatrixXd j(rows_, axes() * int(burns.size()));
    for (std::size_t i = 0; i < burns.size(); ++i) {
      for (int axis = 0; axis < axes(); ++axis) {
        j.col(axes() * int(i) + axis) = finite_influence(model_, Axis(axis), burns[i], vehicle_, n_).head(rows_);
      }
    }
    return j;
  }

  int axes() const { return 3; }  // T, N, W of every burn

 private:
  // Linear predictor: B of the remaining burns, the deviation now mapped to rendezvous by the inverse free drift.
  DeviationVector deviation_at_rendezvous_of_now() const {
    const double psi = flight_.psi_of(flight_.now_s());
    Eigen::MatrixXd drift(rows_, rows_);
    for (int i = 0; i < rows_; ++i) drift.col(i) = model_.free_drift_deviation(DeviationVector::Unit(rows_, i), psi);
    return drift.fullPivLu().solve(flight_.deviation(rows_));
  }

  const detail::Flight& flight_;
  const Vehicle& vehicle_;
  const LinearModel& model_;
  double n_;
  int rows_;
  double mass_kg_;
  bool first_of_flight_;
  const RetargetOptions& options_;
  std::optional<DeviationVector> b_remaining_;
};

// The metric of the minimum-norm change: turning a burn of |Δv| by δ costs ≈ δ² / (2 |Δv|), changing its magnitude
// costs δ. The change is taken as the least δ∥² + δ⊥² / |Δv| (|Δv| in m/s, at least 1): a large burn turns rather
// than grows, a small one changes in magnitude. Applied as a column scaling √|Δv| across each burn's direction.
Eigen::MatrixXd change_scaling(const Remaining& r) {
  const int m = int(r.dv_tnw_mps.size());
  Eigen::MatrixXd s = Eigen::MatrixXd::Identity(3 * m, 3 * m);
  for (int i = 0; i < m; ++i) {
    const double dv = r.dv_tnw_mps[std::size_t(i)].norm();
    if (dv <= 0.0) continue;
    const Vec3 u = r.dv_tnw_mps[std::size_t(i)] / dv;
    const double across = std::sqrt(std::max(dv, 1.0));
    s.block<3, 3>(3 * i, 3 * i) = Eigen::Matrix3d::Identity() + (across - 1.0) * (Eigen::Matrix3d::Identity() - u * u.transpose());
  }
  return s;
}

RetargetStep resolve(const Resolver& resolver, Remaining& r, const RetargetOptions& options) {
  RetargetStep step;
  std::optional<DeviationVector> d = resolver.predict(r, &step.predicted_miss_before_m);
  if (!d) throw std::invalid_argument("re-target: the remaining burns as planned cannot be flown");
  step.predicted_before_mps = largest(*d);
  const Remaining before = r;
  const int axes = resolver.axes();
  // Newton steps on the predicted deviation, its Jacobian started from the linear columns and corrected by Broyden's
  // rank-one update after each step (the flown arrival is not linear over a correction of a few m/s at ψ ≈ 290 rad);
  // a step is halved until it reduces ‖d‖₂ (the rows share the unit m/s).
  Eigen::MatrixXd jacobian = resolver.jacobian(r);
  for (int it = 0; it < options.max_iterations && largest(*d) > options.tolerance_mps; ++it) {
    const Eigen::MatrixXd scale = change_scaling(r);
    const Eigen::VectorXd delta = scale * (jacobian * scale).completeOrthogonalDecomposition().solve(*d);
    bool improved = false;
    for (double t = 1.0; t > 1e-4 && !improved; t *= 0.5) {
      Remaining trial = r;
      for (std::size_t i = 0; i < trial.dv_tnw_mps.size(); ++i) {
        for (int axis = 0; axis < axes; ++axis) trial.dv_tnw_mps[i][axis] += t * delta[axes * int(i) + axis];
      }
      const std::optional<DeviationVector> d_trial = resolver.predict(trial);
      if (d_trial && d_trial->norm() < d->norm()) {
        const Eigen::VectorXd step_x = t * delta;
        jacobian += ((*d - *d_trial) - jacobian * step_x) * step_x.transpose() / step_x.squaredNorm();
        r = trial;
        d = d_trial;
        improved = true;
      }
    }
    ++step.iterations;
    if (!improved) break;  // the least-squares point: fewer free components than rows
  }
  step.predicted_after_mps = largest(*d);
  for (std::size_t i = 0; i < r.dv_tnw_mps.size(); ++i) step.change_mps += (r.dv_tnw_mps[i] - before.dv_tnw_mps[i]).norm();
  return step;
}

}  // namespace

const char* to_string(RetargetPredictor p) { return p == RetargetPredictor::linear ? "linear" : "flown"; }

RetargetPredictor retarget_predictor_from(const std::string& text) {
  if (text == "linear") return RetargetPredictor::linear;
  if (text == "flown") return RetargetPredictor::flown;
  throw std::invalid_argument("re-target predictor must be \"linear\" or \"flown\", got \"" + text + "\"");
}

RetargetedFlight fly_retargeted(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                const std::vector<FiniteBurn>& plan, const Vehicle& vehicle, const LinearModel& model,
                                const PropagationOptions& propagation, const RetargetOptions& options) {
  validate_vehicle(vehicle);
  validate_deviation(b);
  if (plan.empty()) throw std::invalid_argument("re-target: no burns to fly");
  if (options.max_iterations < 1 || !(options.tolerance_mps > 0.0)) {
    throw std::invalid_argument("re-target: max_iterations must be >= 1 and tolerance_mps > 0");
  }
  // All six rows, also for a coplanar case: J2 turns the chaser's plane away from the station's at a rate that
  // depends on its orbit, and the arrival must meet the station out of plane too.
  const int rows = kAllRows;
  const double n = orbit.mean_motion_rad_per_s();
  RetargetedFlight out;
  out.predictor = options.predictor;
  Remaining remaining;
  for (const auto& burn : plan) {
    remaining.psi_rad.push_back(burn.psi_rad);
    remaining.dv_tnw_mps.push_back(burn.dv_tnw_mps);
    out.planned_dv_mps += burn.dv_mps;
  }
  // The chaser's orbit is set at the first burn's point, as in the open-loop flights (propagate.hpp).
  detail::Flight flight(orbit, u_rdv_rad, b, model, propagation, plan.front().psi_rad);
  double mass = plan.front().mass_before_kg;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const Resolver resolver(flight, vehicle, model, n, rows, mass, k == 0, options);
    RetargetStep step = resolve(resolver, remaining, options);
    step.burn = int(k);
    step.psi_rad = remaining.psi_rad.front();
    out.steps.push_back(step);
    const FiniteBurn burn = schedule(remaining, vehicle, mass, n).front();
    out.spent_dv_mps.push_back(fly_burn(flight, burn, vehicle, mass, k == 0));
    out.total_dv_mps += out.spent_dv_mps.back();
    out.flown.push_back(burn);
    remaining.psi_rad.erase(remaining.psi_rad.begin());
    remaining.dv_tnw_mps.erase(remaining.dv_tnw_mps.begin());
  }
  out.final_mass_kg = mass;
  out.arrival = flight.arrive();
  return out;
}

}  // namespace gnc::rendezvous
