#include "rendezvous/flight.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "math/units.hpp"

namespace gnc::rendezvous::detail {
namespace {

using Vec3 = Eigen::Vector3d;
using MassState = Eigen::Matrix<double, 7, 1>;  // position, velocity, mass

}  // namespace

Vec3 gravity(const Vec3& r, const EarthModel& earth, bool j2) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  Vec3 acc = -earth.mu_m3_per_s2 / (r2 * rn) * r;
  if (j2) {
    const double f = 1.5 * earth.j2 * earth.mu_m3_per_s2 * earth.radius_m * earth.radius_m / (r2 * r2 * rn);
    const double zz = 5.0 * r.z() * r.z() / r2;
    acc += f * Vec3(r.x() * (zz - 1.0), r.y() * (zz - 1.0), r.z() * (zz - 3.0));
  }
  return acc;
}

namespace {

// Argument of latitude from the ascending node of the instantaneous orbit plane.
double argument_of_latitude(const OrbitalState& s) {
  const LocalFrame f = local_frame(s);
  Vec3 node = Vec3::UnitZ().cross(f.normal);
  if (node.norm() < 1e-12) node = Vec3::UnitX();
  node.normalize();
  const Vec3 ahead = f.normal.cross(node);
  return std::atan2(f.radial.dot(ahead), f.radial.dot(node));
}

}  // namespace

LocalFrame local_frame(const OrbitalState& s) {
  LocalFrame f;
  f.radial = s.head<3>().normalized();
  f.normal = s.head<3>().cross(s.tail<3>()).normalized();
  f.transversal = f.normal.cross(f.radial);
  return f;
}

Flight::Flight(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b, const LinearModel& model,
               const PropagationOptions& opt, double psi0)
    : orbit_(orbit), options_(opt) {
  validate_deviation(b);
  validate_psi(psi0, "flight start");
  if (!std::isfinite(opt.max_step_s) || opt.max_step_s <= 0.0 || opt.max_step_s > 600.0) {
    throw std::invalid_argument("propagation: step must be within (0, 600] s");
  }
  if (!std::isfinite(u_rdv_rad)) throw std::invalid_argument("propagation: rendezvous argument of latitude not finite");
  const EarthModel& earth = orbit.earth;
  const double n = orbit.mean_motion_rad_per_s();

  // ψ → t from the station's unwrapped argument of latitude, integrating backward from rendezvous.
  const OrbitalState station_rdv = circular_state(orbit, u_rdv_rad);
  psi_table_ = {0.0};
  t_table_ = {0.0};
  {
    const double h = -opt.max_step_s;
    OrbitalState s = station_rdv;
    double u_prev = argument_of_latitude(s);
    double psi = 0.0;
    double t = 0.0;
    const long limit = long(std::ceil((psi0 + 1.0) / (0.5 * n * opt.max_step_s))) + 10;
    for (long k = 0; psi <= psi0 + 1e-9 && k < limit; ++k) {
      s = rk4_step(s, h, earth, opt.j2);
      t += h;
      const double u = argument_of_latitude(s);
      psi += math::wrap_pi(u_prev - u);
      u_prev = u;
      psi_table_.push_back(psi);
      t_table_.push_back(t);
    }
  }
  start_.start_psi_rad = psi0;
  start_.start_time_s = time_of(psi0);

  // Station at the start: integrate back from rendezvous to the exact start time.
  station_ = station_rdv;
  if (start_.start_time_s != 0.0) {
    const long steps = std::max(1L, long(std::ceil(std::abs(start_.start_time_s) / opt.max_step_s)));
    const double h = start_.start_time_s / double(steps);
    for (long k = 0; k < steps; ++k) station_ = rk4_step(station_, h, earth, opt.j2);
  }

  // Chaser at the start from the linear free drift (station minus vehicle, B units).
  const DeviationVector d = model.free_drift_deviation(b, psi0);
  const double x = -d[0] / n;
  const double xdot = -d[1];
  const double dv_tau = -d[2];
  const double y = -d[3] / n;
  const double z = d.size() == kAllRows ? -d[4] / n : 0.0;
  const double zdot = d.size() == kAllRows ? -d[5] : 0.0;
  const LocalFrame fs = local_frame(station_);
  const double r_s = station_.head<3>().norm();
  const double vr_s = station_.tail<3>().dot(fs.radial);
  const double vt_s = station_.tail<3>().dot(fs.transversal);
  const double angle = y / r_s;
  const Vec3 radial = std::cos(angle) * fs.radial + std::sin(angle) * fs.transversal;
  const Vec3 transversal = -std::sin(angle) * fs.radial + std::cos(angle) * fs.transversal;
  chaser_ << (r_s + x) * radial + z * fs.normal, (vr_s + xdot) * radial + (vt_s + dv_tau) * transversal + zdot * fs.normal;
  start_.initial_phase_rad = angle;
  t_s_ = start_.start_time_s;
  min_radius_m_ = chaser_.head<3>().norm();
}

double Flight::time_of(double psi) const {
  const auto it = std::lower_bound(psi_table_.begin(), psi_table_.end(), psi);
  if (it == psi_table_.begin()) return 0.0;
  if (it == psi_table_.end()) return t_table_.back();
  const std::size_t i = std::size_t(it - psi_table_.begin());
  const double w = (psi - psi_table_[i - 1]) / (psi_table_[i] - psi_table_[i - 1]);
  return t_table_[i - 1] + w * (t_table_[i] - t_table_[i - 1]);
}

