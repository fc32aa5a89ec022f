#include "planning/optimal/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "planning/optimal/initial_guess.hpp"

namespace gnc::planning::optimal {

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
void parallel_for(std::size_t n, int threads, F&& f) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) f(i);
  };
  const std::size_t extra = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads))) - 1;
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

PlanRequest as_opm(PlanRequest r) {
  r.algorithm = Algorithm::kOpm;
  return r;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct OpmStage {
  std::shared_ptr<const Transcription> tr;
  std::vector<NamedStart> starts;
  std::vector<NlpSolve> solves;
  std::size_t best = std::numeric_limits<std::size_t>::max();
};

OpmStage run_opm_starts(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                        const ephem::EphemerisModel& ephemeris) {
  OpmStage st;
  st.tr = std::make_shared<const Transcription>(as_opm(request), model, ephemeris);
  st.starts = standard_starts(*st.tr, ephemeris);
  st.solves.resize(st.starts.size());
  parallel_for(st.starts.size(), request.solver.threads, [&](std::size_t i) {
    PrimalDual g;
    g.x = guess_from_path(*st.tr, ephemeris, st.starts[i].path);
    st.solves[i] = solve_nlp(*st.tr, {}, 0.0, std::move(g), StartMode::kCold, request.solver, request.cancel);
  });
  for (std::size_t i = 0; i < st.solves.size(); ++i)
    if (st.solves[i].converged &&
        (st.best == std::numeric_limits<std::size_t>::max() ||
         st.solves[i].outcome.objective_kg < st.solves[st.best].outcome.objective_kg))
      st.best = i;
  return st;
}

void fill_start_reports(PlanResult& r, const OpmStage& st, double agreement, const ephem::EphemerisModel& ephemeris) {
  r.starts = static_cast<int>(st.starts.size());
  for (std::size_t i = 0; i < st.starts.size(); ++i) {
    const NlpSolve& s = st.solves[i];
    r.start_reports.push_back({st.starts[i].name, s.converged, s.status, s.outcome.iterations, s.outcome.objective_kg,
                               s.seconds,
                               s.converged ? std::make_shared<const OptimalPlan>(st.tr, s.outcome.solution.x, ephemeris)
                                           : nullptr,
                               {}});
    r.starts_converged += s.converged ? 1 : 0;
  }
  if (st.best < st.solves.size()) {
    const double best = st.solves[st.best].outcome.objective_kg;
    for (const NlpSolve& s : st.solves)
      if (s.converged && std::abs(s.outcome.objective_kg - best) <= agreement * std::max(best, 1e-9)) ++r.starts_agreed;
  }
}

double thermal_target_rad(const PlanRequest& r) {
  return math::deg_to_rad(r.thermal.min_angle_deg + r.thermal.margin_deg);
}

}  // namespace

std::vector<SunlitWindow> thermal_windows(const Transcription& tr, const ephem::EphemerisModel& ephemeris) {
  if (!tr.thermal()) return {};
  std::vector<double> grid;
  for (int j = 0; j < tr.points(); ++j) grid.push_back(tr.time_s(j));
  return sunlit_windows(ephemeris, tr.t0_s(), tr.tf_s(), tr.request().thermal.window_min * 60.0, grid);
}

