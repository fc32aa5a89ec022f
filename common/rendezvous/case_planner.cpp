// Orchestration of a rendezvous case, shared by the CLI and the planner service (case_planner.hpp).
#include "rendezvous/case_planner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "math/units.hpp"
#include "rendezvous/kappa.hpp"
#include "rendezvous/search.hpp"
#include "rendezvous/solve.hpp"

namespace gnc::rendezvous {
namespace {

using nlohmann::json;

[[noreturn]] void input_error(const std::string& source, const std::string& what) {
  throw CaseFileError(source + ": " + what);
}

double kappa_for(const RendezvousCase& c, const std::string& override_text) {
  if (override_text.empty()) return case_kappa(c);
  try {
    std::size_t used = 0;
    const double value = std::stod(override_text, &used);
    if (used == override_text.size()) return LinearModel(value).kappa();
  } catch (const std::out_of_range&) {
    throw CaseFileError("--kappa: '" + override_text + "' is out of range");
  } catch (const std::invalid_argument&) {
    // not a number: a mode name
  }
  RendezvousCase copy = c;
  try {
    copy.kappa_mode = parse_kappa_mode(override_text);
  } catch (const std::invalid_argument& e) {
    throw CaseFileError(std::string("--kappa: ") + e.what());
  }
  return case_kappa(copy);
}

WeightForm split_form_for(const RendezvousCase& c, const std::string& text) {
  const bool six = c.b.size() == kAllRows;
  if (text.empty()) {
    if (c.split) return c.split->form;
    return six ? WeightForm::lateral_in_first : WeightForm::uniform;
  }
  if (text == "11" && !six) return WeightForm::uniform;
  if (text == "15" && six) return WeightForm::uniform;
  if (text == "16" && six) return WeightForm::lateral_in_first;
  throw CaseFileError("--split-form " + text + " does not apply to a " + (six ? "non-coplanar" : "coplanar") +
                      " case (coplanar: 11; non-coplanar: 15 or 16)");
}

std::string form_name(WeightForm form, int rows) {
  if (form == WeightForm::lateral_in_first) return "16";
  return rows == kAllRows ? "15" : "11";
}

// A finite-burn plan the inputs make impossible (burns that overlap, a vehicle too light) is reported, not thrown:
// the impulsive strategy stands on its own.
CasePlanFinite plan_finite(const RendezvousCase& c, const CasePlanOptions& a, const LinearModel& model,
                           const Strategy& chosen) {
  CasePlanFinite f;
  f.vehicle = c.vehicle;
  const double n = c.orbit.mean_motion_rad_per_s();
  try {
    f.plan = plan_finite_burns(model, chosen, c.b, c.vehicle, n);
  } catch (const std::invalid_argument& e) {
    f.error = e.what();
    return f;
  }
  if (c.propagate && a.propagate) {
    const double u_rdv = c.rendezvous ? c.rendezvous->u_rad : 0.0;
    f.flown_impulsive = propagate_finite_burns(c.orbit, u_rdv, c.b, f.plan->impulsive_burns, c.vehicle, model, c.propagation);
    f.flown_corrected = propagate_finite_burns(c.orbit, u_rdv, c.b, f.plan->burns, c.vehicle, model, c.propagation);
    if (a.retarget) {
      RetargetOptions ro;
      ro.predictor = *a.retarget;
      try {
        f.retargeted = fly_retargeted(c.orbit, u_rdv, c.b, f.plan->burns, c.vehicle, model, c.propagation, ro);
      } catch (const std::invalid_argument& e) {
        f.retarget_error = e.what();
      }
    }
  }
  return f;
}

void plan_into(CasePlanResult& out, const RendezvousCase& c, const CasePlanOptions& a) {
  const std::string& file = c.source;
  const LinearModel model(out.kappa);
  const int rows = int(c.b.size());

  // Base strategy: the search over windows, else the given points, else the reference as printed.
  std::vector<ApplicationPoint> layout;
  if (c.search) {
    const auto windows = search_windows(c);
    const auto r = search_min_total_dv(model, windows, c.b);
    out.base = r.best.strategy;
    layout = r.best_points;
    out.method = "search";
    out.search = CasePlanSearch{r.combinations_evaluated, r.combinations_singular,
                                math::rad_to_deg(c.search->grid_step_rad)};
  } else if (!c.points.empty()) {
    const auto r = solve_strategy(model, c.points, c.b);
    out.base = r.strategy;
    layout = c.points;
    out.method = std::string("points_") + to_string(r.kind);
  } else if (c.reference) {
    out.base = *c.reference;
    out.method = "reference";
  } else {
    input_error(file, "the case has no points, search windows or reference strategy to evaluate");
  }
  if (c.reference) {
    out.reference = CasePlanReference{*c.reference, model.residual(*c.reference, c.b), c.reference_total_dv_mps};
  }

  out.chosen = out.base;
  const std::string base_method = out.method;
  if (a.split_alpha || a.alpha_sweep > 0) {
    if (layout.empty()) input_error(file, "splitting needs application points (\"points\" or \"search\")");
    const WeightForm form = split_form_for(c, a.split_form);
    if (a.split_alpha) {
      const auto s = split_first_maneuver(model, layout, c.b, {*a.split_alpha, form});
      out.split = CasePlanSplit{*a.split_alpha,    form_name(form, rows), s.first_part_mps,
                                s.second_part_mps, s.first_psi_rad,       s.second_psi_rad};
      out.chosen = s.strategy;
      out.method = "split";
    }
    if (a.alpha_sweep > 0) {
      std::vector<double> alphas;
      for (int i = 0; i <= a.alpha_sweep; ++i) alphas.push_back(double(i) / a.alpha_sweep);
      out.sweep = CasePlanSweep{form_name(form, rows), alpha_sweep(model, layout, c.b, form, alphas)};
    }
  }
  if (a.optimal) {
    const auto grid = optimum_grid(c);
    OptimumOptions o;
    o.components = c.optimum->components.value_or(default_optimum_components(c.mode));
    o.cap_per_burn_mps = c.optimum->cap_per_burn_mps;
    o.cap_per_revolution_mps = c.optimum->cap_per_revolution_mps;
    const std::optional<double> floor_m = a.min_altitude_m ? (*a.min_altitude_m < 0.0 ? std::nullopt : a.min_altitude_m)
                                                           : c.optimum->min_altitude_m;
    if (floor_m) o.altitude_floor = altitude_floor_over(c.orbit, *floor_m);
    if (a.cap_per_burn_mps) o.cap_per_burn_mps = a.cap_per_burn_mps;
    if (a.cap_per_revolution_mps) o.cap_per_revolution_mps = a.cap_per_revolution_mps;
    OptimumResult r;
    try {
      r = constrained_optimum(model, grid, c.b, o);
    } catch (const std::invalid_argument& e) {
      input_error(file, std::string("optimum: ") + e.what());
    }
    if (!r.solved) {
      input_error(file, "optimum: no solution on this grid (" + std::string(to_string(r.status)) +
                            (r.solver_return.empty() ? "" : ", " + r.solver_return) + "): the caps" +
                            (o.altitude_floor ? " or the minimum altitude" : "") + " may be infeasible for this case");
    }
    out.chosen = r.strategy;
    out.method = "optimal";
    out.optimum = CasePlanOptimum{to_string(o.components), std::move(r), o.cap_per_burn_mps, o.cap_per_revolution_mps,
                                  floor_m};
  }
  out.residual = model.residual(out.chosen, c.b);

  if (c.propagate && a.propagate && !out.chosen.maneuvers.empty()) {
    const double u_rdv = c.rendezvous ? c.rendezvous->u_rad : 0.0;
    auto propagate = [&](const Strategy& s) { return propagate_strategy(c.orbit, u_rdv, c.b, s, model, c.propagation); };
    out.propagation = propagate(out.chosen);
    out.propagation_j2 = c.propagation.j2;
    // Every strategy of the run: the reference as printed, the base (search or given points), the chosen one.
    if (out.reference && out.method != "reference") {
      out.propagations.push_back({"reference", propagate(out.reference->strategy)});
    }
    if (out.method != base_method && !out.base.maneuvers.empty() && base_method != "reference") {
      out.propagations.push_back({base_method, propagate(out.base)});
    }
    out.propagations.push_back({out.method, *out.propagation});
  }
  if (a.finite_burns && !out.chosen.maneuvers.empty()) out.finite = plan_finite(c, a, model, out.chosen);
}

json maneuvers_json(const Strategy& s, const std::optional<RendezvousPoint>& point) {
  json out = json::array();
  for (const auto& m : s.maneuvers) {
    json j{{"psi_rad", m.psi_rad}, {"T_mps", m.t_mps}, {"N_mps", m.n_mps}, {"W_mps", m.w_mps},
           {"dv_mps", m.dv_mps()}};
    if (point) {
      j["rev"] = revolution_of(*point, m.psi_rad);
      j["u_deg"] = math::rad_to_deg(u_of(*point, m.psi_rad));
    }
    out.push_back(j);
  }
  return out;
}

json residual_json(const EquationResidual& r) {
  json rows = json::object();
  for (Eigen::Index i = 0; i < r.rows_mps.size(); ++i) rows[std::string(row_name(int(i)))] = r.rows_mps[i];
  return {{"max_abs_mps", r.max_abs_mps}, {"relative", r.relative}, {"rows_mps", rows}};
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json flight_json(const FiniteFlightResult& f) {
  const PropagationResult& p = f.propagation;
  return {{"miss_distance_m", p.miss_distance_m},
          {"relative_speed_mps", p.relative_speed_mps},
          {"relative_speed_local_mps", p.relative_speed_local_mps},
          {"min_chaser_altitude_m", p.min_chaser_altitude_m},
          {"final_mass_kg", f.final_mass_kg},
          {"spent_dv_mps", f.spent_dv_mps}};
}

json burns_json(const FiniteBurnPlan& p) {
  json out = json::array();
  for (std::size_t i = 0; i < p.burns.size(); ++i) {
    const FiniteBurn& b = p.burns[i];
    double impulsive = 0.0;
    json impulses = json::array();
    for (int k : p.sources[i]) {
      impulsive += p.impulsive.maneuvers[std::size_t(k)].dv_mps();
      impulses.push_back(k + 1);
    }
    out.push_back({{"psi_rad", b.psi_rad},
                   {"T_mps", b.dv_tnw_mps.x()},
                   {"N_mps", b.dv_tnw_mps.y()},
                   {"W_mps", b.dv_tnw_mps.z()},
                   {"dv_mps", b.dv_mps},
                   {"impulses", impulses},
                   {"impulsive_dv_mps", impulsive},
                   {"loss_mps", b.dv_mps - impulsive},
                   {"duration_s", b.duration_s},
                   {"arc_deg", math::rad_to_deg(b.arc_rad())},
                   {"mass_before_kg", b.mass_before_kg},
                   {"mass_after_kg", b.mass_after_kg},
                   {"ends_at_rendezvous", b.ends_at_rendezvous}});
  }
  return out;
}

json retargeted_json(const RetargetedFlight& r) {
  json steps = json::array();
  for (const auto& s : r.steps) {
    steps.push_back({{"burn", s.burn + 1},
                     {"psi_rad", s.psi_rad},
                     {"predicted_before_mps", s.predicted_before_mps},
                     {"predicted_after_mps", s.predicted_after_mps},
                     {"change_mps", s.change_mps},
                     {"iterations", s.iterations}});
    if (r.predictor == RetargetPredictor::flown) steps.back()["predicted_miss_before_m"] = s.predicted_miss_before_m;
  }
  json burns = json::array();
  for (std::size_t i = 0; i < r.flown.size(); ++i) {
    const FiniteBurn& b = r.flown[i];
    burns.push_back({{"psi_rad", b.psi_rad},
                     {"T_mps", b.dv_tnw_mps.x()},
                     {"N_mps", b.dv_tnw_mps.y()},
                     {"W_mps", b.dv_tnw_mps.z()},
                     {"dv_mps", b.dv_mps},
                     {"spent_dv_mps", r.spent_dv_mps[i]},
                     {"duration_s", b.duration_s}});
  }
  const PropagationResult& p = r.arrival;
  return {{"predictor", to_string(r.predictor)},
          {"miss_distance_m", p.miss_distance_m},
          {"relative_speed_mps", p.relative_speed_mps},
          {"relative_speed_local_mps", p.relative_speed_local_mps},
          {"min_chaser_altitude_m", p.min_chaser_altitude_m},
          {"planned_dv_mps", r.planned_dv_mps},
          {"total_dv_mps", r.total_dv_mps},
          {"dv_increase_percent", 100.0 * r.dv_increase_fraction()},
          {"final_mass_kg", r.final_mass_kg},
          {"steps", steps},
          {"burns", burns}};
}

json finite_json(const CasePlanFinite& f) {
  json out{{"vehicle", {{"mass_kg", f.vehicle.mass_kg}, {"thrust_n", f.vehicle.thrust_n}, {"isp_s", f.vehicle.isp_s}}}};
  if (!f.plan) {
    out["error"] = f.error;
    return out;
  }
  const FiniteBurnPlan& p = *f.plan;
  double longest = 0.0;
  for (const auto& b : p.burns) longest = std::max(longest, b.duration_s);
  out["burns"] = burns_json(p);
  out["impulsive_total_dv_mps"] = p.impulsive.total_dv_mps();
  out["total_dv_mps"] = p.corrected.total_dv_mps();
  out["loss_mps"] = p.loss_mps();
  out["longest_burn_s"] = longest;
  out["iterations"] = p.iterations;
  out["solved"] = p.solved;
  out["impulsive_residual"] = residual_json(p.impulsive_residual);
  out["residual"] = residual_json(p.residual);
  if (f.flown_impulsive) out["flown_impulsive"] = flight_json(*f.flown_impulsive);
  if (f.flown_corrected) out["flown_corrected"] = flight_json(*f.flown_corrected);
  if (f.retargeted) out["retargeted"] = retargeted_json(*f.retargeted);
  if (!f.retarget_error.empty()) out["retarget_error"] = f.retarget_error;
  return out;
}

}  // namespace

CasePlanResult plan_case(const RendezvousCase& c, const CasePlanOptions& options) {
  CasePlanResult out;
  out.case_name = c.name;
  out.source = c.source;
  out.mode = to_string(c.mode);
  out.kappa_mode = options.kappa.empty() ? to_string(c.kappa_mode) : options.kappa;
  out.b = c.b;
  out.rendezvous = c.rendezvous;
  out.kappa = kappa_for(c, options.kappa);
  out.lower_bound = lower_bound(c.b);
  try {
    plan_into(out, c, options);
  } catch (const std::invalid_argument& e) {
    input_error(c.source, e.what());
  }
  return out;
}

json case_plan_json(const CasePlanResult& r) {
  json out{{"case", r.case_name},
           {"mode", r.mode},
           {"kappa", r.kappa},
           {"kappa_mode", r.kappa_mode},
           {"B", std::vector<double>(r.b.data(), r.b.data() + r.b.size())}};
  const LowerBound& lb = r.lower_bound;
  out["lower_bound"] = {{"delta_a_mps", lb.delta_a_mps},
                        {"eccentricity_mps", lb.eccentricity_mps},
                        {"out_of_plane_mps", lb.out_of_plane_mps},
                        {"total_mps", lb.total_mps}};
  if (r.search) {
    out["search"] = {{"combinations", r.search->combinations},
                     {"singular", r.search->singular},
                     {"grid_step_deg", r.search->grid_step_deg}};
  }
  if (r.reference) {
    out["reference"] = {{"maneuvers", maneuvers_json(r.reference->strategy, r.rendezvous)},
                        {"total_dv_mps", r.reference->strategy.total_dv_mps()},
                        {"residual", residual_json(r.reference->residual)}};
    if (r.reference->printed_total_dv_mps) out["reference"]["printed_total_dv_mps"] = *r.reference->printed_total_dv_mps;
  }
  if (r.split) {
    out["split"] = {{"alpha", r.split->alpha},
                    {"form", r.split->form},
                    {"first_part_mps", r.split->first_part_mps},
                    {"second_part_mps", r.split->second_part_mps},
                    {"first_psi_rad", r.split->first_psi_rad},
                    {"second_psi_rad", r.split->second_psi_rad},
                    {"base_total_dv_mps", r.base.total_dv_mps()}};
  }
  if (r.sweep) {
    json sweep = json::array();
    for (const auto& p : r.sweep->points) {
      sweep.push_back({{"alpha", p.alpha},
                       {"first_part_mps", p.first_part_mps},
                       {"second_part_mps", p.second_part_mps},
                       {"total_dv_mps", p.total_dv_mps}});
    }
    out["alpha_sweep"] = {{"form", r.sweep->form}, {"points", sweep}};
  }
  if (r.optimum) {
    const OptimumResult& o = r.optimum->result;
    out["optimum"] = {{"components", r.optimum->components},
                      {"grid_points", o.grid_points},
                      {"solver_status", to_string(o.status)},
                      {"solver_return", o.solver_return},
                      {"lp_directions_only", o.lp_directions_only},
                      {"iterations", o.iterations},
                      {"rounds", o.rounds},
                      {"caps_respected", o.caps_respected},
                      {"max_burn_mps", o.max_burn_mps},
                      {"max_revolution_total_mps", o.max_revolution_total_mps},
                      {"base_total_dv_mps", r.base.total_dv_mps()}};
    out["optimum"]["cap_per_burn_mps"] = optional_json(r.optimum->cap_per_burn_mps);
    out["optimum"]["cap_per_revolution_mps"] = optional_json(r.optimum->cap_per_revolution_mps);
    out["optimum"]["min_altitude_km"] =
        r.optimum->min_altitude_m ? json(*r.optimum->min_altitude_m / 1e3) : json(nullptr);
    out["optimum"]["min_linear_altitude_km"] =
        o.min_linear_altitude_m ? json(*o.min_linear_altitude_m / 1e3) : json(nullptr);
    out["optimum"]["altitude_rows"] = o.altitude_rows;
  }
  if (r.finite) out["finite_burns"] = finite_json(*r.finite);
  out["method"] = r.method;
  out["maneuvers"] = maneuvers_json(r.chosen, r.rendezvous);
  out["total_dv_mps"] = r.chosen.total_dv_mps();
  out["max_burn_mps"] = r.chosen.max_burn_mps();
  out["residual"] = residual_json(r.residual);
  if (r.propagation) {
    const PropagationResult& p = *r.propagation;
    out["propagation"] = {{"j2", r.propagation_j2},
                          {"miss_distance_m", p.miss_distance_m},
                          {"relative_speed_mps", p.relative_speed_mps},
                          {"miss_rtn_m", {p.miss_rtn_m.x(), p.miss_rtn_m.y(), p.miss_rtn_m.z()}},
                          {"relative_velocity_rtn_mps",
                           {p.relative_velocity_rtn_mps.x(), p.relative_velocity_rtn_mps.y(),
                            p.relative_velocity_rtn_mps.z()}},
                          {"relative_speed_local_mps", p.relative_speed_local_mps},
                          {"relative_velocity_local_mps",
                           {p.relative_velocity_local_mps.x(), p.relative_velocity_local_mps.y(),
                            p.relative_velocity_local_mps.z()}},
                          {"min_chaser_altitude_m", p.min_chaser_altitude_m},
                          {"start_time_s", p.start_time_s},
                          {"initial_phase_deg", math::rad_to_deg(p.initial_phase_rad)}};
    json all = json::array();
    for (const auto& [strategy, q] : r.propagations) {
      all.push_back({{"strategy", strategy},
                     {"miss_distance_m", q.miss_distance_m},
                     {"relative_speed_mps", q.relative_speed_mps},
                     {"relative_speed_local_mps", q.relative_speed_local_mps},
                     {"min_chaser_altitude_m", q.min_chaser_altitude_m}});
    }
    out["propagations"] = all;
  }
  return out;
}

}  // namespace gnc::rendezvous