double Flight::psi_of(double t) const {
  // t_table_ falls from 0 as psi_table_ grows.
  const auto it = std::lower_bound(t_table_.begin(), t_table_.end(), t, std::greater<double>());
  if (it == t_table_.begin()) return 0.0;
  if (it == t_table_.end()) return psi_table_.back();
  const std::size_t i = std::size_t(it - t_table_.begin());
  const double w = (t - t_table_[i - 1]) / (t_table_[i] - t_table_[i - 1]);
  return psi_table_[i - 1] + w * (psi_table_[i] - psi_table_[i - 1]);
}

DeviationVector Flight::deviation(int rows) const {
  const double n = orbit_.mean_motion_rad_per_s();
  const LocalFrame fs = local_frame(station_);
  const LocalFrame fc = local_frame(chaser_);
  const Vec3 rc = chaser_.head<3>();
  const Vec3 vc = chaser_.tail<3>();
  const Vec3 vs = station_.tail<3>();
  const double r_s = station_.head<3>().norm();
  const double angle = std::atan2(rc.dot(fs.transversal), rc.dot(fs.radial));
  DeviationVector d(rows);
  d[0] = -n * (rc.norm() - r_s);
  d[1] = -(vc.dot(fc.radial) - vs.dot(fs.radial));
  d[2] = -(vc.dot(fc.transversal) - vs.dot(fs.transversal));
  d[3] = -n * r_s * angle;
  if (rows == kAllRows) {
    d[4] = -n * rc.dot(fs.normal);
    d[5] = -(vc - vs).dot(fs.normal);
  }
  return d;
}

void Flight::step_pair(double h) {
  station_ = rk4_step(station_, h, orbit_.earth, options_.j2);
  chaser_ = rk4_step(chaser_, h, orbit_.earth, options_.j2);
  min_radius_m_ = std::min(min_radius_m_, chaser_.head<3>().norm());
}

void Flight::coast_to(double t1) {
  const double span = t1 - t_s_;
  if (span == 0.0) return;
  const long steps = std::max(1L, long(std::ceil(std::abs(span) / options_.max_step_s)));
  const double h = span / double(steps);
  for (long k = 0; k < steps; ++k) step_pair(h);
  t_s_ = t1;
}

void Flight::impulse(const Eigen::Vector3d& dv_tnw) { chaser_.tail<3>() += local_frame(chaser_).to_inertial(dv_tnw); }

double Flight::burn(const Eigen::Vector3d& direction_tnw, double duration_s, const Vehicle& vehicle, double& mass_kg) {
  if (duration_s <= 0.0) return 0.0;
  const EarthModel& earth = orbit_.earth;
  const bool j2 = options_.j2;
  const double flow = vehicle.mass_flow_kg_per_s();
  auto derivative = [&](const MassState& s) {
    OrbitalState rv = s.head<6>();
    const Vec3 thrust = vehicle.thrust_n / s[6] * local_frame(rv).to_inertial(direction_tnw);
    MassState d;
    d << s.segment<3>(3), gravity(s.head<3>(), earth, j2) + thrust, -flow;
    return d;
  };
  // At least 20 steps per arc, so a short burn is resolved as well as a long one.
  const long steps = std::max(20L, long(std::ceil(duration_s / options_.max_step_s)));
  const double h = duration_s / double(steps);
  MassState s;
  s << chaser_, mass_kg;
  double spent_dv = 0.0;
  for (long k = 0; k < steps; ++k) {
    const double m0 = s[6];
    const MassState k1 = derivative(s);
    const MassState k2 = derivative(s + 0.5 * h * k1);
    const MassState k3 = derivative(s + 0.5 * h * k2);
    const MassState k4 = derivative(s + h * k3);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    station_ = rk4_step(station_, h, earth, j2);
    // ∫ F / m dt over the step by Simpson's rule on the linear mass.
    spent_dv += h / 6.0 * vehicle.thrust_n * (1.0 / m0 + 4.0 / (m0 - 0.5 * flow * h) + 1.0 / (m0 - flow * h));
    min_radius_m_ = std::min(min_radius_m_, s.head<3>().norm());
  }
  chaser_ = s.head<6>();
  mass_kg = s[6];
  t_s_ += duration_s;
  return spent_dv;
}

PropagationResult Flight::arrive() {
  coast_to(0.0);
  PropagationResult out = start_;
  const LocalFrame f = local_frame(station_);
  const Vec3 dr = chaser_.head<3>() - station_.head<3>();
  const Vec3 dv = chaser_.tail<3>() - station_.tail<3>();
  out.miss_distance_m = dr.norm();
  out.relative_speed_mps = dv.norm();
  out.miss_rtn_m = Vec3(dr.dot(f.radial), dr.dot(f.transversal), dr.dot(f.normal));
  out.relative_velocity_rtn_mps = Vec3(dv.dot(f.radial), dv.dot(f.transversal), dv.dot(f.normal));
  const LocalFrame fc = local_frame(chaser_);
  const Vec3 vc = chaser_.tail<3>();
  const Vec3 vs = station_.tail<3>();
  out.relative_velocity_local_mps = Vec3(vc.dot(fc.radial) - vs.dot(f.radial), vc.dot(fc.transversal) - vs.dot(f.transversal),
                                         vc.dot(f.normal) - vs.dot(f.normal));
  out.relative_speed_local_mps = out.relative_velocity_local_mps.norm();
  out.min_chaser_altitude_m = min_radius_m_ - orbit_.earth.radius_m;
  return out;
}

}  // namespace gnc::rendezvous::detail
