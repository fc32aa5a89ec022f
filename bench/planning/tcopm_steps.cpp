// Diagnostic: TCOPM solve time and result vs the continuation schedule. Usage: tcopm_steps beta [t0_offset_min] [K...]
#include <cstdio>
#include <cstdlib>

#include "config/iss_config.hpp"
#include "frames/euler.hpp"
#include "planning/optimal/planner.hpp"

using namespace gnc;
using namespace gnc::planning::optimal;

int main(int argc, char** argv) {
  const double beta = argc > 1 ? std::atof(argv[1]) : 75.0;
  const double offset_min = argc > 2 ? std::atof(argv[2]) : 0.0;
  const auto cfg = config::load_config(config::default_config_path());
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(beta), cfg.orbit);
  for (int a = 3; a < std::max(argc, 4); ++a) {
    PlanRequest rq;
    rq.algorithm = Algorithm::kTcopm;
    rq.q_B_Lf = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
    rq.start = {StartTime::Kind::kAt, eph.next_orbit_noon(0.0) + offset_min * 60.0};
    if (argc > 3) rq.thermal.continuation_steps = std::abs(std::atoi(argv[a]));
    rq.thermal.warm_start_from_opm_duals = !(argc > 3 && std::atoi(argv[a]) < 0);  // negative K: primal-only start
    const PlanResult r = plan(rq, model, eph);
    std::printf("beta %.0f duals %d K=%d: %s %.4f kg (OPM %.4f, ratio %.3f) %d it, %.2f s\n", beta, rq.thermal.warm_start_from_opm_duals ? 1 : 0, rq.thermal.continuation_steps,
                r.status.c_str(), r.propellant_kg, r.thermal ? r.thermal->opm_propellant_kg : 0.0,
                r.thermal ? r.propellant_kg / r.thermal->opm_propellant_kg : 0.0, r.iterations, r.solve_time_s);
    for (const auto& s : r.start_reports)
      std::printf("   %-32s %s %4d it %7.3f kg %6.2f s\n", s.name.c_str(), s.converged ? "ok " : "BAD", s.iterations,
                  s.propellant_kg, s.solve_time_s);
  }
  return 0;
}
