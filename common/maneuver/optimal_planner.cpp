#include "maneuver/optimal_planner.hpp"
#include "planning/optimal/transcription.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gnc::maneuver {

namespace opt = planning::optimal;

namespace {

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool same_attitude(const math::Quat& a, const math::Quat& b) { return math::attitude_error_rad(a, b) < 1e-9; }

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

bool warm_compatible(const opt::PlanRequest& p, const opt::PlanRequest& n) {
  return p.algorithm == n.algorithm && same_attitude(p.q_B_L0, n.q_B_L0) && same_attitude(p.q_B_Lf, n.q_B_Lf) &&
         std::abs(p.duration_s - n.duration_s) < 1e-9 && p.segments == n.segments;
}

struct OptimalPlanner::Solved {
  opt::PlanResult result;
  bool warm = false;
};

OptimalPlanner::OptimalPlanner(const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris,
                               const thermal::SsvThresholds& thresholds, const OptimalOptions& options)
    : model_(model), ephemeris_(ephemeris), thresholds_(thresholds), options_(options) {}

std::variant<OptimalJob, std::string> OptimalPlanner::prepare(const ResolvedRequest& r, bool start_is_now) const {
  if (!is_optimal(r.algorithm)) return "algorithm " + r.algorithm + " is not an optimal planner";
  OptimalJob job;
  job.request = r;
  job.retime_if_late = start_is_now;
  opt::PlanRequest& rq = job.plan_request;
  rq.algorithm = r.algorithm == "opm" ? opt::Algorithm::kOpm : opt::Algorithm::kTcopm;
  rq.q_B_L0 = r.from.q_B_L();
  rq.q_B_Lf = r.to.q_B_L();
  rq.start = {opt::StartTime::Kind::kAt, r.t0_s};
  rq.duration_s = r.duration_s;
  rq.segments = options_.segments;
  rq.envelope = options_.envelope;
  rq.solver.threads = options_.threads;
  rq.solver.perturbed_starts_per_direction = options_.perturbed_starts_per_direction;
  try {
    opt::validate_request(rq, model_, ephemeris_);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  if (last_ && warm_compatible(last_->request, rq)) {
    job.warm = last_->warm;
    job.warm_from = last_->id;
  }
  return job;
}

std::variant<Plan, std::string> OptimalPlanner::rebuild(const ResolvedRequest& r, bool thermal, std::vector<double> x) const {
  auto prepared = prepare(r, false);
  if (const auto* reason = std::get_if<std::string>(&prepared)) return *reason;
  try {
    const auto plan = opt::rebuild_plan(std::get<OptimalJob>(prepared).plan_request, thermal, std::move(x), model_,
                                        ephemeris_);
    Plan p;
    p.request = r;
    p.reference = [plan](double t) { return plan->at(t); };
    p.optimal = plan;
    p.samples = plan->sample(options_.plan_sample_dt_s);
    p.detail = r.algorithm + " restored from checkpoint";
    return p;
  } catch (const std::invalid_argument& e) {
    return std::string("cannot rebuild the plan: ") + e.what();
  }
}

std::string OptimalPlanner::describe(const OptimalJob& job) const {
  const auto& rq = job.plan_request;
  std::string s = job.request.algorithm + " ";
  if (job.warm)
    s += "warm re-plan from " + job.warm_from;
  else
    s += "cold solve, " + std::to_string(2 + 2 * rq.solver.perturbed_starts_per_direction) + " starts";
  s += ", " + std::to_string(rq.segments) + " segments, for start t=" + fmt("%.1f", job.request.t0_s) +
       " s; screening closed loop at the scenario beta; holding meanwhile";
  return s;
}

OptimalPlanner::Solved OptimalPlanner::solve(const opt::PlanRequest& rq, const opt::WarmStart* warm,
                                             const std::atomic<bool>* cancel) const {
  opt::PlanRequest r = rq;
  r.cancel = cancel;
  Solved s;
  if (warm && warm->valid()) {
    try {
      s.result = opt::replan(r, model_, ephemeris_, *warm);
      s.warm = true;
      if (s.result.converged || (cancel && cancel->load())) return s;
    } catch (const std::invalid_argument&) {
      // a shape mismatch (e.g. a different number of TCOPM windows at the new start): solve cold
    }
  }
  s.result = opt::plan(r, model_, ephemeris_);
  s.warm = false;
  return s;
}

OptimalOutcome OptimalPlanner::run(const OptimalJob& job, const std::function<double()>& sim_now,
                                   const std::atomic<bool>* cancel) const {
  OptimalOutcome out;
  out.id = job.request.id;
  out.plan_request = job.plan_request;
  const double wall0 = wall_s(), sim0 = sim_now();
  const std::string alg = job.request.algorithm;
  const auto cancelled = [&] { return cancel && cancel->load(); };
  const auto fail = [&](std::string why) {
    out.plan.reset();
    out.reason = cancelled() ? "cancelled" : std::move(why);
    out.cancelled = cancelled();
    return out;
  };
  Solved s;
  opt::PlanScreening sc;
  // Solve and screen one request; returns the reason it cannot fly.
  const auto attempt = [&](const opt::WarmStart* warm) -> std::optional<std::string> {
    const double w0 = wall_s();
    s = solve(out.plan_request, warm, cancel);
    out.solve_s += wall_s() - w0;
    out.warm = s.warm;
    out.iterations = s.result.iterations;
    if (cancelled()) return "cancelled";
    if (!s.result.converged || !s.result.plan) return alg + " did not converge: " + s.result.status;
    const double w1 = wall_s();
    opt::ScreeningOptions so;
    so.thresholds = thresholds_;
    so.control_rate_hz = options_.control_rate_hz;
    so.beta_sweep = options_.beta_sweep;
    so.mesh_check = options_.mesh_check;
    opt::PlanRequest screened = out.plan_request;
    screened.cancel = cancel;
    sc = opt::screen_plan(screened, s.result, model_, ephemeris_, so);
    out.screen_s += wall_s() - w1;
    if (cancelled()) return "cancelled";
    out.planned_kg = s.result.propellant_kg;
    out.flown_kg = sc.closed_loop.propellant_kg;
    out.eigenaxis_kg = sc.eigenaxis_propellant_kg;
    out.final_error_deg = sc.closed_loop.final_attitude_error_deg;
    out.warm_start = s.result.warm_start;
    if (!sc.closed_loop.tracked_throughout)
      return alg + " plan fails screening: the closed-loop flight left tracking (max error " +
             fmt("%.2f", sc.closed_loop.max_tracking_error_deg) + " deg)";
    if (!(sc.closed_loop.final_attitude_error_deg <= options_.max_final_error_deg))
      return alg + " plan fails screening: closed-loop end attitude " + fmt("%.2f", sc.closed_loop.final_attitude_error_deg) +
             " deg off (limit " + fmt("%.2f", options_.max_final_error_deg) + ")";
    if (sc.mesh && !sc.mesh->passed)
      return alg + " plan fails screening: mesh check " + sc.mesh->status + ", propellant moves " +
             fmt("%.2f", 100.0 * sc.mesh->relative_change) + " % at 2N segments";
    if (out.plan_request.algorithm == opt::Algorithm::kTcopm && sc.flown_ssv.rate_ssv)
      return "tcopm plan fails screening: the flown path still has a rate SSV (min sunlit avg " +
             fmt("%.2f", sc.flown_ssv.min_forward_avg_rate_deg_per_min.value_or(-1.0)) + " deg/min)";
    return std::nullopt;
  };

  if (auto why = attempt(job.warm ? &*job.warm : nullptr)) return fail(*why);
  // Ready too late for its start: `now` is re-timed once, by a warm re-plan from this solution starting as far
  // after the present as this first solve and screening took (a warm solve is faster than the cold multi-start).
  const double dt = 1.0 / options_.control_rate_hz;
  const auto late = [&](double t0) { return sim_now() + dt + options_.ready_margin_s > t0; };
  if (late(s.result.plan->t0_s()) && job.retime_if_late) {
    const double took = sim_now() - sim0;
    out.plan_request.start.t_s = std::ceil((sim_now() + took + 2.0 * dt + options_.ready_margin_s) / dt) * dt;
    out.retimed = true;
    const opt::WarmStart from = s.result.warm_start;
    if (auto why = attempt(&from)) return fail("re-timed re-plan: " + *why);
  }
  const auto& plan = s.result.plan;
  if (late(plan->t0_s()))
    return fail("the start t=" + fmt("%.1f", plan->t0_s()) + " s is no longer ahead: the plan was ready at t=" +
                fmt("%.1f", sim_now()) + " s (" + fmt("%.1f", wall_s() - wall0) + " s wall of solve and screening)");

  Plan p;
  p.request = job.request;
  p.request.t0_s = plan->t0_s();
  p.reference = [plan](double t) { return plan->at(t); };
  p.optimal = plan;
  p.samples = plan->sample(options_.plan_sample_dt_s);
  p.screening.predicted_propellant_kg = sc.closed_loop.propellant_kg;  // what the vehicle is predicted to use
  p.screening.eigenaxis_propellant_kg = sc.eigenaxis_propellant_kg;
  p.screening.ssv = sc.flown_ssv;
  const double min_avg = sc.flown_ssv.min_forward_avg_rate_deg_per_min.value_or(-1.0);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %s: flown %.2f kg (planned %.2f, eigenaxis %.1f), end %.2f deg; SSV rate %s (%s), dwell %s (%.1f min)",
                alg.c_str(), out.warm ? "warm" : "cold", sc.closed_loop.propellant_kg, s.result.propellant_kg,
                sc.eigenaxis_propellant_kg, sc.closed_loop.final_attitude_error_deg, sc.flown_ssv.rate_ssv ? "YES" : "no",
                min_avg < 0 ? "n/a" : fmt("%.2f", min_avg).c_str(), sc.flown_ssv.dwell_ssv ? "YES" : "no",
                sc.flown_ssv.max_cone_dwell_min);
  p.screening.verdict = buf;
  char detail[200];
  std::snprintf(detail, sizeof detail, "%s%s, %d iterations, %d/%d starts agreed, solve %.2f s + screen %.2f s wall",
                out.warm ? "warm from " : "cold", out.warm ? (job.warm_from.empty() ? out.id : job.warm_from).c_str() : "", s.result.iterations,
                s.result.starts_agreed, s.result.starts, out.solve_s, out.screen_s);
  p.detail = std::string(detail) + (out.retimed ? ", re-timed (ready after the first start)" : "");
  out.plan = std::move(p);
  return out;
}

void OptimalPlanner::remember(const OptimalOutcome& o) {
  if (!o.warm_start.valid()) return;
  last_ = Memory{o.id, o.plan_request, o.warm_start};
}

// ---------------------------------------------------------------------------------------------- worker

PlanningWorker::~PlanningWorker() {
  std::vector<std::shared_ptr<Job>> all;
  {
    std::lock_guard lock(mutex_);
    if (active_) retired_.push_back(std::move(active_));
    all.swap(retired_);
  }
  for (auto& j : all) {
    j->cancel = true;
    if (j->thread.joinable()) j->thread.join();
  }
}

void PlanningWorker::start(const std::string& id, Work work) {
  std::lock_guard lock(mutex_);
  if (active_) throw std::logic_error("a planning job is already running");
  auto job = std::make_shared<Job>();
  job->id = id;
  Job* raw = job.get();
  job->thread = std::thread([this, raw, work = std::move(work)] {
    OptimalOutcome o;
    try {
      o = work(&raw->cancel);
    } catch (const std::exception& e) {
      o.id = raw->id;
      o.reason = std::string("planner error: ") + e.what();
    }
    {
      std::lock_guard l(mutex_);
      raw->outcome = std::move(o);
      raw->done = true;
    }
    if (on_done_) on_done_();
  });
  active_ = std::move(job);
}

std::optional<std::string> PlanningWorker::active() const {
  std::lock_guard lock(mutex_);
  if (!active_) return std::nullopt;
  return active_->id;
}

bool PlanningWorker::cancel() {
  std::lock_guard lock(mutex_);
  if (!active_) return false;
  active_->cancel = true;
  retired_.push_back(std::move(active_));
  active_.reset();
  return true;
}

void PlanningWorker::reap() {
  for (auto it = retired_.begin(); it != retired_.end();) {
    if ((*it)->done) {
      if ((*it)->thread.joinable()) (*it)->thread.join();  // it has finished: returns at once
      it = retired_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<OptimalOutcome> PlanningWorker::take() {
  std::shared_ptr<Job> finished;
  {
    std::lock_guard lock(mutex_);
    reap();
    if (!active_ || !active_->done) return std::nullopt;
    finished = std::move(active_);
    active_.reset();
  }
  if (finished->thread.joinable()) finished->thread.join();
  return std::move(finished->outcome);
}

}  // namespace gnc::maneuver
