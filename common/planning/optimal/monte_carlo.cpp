#include "planning/optimal/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::planning::optimal {

using math::Mat3;
using math::Vec3;

void validate_dispersion(const DispersionSpec& s) {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad(s.inertia_fraction) || s.inertia_fraction >= 0.5)
    throw std::invalid_argument("dispersion: inertia fraction must be in [0, 0.5)");
  if (bad(s.attitude_deg) || s.attitude_deg > 180.0)
    throw std::invalid_argument("dispersion: attitude bound must be in [0, 180] deg");
  if (bad(s.rate_deg_per_s)) throw std::invalid_argument("dispersion: rate bound must be finite and >= 0");
  if (!std::isfinite(s.density_min) || !std::isfinite(s.density_max) || !(s.density_min > 0.0) ||
      s.density_max < s.density_min)
    throw std::invalid_argument("dispersion: density scale range must satisfy 0 < min <= max");
}

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t index)
    : state_(seed * 0x9E3779B97F4A7C15ull ^ (index + 0x632BE59BD9B4E019ull) * 0xD1B54A32D192ED03ull) {
  for (int i = 0; i < 4; ++i) next_u64();  // decorrelate neighbouring (seed, index) pairs
}

std::uint64_t RandomStream::next_u64() {  // SplitMix64
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double RandomStream::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

bool physical_inertia(const Mat3& J) {
  if (!J.allFinite() || !(J - J.transpose()).isZero(1e-12 * J.norm())) return false;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
  const Vec3 l = eig.eigenvalues();  // ascending
  return l(0) > 0.0 && l(0) + l(1) >= l(2);
}

Dispersion sample_dispersion(const spacecraft::SpacecraftModel& nominal, const DispersionSpec& spec, RandomStream& rnd) {
  validate_dispersion(spec);
  Dispersion d;
  const Mat3& J0 = nominal.inertia_kg_m2;
  for (int attempt = 0;; ++attempt) {
    Mat3 J = J0;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        const double f = 1.0 + rnd.uniform(-spec.inertia_fraction, spec.inertia_fraction);
        J(i, j) = J0(i, j) * f;
        J(j, i) = J(i, j);
      }
    if (physical_inertia(J)) {
      d.inertia_kg_m2 = J;
      break;
    }
    ++d.inertia_redraws;
    if (attempt > 1000) throw std::runtime_error("dispersion: no physical inertia within the bound after 1000 draws");
  }
  // Uniform axis on the sphere (z uniform in [-1, 1], azimuth uniform), angle uniform in [0, bound].
  const double z = rnd.uniform(-1.0, 1.0), az = rnd.uniform(0.0, 2.0 * M_PI), r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double angle = rnd.uniform(0.0, math::deg_to_rad(spec.attitude_deg));
  d.attitude_rotation_rad = angle * Vec3(r * std::cos(az), r * std::sin(az), z);
  const double wb = math::deg_to_rad(spec.rate_deg_per_s);
  for (int i = 0; i < 3; ++i) d.rate_offset_rad_per_s(i) = rnd.uniform(-wb, wb);
  const double lo = std::log(spec.density_min), hi = std::log(spec.density_max);
  d.density_scale = std::exp(rnd.uniform(lo, hi));
  return d;
}

spacecraft::SpacecraftModel dispersed_model(const spacecraft::SpacecraftModel& nominal, const Dispersion& d) {
  spacecraft::SpacecraftModel m = nominal;
  m.inertia_kg_m2 = d.inertia_kg_m2;
  m.inverse_inertia = d.inertia_kg_m2.inverse();
  m.environment.aero.rho0_kg_per_m3 *= d.density_scale;
  return m;
}

Statistics statistics(std::vector<double> v) {
  Statistics s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  const auto pct = [&](double p) {
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.p05 = pct(0.05);
  s.p50 = pct(0.50);
  s.p95 = pct(0.95);
  return s;
}

MonteCarloRun fly_dispersed(const ReferenceSource& reference, double t0_s, double tf_s, const math::Quat& q_B_Lf,
                            const spacecraft::SpacecraftModel& nominal, const ephem::EphemerisModel& ephemeris,
                            const thermal::SsvThresholds& thresholds, const Dispersion& d,
                            const FlightOptions& options) {
  const spacecraft::SpacecraftModel truth = dispersed_model(nominal, d);
  const ReferencePoint r0 = reference(t0_s);
  spacecraft::AttitudeState s0;
  // q_B_I = δq ⊗ q_R_I with δq the rotation of angle |θ| about θ: the initial attitude error angle is |θ|.
  const double a = d.attitude_rotation_rad.norm();
  const math::Quat dq = a > 0.0 ? math::Quat(Eigen::AngleAxisd(a, d.attitude_rotation_rad / a)) : math::Quat::Identity();
  s0.q_B_I = math::canonical((dq * r0.q_B_I).normalized());
  s0.w_B = r0.w_B + d.rate_offset_rad_per_s;
  const ClosedLoopFlight fl = fly_closed_loop(reference, t0_s, tf_s, q_B_Lf, truth, ephemeris, options.control_rate_hz,
                                              options.sample_dt_s, s0);
  const thermal::SsvReport rep = ssv_of(fl.flown, thresholds);
  MonteCarloRun run;
  run.dispersion = d;
  run.propellant_kg = fl.propellant_kg;
  run.final_attitude_error_deg = fl.final_attitude_error_deg;
  run.max_tracking_error_deg = fl.max_tracking_error_deg;
  run.tracked_throughout = fl.tracked_throughout;
  run.min_avg_rate_deg_per_min = rep.min_forward_avg_rate_deg_per_min;
  run.rate_ssv = rep.rate_ssv;
  run.dwell_ssv = rep.dwell_ssv;
  run.max_cone_dwell_min = rep.max_cone_dwell_min;
  return run;
}

}  // namespace gnc::planning::optimal
