// `rendezvous`: strategies of the Kuzmak linear model (seed 002, DESIGN §10, §12).
#include "cmd_rendezvous.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "options.hpp"
#include "rendezvous/bounds.hpp"
#include "rendezvous/case_file.hpp"
#include "rendezvous/kappa.hpp"
#include "rendezvous/optimum.hpp"
#include "rendezvous/propagate.hpp"
#include "rendezvous/search.hpp"
#include "rendezvous/solve.hpp"
#include "rendezvous/split.hpp"
#include "table.hpp"

namespace gnc::analyze {
namespace {

namespace rdv = gnc::rendezvous;

struct RendezvousArgs {
  std::string case_path;
  double split_alpha = 0.5;
  std::string split_form;  // "11", "15", "16" or empty (case / mode default)
  bool optimal = false;
  double cap_mps = 0.0;
  double cap_rev_mps = 0.0;
  std::string kappa;  // override: zero | j2 | fitted | number
  int alpha_sweep = 0;
  bool no_propagate = false;
};

// Bad input found after parsing: one line naming the case file.
[[noreturn]] void input_error(const std::string& file, const std::string& what) {
  throw InputError(file + ": " + what);
}

double kappa_for(const rdv::RendezvousCase& c, const std::string& override_text) {
  if (override_text.empty()) return rdv::case_kappa(c);
  try {
    std::size_t used = 0;
    const double value = std::stod(override_text, &used);
    if (used == override_text.size()) return rdv::LinearModel(value).kappa();
  } catch (const std::out_of_range&) {
    throw InputError("--kappa: '" + override_text + "' is out of range");
  } catch (const std::invalid_argument&) {
    // not a number: a mode name
  }
  rdv::RendezvousCase copy = c;
  try {
    copy.kappa_mode = rdv::parse_kappa_mode(override_text);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--kappa: ") + e.what());
  }
  return rdv::case_kappa(copy);
}

rdv::WeightForm split_form_for(const rdv::RendezvousCase& c, const std::string& text) {
  const bool six = c.b.size() == rdv::kAllRows;
  if (text.empty()) {
    if (c.split) return c.split->form;
    return six ? rdv::WeightForm::lateral_in_first : rdv::WeightForm::uniform;
  }
  if (text == "11" && !six) return rdv::WeightForm::uniform;
  if (text == "15" && six) return rdv::WeightForm::uniform;
  if (text == "16" && six) return rdv::WeightForm::lateral_in_first;
  throw InputError("--split-form " + text + " does not apply to a " + (six ? "non-coplanar" : "coplanar") +
                   " case (coplanar: 11; non-coplanar: 15 or 16)");
}

std::string form_name(rdv::WeightForm form, int rows) {
  if (form == rdv::WeightForm::lateral_in_first) return "16";
  return rows == rdv::kAllRows ? "15" : "11";
}

nlohmann::json maneuvers_json(const rdv::Strategy& s, const std::optional<rdv::RendezvousPoint>& point) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : s.maneuvers) {
    nlohmann::json j{{"psi_rad", m.psi_rad}, {"T_mps", m.t_mps}, {"N_mps", m.n_mps}, {"W_mps", m.w_mps},
                     {"dv_mps", m.dv_mps()}};
    if (point) {
      j["rev"] = rdv::revolution_of(*point, m.psi_rad);
      j["u_deg"] = math::rad_to_deg(rdv::u_of(*point, m.psi_rad));
    }
    out.push_back(j);
  }
  return out;
}

nlohmann::json residual_json(const rdv::EquationResidual& r) {
  nlohmann::json rows = nlohmann::json::object();
  for (Eigen::Index i = 0; i < r.rows_mps.size(); ++i) rows[std::string(rdv::row_name(int(i)))] = r.rows_mps[i];
  return {{"max_abs_mps", r.max_abs_mps}, {"relative", r.relative}, {"rows_mps", rows}};
}

void print_strategy(const std::string& title, const rdv::Strategy& s, const std::optional<rdv::RendezvousPoint>& point) {
  std::cout << title << '\n';
  Table t(point ? std::vector<std::string>{"#", "rev", "u (deg)", "psi (rad)", "T (m/s)", "N (m/s)", "W (m/s)", "|dv| (m/s)"}
                : std::vector<std::string>{"#", "psi (rad)", "T (m/s)", "N (m/s)", "W (m/s)", "|dv| (m/s)"});
  int i = 0;
  for (const auto& m : s.maneuvers) {
    std::vector<std::string> row{std::to_string(++i)};
    if (point) {
      row.push_back(std::to_string(rdv::revolution_of(*point, m.psi_rad)));
      row.push_back(fixed(math::rad_to_deg(rdv::u_of(*point, m.psi_rad)), 2));
    }
    for (double v : {m.psi_rad, m.t_mps, m.n_mps, m.w_mps, m.dv_mps()}) row.push_back(fixed(v, 3));
    t.add_row(row);
  }
  t.print(std::cout);
  std::cout << "  total dv F (seed eq. 3)   " << fixed(s.total_dv_mps(), 3) << " m/s\n";
}

