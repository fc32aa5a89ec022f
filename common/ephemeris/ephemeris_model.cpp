#include "ephemeris/ephemeris_model.hpp"

#include <cmath>
#include <stdexcept>

#include "frames/lvlh.hpp"

namespace gnc::ephem {

EphemerisModel::EphemerisModel(const CircularOrbit& orbit, const SunModel& sun) : orbit_(orbit), sun_(sun) {}

EphemerisModel EphemerisModel::synthetic_beta(double beta_rad, CircularOrbitParams p) {
  if (!std::isfinite(beta_rad) || std::abs(beta_rad) > math::kPi / 2.0)
    throw std::invalid_argument("beta must be within [-90, 90] deg");
  p.raan_epoch_rad = 0.0;
  p.arg_lat_epoch_rad = 0.0;
  const CircularOrbit orbit(p);
  const Vec3 u_noon = orbit.state(0.0).r_I.normalized();
  const Vec3 n_hat = orbit.orbit_normal_I(0.0);
  return {orbit, SunModel::fixed_direction(std::cos(beta_rad) * u_noon + std::sin(beta_rad) * n_hat)};
}

double EphemerisModel::beta_rad(double t_s) const {
  return beta_angle_rad(sun_.sun_unit_I(t_s), orbit_.orbit_normal_I(t_s));
}

double EphemerisModel::beta_star_rad() const {
  return ephem::beta_star_rad(orbit_.params().earth.radius_m, orbit_.params().altitude_m);
}

bool EphemerisModel::sunlit(double t_s) const {
  return !in_shadow(orbit_.state(t_s).r_I, sun_.sun_unit_I(t_s), orbit_.params().earth.radius_m);
}

EphemerisSnapshot EphemerisModel::at(double t_s) const {
  EphemerisSnapshot s;
  s.t_s = t_s;
  s.orbit = orbit_.state(t_s);
  s.q_L_I = frames::q_L_I_from_rv(s.orbit.r_I, s.orbit.v_I);
  s.w_LI_I = lvlh_rate_I(t_s);
  s.sun_I = sun_.sun_unit_I(t_s);
  s.beta_rad = beta_angle_rad(s.sun_I, orbit_.orbit_normal_I(t_s));
  s.gamma_rad = sun_.gamma_rad(t_s);
  s.raan_rad = orbit_.raan_rad(t_s);
  s.sunlit = !in_shadow(s.orbit.r_I, s.sun_I, orbit_.params().earth.radius_m);
  s.orbit_angle_from_noon_rad = math::wrap_two_pi(noon_phase_error_rad(t_s));
  return s;
}

Vec3 EphemerisModel::lvlh_rate_I(double t_s) const {
  return orbit_.mean_motion_rad_per_s() * orbit_.orbit_normal_I(t_s) + orbit_.raan_rate_rad_per_s() * Vec3::UnitZ();
}

double EphemerisModel::noon_phase_error_rad(double t_s) const {
  const Vec3 s = sun_.sun_unit_I(t_s);
  const double u_sun = std::atan2(s.dot(orbit_.in_plane_normal_to_node_I(t_s)), s.dot(orbit_.node_unit_I(t_s)));
  return math::wrap_pi(orbit_.arg_lat_rad(t_s) - u_sun);
}

double EphemerisModel::refine_noon(double t_s) const {
  // Newton on the in-plane phase; the sun's in-plane direction drifts ~1e-3 of n, so n is the slope.
  const double n = orbit_.mean_motion_rad_per_s();
  for (int iter = 0; iter < 6; ++iter) t_s -= noon_phase_error_rad(t_s) / n;
  return t_s;
}

double EphemerisModel::orbit_noon_at_or_before(double t_s) const {
  const double n = orbit_.mean_motion_rad_per_s();
  double noon = refine_noon(t_s - math::wrap_two_pi(noon_phase_error_rad(t_s)) / n);
  const double tolerance_s = 1e-6;
  if (noon > t_s + tolerance_s) noon = refine_noon(noon - orbit_.period_s());
  if (noon + orbit_.period_s() <= t_s - tolerance_s) noon = refine_noon(noon + orbit_.period_s());
  return noon;
}

double EphemerisModel::next_orbit_noon(double t_s) const {
  const double noon = orbit_noon_at_or_before(t_s);
  if (std::abs(noon - t_s) <= 1e-6) return noon;
  return refine_noon(noon + orbit_.period_s());
}

OrbitEvents EphemerisModel::orbit_events(double t_s) const {
  OrbitEvents ev;
  ev.noon_t_s = orbit_noon_at_or_before(t_s);
  ev.next_noon_t_s = refine_noon(ev.noon_t_s + orbit_.period_s());
  const double R = orbit_.params().earth.radius_m;
  const auto margin = [&](double t) { return shadow_margin_m(orbit_.state(t).r_I, sun_.sun_unit_I(t), R); };
  // Scan the orbit at 1° of orbit angle, then bisect each sign change of the continuous shadow margin to 1 ms.
  const int steps = 360;
  const double dt = (ev.next_noon_t_s - ev.noon_t_s) / steps;
  double t_prev = ev.noon_t_s, m_prev = margin(t_prev);
  for (int k = 1; k <= steps; ++k) {
    const double t_next = ev.noon_t_s + k * dt;
    const double m_next = margin(t_next);
    if ((m_prev >= 0.0) != (m_next >= 0.0)) {
      double lo = t_prev, hi = t_next;
      const bool entering = m_prev >= 0.0;
      while (hi - lo > 1e-3) {
        const double mid = 0.5 * (lo + hi);
        if ((margin(mid) >= 0.0) == entering) lo = mid; else hi = mid;
      }
      (entering ? ev.eclipse_entry_t_s : ev.eclipse_exit_t_s) = 0.5 * (lo + hi);
    }
    t_prev = t_next;
    m_prev = m_next;
  }
  return ev;
}

}  // namespace gnc::ephem
