// `rendezvous`: strategies of the Kuzmak linear model (seed 002, docs/design.md §10, §12).
#include "cmd_rendezvous.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "options.hpp"
#include "rendezvous/case_file.hpp"
#include "rendezvous/case_planner.hpp"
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
  double min_alt_km = 0.0;
  std::string kappa;  // override: zero | j2 | fitted | number
  int alpha_sweep = 0;
  bool no_propagate = false;
  std::string retarget;  // empty: open loop only; linear | flown
};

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

void print_retargeted(const nlohmann::json& r) {
  const bool flown = r["predictor"] == "flown";
  std::cout << "\nRe-targeted flight (" << r["predictor"].get<std::string>() << " predictor: the remaining burns re-solved before each burn)\n";
  Table t(flown ? std::vector<std::string>{"burn", "psi (rad)", "predicted miss before (km)", "max row before (m/s)",
                                           "after (m/s)", "change (m/s)", "iterations", "flown dv (m/s)"}
                : std::vector<std::string>{"burn", "psi (rad)", "max row before (m/s)", "after (m/s)", "change (m/s)",
                                           "iterations", "flown dv (m/s)"});
  for (std::size_t i = 0; i < r["steps"].size(); ++i) {
    const auto& s = r["steps"][i];
    std::vector<std::string> row{std::to_string(s["burn"].get<int>()), fixed(s["psi_rad"].get<double>(), 3)};
    if (flown) row.push_back(fixed(s["predicted_miss_before_m"].get<double>() / 1e3, 3));
    for (const char* k : {"predicted_before_mps", "predicted_after_mps", "change_mps"}) row.push_back(fixed(s[k].get<double>(), 4));
    row.push_back(std::to_string(s["iterations"].get<int>()));
    row.push_back(fixed(r["burns"][i]["dv_mps"].get<double>(), 3));
    t.add_row(row);
  }
  t.print(std::cout);
  std::cout << "  re-targeted miss           " << fixed(r["miss_distance_m"].get<double>(), 3) << " m, relative speed local "
            << fixed(r["relative_speed_local_mps"].get<double>(), 4) << " m/s (inertial "
            << fixed(r["relative_speed_mps"].get<double>(), 4) << " m/s), lowest altitude "
            << fixed(r["min_chaser_altitude_m"].get<double>() / 1e3, 1) << " km\n"
            << "  total dv, re-targeted      " << fixed(r["total_dv_mps"].get<double>(), 3) << " m/s against "
            << fixed(r["planned_dv_mps"].get<double>(), 3) << " m/s planned (" << fixed(r["dv_increase_percent"].get<double>(), 2)
            << " %)\n";
}