void run(const RendezvousArgs& a, bool json, const CLI::App& sub) {
  rdv::RendezvousCase c;
  try {
    c = rdv::load_case_file(a.case_path);
  } catch (const rdv::CaseFileError& e) {
    throw InputError(e.what());
  }
  const std::string& file = a.case_path;
  double kappa = 0.0;
  try {
    kappa = kappa_for(c, a.kappa);
  } catch (const rdv::CaseFileError& e) {
    throw InputError(e.what());
  }
  const rdv::LinearModel model(kappa);
  const int rows = int(c.b.size());
  nlohmann::json out{{"case", c.name},
                     {"file", file},
                     {"mode", rdv::to_string(c.mode)},
                     {"kappa", kappa},
                     {"kappa_mode", a.kappa.empty() ? rdv::to_string(c.kappa_mode) : a.kappa},
                     {"B", std::vector<double>(c.b.data(), c.b.data() + c.b.size())}};
  const rdv::LowerBound lb = rdv::lower_bound(c.b);
  out["lower_bound"] = {{"delta_a_mps", lb.delta_a_mps},
                        {"eccentricity_mps", lb.eccentricity_mps},
                        {"out_of_plane_mps", lb.out_of_plane_mps},
                        {"total_mps", lb.total_mps}};

  try {
    // Base strategy: the search over windows, else the given points, else the reference as printed.
    rdv::Strategy base;
    std::vector<rdv::ApplicationPoint> layout;
    std::string method;
    if (c.search) {
      const auto windows = rdv::search_windows(c);
      const auto r = rdv::search_min_total_dv(model, windows, c.b);
      base = r.best.strategy;
      layout = r.best_points;
      method = "search";
      out["search"] = {{"combinations", r.combinations_evaluated},
                       {"singular", r.combinations_singular},
                       {"grid_step_deg", math::rad_to_deg(c.search->grid_step_rad)}};
    } else if (!c.points.empty()) {
      const auto r = rdv::solve_strategy(model, c.points, c.b);
      base = r.strategy;
      layout = c.points;
      method = std::string("points_") + rdv::to_string(r.kind);
    } else if (c.reference) {
      base = *c.reference;
      method = "reference";
    } else {
      input_error(file, "the case has no points, search windows or reference strategy to evaluate");
    }
    if (c.reference) {
      const auto r = model.residual(*c.reference, c.b);
      out["reference"] = {{"maneuvers", maneuvers_json(*c.reference, c.rendezvous)},
                          {"total_dv_mps", c.reference->total_dv_mps()},
                          {"residual", residual_json(r)}};
      if (c.reference_total_dv_mps) out["reference"]["printed_total_dv_mps"] = *c.reference_total_dv_mps;
    }

    rdv::Strategy chosen = base;
    if (sub.count("--split") > 0 || a.alpha_sweep > 0) {
      if (layout.empty()) input_error(file, "splitting needs application points (\"points\" or \"search\")");
      const rdv::WeightForm form = split_form_for(c, a.split_form);
      if (sub.count("--split") > 0) {
        const auto s = rdv::split_first_maneuver(model, layout, c.b, {a.split_alpha, form});
        out["split"] = {{"alpha", a.split_alpha},
                        {"form", form_name(form, rows)},
                        {"first_part_mps", s.first_part_mps},
                        {"second_part_mps", s.second_part_mps},
                        {"first_psi_rad", s.first_psi_rad},
                        {"second_psi_rad", s.second_psi_rad},
                        {"base_total_dv_mps", base.total_dv_mps()}};
        chosen = s.strategy;
        method = "split";
      }
      if (a.alpha_sweep > 0) {
        std::vector<double> alphas;
        for (int i = 0; i <= a.alpha_sweep; ++i) alphas.push_back(double(i) / a.alpha_sweep);
        nlohmann::json sweep = nlohmann::json::array();
        for (const auto& p : rdv::alpha_sweep(model, layout, c.b, form, alphas)) {
          sweep.push_back({{"alpha", p.alpha},
                           {"first_part_mps", p.first_part_mps},
                           {"second_part_mps", p.second_part_mps},
                           {"total_dv_mps", p.total_dv_mps}});
        }
        out["alpha_sweep"] = {{"form", form_name(form, rows)}, {"points", sweep}};
      }
    }
    if (a.optimal) {
      const auto grid = rdv::optimum_grid(c);
      rdv::OptimumOptions o;
      o.components = c.optimum->components.value_or(rdv::default_optimum_components(c.mode));
      o.cap_per_burn_mps = c.optimum->cap_per_burn_mps;
      o.cap_per_revolution_mps = c.optimum->cap_per_revolution_mps;
      if (sub.count("--cap-mps") > 0) o.cap_per_burn_mps = a.cap_mps;
      if (sub.count("--cap-rev-mps") > 0) o.cap_per_revolution_mps = a.cap_rev_mps;
      const auto r = rdv::constrained_optimum(model, grid, c.b, o);
      if (!r.solved) {
        input_error(file, "optimum: no solution on this grid (" + r.solver_status +
                              "): the caps may be infeasible for this case");
      }
      out["optimum"] = {{"components", rdv::to_string(o.components)},
                        {"grid_points", r.grid_points},
                        {"solver_status", r.solver_status},
                        {"iterations", r.iterations},
                        {"rounds", r.rounds},
                        {"caps_respected", r.caps_respected},
                        {"max_burn_mps", r.max_burn_mps},
                        {"max_revolution_total_mps", r.max_revolution_total_mps},
                        {"base_total_dv_mps", base.total_dv_mps()}};
      out["optimum"]["cap_per_burn_mps"] = o.cap_per_burn_mps ? nlohmann::json(*o.cap_per_burn_mps) : nullptr;
      out["optimum"]["cap_per_revolution_mps"] =
          o.cap_per_revolution_mps ? nlohmann::json(*o.cap_per_revolution_mps) : nullptr;
      chosen = r.strategy;
      method = "optimal";
    }
    out["method"] = method;
    out["maneuvers"] = maneuvers_json(chosen, c.rendezvous);
    out["total_dv_mps"] = chosen.total_dv_mps();
    out["max_burn_mps"] = chosen.max_burn_mps();
    out["residual"] = residual_json(model.residual(chosen, c.b));

    if (c.propagate && !a.no_propagate && !chosen.maneuvers.empty()) {
      const double u_rdv = c.rendezvous ? c.rendezvous->u_rad : 0.0;
      const auto p = rdv::propagate_strategy(c.orbit, u_rdv, c.b, chosen, model, c.propagation);
      out["propagation"] = {{"j2", c.propagation.j2},
                            {"miss_distance_m", p.miss_distance_m},
                            {"relative_speed_mps", p.relative_speed_mps},
                            {"miss_rtn_m", {p.miss_rtn_m.x(), p.miss_rtn_m.y(), p.miss_rtn_m.z()}},
                            {"relative_velocity_rtn_mps",
                             {p.relative_velocity_rtn_mps.x(), p.relative_velocity_rtn_mps.y(),
                              p.relative_velocity_rtn_mps.z()}},
                            {"min_chaser_altitude_m", p.min_chaser_altitude_m},
                            {"start_time_s", p.start_time_s},
                            {"initial_phase_deg", math::rad_to_deg(p.initial_phase_rad)}};
    }

    if (json) {
      print_json(out);
      return;
    }
    std::cout << "Rendezvous strategy (seed 002, Kuzmak linear model)\n"
              << "  case                      " << c.name << '\n'
              << "  mode                      " << rdv::to_string(c.mode) << '\n'
              << "  kappa (J2 factor)         " << kappa << " (" << out["kappa_mode"].get<std::string>() << ")\n"
              << "  method                    " << method << '\n';
    if (c.reference) {
      std::cout << "  reference F               " << fixed(c.reference->total_dv_mps(), 3) << " m/s, residual "
                << fixed(out["reference"]["residual"]["max_abs_mps"].get<double>(), 3) << " m/s (max row)\n";
    }
    std::cout << "  lower bound               " << fixed(lb.total_mps, 3) << " m/s (delta-a " << fixed(lb.delta_a_mps, 3)
              << ", e-vector " << fixed(lb.eccentricity_mps, 3) << ", plane " << fixed(lb.out_of_plane_mps, 3) << ")\n";
    if (out.contains("split")) {
      std::cout << "  split (form " << out["split"]["form"].get<std::string>() << ", alpha " << a.split_alpha
                << ")  first burn " << fixed(out["split"]["first_part_mps"].get<double>(), 3) << " + "
                << fixed(out["split"]["second_part_mps"].get<double>(), 3) << " m/s\n";
    }
    if (out.contains("optimum")) {
      std::cout << "  optimum                   " << out["optimum"]["grid_points"].get<std::size_t>() << " grid points, "
                << out["optimum"]["rounds"].get<int>() << " LP rounds, " << out["optimum"]["iterations"].get<int>()
                << " Ipopt iterations, caps respected: " << yes_no(out["optimum"]["caps_respected"].get<bool>()) << '\n';
    }
    std::cout << '\n';
    print_strategy("Maneuvers", chosen, c.rendezvous);
    std::cout << "  largest burn              " << fixed(chosen.max_burn_mps(), 3) << " m/s\n"
              << "  equation residual         " << fixed(out["residual"]["max_abs_mps"].get<double>(), 6)
              << " m/s (max row), " << out["residual"]["relative"].get<double>() << " relative\n";
    if (out.contains("propagation")) {
      const auto& p = out["propagation"];
      std::cout << "  propagated miss (" << (c.propagation.j2 ? "two-body + J2" : "two-body") << ")  "
                << fixed(p["miss_distance_m"].get<double>() / 1e3, 3) << " km, relative speed "
                << fixed(p["relative_speed_mps"].get<double>(), 3) << " m/s, lowest chaser altitude "
                << fixed(p["min_chaser_altitude_m"].get<double>() / 1e3, 1) << " km\n";
    }
    if (out.contains("alpha_sweep")) {
      std::cout << "\nAlpha sweep (form " << out["alpha_sweep"]["form"].get<std::string>() << ")\n";
      Table t({"alpha", "first part (m/s)", "second part (m/s)", "F (m/s)"});
      for (const auto& p : out["alpha_sweep"]["points"]) {
        t.add_row({fixed(p["alpha"].get<double>(), 3), fixed(p["first_part_mps"].get<double>(), 3),
                   fixed(p["second_part_mps"].get<double>(), 3), fixed(p["total_dv_mps"].get<double>(), 3)});
      }
      t.print(std::cout);
    }
  } catch (const rdv::CaseFileError& e) {
    throw InputError(e.what());
  } catch (const std::invalid_argument& e) {
    input_error(file, e.what());
  }
}