PlanResult plan(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                const ephem::EphemerisModel& ephemeris) {
  validate_request(request, model, ephemeris);
  const auto t_begin = Clock::now();
  PlanResult r;
  r.algorithm = request.algorithm;
  OpmStage opm = run_opm_starts(request, model, ephemeris);
  fill_start_reports(r, opm, request.solver.agreement_fraction, ephemeris);
  if (opm.best >= opm.solves.size()) {
    r.status = "no OPM start converged";
    for (const StartReport& s : r.start_reports) r.status += "; " + s.name + ": " + s.status;
    r.solve_time_s = seconds_since(t_begin);
    return r;
  }
  r.best_start = opm.starts[opm.best].name;
  if (request.algorithm == Algorithm::kOpm) {
    const NlpSolve& best = opm.solves[opm.best];
    r.converged = true;
    r.status = best.status;
    r.iterations = best.outcome.iterations;
    r.propellant_kg = best.outcome.objective_kg;
    r.plan = std::make_shared<const OptimalPlan>(opm.tr, best.outcome.solution.x, ephemeris);
    r.warm_start = {Algorithm::kOpm, request.segments, 0, 0.0, best.outcome.solution};
    r.solve_time_s = seconds_since(t_begin);
    return r;
  }

  // TCOPM: continuation chains from the best OPM of each direction family.
  auto tc = std::make_shared<const Transcription>(request, model, ephemeris);
  const std::vector<SunlitWindow> windows = thermal_windows(*tc, ephemeris);
  const double target = thermal_target_rad(request);
  // Chain candidates: per direction family the cheapest `chains_per_direction` OPM optima (optima of equal cost can
  // still differ in how they move the sun).
  std::vector<std::size_t> chain_from;
  for (const bool long_way : {false, true}) {
    std::vector<std::size_t> fam;
    for (std::size_t i = 0; i < opm.solves.size(); ++i)
      if (opm.solves[i].converged && opm.starts[i].long_way == long_way) fam.push_back(i);
    std::stable_sort(fam.begin(), fam.end(), [&](std::size_t x, std::size_t y) {
      return opm.solves[x].outcome.objective_kg < opm.solves[y].outcome.objective_kg;
    });
    fam.resize(std::min(fam.size(), static_cast<std::size_t>(std::max(1, request.thermal.chains_per_direction))));
    chain_from.insert(chain_from.end(), fam.begin(), fam.end());
  }
  struct Chain {
    std::size_t from = 0;
    PrimalDual start;
    double opm_min_angle = 0.0;
    NlpSolve last;
    int iterations = 0, solves = 0;
    double seconds = 0.0;
    std::vector<ContinuationStep> steps;
  };
  std::vector<Chain> chains(chain_from.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    Chain& ch = chains[c];
    ch.from = chain_from[c];
    const PrimalDual& opm_point = opm.solves[ch.from].outcome.solution;
    ch.start.x = lift_to_tcopm(*opm.tr, opm_point.x, *tc);
    const AttitudeNlp probe(*tc, windows, target, ch.start, nullptr);
    ch.opm_min_angle = windows.empty() ? target : min_window_angle_rad(probe, windows, ch.start.x.data());
    // The first step starts from the OPM's primal AND dual point (the OPM rows keep their multipliers, the sun
    // rows and windows start at 0), so Ipopt resumes near the OPM's central path instead of re-centring from
    // μ = 0.1 (issue 5: 101 of the 139 iterations of the β = 75° chain were that first step).
    if (request.thermal.warm_start_from_opm_duals) {
      const AttitudeNlp opm_probe(*opm.tr, {}, 0.0, opm_point, nullptr);
      ch.start = probe.lift_point(opm_probe, opm_point, ch.start.x);
    }
  }
  // Likeliest winner first (it gets a thread first): the OPM whose worst window is closest to the threshold — the
  // TCOPM has to buy the missing sun angle with propellant — then the cheaper OPM.
  std::stable_sort(chains.begin(), chains.end(), [&](const Chain& x, const Chain& y) {
    const double dx = std::max(0.0, target - x.opm_min_angle), dy = std::max(0.0, target - y.opm_min_angle);
    if (std::abs(dx - dy) > 1e-9) return dx < dy;
    return opm.solves[x.from].outcome.objective_kg < opm.solves[y.from].outcome.objective_kg;
  });
  // The best OPM is (as far as the starts tell) the optimum of the relaxed problem, so no TCOPM can cost less: once
  // one chain ends within agreement_fraction of it, the chains still running are stopped (they could at most
  // agree with it).
  const double bound_kg = opm.solves[opm.best].outcome.objective_kg * (1.0 + request.solver.agreement_fraction);
  std::atomic<bool> won{false};
  const std::atomic<bool>* stop = request.thermal.stop_at_opm_bound ? &won : nullptr;
  parallel_for(chains.size(), request.solver.threads, [&](std::size_t c) {
    const auto t_chain = Clock::now();
    Chain& ch = chains[c];
    if (stop != nullptr && won.load()) {
      ch.last.status = "Skipped_Another_Chain_Reached_The_OPM_Bound";
      return;
    }
    // Threshold continuation from the OPM's worst window to the target, in steps of at most continuation_step_deg
    // (at most continuation_steps of them): a small deficit is closed in one solve.
    const double deficit = target - ch.opm_min_angle;
    std::vector<double> thresholds;
    if (deficit <= 0.0) {
      thresholds.push_back(target);
    } else {
      const double step = math::deg_to_rad(std::max(1e-3, request.thermal.continuation_step_deg));
      const int K = std::clamp(static_cast<int>(std::ceil(deficit / step - 1e-9)), 1,
                               std::max(1, request.thermal.continuation_steps));
      for (int i = 1; i <= K; ++i) thresholds.push_back(ch.opm_min_angle + deficit * i / K);
    }
    PrimalDual p = ch.start;
    StartMode mode = request.thermal.warm_start_from_opm_duals ? StartMode::kPrimalDual : StartMode::kPrimal;
    for (double th : thresholds) {
      ch.last = solve_nlp(*tc, windows, th, p, mode, request.solver, request.cancel, stop);
      ch.iterations += ch.last.outcome.iterations;
      ++ch.solves;
      ch.steps.push_back({math::rad_to_deg(th), ch.last.status, ch.last.outcome.iterations,
                          ch.last.outcome.objective_kg, ch.last.seconds});
      if (!ch.last.converged) break;
      p = ch.last.outcome.solution;
      mode = StartMode::kPrimalDual;
    }
    if (ch.last.converged && ch.last.outcome.objective_kg <= bound_kg) won.store(true);
    else if (!ch.last.converged && stop != nullptr && won.load() && !(request.cancel && request.cancel->load()))
      ch.last.status = "Stopped_Another_Chain_Reached_The_OPM_Bound";
    ch.seconds = seconds_since(t_chain);
  });
  std::size_t best = chains.size();
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const Chain& ch = chains[c];
    r.start_reports.push_back({"tcopm-from-" + opm.starts[ch.from].name, ch.last.converged, ch.last.status,
                               ch.iterations, ch.last.outcome.objective_kg, ch.seconds,
                               ch.last.converged
                                   ? std::make_shared<const OptimalPlan>(tc, ch.last.outcome.solution.x, ephemeris)
                                   : nullptr,
                               ch.steps});
    if (ch.last.converged &&
        (best == chains.size() || ch.last.outcome.objective_kg < chains[best].last.outcome.objective_kg))
      best = c;
  }
  ThermalSummary ts;
  ts.windows = windows.size();
  ts.threshold_deg = math::rad_to_deg(target);
  ts.opm_propellant_kg = opm.solves[opm.best].outcome.objective_kg;
  if (best == chains.size()) {
    r.status = "no TCOPM continuation converged";
    for (const Chain& ch : chains) r.status += "; " + ch.last.status;
    r.thermal = ts;
    r.solve_time_s = seconds_since(t_begin);
    return r;
  }
  const Chain& ch = chains[best];
  r.converged = true;
  r.status = ch.last.status;
  r.iterations = ch.iterations;
  r.propellant_kg = ch.last.outcome.objective_kg;
  r.best_start = "tcopm-from-" + opm.starts[chains[best].from].name;
  r.plan = std::make_shared<const OptimalPlan>(tc, ch.last.outcome.solution.x, ephemeris);
  r.warm_start = {Algorithm::kTcopm, request.segments, windows.size(), target, ch.last.outcome.solution};
  ts.opm_min_window_angle_deg = math::rad_to_deg(ch.opm_min_angle);
  ts.continuation_solves = ch.solves;
  {
    const AttitudeNlp probe(*tc, windows, target, ch.last.outcome.solution, nullptr);
    ts.min_window_angle_deg =
        windows.empty() ? 0.0 : math::rad_to_deg(min_window_angle_rad(probe, windows, ch.last.outcome.solution.x.data()));
  }
  r.thermal = ts;
  r.solve_time_s = seconds_since(t_begin);
  return r;
}