void print_finite_burns(const nlohmann::json& f) {
  const auto& v = f["vehicle"];
  std::cout << "\nFinite burns (vehicle " << fixed(v["mass_kg"].get<double>(), 0) << " kg, " << fixed(v["thrust_n"].get<double>(), 0)
            << " N, Isp " << fixed(v["isp_s"].get<double>(), 0) << " s)\n";
  if (f.contains("error")) {
    std::cout << "  not planned: " << f["error"].get<std::string>() << '\n';
    return;
  }
  Table t({"#", "psi (rad)", "impulse (m/s)", "finite (m/s)", "loss (m/s)", "duration (s)", "arc (deg)", "mass after (kg)"});
  int i = 0;
  for (const auto& b : f["burns"]) {
    t.add_row({std::to_string(++i), fixed(b["psi_rad"].get<double>(), 3), fixed(b["impulsive_dv_mps"].get<double>(), 3),
               fixed(b["dv_mps"].get<double>(), 3), fixed(b["loss_mps"].get<double>(), 3),
               fixed(b["duration_s"].get<double>(), 1), fixed(b["arc_deg"].get<double>(), 2),
               fixed(b["mass_after_kg"].get<double>(), 1)});
  }
  t.print(std::cout);
  std::cout << "  total dv, finite burns     " << fixed(f["total_dv_mps"].get<double>(), 3) << " m/s (finite-burn loss "
            << fixed(f["loss_mps"].get<double>(), 3) << " m/s), longest burn " << fixed(f["longest_burn_s"].get<double>(), 1)
            << " s\n"
            << (f["solved"].get<bool>() ? ""
                                        : "  NOT SOLVED: these points cannot carry the corrections as finite burns (see the "
                                          "corrected residual)\n")
            << "  linear residual, impulses flown finite  " << fixed(f["impulsive_residual"]["max_abs_mps"].get<double>(), 3)
            << " m/s (max row); corrected " << fixed(f["residual"]["max_abs_mps"].get<double>(), 6) << " m/s\n";
  for (const char* key : {"flown_impulsive", "flown_corrected"}) {
    if (!f.contains(key)) continue;
    const auto& p = f[key];
    std::cout << "  open-loop miss, " << (std::string(key) == "flown_impulsive" ? "impulses as burns " : "corrected burns   ")
              << fixed(p["miss_distance_m"].get<double>() / 1e3, 3) << " km, relative speed local "
              << fixed(p["relative_speed_local_mps"].get<double>(), 3) << " m/s, lowest altitude "
              << fixed(p["min_chaser_altitude_m"].get<double>() / 1e3, 1) << " km\n";
  }
  if (f.contains("retarget_error")) std::cout << "  re-targeted flight not flown: " << f["retarget_error"].get<std::string>() << '\n';
  if (f.contains("retargeted")) print_retargeted(f["retargeted"]);
}

