#include "planning/optimal/plan_screening.hpp"

#include <cmath>
#include <cstdio>

#include "planning/eigenaxis.hpp"
#include "planning/optimal/initial_guess.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "spacecraft/orbit_sampler.hpp"
#include "spacecraft/thrusters.hpp"
#include "thermal/ssv_batch.hpp"
#include "trajectory/sun_samples.hpp"

namespace gnc::planning::optimal {

using math::Quat;
using math::Vec3;

thermal::SsvReport ssv_of(const trajectory::Trajectory& t, const thermal::SsvThresholds& th) {
  return thermal::evaluate_ssv(trajectory::sun_samples(t), th);
}

ClosedLoopFlight fly_closed_loop(const ReferenceSource& reference, double t0_s, double tf_s, const Quat& q_B_Lf,
                                 const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris,
                                 double control_rate_hz, double sample_dt_s,
                                 const std::optional<spacecraft::AttitudeState>& initial,
                                 const spacecraft::ActuatorSimOptions& sim_options) {
  const double dt = 1.0 / control_rate_hz;
  spacecraft::ActuatorSimCore sim(model, sim_options);
  const ReferencePoint r0 = reference(t0_s);
  const spacecraft::AttitudeState s0 = initial.value_or(spacecraft::AttitudeState{r0.q_B_I, r0.w_B});
  sim.reset(t0_s, s0.q_B_I, s0.w_B);
  const spacecraft::OrbitSampler orbit_at = spacecraft::orbit_sampler(ephemeris);
  const auto ticks = static_cast<long long>(std::llround((tf_s - t0_s) / dt));
  const auto every = std::max<long long>(1, std::llround(sample_dt_s / dt));
  ClosedLoopFlight out;
  const auto record = [&](double t, const Quat& q, const Vec3& w, const Vec3& tau) {
    const ephem::EphemerisSnapshot e = ephemeris.at(t);
    out.flown.push_back({t, q, w, tau, e.orbit.r_I, e.orbit.v_I, e.sun_I, e.sunlit});
  };
  record(t0_s, s0.q_B_I, s0.w_B, Vec3::Zero());
  spacecraft::ActuatorTick tick;
  double sum_sq_error = 0.0;
  for (long long k = 0; k < ticks; ++k) {
    const double t = t0_s + static_cast<double>(k) * dt;
    const ReferencePoint ref = reference(t);
    tick = sim.step(ephemeris.at(t), orbit_at, to_command(ref), dt);
    out.tracked_throughout = out.tracked_throughout && tick.mode == spacecraft::ActuatorMode::kTracking;
    const double err_deg = math::rad_to_deg(tick.attitude_error_rad);
    out.max_tracking_error_deg = std::max(out.max_tracking_error_deg, err_deg);
    sum_sq_error += err_deg * err_deg;
    out.feedforward_ideal_kg += spacecraft::ideal_propellant_rate_kg_per_s(ref.tau_ctrl_B, model) * dt;
    out.command_ideal_kg += spacecraft::ideal_propellant_rate_kg_per_s(tick.tau_cmd_B, model) * dt;
    out.feedback_ideal_kg += spacecraft::ideal_propellant_rate_kg_per_s(tick.tau_cmd_B - ref.tau_ctrl_B, model) * dt;
    if ((k + 1) % every == 0 || k + 1 == ticks) record(tick.t_s, tick.q_B_I, tick.w_B, tick.tau_applied_B);
  }
  out.propellant_kg = tick.propellant_used_kg;
  out.rms_tracking_error_deg = ticks > 0 ? std::sqrt(sum_sq_error / static_cast<double>(ticks)) : 0.0;
  out.final_attitude_error_deg = math::rad_to_deg(math::attitude_error_rad(tick.q_B_L, q_B_Lf));
  return out;
}

std::vector<BetaSweepRow> beta_sweep(const std::function<Quat(double)>& q_B_L_at, double t0_s, double tf_s,
                                     const ephem::EphemerisModel& ephemeris, const thermal::SsvThresholds& th,
                                     const BetaSweepRange& range, double dt_s) {
  const double since_noon = t0_s - ephemeris.orbit_noon_at_or_before(t0_s);
  const auto n_t = static_cast<long long>(std::ceil((tf_s - t0_s) / dt_s - 1e-9));
  std::vector<Quat> q_B_L;
  for (long long k = 0; k <= n_t; ++k) q_B_L.push_back(q_B_L_at(std::min(tf_s, t0_s + static_cast<double>(k) * dt_s)));
  std::vector<BetaSweepRow> rows;
  const int n_b = static_cast<int>(std::floor((range.max_deg - range.min_deg) / range.step_deg + 1e-9));
  for (int b = 0; b <= n_b; ++b) {
    const double beta = range.min_deg + b * range.step_deg;
    const auto eb = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(beta), ephemeris.orbit().params());
    const double t0b = eb.next_orbit_noon(0.0) + since_noon;
    trajectory::Trajectory tr;
    for (long long k = 0; k <= n_t; ++k) {
      const double dtk = std::min(tf_s - t0_s, static_cast<double>(k) * dt_s);
      const ephem::EphemerisSnapshot e = eb.at(t0b + dtk);
      trajectory::TrajectorySample s;
      s.t_s = t0b + dtk;
      s.q_B_I = (q_B_L[static_cast<std::size_t>(k)] * e.q_L_I).normalized();
      s.sun_I = e.sun_I;
      s.sunlit = e.sunlit;
      s.r_I = e.orbit.r_I;
      s.v_I = e.orbit.v_I;
      tr.push_back(s);
    }
    const thermal::SsvReport rep = ssv_of(tr, th);
    rows.push_back({beta, rep.min_forward_avg_rate_deg_per_min, rep.rate_ssv, rep.max_cone_dwell_min, rep.dwell_ssv,
                    rep.sunlit_windows});
  }
  return rows;
}

