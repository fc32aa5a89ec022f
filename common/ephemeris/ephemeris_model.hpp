#pragma once
// The ephemeris of a scenario: circular orbit + sun model, and the derived quantities published every tick
// (docs/design.md §7): r, v, q_L_I, s_I, β, sunlit, orbit angle from orbit noon, eclipse entry/exit of the orbit.
#include <optional>

#include "ephemeris/orbit.hpp"
#include "ephemeris/sun_model.hpp"

namespace gnc::ephem {

// One orbit, from an orbit noon (the ISS closest to the sun's direction in the orbit plane) to the next.
struct OrbitEvents {
  double noon_t_s = 0.0;
  double next_noon_t_s = 0.0;
  std::optional<double> eclipse_entry_t_s;  // absent when the whole orbit is sunlit (|β| >= β*)
  std::optional<double> eclipse_exit_t_s;
};

struct EphemerisSnapshot {
  double t_s = 0.0;
  OrbitState orbit;
  math::Quat q_L_I;
  Vec3 w_LI_I;  // angular velocity of LVLH w.r.t. ECI, ECI components (orbit rate + nodal regression)
  Vec3 sun_I;  // unit
  double beta_rad = 0.0;
  double gamma_rad = 0.0;
  double raan_rad = 0.0;
  bool sunlit = true;
  double orbit_angle_from_noon_rad = 0.0;  // [0, 2π)
};

class EphemerisModel {
 public:
  EphemerisModel(const CircularOrbit& orbit, const SunModel& sun);

  // docs/design.md §7 synthetic geometry for sweeps: orbit (i, Ω = 0, u = 0 at t = 0), sun at
  // s = cos B û_noon + sin B n̂ with û_noon the ISS direction at t = 0, so t = 0 is orbit noon.
  static EphemerisModel synthetic_beta(double beta_rad, CircularOrbitParams orbit_params = {});

  const CircularOrbit& orbit() const { return orbit_; }
  const SunModel& sun() const { return sun_; }

  EphemerisSnapshot at(double t_s) const;
  // LVLH angular velocity w.r.t. ECI (ECI components): n n̂ + Ω̇ ẑ — the orbit turns at n about its normal
  // while the node regresses about the pole.
  Vec3 lvlh_rate_I(double t_s) const;
  bool sunlit(double t_s) const;
  double beta_rad(double t_s) const;
  double beta_star_rad() const;

  // The orbit noon at or before t, and the orbit that starts there.
  double orbit_noon_at_or_before(double t_s) const;
  OrbitEvents orbit_events(double t_s) const;
  // First orbit noon at or after t.
  double next_orbit_noon(double t_s) const;

 private:
  double noon_phase_error_rad(double t_s) const;  // wrap_pi(u(t) − u_sun(t))
  double refine_noon(double t_guess_s) const;

  CircularOrbit orbit_;
  SunModel sun_;
};

}  // namespace gnc::ephem
