// Prints, as JSON, the critical beta and the eclipse fraction of the mission file's orbit at the given beta angles,
// computed by the installed libraries (seed 000 eqs. 5-6): usage eclipse_fraction ISS_JSON BETA_DEG...
#include <cstdlib>
#include <iostream>
#include <string>

#include "config/iss_config.hpp"
#include "ephemeris/geometry.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: eclipse_fraction ISS_JSON BETA_DEG...\n";
    return 2;
  }
  const auto config = gnc::config::load_config(argv[1]);
  const double beta_star = gnc::ephem::beta_star_rad(config.orbit.earth.radius_m, config.orbit.altitude_m);
  nlohmann::json out{{"beta_star_rad", beta_star}, {"fractions", nlohmann::json::array()}};
  for (int i = 2; i < argc; ++i) {
    const double beta = gnc::math::deg_to_rad(std::strtod(argv[i], nullptr));
    out["fractions"].push_back({{"beta_deg", std::strtod(argv[i], nullptr)},
                                {"eclipse_fraction", gnc::ephem::eclipse_fraction(beta, beta_star)}});
  }
  std::cout << out.dump() << "\n";
  return 0;
}