bool json_requested(const CLI::App& sub) {
  for (const CLI::App* app = &sub; app != nullptr; app = app->get_parent()) {
    if (const CLI::Option* o = app->get_option_no_throw("--json"); o != nullptr && o->count() > 0) return true;
  }
  return false;
}

}  // namespace

void add_rendezvous_command(CLI::App& app) {
  auto args = std::make_shared<RendezvousArgs>();
  CLI::App* sub = app.add_subcommand(
      "rendezvous", "Rendezvous strategy (seed 002): solve/search, --split ALPHA, --optimal [--cap-mps X]");
  sub->add_option("--case", args->case_path, "Rendezvous case file (JSON, docs/rendezvous-case-format.md)")
      ->required();
  add_number(sub, "--split", args->split_alpha, 0.0, 1.0, "Split the first maneuver with weight alpha");
  sub->add_option("--split-form", args->split_form, "Weight-matrix form: 11 (coplanar), 15 or 16 (non-coplanar)")
      ->check(CLI::IsMember({"11", "15", "16"}));
  sub->add_flag("--optimal", args->optimal, "Constrained optimum over the case's dense grid (Ipopt)");
  add_number(sub, "--cap-mps", args->cap_mps, 1e-6, 1e5, "Cap on each burn for --optimal (m/s)");
  add_number(sub, "--cap-rev-mps", args->cap_rev_mps, 1e-6, 1e5, "Cap on each revolution's total for --optimal (m/s)");
  sub->add_option("--kappa", args->kappa, "J2 factor: zero, j2, fitted or a value (overrides the case)");
  sub->add_option("--alpha-sweep", args->alpha_sweep, "Also sweep alpha over N+1 values in [0, 1] (seed Figs 1-3)")
      ->check(CLI::Range(1, 1000));
  sub->add_flag("--no-propagate", args->no_propagate, "Skip the validation by propagation");
  sub->callback([args, sub] {
    if ((sub->count("--cap-mps") > 0 || sub->count("--cap-rev-mps") > 0) && !args->optimal) {
      throw InputError("--cap-mps and --cap-rev-mps need --optimal");
    }
    if (args->optimal && sub->count("--split") > 0) throw InputError("--split and --optimal are exclusive");
    run(*args, json_requested(*sub), *sub);
  });
}

}  // namespace gnc::analyze
