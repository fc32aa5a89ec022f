// Diagnostic (issue 5 follow-up): where does the propellant of a closed-loop flight of an OPM/TCOPM plan go?
// Prints, for one plan, the planned L1 propellant, the L1 of the streamed feed-forward, the residual between the
// reference's own inverse dynamics and the feed-forward (what the feedback must make up even with perfect
// tracking), and closed-loop flights under variants of the actuator (min on-time, control rate, controller
// bandwidth) and of the mesh. Usage: closed_loop_gap [opm|tcopm] [beta_deg] [segments]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/iss_config.hpp"
#include "frames/euler.hpp"
#include "planning/optimal/plan_screening.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/thrusters.hpp"

using namespace gnc;
using namespace gnc::planning;
using namespace gnc::planning::optimal;

namespace {

// One closed-loop flight through the screening's own fly_closed_loop (same simulator core, same bookkeeping),
// with the controller bandwidth `wn` and the control rate `hz` varied.
ClosedLoopFlight fly(const ReferenceSource& ref, double t0, double tf, const math::Quat& qf,
                     const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph, double hz, double wn) {
  spacecraft::ActuatorSimOptions so;
  so.controller.bandwidth_rad_per_s = wn;
  return fly_closed_loop(ref, t0, tf, qf, model, eph, hz, /*sample_dt_s=*/tf - t0, std::nullopt, so);
}

void print(const char* name, const ClosedLoopFlight& f) {
  std::printf("%-44s flown %.4f kg | ideal L1: ff %.4f cmd %.4f fb %.4f | att err rms %.4f max %.4f final %.4f deg\n",
              name, f.propellant_kg, f.feedforward_ideal_kg, f.command_ideal_kg, f.feedback_ideal_kg,
              f.rms_tracking_error_deg, f.max_tracking_error_deg, f.final_attitude_error_deg);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string alg = argc > 1 ? argv[1] : "opm";
  const double beta = argc > 2 ? std::atof(argv[2]) : 0.0;
  const int segs = argc > 3 ? std::atoi(argv[3]) : 93;
  const auto cfg = config::load_config(config::default_config_path());
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(beta), cfg.orbit);
  PlanRequest rq;
  rq.algorithm = alg == "tcopm" ? Algorithm::kTcopm : Algorithm::kOpm;
  rq.q_B_Lf = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
  rq.segments = segs;
  const PlanResult res = plan(rq, model, eph);
  if (!res.plan) {
    std::printf("no plan: %s\n", res.status.c_str());
    return 1;
  }
  const OptimalPlan& p = *res.plan;
  const double t0 = p.t0_s(), tf = p.tf_s();
  std::printf("%s beta %.0f N=%d: planned %.4f kg (%s, %.2f s)\n", alg.c_str(), beta, segs, res.propellant_kg,
              res.best_start.c_str(), res.solve_time_s);

  // Reference consistency: inverse dynamics of the streamed (q, w, ẇ) vs the streamed feed-forward.
  const auto orbit_at = spacecraft::orbit_sampler(eph);
  double l1_ff = 0, l1_inv = 0, l1_res = 0, max_res = 0;
  const double dt = 0.1;
  for (double t = t0; t < tf; t += dt) {
    const ReferencePoint r = p.at(t);
    const spacecraft::OrbitSample o = orbit_at(t);
    const math::Vec3 inv = spacecraft::inverse_dynamics_torque_B(model, r.q_B_I, r.w_B, r.wdot_B, o);
    l1_ff += spacecraft::ideal_propellant_rate_kg_per_s(r.tau_ctrl_B, model) * dt;
    l1_inv += spacecraft::ideal_propellant_rate_kg_per_s(inv, model) * dt;
    l1_res += spacecraft::ideal_propellant_rate_kg_per_s(inv - r.tau_ctrl_B, model) * dt;
    max_res = std::max(max_res, (inv - r.tau_ctrl_B).cwiseQuotient(model.max_torque_nm()).cwiseAbs().maxCoeff());
  }
  std::printf("reference: L1 of ff (quadratic control) %.4f kg, of inverse dynamics of the streamed state %.4f kg, "
              "of their difference %.4f kg (max |diff|/tau_max %.4f)\n",
              l1_ff, l1_inv, l1_res, max_res);

