// `plan` and `beta-sweep` (docs/design.md §12): eigenaxis, OPM or TCOPM for a maneuver in the synthetic geometry of
// --beta-deg, screened like a plan before it flies (closed loop through the actuator simulator's core, SSV
// metrics, mesh check); `beta-sweep` re-flies the plan's LVLH-relative attitude history under each β's sun.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "cli_error.hpp"
#include "commands.hpp"
#include "frames/attitude_arg.hpp"
#include "planning/eigenaxis.hpp"
#include "planning/optimal/monte_carlo.hpp"
#include "planning/optimal/plan_screening.hpp"
#include "spacecraft/spacecraft_model.hpp"
#include "ssv_output.hpp"
#include "table.hpp"
#include "trajectory/csv.hpp"

namespace gnc::analyze {
namespace {

using planning::optimal::Algorithm;

struct PlanArgs {
  std::string algorithm = "opm", from = "+XVV", to = "-XVV", start = "orbit-noon", trajectory_out;
  double duration_min = 93.0, beta_deg = 0.0, max_tilt_deg = 45.0, max_rate_deg_per_s = 0.2, margin_deg = 1.0;
  int nodes = 93;
  bool no_mesh_check = false;
  double beta_min = -75.0, beta_max = 75.0, step = 5.0;
};

// One planned maneuver, whichever algorithm, with what the outputs need.
struct Planned {
  std::string status = "Solve_Succeeded";
  bool converged = true;
  double propellant_kg = 0.0, solve_time_s = 0.0, t0_s = 0.0, tf_s = 0.0;
  int iterations = 0, starts = 1, starts_agreed = 1;
  std::string best_start;
  planning::optimal::ReferenceSource reference;
  std::shared_ptr<const void> keep_alive;
  planning::optimal::PlanResult result;  // optimal only
  planning::optimal::PlanRequest request;
};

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
  if (a.algorithm != "opm" && a.algorithm != "tcopm") throw InputError("--algorithm must be eigenaxis, opm or tcopm");
  planning::optimal::PlanRequest& rq = p.request;
  rq.algorithm = a.algorithm == "opm" ? Algorithm::kOpm : Algorithm::kTcopm;
  rq.q_B_L0 = from.q_B_L();
  rq.q_B_Lf = to.q_B_L();
  rq.start = {planning::optimal::StartTime::Kind::kAt, start_time(a.start, eph)};
  rq.duration_s = a.duration_min * 60.0;
  rq.segments = a.nodes;
  rq.envelope.max_nadir_tilt_deg = a.max_tilt_deg;
  rq.envelope.max_rate_rel_lvlh_deg_per_s = a.max_rate_deg_per_s;
  rq.thermal.margin_deg = a.margin_deg;
  p.result = planning::optimal::plan(rq, model, eph);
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

void run_plan(GlobalOptions& global, const PlanArgs& a, const CLI::App& sub) {
  const auto& cfg = global.config();
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(a.beta_deg), cfg.orbit);
  const Planned p = make_plan(a, model, eph);
  nlohmann::json out = {{"algorithm", a.algorithm}, {"from", a.from}, {"to", a.to}, {"duration_min", a.duration_min},
                        {"beta_deg", a.beta_deg}, {"status", p.status}, {"converged", p.converged},
                        {"propellant_kg", p.propellant_kg}, {"solve_time_s", p.solve_time_s},
                        {"iterations", p.iterations}, {"starts", p.starts}, {"starts_agreed", p.starts_agreed},
                        {"best_start", p.best_start}, {"nodes", a.algorithm == "eigenaxis" ? 0 : a.nodes}};
  out["model"] = model_json(cfg, model, eph, a.beta_deg);
  if (!p.converged) {
    out["reason"] = p.status;
    if (global.json) print_json(out);
    else std::cout << "plan REJECTED: " << p.status << '\n';
    throw InputError("plan did not converge: " + p.status);
  }
  planning::EigenaxisRequest er;
  er.q_B_L0 = frames::parse_attitude(a.from).q_B_L();
  er.q_B_Lf = frames::parse_attitude(a.to).q_B_L();
  er.t0_s = p.t0_s;
  er.duration_s = a.duration_min * 60.0;
  const double eig_kg = planning::EigenaxisManeuver(er, model, eph).predicted_propellant_kg();
  const auto fl = planning::optimal::fly_closed_loop(p.reference, p.t0_s, p.tf_s, er.q_B_Lf, model, eph,
                                                     cfg.control_rate_hz);
  const thermal::SsvReport flown = planning::optimal::ssv_of(fl.flown, cfg.thermal);
  trajectory::Trajectory planned_traj;
  for (double t = p.t0_s;; t = std::min(p.tf_s, t + 1.0)) {
    const planning::ReferencePoint r = p.reference(t);
    const ephem::EphemerisSnapshot e = eph.at(t);
    planned_traj.push_back({t, r.q_B_I, r.w_B, r.tau_ctrl_B, e.orbit.r_I, e.orbit.v_I, e.sun_I, e.sunlit});
    if (t >= p.tf_s) break;
  }
  const thermal::SsvReport planned = planning::optimal::ssv_of(planned_traj, cfg.thermal);
  if (sub.count("--trajectory-out")) trajectory::write_csv_file(a.trajectory_out, planned_traj);
  out["eigenaxis_propellant_kg"] = eig_kg;
  out["ratio_to_eigenaxis"] = p.propellant_kg / eig_kg;
  out["min_sunlit_avg_rate_deg_per_min"] = flown.min_forward_avg_rate_deg_per_min ? nlohmann::json(*flown.min_forward_avg_rate_deg_per_min) : nlohmann::json();
  out["rate_ssv"] = flown.rate_ssv;
  out["max_cone_dwell_min"] = flown.max_cone_dwell_min;
  out["dwell_ssv"] = flown.dwell_ssv;
  out["final_attitude_error_deg"] = fl.final_attitude_error_deg;
  out["closed_loop"] = {{"propellant_kg", fl.propellant_kg}, {"max_tracking_error_deg", fl.max_tracking_error_deg},
                        {"rms_tracking_error_deg", fl.rms_tracking_error_deg},
                        {"feedforward_ideal_kg", fl.feedforward_ideal_kg}, {"command_ideal_kg", fl.command_ideal_kg},
                        {"tracked_throughout", fl.tracked_throughout}, {"ssv", ssv_json(flown, cfg.thermal)}};
  out["planned_ssv"] = ssv_json(planned, cfg.thermal);
  if (a.algorithm != "eigenaxis") {
    nlohmann::json starts = nlohmann::json::array();
    for (const auto& s : p.result.start_reports)
      starts.push_back({{"name", s.name}, {"converged", s.converged}, {"status", s.status}, {"iterations", s.iterations},
                        {"propellant_kg", s.propellant_kg}, {"solve_time_s", s.solve_time_s}});
    out["start_reports"] = starts;
    if (p.result.thermal) {
      const auto& t = *p.result.thermal;
      out["thermal"] = {{"windows", t.windows}, {"threshold_deg", t.threshold_deg},
                        {"min_window_angle_deg", t.min_window_angle_deg},
                        {"opm_min_window_angle_deg", t.opm_min_window_angle_deg},
                        {"opm_propellant_kg", t.opm_propellant_kg}, {"ratio_to_opm", p.propellant_kg / t.opm_propellant_kg},
                        {"continuation_solves", t.continuation_solves}};
    }
    if (!a.no_mesh_check) {
      const auto m = planning::optimal::mesh_check(p.request, p.result, model, eph);
      out["mesh_check"] = {{"nodes", m.segments}, {"doubled_nodes", m.doubled_segments},
                           {"propellant_kg", m.propellant_kg}, {"doubled_propellant_kg", m.doubled_propellant_kg},
                           {"relative_change", m.relative_change}, {"passed", m.passed}, {"status", m.status}};
    }
  }
  if (global.json) {
    print_json(out);
    return;
  }
  std::cout << a.algorithm << ' ' << a.from << " -> " << a.to << ", " << fixed(a.duration_min, 1) << " min, beta "
            << fixed(a.beta_deg, 1) << " deg: " << p.status << '\n'
            << "  propellant " << fixed(p.propellant_kg, 4) << " kg (eigenaxis " << fixed(eig_kg, 3) << " kg, ratio "
            << fixed(p.propellant_kg / eig_kg, 4) << "), " << p.iterations << " iterations, "
            << fixed(p.solve_time_s, 2) << " s, starts agreed " << p.starts_agreed << '/' << p.starts << '\n'
            << "  closed loop: " << fixed(fl.propellant_kg, 4) << " kg, final error "
            << fixed(fl.final_attitude_error_deg, 3) << " deg\n";
  print_ssv(std::cout, flown, cfg.thermal);
  if (out.contains("mesh_check"))
    std::cout << "  mesh check: " << out["mesh_check"].dump() << '\n';
}

void run_sweep(GlobalOptions& global, const PlanArgs& a) {
  if (a.beta_max < a.beta_min) throw InputError("--beta-max must not be below --beta-min");
  const auto& cfg = global.config();
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(a.beta_deg), cfg.orbit);
  const Planned p = make_plan(a, model, eph);
  if (!p.converged) throw InputError("plan did not converge: " + p.status);
  const auto rows = planning::optimal::beta_sweep([&](double t) { return p.reference(t).q_B_L; }, p.t0_s, p.tf_s, eph,
                                                  cfg.thermal, {a.beta_min, a.beta_max, a.step});
  if (global.json) {
    nlohmann::json betas = nlohmann::json::array();
    for (const auto& r : rows)
      betas.push_back({{"beta_deg", r.beta_deg},
                       {"min_sunlit_avg_rate_deg_per_min",
                        r.min_avg_rate_deg_per_min ? nlohmann::json(*r.min_avg_rate_deg_per_min) : nlohmann::json()},
                       {"rate_ssv", r.rate_ssv}, {"max_cone_dwell_min", r.max_cone_dwell_min},
                       {"dwell_ssv", r.dwell_ssv}, {"sunlit_windows", r.sunlit_windows}});
    print_json({{"algorithm", a.algorithm}, {"from", a.from}, {"to", a.to}, {"planned_at_beta_deg", a.beta_deg},
                {"propellant_kg", p.propellant_kg}, {"betas", betas},
                {"model", model_json(cfg, model, eph, a.beta_deg)}});
    return;
  }
  std::cout << a.algorithm << ' ' << a.from << " -> " << a.to << " planned at beta " << fixed(a.beta_deg, 1)
            << " deg (" << fixed(p.propellant_kg, 4) << " kg), re-flown under each beta\n";
  Table table({"β deg", "min 20-min avg", "rate SSV", "max dwell min", "dwell SSV", "sunlit windows"});
  for (const auto& r : rows)
    table.add_row({fixed(r.beta_deg, 1), r.min_avg_rate_deg_per_min ? fixed(*r.min_avg_rate_deg_per_min, 3) : "-",
                   yes_no(r.rate_ssv), fixed(r.max_cone_dwell_min, 1), yes_no(r.dwell_ssv),
                   std::to_string(r.sunlit_windows)});
  table.print(std::cout);
}

