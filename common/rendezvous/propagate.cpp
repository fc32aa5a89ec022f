#include "rendezvous/propagate.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rendezvous/flight.hpp"

namespace gnc::rendezvous {
namespace {

OrbitalState derivative(const OrbitalState& s, const EarthModel& earth, bool j2) {
  OrbitalState d;
  d << s.tail<3>(), detail::gravity(s.head<3>(), earth, j2);
  return d;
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
  const Strategy strategy = normalized(strategy_in);
  detail::Flight flight(orbit, u_rdv_rad, b, model, opt, strategy.maneuvers.front().psi_rad);
  for (const auto& m : strategy.maneuvers) {
    flight.coast_to(flight.time_of(m.psi_rad));
    flight.impulse(Eigen::Vector3d(m.t_mps, m.n_mps, m.w_mps));
  }
  return flight.arrive();
}

FiniteFlightResult propagate_finite_burns(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b,
                                          const std::vector<FiniteBurn>& burns, const Vehicle& vehicle,
                                          const LinearModel& model, const PropagationOptions& opt) {
  validate_vehicle(vehicle);
  if (burns.empty()) throw std::invalid_argument("propagation: no burns to fly");
  // The chaser's orbit is set at the first impulse's time, as for the impulses (propagate_strategy), and coasted back
  // from there to the first ignition: both validations fly the same initial orbit.
  detail::Flight flight(orbit, u_rdv_rad, b, model, opt, burns.front().psi_rad);
  FiniteFlightResult out;
  double mass = burns.front().mass_before_kg;
  for (const auto& burn : burns) {
    // Centred on the impulse's time; one that would run past rendezvous ends there (burn_schedule's rule).
    const double centre = flight.time_of(burn.psi_rad);
    const double ignition = burn.ends_at_rendezvous ? -burn.duration_s : centre - 0.5 * burn.duration_s;
    if (&burn != &burns.front() && ignition < flight.now_s()) {
      throw std::invalid_argument("propagation: a burn at psi " + std::to_string(burn.psi_rad) +
                                  " rad would start before the previous one ended");
    }
    flight.coast_to(ignition);
    const Eigen::Vector3d direction = burn.dv_mps > 0.0 ? Eigen::Vector3d(burn.dv_tnw_mps / burn.dv_mps)
                                                        : Eigen::Vector3d::Zero();
    out.spent_dv_mps.push_back(flight.burn(direction, burn.duration_s, vehicle, mass));
  }
  out.final_mass_kg = mass;
  out.propagation = flight.arrive();
  return out;
}

}  // namespace gnc::rendezvous
