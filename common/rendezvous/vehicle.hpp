#pragma once
// The chaser as a rocket (docs/rendezvous.md, "Finite burns"): a constant thrust F at a constant specific impulse
// I_sp, so the exhaust velocity is c = I_sp g₀ and the mass flow F / c. A burn of Δv from mass m takes
//   Δm = m (1 − e^{−Δv / c})     (Tsiolkovsky)        and lasts   τ = Δm c / F.
// The defaults are public, illustrative ATV-like figures (4 × 490 N main engines, ≈ 20 t at the phasing burns,
// I_sp ≈ 310 s for MMH/MON bipropellant), not data of any real flight.
#include <string>

namespace gnc::rendezvous {

inline constexpr double kStandardGravityMps2 = 9.80665;
inline constexpr double kMinIspS = 50.0;   // below cold gas
inline constexpr double kMaxIspS = 500.0;  // above any chemical engine

struct Vehicle {
  double mass_kg = 20000.0;   // at the first burn
  double thrust_n = 4 * 490.0;
  double isp_s = 310.0;

  double exhaust_velocity_mps() const { return isp_s * kStandardGravityMps2; }
  double mass_flow_kg_per_s() const { return thrust_n / exhaust_velocity_mps(); }
};

// Throws std::invalid_argument naming the field ("mass_kg", "thrust_n", "isp_s") unless the mass and the thrust are
// finite and > 0 and I_sp is within [50, 500] s.
void validate_vehicle(const Vehicle& vehicle);

// Mass spent and duration of a burn of `dv_mps` ≥ 0 from `mass_kg`.
double propellant_for_kg(const Vehicle& vehicle, double mass_kg, double dv_mps);
double burn_duration_s(const Vehicle& vehicle, double mass_kg, double dv_mps);

// The largest Δv a burn of `duration_s` gives from `mass_kg` (the inverse of burn_duration_s). A burn that would
// spend the whole mass is refused (std::invalid_argument).
double dv_for_duration_mps(const Vehicle& vehicle, double mass_kg, double duration_s);

}  // namespace gnc::rendezvous