PlanResult replan(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                  const ephem::EphemerisModel& ephemeris, const WarmStart& warm) {
  validate_request(request, model, ephemeris);
  const auto t_begin = Clock::now();
  auto tr = std::make_shared<const Transcription>(request, model, ephemeris);
  const std::vector<SunlitWindow> windows = thermal_windows(*tr, ephemeris);
  if (!warm.valid() || warm.algorithm != request.algorithm || warm.segments != request.segments ||
      warm.windows != windows.size() || static_cast<int>(warm.point.x.size()) != tr->n_vars())
    throw std::invalid_argument("optimal planner: warm start does not match the request (algorithm, segments or "
                                "thermal windows differ); plan cold instead");
  const double target = request.algorithm == Algorithm::kTcopm ? thermal_target_rad(request) : 0.0;
  const NlpSolve s = solve_nlp(*tr, windows, target, warm.point, StartMode::kPrimalDual, request.solver, request.cancel);
  PlanResult r;
  r.algorithm = request.algorithm;
  r.starts = 1;
  r.start_reports.push_back({"warm", s.converged, s.status, s.outcome.iterations, s.outcome.objective_kg, s.seconds, {}, {}});
  r.converged = s.converged;
  r.status = s.status;
  r.iterations = s.outcome.iterations;
  r.propellant_kg = s.outcome.objective_kg;
  r.best_start = "warm";
  if (s.converged) {
    r.starts_converged = r.starts_agreed = 1;
    r.plan = std::make_shared<const OptimalPlan>(tr, s.outcome.solution.x, ephemeris);
    r.warm_start = {request.algorithm, request.segments, windows.size(), target, s.outcome.solution};
  }
  r.solve_time_s = seconds_since(t_begin);
  return r;
}