struct McArgs {
  int runs = 20;
  std::uint64_t seed = 1;
  int threads = 1;
  double inertia_pct = 5.0, attitude_deg = 1.0, rate_deg_per_s = 0.01, density_min = 0.5, density_max = 2.0;
  std::string csv;
};

nlohmann::json stats_json(const planning::optimal::Statistics& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"max", s.max},
          {"p05", s.p05},     {"p50", s.p50},   {"p95", s.p95}};
}

void run_montecarlo(GlobalOptions& global, const PlanArgs& a, const McArgs& m, const CLI::App& sub) {
  namespace opt = planning::optimal;
  opt::DispersionSpec spec;
  spec.inertia_fraction = m.inertia_pct / 100.0;
  spec.attitude_deg = m.attitude_deg;
  spec.rate_deg_per_s = m.rate_deg_per_s;
  spec.density_min = m.density_min;
  spec.density_max = m.density_max;
  if (m.density_max < m.density_min) throw InputError("--density-max must not be below --density-min");
  opt::validate_dispersion(spec);
  const auto& cfg = global.config();
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(a.beta_deg), cfg.orbit);
  const auto t_begin = std::chrono::steady_clock::now();
  const Planned p = make_plan(a, model, eph);
  if (!p.converged) throw InputError("plan did not converge: " + p.status);
  const math::Quat q_f = frames::parse_attitude(a.to).q_B_L();
  const opt::FlightOptions fo{cfg.control_rate_hz, 1.0};
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count(); };
  std::cerr << "montecarlo: " << a.algorithm << " planned " << fixed(p.propellant_kg, 4) << " kg in "
            << fixed(p.solve_time_s, 2) << " s; flying " << m.runs << " dispersed runs (seed " << m.seed << ")\n";

  opt::Dispersion nominal_d;
  nominal_d.inertia_kg_m2 = model.inertia_kg_m2;
  const opt::MonteCarloRun nominal =
      opt::fly_dispersed(p.reference, p.t0_s, p.tf_s, q_f, model, eph, cfg.thermal, nominal_d, fo);

  std::vector<opt::MonteCarloRun> runs(static_cast<std::size_t>(m.runs));
  std::atomic<int> next{0}, done{0};
  std::mutex progress;
  double last_print = elapsed();
  const auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < m.runs;) {
      opt::RandomStream rs(m.seed, static_cast<std::uint64_t>(i));
      const opt::Dispersion d = opt::sample_dispersion(model, spec, rs);
      opt::MonteCarloRun r = opt::fly_dispersed(p.reference, p.t0_s, p.tf_s, q_f, model, eph, cfg.thermal, d, fo);
      r.index = i;
      runs[static_cast<std::size_t>(i)] = r;
      const int n = ++done;
      const std::lock_guard<std::mutex> lock(progress);
      const double now = elapsed();
      if (now - last_print >= 1.0 || n == m.runs || n == 1) {
        last_print = now;
        std::cerr << "montecarlo: " << n << '/' << m.runs << " runs, " << fixed(now, 1) << " s elapsed\n";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(m.threads, m.runs); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  std::vector<double> prop, ferr, terr, rate, dwell, dens, att, wofs;
  int rate_ssv = 0, dwell_ssv = 0, untracked = 0, no_window = 0;
  for (const auto& r : runs) {
    prop.push_back(r.propellant_kg);
    ferr.push_back(r.final_attitude_error_deg);
    terr.push_back(r.max_tracking_error_deg);
    if (r.min_avg_rate_deg_per_min) rate.push_back(*r.min_avg_rate_deg_per_min);
    else ++no_window;
    dwell.push_back(r.max_cone_dwell_min);
    dens.push_back(r.dispersion.density_scale);
    att.push_back(math::rad_to_deg(r.dispersion.attitude_rotation_rad.norm()));
    wofs.push_back(math::rad_to_deg(r.dispersion.rate_offset_rad_per_s.cwiseAbs().maxCoeff()));
    rate_ssv += r.rate_ssv ? 1 : 0;
    dwell_ssv += r.dwell_ssv ? 1 : 0;
    untracked += r.tracked_throughout ? 0 : 1;
  }
  const auto S = [](const std::vector<double>& v) { return opt::statistics(v); };
  if (sub.count("--csv")) {
    std::ofstream f(m.csv);
    if (!f) throw InputError("--csv: cannot write '" + m.csv + "'");
    f << "run,density_scale,attitude_error_deg,rate_offset_x_deg_per_s,rate_offset_y_deg_per_s,rate_offset_z_deg_per_s,"
         "J_xx,J_yy,J_zz,J_xy,J_xz,J_yz,propellant_kg,final_attitude_error_deg,max_tracking_error_deg,"
         "min_sunlit_avg_rate_deg_per_min,rate_ssv,max_cone_dwell_min,dwell_ssv\n";
    f.precision(10);
    for (const auto& r : runs) {
      const auto& J = r.dispersion.inertia_kg_m2;
      const math::Vec3 w = r.dispersion.rate_offset_rad_per_s * (180.0 / M_PI);
      f << r.index << ',' << r.dispersion.density_scale << ',' << math::rad_to_deg(r.dispersion.attitude_rotation_rad.norm())
        << ',' << w.x() << ',' << w.y() << ',' << w.z() << ',' << J(0, 0) << ',' << J(1, 1) << ',' << J(2, 2) << ','
        << J(0, 1) << ',' << J(0, 2) << ',' << J(1, 2) << ',' << r.propellant_kg << ',' << r.final_attitude_error_deg
        << ',' << r.max_tracking_error_deg << ','
        << (r.min_avg_rate_deg_per_min ? std::to_string(*r.min_avg_rate_deg_per_min) : std::string()) << ','
        << (r.rate_ssv ? 1 : 0) << ',' << r.max_cone_dwell_min << ',' << (r.dwell_ssv ? 1 : 0) << '\n';
    }
  }
  if (global.json) {
    nlohmann::json per_run = nlohmann::json::array();
    for (const auto& r : runs)
      per_run.push_back({{"run", r.index}, {"density_scale", r.dispersion.density_scale},
                         {"attitude_error_deg", math::rad_to_deg(r.dispersion.attitude_rotation_rad.norm())},
                         {"propellant_kg", r.propellant_kg}, {"final_attitude_error_deg", r.final_attitude_error_deg},
                         {"min_sunlit_avg_rate_deg_per_min",
                          r.min_avg_rate_deg_per_min ? nlohmann::json(*r.min_avg_rate_deg_per_min) : nlohmann::json()},
                         {"rate_ssv", r.rate_ssv}, {"max_cone_dwell_min", r.max_cone_dwell_min},
                         {"dwell_ssv", r.dwell_ssv}});
    print_json({{"algorithm", a.algorithm}, {"from", a.from}, {"to", a.to}, {"duration_min", a.duration_min},
                {"beta_deg", a.beta_deg}, {"runs", m.runs}, {"seed", m.seed},
                {"dispersions",
                 {{"inertia_fraction", spec.inertia_fraction}, {"attitude_deg", spec.attitude_deg},
                  {"rate_deg_per_s", spec.rate_deg_per_s}, {"density_scale_min", spec.density_min},
                  {"density_scale_max", spec.density_max},
                  {"note", "inertia elementwise uniform, redrawn until physical; attitude: angle uniform in [0, bound] "
                           "about a random axis; rate: per axis uniform; density: log-uniform"}}},
                {"planned_propellant_kg", p.propellant_kg}, {"solve_time_s", p.solve_time_s},
                {"nominal", {{"propellant_kg", nominal.propellant_kg},
                             {"final_attitude_error_deg", nominal.final_attitude_error_deg},
                             {"min_sunlit_avg_rate_deg_per_min", nominal.min_avg_rate_deg_per_min
                                                                    ? nlohmann::json(*nominal.min_avg_rate_deg_per_min)
                                                                    : nlohmann::json()},
                             {"rate_ssv", nominal.rate_ssv}, {"max_cone_dwell_min", nominal.max_cone_dwell_min},
                             {"dwell_ssv", nominal.dwell_ssv}}},
                {"statistics",
                 {{"propellant_kg", stats_json(S(prop))}, {"final_attitude_error_deg", stats_json(S(ferr))},
                  {"max_tracking_error_deg", stats_json(S(terr))},
                  {"min_sunlit_avg_rate_deg_per_min", stats_json(S(rate))},
                  {"max_cone_dwell_min", stats_json(S(dwell))}, {"density_scale", stats_json(S(dens))},
                  {"initial_attitude_error_deg", stats_json(S(att))},
                  {"initial_rate_offset_max_axis_deg_per_s", stats_json(S(wofs))}}},
                {"rate_ssv_runs", rate_ssv}, {"dwell_ssv_runs", dwell_ssv}, {"runs_without_sunlit_window", no_window},
                {"runs_left_tracking", untracked}, {"wall_time_s", elapsed()}, {"per_run", per_run},
                {"model", model_json(cfg, model, eph, a.beta_deg)}});
    return;
  }
  std::cout << "montecarlo " << a.algorithm << ' ' << a.from << " -> " << a.to << ", beta " << fixed(a.beta_deg, 1)
            << " deg: " << m.runs << " runs, seed " << m.seed << "; planned " << fixed(p.propellant_kg, 4)
            << " kg, nominal flight " << fixed(nominal.propellant_kg, 4) << " kg\n"
            << "  dispersions: inertia +-" << fixed(m.inertia_pct, 1) << " %, attitude <= " << fixed(m.attitude_deg, 2)
            << " deg, rate +-" << fixed(m.rate_deg_per_s, 4) << " deg/s per axis, density x" << fixed(m.density_min, 2)
            << "..x" << fixed(m.density_max, 2) << '\n';
  Table table({"metric", "mean", "std", "min", "p05", "p50", "p95", "max"});
  const auto row = [&](const std::string& name, const std::vector<double>& v, int digits) {
    const opt::Statistics s = S(v);
    table.add_row({name, fixed(s.mean, digits), fixed(s.std, digits), fixed(s.min, digits), fixed(s.p05, digits),
                   fixed(s.p50, digits), fixed(s.p95, digits), fixed(s.max, digits)});
  };
  row("propellant kg", prop, 4);
  row("final att. error deg", ferr, 4);
  row("max tracking error deg", terr, 4);
  row("min sunlit 20-min avg deg/min", rate, 3);
  row("max cone dwell min", dwell, 2);
  table.print(std::cout);
  std::cout << "  rate SSV in " << rate_ssv << '/' << m.runs << " runs, dwell SSV in " << dwell_ssv << '/' << m.runs
            << " runs" << (no_window ? " (" + std::to_string(no_window) + " runs without a sunlit window)" : "") << '\n';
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

}  // namespace

void add_plan_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "Plan and screen an eigenaxis, OPM or TCOPM maneuver");
  add_common(sub, *args);
  sub->add_option("--trajectory-out", args->trajectory_out, "Write the planned trajectory CSV (docs/design.md §12)");
  sub->add_flag("--no-mesh-check", args->no_mesh_check, "Skip the doubled-mesh re-solve");
  sub->callback([&global, args, sub] { run_plan(global, *args, *sub); });
}

