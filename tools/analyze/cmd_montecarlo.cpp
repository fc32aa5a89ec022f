// `montecarlo` (docs/design.md §12): a plan flown closed loop under dispersed inertia, initial state and density, on
// threads or over the ranks of an MPI job (--mpi), with the same runs either way.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "cli_error.hpp"
#include "commands.hpp"
#include "frames/attitude_arg.hpp"
#include "mpi_batch.hpp"
#include "options.hpp"
#include "plan_args.hpp"
#include "planning/optimal/batch_records.hpp"
#include "planning/optimal/monte_carlo.hpp"
#include "table.hpp"

namespace gnc::analyze {
namespace {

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
  if (a.mpi && m.threads > 1)
    throw InputError("--threads with --mpi: each rank flies one run at a time; the rank count is the parallelism "
                     "(mpirun -np N)");
  std::optional<MpiBatch> mpi;
  if (a.mpi) mpi.emplace();
  const bool root = !mpi || mpi->root();
  const auto& cfg = global.config();
  const auto model = spacecraft::make_spacecraft_model(cfg);
  const auto eph = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(a.beta_deg), cfg.orbit);
  const auto t_begin = std::chrono::steady_clock::now();
  const Planned p = plan_on_ranks(a, model, eph, mpi ? &*mpi : nullptr);
  if (!p.converged) throw InputError("plan did not converge: " + p.status);
  const math::Quat q_f = frames::parse_attitude(a.to).q_B_L();
  const opt::FlightOptions fo{cfg.control_rate_hz, 1.0};
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count(); };
  const int ranks = mpi ? mpi->size() : 1;
  if (root)
    std::cerr << "montecarlo: " << a.algorithm << " planned " << fixed(p.propellant_kg, 4) << " kg in "
              << fixed(p.solve_time_s, 2) << " s; flying " << m.runs << " dispersed runs (seed " << m.seed << ")"
              << (mpi ? " on " + std::to_string(ranks) + " MPI ranks" : std::string()) << '\n';

  // A run's draw depends only on (seed, index), so where it is flown does not change it.
  const auto fly_run = [&](int i) {
    opt::RandomStream rs(m.seed, static_cast<std::uint64_t>(i));
    const opt::Dispersion d = opt::sample_dispersion(model, spec, rs);
    opt::MonteCarloRun r = opt::fly_dispersed(p.reference, p.t0_s, p.tf_s, q_f, model, eph, cfg.thermal, d, fo);
    r.index = i;
    return r;
  };
  std::mutex progress_mutex;
  double last_print = elapsed();
  const auto progress = [&](int done) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    const double now = elapsed();
    if (now - last_print >= 1.0 || done == m.runs || done == 1) {
      last_print = now;
      std::cerr << "montecarlo: " << done << '/' << m.runs << " runs, " << fixed(now, 1) << " s elapsed\n";
    }
  };

  std::vector<opt::MonteCarloRun> runs(static_cast<std::size_t>(m.runs));
  if (mpi) {
    const auto records = mpi->run(m.runs, [&](int i) { return opt::encode(fly_run(i)); }, progress);
    if (!root) return;
    for (std::size_t i = 0; i < records.size(); ++i) runs[i] = opt::decode_monte_carlo_run(records[i]);
  } else {
    std::atomic<int> next{0}, done{0};
    const auto worker = [&] {
      for (int i; (i = next.fetch_add(1)) < m.runs;) {
        runs[static_cast<std::size_t>(i)] = fly_run(i);
        progress(++done);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min(m.threads, m.runs); ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }
  opt::Dispersion nominal_d;
  nominal_d.inertia_kg_m2 = model.inertia_kg_m2;
  const opt::MonteCarloRun nominal =
      opt::fly_dispersed(p.reference, p.t0_s, p.tf_s, q_f, model, eph, cfg.thermal, nominal_d, fo);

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
                {"runs_left_tracking", untracked}, {"wall_time_s", elapsed()}, {"mpi_ranks", ranks}, {"per_run", per_run},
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

}  // namespace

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
  sub->add_flag("--mpi", args->mpi, "Spread the runs over the ranks of an MPI job (mpirun -np N ...; docs/deployment.md)");
  add_number(sub, "--inertia-pct", mc->inertia_pct, 0.0, 49.0, "Inertia dispersion per element, +- percent (default 5)");
  add_number(sub, "--attitude-deg", mc->attitude_deg, 0.0, 180.0, "Initial attitude error bound, deg (default 1)");
  add_number(sub, "--rate-deg-per-s", mc->rate_deg_per_s, 0.0, 10.0, "Initial rate error per axis, deg/s (default 0.01)");
  add_number(sub, "--density-min", mc->density_min, 1e-3, 1e3, "Lowest density scale (default 0.5)");
  add_number(sub, "--density-max", mc->density_max, 1e-3, 1e3, "Highest density scale (default 2)");
  sub->add_option("--csv", mc->csv, "Write one row per run (dispersions and metrics)");
  sub->callback([&global, args, mc, sub] { run_montecarlo(global, *args, *mc, *sub); });
}

}  // namespace gnc::analyze
