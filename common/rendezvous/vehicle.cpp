#include "rendezvous/vehicle.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::rendezvous {

void validate_vehicle(const Vehicle& v) {
  if (!std::isfinite(v.mass_kg) || v.mass_kg <= 0.0) throw std::invalid_argument("mass_kg must be finite and > 0");
  if (!std::isfinite(v.thrust_n) || v.thrust_n <= 0.0) throw std::invalid_argument("thrust_n must be finite and > 0");
  if (!std::isfinite(v.isp_s) || v.isp_s < kMinIspS || v.isp_s > kMaxIspS) {
    throw std::invalid_argument("isp_s must be within [50, 500] s");
  }
}

double propellant_for_kg(const Vehicle& v, double mass_kg, double dv_mps) {
  if (!(dv_mps >= 0.0) || !std::isfinite(dv_mps)) throw std::invalid_argument("burn dv must be finite and >= 0");
  // −expm1 keeps the precision of a small burn (1 − e^{−x} ≈ x).
  return -mass_kg * std::expm1(-dv_mps / v.exhaust_velocity_mps());
}

double burn_duration_s(const Vehicle& v, double mass_kg, double dv_mps) {
  return propellant_for_kg(v, mass_kg, dv_mps) / v.mass_flow_kg_per_s();
}

double dv_for_duration_mps(const Vehicle& v, double mass_kg, double duration_s) {
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) throw std::invalid_argument("burn duration must be > 0");
  const double spent = v.mass_flow_kg_per_s() * duration_s;
  if (spent >= mass_kg) {
    throw std::invalid_argument("a burn of " + std::to_string(duration_s) + " s would spend the vehicle's whole mass");
  }
  return -v.exhaust_velocity_mps() * std::log1p(-spent / mass_kg);
}

}  // namespace gnc::rendezvous