  const auto plan_ref = [&](double t) { return p.at(t); };
  const auto inv_ref = [&](double t) {
    ReferencePoint r = p.at(t);
    r.tau_ctrl_B = spacecraft::inverse_dynamics_torque_B(model, r.q_B_I, r.w_B, r.wdot_B, orbit_at(t));
    return r;
  };
  // The control held over each collocation point's Simpson weight (node ±h/6, midpoint ±h/3): same signed impulse
  // per point as the quadrature, ∫|τ| = the L1 cost.
  const Transcription& tr = p.transcription();
  const auto zoh = [&](double t) {
    const int N = tr.segments();
    const double tau = std::clamp((t - t0) / tr.duration_s(), 0.0, 1.0);
    const int k = std::min(N - 1, static_cast<int>(std::floor(tau * N)));
    const double sl = tau * N - k;
    const int j = 2 * k + (sl < 1.0 / 6.0 ? 0 : (sl < 5.0 / 6.0 ? 1 : 2));
    math::Vec3 u;
    for (int i = 0; i < 3; ++i) u(i) = p.variables()[tr.var(j, kUp + i)] - p.variables()[tr.var(j, kUm + i)];
    return math::Vec3(tr.torque_bound_nm().cwiseProduct(u));
  };
  const auto zoh_ref = [&](double t) {
    ReferencePoint r = p.at(t);
    r.tau_ctrl_B = zoh(t);
    return r;
  };
  {
    double l1 = 0;
    for (double t = t0; t < tf; t += dt) l1 += spacecraft::ideal_propellant_rate_kg_per_s(zoh(t), model) * dt;
    std::printf("reference: L1 of the Simpson-weight zero-order hold %.4f kg\n", l1);
  }
  print("ff = Simpson-weight ZOH", fly(zoh_ref, t0, tf, rq.q_B_Lf, model, eph, 10, 0.15));
  print("ff = Simpson-weight ZOH, t_min 0", [&] { auto m = model; m.min_on_time_s = 0.0; return fly(zoh_ref, t0, tf, rq.q_B_Lf, m, eph, 10, 0.15); }());
  if (argc > 4) return 0;
  print("baseline 10 Hz, t_min 40 ms, wn 0.15", fly(plan_ref, t0, tf, rq.q_B_Lf, model, eph, 10, 0.15));
  print("ff = inverse dynamics of reference", fly(inv_ref, t0, tf, rq.q_B_Lf, model, eph, 10, 0.15));
  auto m0 = model;
  m0.min_on_time_s = 0.0;
  print("t_min 0 (no quantisation)", fly(plan_ref, t0, tf, rq.q_B_Lf, m0, eph, 10, 0.15));
  print("t_min 0 + ff = inverse dynamics", fly(inv_ref, t0, tf, rq.q_B_Lf, m0, eph, 10, 0.15));
  print("t_min 4 ms", [&] { auto m = model; m.min_on_time_s = 0.004; return fly(plan_ref, t0, tf, rq.q_B_Lf, m, eph, 10, 0.15); }());
  for (double hz : {2.0, 5.0, 20.0, 25.0}) {
    char name[64];
    std::snprintf(name, sizeof name, "control rate %.0f Hz", hz);
    print(name, fly(plan_ref, t0, tf, rq.q_B_Lf, model, eph, hz, 0.15));
  }
  for (double wn : {0.05, 0.1, 0.3}) {
    char name[64];
    std::snprintf(name, sizeof name, "bandwidth %.2f rad/s", wn);
    print(name, fly(plan_ref, t0, tf, rq.q_B_Lf, model, eph, 10, wn));
  }
  return 0;
}