MeshCheck mesh_check(const PlanRequest& request, const PlanResult& result, const spacecraft::SpacecraftModel& model,
                     const ephem::EphemerisModel& ephemeris) {
  MeshCheck m;
  m.segments = request.segments;
  m.doubled_segments = 2 * request.segments;
  m.propellant_kg = result.propellant_kg;
  if (!result.plan) {
    m.status = "no plan";
    return m;
  }
  PlanRequest fine = request;
  fine.segments = m.doubled_segments;
  const Transcription tr(fine, model, ephemeris);
  const std::vector<SunlitWindow> windows = thermal_windows(tr, ephemeris);
  PrimalDual g;
  g.x = guess_from_plan(tr, *result.plan);
  const double target = request.algorithm == Algorithm::kTcopm
                            ? math::deg_to_rad(request.thermal.min_angle_deg + request.thermal.margin_deg)
                            : 0.0;
  const NlpSolve s = solve_nlp(tr, windows, target, std::move(g), StartMode::kPrimal, request.solver, request.cancel);
  m.doubled_converged = s.converged;
  m.status = s.status;
  m.doubled_propellant_kg = s.outcome.objective_kg;
  m.relative_change = std::abs(m.doubled_propellant_kg - m.propellant_kg) / std::max(m.propellant_kg, 1e-9);
  m.passed = s.converged && m.relative_change < 0.01;
  return m;
}

PlanScreening screen_plan(const PlanRequest& request, const PlanResult& result, const spacecraft::SpacecraftModel& model,
                          const ephem::EphemerisModel& ephemeris, const ScreeningOptions& options) {
  PlanScreening sc;
  if (!result.plan) {
    sc.verdict = "not screened: no plan (" + result.status + ")";
    return sc;
  }
  const OptimalPlan& plan = *result.plan;
  sc.planned_ssv = ssv_of(plan.sample(options.sample_dt_s), options.thresholds);
  sc.closed_loop = fly_closed_loop([&](double t) { return plan.at(t); }, plan.t0_s(), plan.tf_s(), request.q_B_Lf, model,
                                   ephemeris, options.control_rate_hz, options.sample_dt_s);
  sc.flown_ssv = ssv_of(sc.closed_loop.flown, options.thresholds);
  if (options.beta_sweep)
    sc.beta_sweep = beta_sweep([&](double t) { return plan.at(t).q_B_L; }, plan.t0_s(), plan.tf_s(), ephemeris,
                               options.thresholds, options.sweep);
  if (options.mesh_check) sc.mesh = mesh_check(request, result, model, ephemeris);
  EigenaxisRequest er;
  er.q_B_L0 = request.q_B_L0;
  er.q_B_Lf = request.q_B_Lf;
  er.t0_s = plan.t0_s();
  er.duration_s = request.duration_s;
  sc.eigenaxis_propellant_kg = EigenaxisManeuver(er, model, ephemeris).predicted_propellant_kg();
  sc.passed = !sc.flown_ssv.rate_ssv && !sc.flown_ssv.dwell_ssv && (!sc.mesh || sc.mesh->passed);
  char buf[400];
  const double min_avg = sc.flown_ssv.min_forward_avg_rate_deg_per_min.value_or(-1.0);
  std::snprintf(buf, sizeof buf,
                "%s %s: planned %.3f kg (eigenaxis %.2f kg), flown %.3f kg, final error %.3f deg; SSV rate %s "
                "(min sunlit avg %s deg/min), dwell %s (max %.1f min); mesh %s",
                to_string(request.algorithm), sc.passed ? "PASSED" : "FAILED", result.propellant_kg,
                sc.eigenaxis_propellant_kg, sc.closed_loop.propellant_kg, sc.closed_loop.final_attitude_error_deg,
                sc.flown_ssv.rate_ssv ? "YES" : "no", min_avg < 0 ? "n/a" : std::to_string(min_avg).substr(0, 5).c_str(),
                sc.flown_ssv.dwell_ssv ? "YES" : "no", sc.flown_ssv.max_cone_dwell_min,
                !sc.mesh ? "not run" : (sc.mesh->passed ? "ok" : "FAILED"));
  sc.verdict = buf;
  return sc;
}

}  // namespace gnc::planning::optimal
