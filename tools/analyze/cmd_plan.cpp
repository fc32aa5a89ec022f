// `plan` and `beta-sweep` (docs/design.md §12): eigenaxis, OPM or TCOPM for a maneuver in the synthetic geometry of
// --beta-deg, screened like a plan before it flies (closed loop through the actuator simulator's core, SSV
// metrics, mesh check); `beta-sweep` re-flies the plan's LVLH-relative attitude history under each β's sun.
#include <cmath>
#include <iostream>
#include <optional>

#include "cli_error.hpp"
#include "commands.hpp"
#include "frames/attitude_arg.hpp"
#include "mpi_batch.hpp"
#include "plan_args.hpp"
#include "planning/eigenaxis.hpp"
#include "planning/optimal/batch_records.hpp"
#include "planning/optimal/plan_screening.hpp"
#include "spacecraft/spacecraft_model.hpp"
#include "ssv_output.hpp"
#include "table.hpp"
#include "trajectory/csv.hpp"

namespace gnc::analyze {
namespace {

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
  std::optional<MpiBatch> mpi;
  if (a.mpi) mpi.emplace();
  const Planned p = plan_on_ranks(a, model, eph, mpi ? &*mpi : nullptr);
  if (!p.converged) throw InputError("plan did not converge: " + p.status);
  const auto q_B_L_at = [&](double t) { return p.reference(t).q_B_L; };
  std::vector<planning::optimal::BetaSweepRow> rows;
  if (mpi) {
    // One β per case, at the β the serial sweep would use (min + k step), so the rows are the same bit for bit.
    const int n = static_cast<int>(std::floor((a.beta_max - a.beta_min) / a.step + 1e-9)) + 1;
    const auto records = mpi->run(
        n,
        [&](int k) {
          const double beta = a.beta_min + k * a.step;
          return planning::optimal::encode(
              planning::optimal::beta_sweep(q_B_L_at, p.t0_s, p.tf_s, eph, cfg.thermal, {beta, beta, a.step}).at(0));
        },
        [](int) {});
    if (!mpi->root()) return;
    for (const auto& r : records) rows.push_back(planning::optimal::decode_beta_sweep_row(r));
  } else {
    rows = planning::optimal::beta_sweep(q_B_L_at, p.t0_s, p.tf_s, eph, cfg.thermal, {a.beta_min, a.beta_max, a.step});
  }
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
  sub->add_flag("--mpi", args->mpi, "Spread the betas over the ranks of an MPI job (mpirun -np N ...; docs/deployment.md)");
  sub->callback([&global, args] { run_sweep(global, *args); });
}

}  // namespace gnc::analyze