void add_beta_sweep_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("beta-sweep", "SSV metrics of a plan re-flown over a range of beta");
  add_common(sub, *args);
  add_number(sub, "--beta-min", args->beta_min, -90.0, 90.0, "First beta, deg (default -75)");
  add_number(sub, "--beta-max", args->beta_max, -90.0, 90.0, "Last beta, deg (default 75)");
  add_number(sub, "--step", args->step, 0.1, 90.0, "Beta step, deg (default 5)");
  sub->callback([&global, args] { run_sweep(global, *args); });
}

void add_montecarlo_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<PlanArgs>();
  auto mc = std::make_shared<McArgs>();
  CLI::App* sub = app.add_subcommand("montecarlo", "Fly a plan closed loop under dispersed inertia, initial state and density");
  add_common(sub, *args);
  sub->add_option("--runs", mc->runs, "Number of dispersed runs (default 20)")->check(CLI::Range(1, 100000));
  sub->add_option("--seed", mc->seed, "Random seed (unsigned integer, default 1)")
      ->check(CLI::Validator(
          [](const std::string& v) {
            const bool digits = !v.empty() && v.size() <= 19 && v.find_first_not_of("0123456789") == std::string::npos;
            return digits ? std::string() : "--seed must be an unsigned integer below 10^19, got '" + v + "'";
          },
          "UINT"));
  sub->add_option("--threads", mc->threads, "Parallel runs (default 1: the machine is shared)")->check(CLI::Range(1, 64));
  add_number(sub, "--inertia-pct", mc->inertia_pct, 0.0, 49.0, "Inertia dispersion per element, +- percent (default 5)");
  add_number(sub, "--attitude-deg", mc->attitude_deg, 0.0, 180.0, "Initial attitude error bound, deg (default 1)");
  add_number(sub, "--rate-deg-per-s", mc->rate_deg_per_s, 0.0, 10.0, "Initial rate error per axis, deg/s (default 0.01)");
  add_number(sub, "--density-min", mc->density_min, 1e-3, 1e3, "Lowest density scale (default 0.5)");
  add_number(sub, "--density-max", mc->density_max, 1e-3, 1e3, "Highest density scale (default 2)");
  sub->add_option("--csv", mc->csv, "Write one row per run (dispersions and metrics)");
  sub->callback([&global, args, mc, sub] { run_montecarlo(global, *args, *mc, *sub); });
}

}  // namespace gnc::analyze
