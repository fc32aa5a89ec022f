#pragma once
// Exponential atmosphere (docs/design.md §5): ρ(h) = ρ0 exp(−(h − h0)/H). Defaults ρ0 = 3.725e-12 kg/m³ at
// h0 = 400 km, H = 58.515 km give ρ(415 km) ≈ 2.8e-12 kg/m³.
#include <cmath>

#include "config/iss_config.hpp"

namespace gnc::spacecraft {

template <class T>
T atmosphere_density_kg_per_m3(const T& altitude_m, const config::AeroParams& aero) {
  using std::exp;
  return aero.rho0_kg_per_m3 * exp(-(altitude_m - aero.rho0_altitude_m) / aero.scale_height_m);
}

}  // namespace gnc::spacecraft
