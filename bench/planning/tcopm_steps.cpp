// Diagnostic: TCOPM solve time and result vs the continuation schedule, with where the time goes (per start and
// continuation step: iterations, wall time; process-wide time inside MUMPS and waiting for its guard).
// Usage: planning_tcopm_steps beta [t0_offset_min] [K...] [--threads N] [--no-stop] [--perturbed P]
//        [--chains C] [--step-deg D]   (K: the most continuation steps; D: the largest threshold step)
//   K < 0: K steps with a primal-only first step (no OPM duals).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "config/iss_config.hpp"
#include "frames/euler.hpp"
#include "planning/optimal/mumps_guard.hpp"
#include "planning/optimal/planner.hpp"

using namespace gnc;
using namespace gnc::planning::optimal;

int main(int argc, char** argv) {
  std::vector<const char*> pos;
  int threads = 2, perturbed = -1, chains = 1;
  double step_deg = PlanRequest{}.thermal.continuation_step_deg;
  bool stop = true;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--threads") && a + 1 < argc) threads = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--perturbed") && a + 1 < argc) perturbed = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--chains") && a + 1 < argc) chains = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--step-deg") && a + 1 < argc) step_deg = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--no-stop")) stop = false;
    else pos.push_back(argv[a]);
  }
  const double beta = pos.size() > 0 ? std::atof(pos[0]) : 75.0;
  const double offset_min = pos.size() > 1 ? std::atof(pos[1]) : 0.0;
  std::vector<int> ks;
  for (std::size_t i = 2; i < pos.size(); ++i) ks.push_back(std::atoi(pos[i]));
  if (ks.empty()) ks.push_back(PlanRequest{}.thermal.continuation_steps);
  const auto cfg = config::load_config(config::default_config_path());
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(beta), cfg.orbit);
  for (const int k : ks) {
    PlanRequest rq;
    rq.algorithm = Algorithm::kTcopm;
    rq.q_B_Lf = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
    rq.start = {StartTime::Kind::kAt, eph.next_orbit_noon(0.0) + offset_min * 60.0};
    rq.thermal.continuation_steps = std::abs(k);
    rq.thermal.warm_start_from_opm_duals = k > 0;
    rq.thermal.stop_at_opm_bound = stop;
    rq.thermal.chains_per_direction = chains;
    rq.thermal.continuation_step_deg = step_deg;
    rq.solver.threads = threads;
    if (perturbed >= 0) rq.solver.perturbed_starts_per_direction = perturbed;
    const MumpsStats m0 = mumps_stats();
    const auto c0 = std::clock();
    const PlanResult r = plan(rq, model, eph);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const MumpsStats m1 = mumps_stats();
    std::printf("beta %.0f offset %.0f min duals %d K=%d threads %d stop %d: %s %.4f kg (OPM %.4f, ratio %.3f) %d it, "
                "%.2f s wall, %.2f s cpu; MUMPS %lld calls %.2f s busy %.2f s waiting\n",
                beta, offset_min, rq.thermal.warm_start_from_opm_duals ? 1 : 0, rq.thermal.continuation_steps, threads,
                stop ? 1 : 0, r.status.c_str(), r.propellant_kg, r.thermal ? r.thermal->opm_propellant_kg : 0.0,
                r.thermal ? r.propellant_kg / r.thermal->opm_propellant_kg : 0.0, r.iterations, r.solve_time_s, cpu,
                m1.calls - m0.calls, m1.busy_s - m0.busy_s, m1.wait_s - m0.wait_s);
    if (r.thermal)
      std::printf("   windows %zu, OPM worst window %.2f deg, TCOPM worst %.2f deg (threshold %.2f)\n", r.thermal->windows,
                  r.thermal->opm_min_window_angle_deg, r.thermal->min_window_angle_deg, r.thermal->threshold_deg);
    for (const auto& s : r.start_reports) {
      std::printf("   %-32s %s %4d it %7.3f kg %6.2f s  %s\n", s.name.c_str(), s.converged ? "ok " : "BAD", s.iterations,
                  s.propellant_kg, s.solve_time_s, s.converged ? "" : s.status.c_str());
      for (const auto& st : s.steps)
        std::printf("      step to %6.2f deg: %4d it %7.3f kg %6.2f s %s\n", st.threshold_deg, st.iterations,
                    st.propellant_kg, st.solve_time_s, st.status.c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}
