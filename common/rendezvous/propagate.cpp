#include "rendezvous/propagate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "math/units.hpp"

namespace gnc::rendezvous {
namespace {

using Vec3 = Eigen::Vector3d;

OrbitalState derivative(const OrbitalState& s, const EarthModel& earth, bool j2) {
  const Vec3 r = s.head<3>();
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  Vec3 acc = -earth.mu_m3_per_s2 / (r2 * rn) * r;
  if (j2) {
    const double f = 1.5 * earth.j2 * earth.mu_m3_per_s2 * earth.radius_m * earth.radius_m / (r2 * r2 * rn);
    const double zz = 5.0 * r.z() * r.z() / r2;
    acc += f * Vec3(r.x() * (zz - 1.0), r.y() * (zz - 1.0), r.z() * (zz - 3.0));
  }
  OrbitalState d;
  d << s.tail<3>(), acc;
  return d;
}

struct LocalFrame {
  Vec3 radial;
  Vec3 transversal;
  Vec3 normal;
};

LocalFrame local_frame(const OrbitalState& s) {
  LocalFrame f;
  f.radial = s.head<3>().normalized();
  f.normal = s.head<3>().cross(s.tail<3>()).normalized();
  f.transversal = f.normal.cross(f.radial);
  return f;
}

// Argument of latitude from the ascending node of the instantaneous orbit plane.
double argument_of_latitude(const OrbitalState& s) {
  const LocalFrame f = local_frame(s);
  Vec3 node = Vec3::UnitZ().cross(f.normal);
  if (node.norm() < 1e-12) node = Vec3::UnitX();
  node.normalize();
  const Vec3 ahead = f.normal.cross(node);
  return std::atan2(f.radial.dot(ahead), f.radial.dot(node));
}

// Propagate both bodies together over [t0, t1] with equal steps ≤ max_step; tracks the chaser's lowest radius.
void propagate_pair(OrbitalState& station, OrbitalState& chaser, double t0, double t1, const EarthModel& earth,
                    const PropagationOptions& opt, double& min_radius) {
  const double span = t1 - t0;
  if (span == 0.0) return;
  const long steps = std::max(1L, long(std::ceil(std::abs(span) / opt.max_step_s)));
  const double h = span / double(steps);
  for (long k = 0; k < steps; ++k) {
    station = rk4_step(station, h, earth, opt.j2);
    chaser = rk4_step(chaser, h, earth, opt.j2);
    min_radius = std::min(min_radius, chaser.head<3>().norm());
  }
}

}  // namespace

OrbitalState rk4_step(const OrbitalState& s, double h, const EarthModel& earth, bool j2) {
  const OrbitalState k1 = derivative(s, earth, j2);
  const OrbitalState k2 = derivative(s + 0.5 * h * k1, earth, j2);
  const OrbitalState k3 = derivative(s + 0.5 * h * k2, earth, j2);
  const OrbitalState k4 = derivative(s + h * k3, earth, j2);
  return s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

OrbitalState circular_state(const ReferenceOrbit& orbit, double u_rad) {
  const double a = orbit.semi_major_axis_m;
  const double v = std::sqrt(orbit.earth.mu_m3_per_s2 / a);
  const double ci = std::cos(orbit.inclination_rad);
  const double si = std::sin(orbit.inclination_rad);
  const double cu = std::cos(u_rad);
  const double su = std::sin(u_rad);
  OrbitalState s;
  s << a * cu, a * su * ci, a * su * si, -v * su, v * cu * ci, v * cu * si;
  return s;
}

PropagationResult propagate_strategy(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                     const Strategy& strategy_in, const LinearModel& model,
                                     const PropagationOptions& opt) {
  validate_deviation(b);
  validate_strategy(strategy_in);
  if (strategy_in.maneuvers.empty()) throw std::invalid_argument("propagation: the strategy has no maneuvers");
  if (!std::isfinite(opt.max_step_s) || opt.max_step_s <= 0.0 || opt.max_step_s > 600.0) {
    throw std::invalid_argument("propagation: step must be within (0, 600] s");
  }
  if (!std::isfinite(u_rdv_rad)) throw std::invalid_argument("propagation: rendezvous argument of latitude not finite");
  const Strategy strategy = normalized(strategy_in);
  const EarthModel& earth = orbit.earth;
  const double n = orbit.mean_motion_rad_per_s();
  const double psi0 = strategy.maneuvers.front().psi_rad;

  // ψ → t from the station's unwrapped argument of latitude, integrating backward from rendezvous.
  const OrbitalState station_rdv = circular_state(orbit, u_rdv_rad);
  std::vector<double> psi_table{0.0};
  std::vector<double> t_table{0.0};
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
      psi_table.push_back(psi);
      t_table.push_back(t);
    }
  }
  auto time_of = [&](double psi) {
    const auto it = std::lower_bound(psi_table.begin(), psi_table.end(), psi);
    if (it == psi_table.begin()) return 0.0;
    if (it == psi_table.end()) return t_table.back();
    const std::size_t i = std::size_t(it - psi_table.begin());
    const double w = (psi - psi_table[i - 1]) / (psi_table[i] - psi_table[i - 1]);
    return t_table[i - 1] + w * (t_table[i] - t_table[i - 1]);
  };