void run(const RendezvousArgs& a, bool json, const CLI::App& sub) {
  rdv::RendezvousCase c;
  rdv::CasePlanResult r;
  rdv::CasePlanOptions o;
  if (sub.count("--split") > 0) o.split_alpha = a.split_alpha;
  o.split_form = a.split_form;
  o.alpha_sweep = a.alpha_sweep;
  o.optimal = a.optimal;
  if (sub.count("--cap-mps") > 0) o.cap_per_burn_mps = a.cap_mps;
  if (sub.count("--cap-rev-mps") > 0) o.cap_per_revolution_mps = a.cap_rev_mps;
  if (sub.count("--min-alt-km") > 0) o.min_altitude_m = a.min_alt_km * 1e3;
  o.kappa = a.kappa;
  o.propagate = !a.no_propagate;
  try {
    if (!a.retarget.empty()) o.retarget = rdv::retarget_predictor_from(a.retarget);
    c = rdv::load_case_file(a.case_path);
    r = rdv::plan_case(c, o);
  } catch (const rdv::CaseFileError& e) {
    throw InputError(e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--retarget: ") + e.what());
  }
  nlohmann::json out = rdv::case_plan_json(r);
  out["file"] = a.case_path;
  if (json) {
    print_json(out);
    return;
  }
  const rdv::Strategy& chosen = r.chosen;
  const rdv::LowerBound& lb = r.lower_bound;
  std::cout << "Rendezvous strategy (seed 002, Kuzmak linear model)\n"
            << "  case                      " << c.name << '\n'
            << "  mode                      " << rdv::to_string(c.mode) << '\n'
            << "  kappa (J2 factor)         " << r.kappa << " (" << r.kappa_mode << ")\n"
            << "  method                    " << r.method << '\n';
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
              << " solver iterations, caps respected: " << yes_no(out["optimum"]["caps_respected"].get<bool>()) << '\n';
  }
  std::cout << '\n';
  print_strategy("Maneuvers", chosen, c.rendezvous);
  std::cout << "  largest burn              " << fixed(chosen.max_burn_mps(), 3) << " m/s\n"
            << "  equation residual         " << fixed(out["residual"]["max_abs_mps"].get<double>(), 6)
            << " m/s (max row), " << out["residual"]["relative"].get<double>() << " relative\n";
  if (out.contains("propagation")) {
    const auto& p = out["propagation"];
    std::cout << "  open-loop miss, impulses (" << (c.propagation.j2 ? "two-body + J2" : "two-body") << ")  "
              << fixed(p["miss_distance_m"].get<double>() / 1e3, 3) << " km, relative speed "
              << fixed(p["relative_speed_mps"].get<double>(), 3) << " m/s inertial, "
              << fixed(p["relative_speed_local_mps"].get<double>(), 3) << " m/s in the local frames, lowest chaser altitude "
              << fixed(p["min_chaser_altitude_m"].get<double>() / 1e3, 1) << " km\n";
    Table t({"strategy", "open-loop miss (km)", "rel. speed inertial (m/s)", "rel. speed local (m/s)", "lowest alt. (km)"});
    for (const auto& q : out["propagations"]) {
      t.add_row({q["strategy"].get<std::string>(), fixed(q["miss_distance_m"].get<double>() / 1e3, 3),
                 fixed(q["relative_speed_mps"].get<double>(), 3), fixed(q["relative_speed_local_mps"].get<double>(), 3),
                 fixed(q["min_chaser_altitude_m"].get<double>() / 1e3, 1)});
    }
    t.print(std::cout);
  }
  if (out.contains("finite_burns")) print_finite_burns(out["finite_burns"]);
  if (out.contains("alpha_sweep")) {
    std::cout << "\nAlpha sweep (form " << out["alpha_sweep"]["form"].get<std::string>() << ")\n";
    Table t({"alpha", "first part (m/s)", "second part (m/s)", "F (m/s)"});
    for (const auto& p : out["alpha_sweep"]["points"]) {
      t.add_row({fixed(p["alpha"].get<double>(), 3), fixed(p["first_part_mps"].get<double>(), 3),
                 fixed(p["second_part_mps"].get<double>(), 3), fixed(p["total_dv_mps"].get<double>(), 3)});
    }
    t.print(std::cout);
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
  sub->add_flag("--optimal", args->optimal, "Constrained optimum over the case's dense grid (Clp LP, Ipopt for N/W)");
  add_number(sub, "--cap-mps", args->cap_mps, 1e-6, 1e5, "Cap on each burn for --optimal (m/s)");
  add_number(sub, "--cap-rev-mps", args->cap_rev_mps, 1e-6, 1e5, "Cap on each revolution's total for --optimal (m/s)");
  add_number(sub, "--min-alt-km", args->min_alt_km, -1.0, 1e5,
             "Lowest chaser altitude for --optimal (km; overrides the case's optimum.min_altitude_km, -1: none)");
  sub->add_option("--kappa", args->kappa, "J2 factor: zero, j2, fitted or a value (overrides the case)");
  sub->add_option("--alpha-sweep", args->alpha_sweep, "Also sweep alpha over N+1 values in [0, 1] (seed Figs 1-3)")
      ->check(CLI::Range(1, 1000));
  sub->add_flag("--no-propagate", args->no_propagate, "Skip the validation by propagation");
  sub->add_option("--retarget", args->retarget,
                  "Also fly the finite burns re-targeted before each burn: flown (predictor-corrector through the "
                  "nonlinear flight) or linear (the linear free drift only); docs/rendezvous.md, \"Re-targeting\"")
      ->check(CLI::IsMember({"flown", "linear"}))
      ->expected(0, 1)
      ->default_str("flown");
  sub->callback([args, sub] {
    if ((sub->count("--cap-mps") > 0 || sub->count("--cap-rev-mps") > 0 || sub->count("--min-alt-km") > 0) &&
        !args->optimal) {
      throw InputError("--cap-mps, --cap-rev-mps and --min-alt-km need --optimal");
    }
    if (args->optimal && sub->count("--split") > 0) throw InputError("--split and --optimal are exclusive");
    if (sub->count("--retarget") > 0 && args->no_propagate) throw InputError("--retarget needs the propagation");
    run(*args, json_requested(*sub), *sub);
  });
}

}  // namespace gnc::analyze