PlanResult solve_single_start(const PlanRequest& request, const spacecraft::SpacecraftModel& model,
                              const ephem::EphemerisModel& ephemeris, std::size_t start_index) {
  validate_request(request, model, ephemeris);
  const auto t_begin = Clock::now();
  auto tr = std::make_shared<const Transcription>(as_opm(request), model, ephemeris);
  const std::vector<NamedStart> starts = standard_starts(*tr, ephemeris);
  if (start_index >= starts.size()) throw std::invalid_argument("optimal planner: no such start");
  PrimalDual g;
  g.x = guess_from_path(*tr, ephemeris, starts[start_index].path);
  const NlpSolve s = solve_nlp(*tr, {}, 0.0, std::move(g), StartMode::kCold, request.solver, request.cancel);
  PlanResult r;
  r.algorithm = Algorithm::kOpm;
  r.starts = 1;
  r.start_reports.push_back({starts[start_index].name, s.converged, s.status, s.outcome.iterations,
                             s.outcome.objective_kg, s.seconds, {}, {}});
  r.converged = s.converged;
  r.status = s.status;
  r.iterations = s.outcome.iterations;
  r.propellant_kg = s.outcome.objective_kg;
  r.best_start = starts[start_index].name;
  if (s.converged) {
    r.starts_converged = r.starts_agreed = 1;
    r.plan = std::make_shared<const OptimalPlan>(tr, s.outcome.solution.x, ephemeris);
    r.warm_start = {Algorithm::kOpm, request.segments, 0, 0.0, s.outcome.solution};
  }
  r.solve_time_s = seconds_since(t_begin);
  return r;
}

}  // namespace gnc::planning::optimal