  PropagationResult out;
  out.start_psi_rad = psi0;
  out.start_time_s = time_of(psi0);

  // Station at the start: integrate back from rendezvous to the exact start time.
  OrbitalState station = station_rdv;
  {
    const long steps = std::max(1L, long(std::ceil(std::abs(out.start_time_s) / opt.max_step_s)));
    const double h = out.start_time_s / double(steps);
    if (out.start_time_s != 0.0) {
      for (long k = 0; k < steps; ++k) station = rk4_step(station, h, earth, opt.j2);
    }
  }

  // Chaser at the start from the linear free drift (station minus vehicle, B units).
  const DeviationVector d = model.free_drift_deviation(b, psi0);
  const double x = -d[0] / n;
  const double xdot = -d[1];
  const double dv_tau = -d[2];
  const double y = -d[3] / n;
  const double z = d.size() == kAllRows ? -d[4] / n : 0.0;
  const double zdot = d.size() == kAllRows ? -d[5] : 0.0;
  const LocalFrame fs = local_frame(station);
  const double r_s = station.head<3>().norm();
  const double vr_s = station.tail<3>().dot(fs.radial);
  const double vt_s = station.tail<3>().dot(fs.transversal);
  const double angle = y / r_s;
  const Vec3 radial = std::cos(angle) * fs.radial + std::sin(angle) * fs.transversal;
  const Vec3 transversal = -std::sin(angle) * fs.radial + std::cos(angle) * fs.transversal;
  OrbitalState chaser;
  chaser << (r_s + x) * radial + z * fs.normal, (vr_s + xdot) * radial + (vt_s + dv_tau) * transversal + zdot * fs.normal;
  out.initial_phase_rad = angle;

  double min_radius = chaser.head<3>().norm();
  double t = out.start_time_s;
  for (const auto& m : strategy.maneuvers) {
    const double ti = time_of(m.psi_rad);
    propagate_pair(station, chaser, t, ti, earth, opt, min_radius);
    t = ti;
    const LocalFrame fc = local_frame(chaser);
    chaser.tail<3>() += m.t_mps * fc.transversal + m.n_mps * fc.radial + m.w_mps * fc.normal;
  }
  propagate_pair(station, chaser, t, 0.0, earth, opt, min_radius);

  const LocalFrame f = local_frame(station);
  const Vec3 dr = chaser.head<3>() - station.head<3>();
  const Vec3 dv = chaser.tail<3>() - station.tail<3>();
  out.miss_distance_m = dr.norm();
  out.relative_speed_mps = dv.norm();
  out.miss_rtn_m = Vec3(dr.dot(f.radial), dr.dot(f.transversal), dr.dot(f.normal));
  out.relative_velocity_rtn_mps = Vec3(dv.dot(f.radial), dv.dot(f.transversal), dv.dot(f.normal));
  const LocalFrame fc = local_frame(chaser);
  const Vec3 vc = chaser.tail<3>();
  const Vec3 vs = station.tail<3>();
  out.relative_velocity_local_mps = Vec3(vc.dot(fc.radial) - vs.dot(f.radial), vc.dot(fc.transversal) - vs.dot(f.transversal),
                                         vc.dot(f.normal) - vs.dot(f.normal));
  out.relative_speed_local_mps = out.relative_velocity_local_mps.norm();
  out.min_chaser_altitude_m = min_radius - earth.radius_m;
  return out;
}

}  // namespace gnc::rendezvous
