#include "plan_args.hpp"

#include <stdexcept>

#include "cli_error.hpp"
#include "frames/attitude_arg.hpp"
#include "mpi_batch.hpp"
#include "options.hpp"
#include "planning/eigenaxis.hpp"
#include "planning/optimal/optimal_plan.hpp"
#include "planning/optimal/transcription.hpp"

namespace gnc::analyze {

using planning::optimal::Algorithm;

double start_time(const std::string& s, const ephem::EphemerisModel& eph) {
  if (s == "orbit-noon") return eph.next_orbit_noon(0.0);
  if (s.rfind("t=", 0) == 0) {
    try {
      return std::stod(s.substr(2));
    } catch (const std::exception&) {
    }
  }
  throw InputError("--start must be orbit-noon or t=SECONDS, got '" + s + "'");
}

planning::optimal::PlanRequest plan_request(const PlanArgs& a, const ephem::EphemerisModel& eph) {
  if (a.algorithm != "opm" && a.algorithm != "tcopm") throw InputError("--algorithm must be eigenaxis, opm or tcopm");
  planning::optimal::PlanRequest rq;
  rq.algorithm = a.algorithm == "opm" ? Algorithm::kOpm : Algorithm::kTcopm;
  rq.q_B_L0 = frames::parse_attitude(a.from).q_B_L();
  rq.q_B_Lf = frames::parse_attitude(a.to).q_B_L();
  rq.start = {planning::optimal::StartTime::Kind::kAt, start_time(a.start, eph)};
  rq.duration_s = a.duration_min * 60.0;
  rq.segments = a.nodes;
  rq.envelope.max_nadir_tilt_deg = a.max_tilt_deg;
  rq.envelope.max_rate_rel_lvlh_deg_per_s = a.max_rate_deg_per_s;
  rq.thermal.margin_deg = a.margin_deg;
  return rq;
}

Planned make_plan(const PlanArgs& a, const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph) {
  const frames::AttitudeTarget from = frames::parse_attitude(a.from), to = frames::parse_attitude(a.to);
  Planned p;
  if (a.algorithm == "eigenaxis") {
    planning::EigenaxisRequest er;
    er.q_B_L0 = from.q_B_L();
    er.q_B_Lf = to.q_B_L();
    er.t0_s = start_time(a.start, eph);
    er.duration_s = a.duration_min * 60.0;
    auto m = std::make_shared<planning::EigenaxisManeuver>(er, model, eph);
    p.propellant_kg = m->predicted_propellant_kg();
    p.t0_s = m->t0_s();
    p.tf_s = m->tf_s();
    p.reference = [m](double t) { return m->at(t); };
    p.keep_alive = m;
    p.best_start = "eigenaxis-short";
    p.iterations = 0;
    return p;
  }
  p.request = plan_request(a, eph);
  p.result = planning::optimal::plan(p.request, model, eph);
  p.status = p.result.status;
  p.converged = p.result.converged;
  p.propellant_kg = p.result.propellant_kg;
  p.solve_time_s = p.result.solve_time_s;
  p.iterations = p.result.iterations;
  p.starts = p.result.starts;
  p.starts_agreed = p.result.starts_agreed;
  p.best_start = p.result.best_start;
  if (p.result.plan) {
    auto plan = p.result.plan;
    p.t0_s = plan->t0_s();
    p.tf_s = plan->tf_s();
    p.reference = [plan](double t) { return plan->at(t); };
  }
  return p;
}

Planned plan_on_ranks(const PlanArgs& a, const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph,
                      const MpiBatch* mpi) {
  // The eigenaxis maneuver is a closed form: every rank builds the same one.
  if (mpi == nullptr || mpi->size() == 1 || a.algorithm == "eigenaxis") return make_plan(a, model, eph);
  std::vector<double> shared;  // [TCOPM grid?, the solution vector...]
  Planned p;
  if (mpi->root()) {
    p = make_plan(a, model, eph);
    if (!p.converged || !p.result.plan) throw InputError("plan did not converge: " + p.status);
    shared.push_back(p.result.plan->transcription().thermal() ? 1.0 : 0.0);
    const auto& x = p.result.plan->variables();
    shared.insert(shared.end(), x.begin(), x.end());
  }
  mpi->broadcast(shared);
  if (mpi->root()) return p;
  // Rebuilt from rank 0's solution on the same grid: one solve for the whole job, and the same reference bit for bit.
  p.request = plan_request(a, eph);
  if (shared.at(0) == 0.0) p.request.algorithm = Algorithm::kOpm;
  const auto plan = planning::optimal::rebuild_plan(p.request, shared.at(0) != 0.0,
                                                    std::vector<double>(shared.begin() + 1, shared.end()), model, eph);
  p.t0_s = plan->t0_s();
  p.tf_s = plan->tf_s();
  p.propellant_kg = plan->propellant_kg();
  p.reference = [plan](double t) { return plan->at(t); };
  p.keep_alive = plan;
  return p;
}

nlohmann::json model_json(const config::IssConfig& cfg, const spacecraft::SpacecraftModel& m,
                          const ephem::EphemerisModel& eph, double beta_deg) {
  nlohmann::json inertia = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back({m.inertia_kg_m2(r, 0), m.inertia_kg_m2(r, 1), m.inertia_kg_m2(r, 2)});
  const ephem::EphemerisSnapshot s0 = eph.at(0.0);
  return {{"inertia_kg_m2", inertia},
          {"thruster_arm_m", {m.thruster_arm_m.x(), m.thruster_arm_m.y(), m.thruster_arm_m.z()}},
          {"jet_thrust_n", m.jet_thrust_n},
          {"isp_s", m.isp_s},
          {"g0_m_per_s2", spacecraft::kStandardGravity_m_per_s2},
          {"min_on_time_s", m.min_on_time_s},
          {"orbit",
           {{"altitude_m", cfg.orbit.altitude_m},
            {"inclination_deg", math::rad_to_deg(cfg.orbit.inclination_rad)},
            {"raan_deg", 0.0},
            {"mu_m3_per_s2", cfg.orbit.earth.mu_m3_per_s2},
            {"earth_radius_m", cfg.orbit.earth.radius_m},
            {"period_s", eph.orbit().period_s()}}},
          {"sun", {{"geometry", "synthetic-beta (docs/design.md §7)"}, {"beta_deg", beta_deg},
                   {"sun_eci", {s0.sun_I.x(), s0.sun_I.y(), s0.sun_I.z()}}}},
          {"aero",
           {{"rho0_kg_per_m3", cfg.aero.rho0_kg_per_m3}, {"drag_coefficient", cfg.aero.drag_coefficient},
            {"area_m2", cfg.aero.area_m2}, {"r_cp_m", {cfg.aero.r_cp_m.x(), cfg.aero.r_cp_m.y(), cfg.aero.r_cp_m.z()}}}}};
}

void add_common(CLI::App* sub, PlanArgs& a) {
  sub->add_option("--algorithm", a.algorithm, "eigenaxis, opm or tcopm")->capture_default_str();
  sub->add_option("--from", a.from, "Start attitude: +XVV, -XVV or ypr:Y,P,R")->capture_default_str();
  sub->add_option("--to", a.to, "End attitude")->capture_default_str();
  add_number(sub, "--duration-min", a.duration_min, 1.0, 200.0, "Duration, min (default 93; at most one orbit)");
  sub->add_option("--start", a.start, "orbit-noon or t=SECONDS")->capture_default_str();
  add_number(sub, "--beta-deg", a.beta_deg, -90.0, 90.0, "Beta of the synthetic geometry, deg (default 0)");
  sub->add_option("--nodes", a.nodes, "Hermite-Simpson segments (default 93)")->check(CLI::Range(4, 2000));
  add_number(sub, "--max-tilt-deg", a.max_tilt_deg, 0.0, 180.0, "Envelope: nadir tilt limit, deg (default 45)");
  add_number(sub, "--max-rate-deg-per-s", a.max_rate_deg_per_s, 1e-6, 10.0, "Envelope: rate relative to LVLH (default 0.2)");
  add_number(sub, "--margin-deg", a.margin_deg, 0.0, 30.0, "TCOPM window margin above 33.4 deg (default 1)");
}

}  // namespace gnc::analyze
