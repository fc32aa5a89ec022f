#pragma once
// OPM and TCOPM maneuvers for the attitude planner service (docs/design.md §8, §11; issue 5 item 4). No DDS, no threads of
// its own beyond PlanningWorker's: the service calls prepare() on its logic thread, run() in a PlanningWorker, and
// remember() + Executive::commit() back on its logic thread.
//
// - prepare(): validates the resolved request as the library does (duration ≤ one orbit, envelope, boundary tilt, …)
//   and attaches a warm start when the request is compatible with the last solution (same algorithm, endpoints,
//   duration, segments): the re-plan is then one warm solve (primal + dual); a warm solve that does not converge
//   falls back to the cold multi-start solve.
// - run(): solve, then screen (screen_plan: closed loop through the actuator simulator's core, SSV along the flown
//   path at the scenario's β; the β sweep is off by default — see OptimalOptions). The outcome is a Plan ready to
//   commit, or the reason it is rejected: not converged; cancelled; the closed-loop flight lost tracking or missed
//   the end attitude; the mesh check failed (when run); a TCOPM whose flown path still has a rate SSV (the one thing
//   a TCOPM promises); or a start that is no longer ahead when the plan is ready. A predicted SSV of an OPM is not
//   a rejection: the plan is published with it and the thermal monitor raises the predicted alarms (as for an
//   eigenaxis plan), so the operator sees them before execution and may abort.
// - Start time: the sim clock keeps running during the solve (lockstep: ~100 sim s per wall second). `now` is
//   resolved by maneuver::resolve() to now + OptimalOptions::now_lead_s; if the plan is ready later than its start
//   minus ready_margin_s, a `now` request is re-timed once — warm re-plan at (sim time then) + the sim time the
//   first solve took + the margin — and a second miss, or any miss of orbit-noon / t=S, is a rejection.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "maneuver/executive.hpp"
#include "planning/optimal/plan_screening.hpp"

namespace gnc::maneuver {

struct OptimalOptions {
  int segments = 93;                       // Hermite–Simpson segments (library default; ~1 min each for 93 min)
  int threads = 2;                         // parallel starts
  int perturbed_starts_per_direction = 1;  // 2 eigenaxis + 2 perturbed starts (the library's bench: ~1.7 s)
  planning::optimal::AttitudeEnvelope envelope;  // docs/design.md §8 defaults: tilt ≤ 45°, rate ≤ 0.2°/s relative to LVLH
  double now_lead_s = 600.0;               // `now`: start this many sim seconds after acceptance
  double ready_margin_s = 5.0;             // the plan must be committed at least this long before its start
  double max_final_error_deg = 0.5;        // closed-loop end attitude error accepted (issue 5 item 6)
  bool beta_sweep = false;                 // the service screens at the scenario's β only (gnc-analyze beta-sweep)
  bool mesh_check = false;                 // doubling the mesh re-solves at 2N: offline (gnc-analyze plan)
  double control_rate_hz = 10.0;
  double plan_sample_dt_s = 10.0;          // plan/maneuver samples
};

// A validated request, ready for a worker.
struct OptimalJob {
  ResolvedRequest request;
  planning::optimal::PlanRequest plan_request;
  std::optional<planning::optimal::WarmStart> warm;  // from a compatible previous solution
  std::string warm_from;                             // its command id
  bool retime_if_late = false;                       // `now`: may be re-timed once
};

struct OptimalOutcome {
  std::string id;
  std::optional<Plan> plan;   // set when it may fly
  std::string reason;         // why not, otherwise
  bool cancelled = false;
  bool warm = false;          // the kept solve was warm-started
  bool retimed = false;
  double solve_s = 0.0, screen_s = 0.0;  // wall clock
  int iterations = 0;
  double planned_kg = 0.0, flown_kg = 0.0, eigenaxis_kg = 0.0, final_error_deg = 0.0;
  planning::optimal::PlanRequest plan_request;  // as solved (after a re-time)
  planning::optimal::WarmStart warm_start;      // the kept solution, for the next re-plan
};

class OptimalPlanner {
 public:
  OptimalPlanner(const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris,
                 const thermal::SsvThresholds& thresholds, const OptimalOptions& options);

  const OptimalOptions& options() const { return options_; }
  // Builds the library request and validates it; attaches the warm start when compatible. Logic thread.
  std::variant<OptimalJob, std::string> prepare(const ResolvedRequest& request, bool start_is_now) const;
  // Solve + screen (worker thread; touches nothing shared). `sim_now` gives the sim time (thread-safe), `cancel`
  // stops the solve at its next iteration.
  OptimalOutcome run(const OptimalJob& job, const std::function<double()>& sim_now, const std::atomic<bool>* cancel) const;
  // Keeps a converged solution for warm re-plans. Logic thread.
  void remember(const OptimalOutcome& outcome);
  // A restarted planner's plan: the solution `x` of the transcription it was solved on (TCOPM's when `thermal`,
  // else the OPM's) for the committed request, streamed exactly as before (no solve, no screening). Returns the
  // reason when it cannot be rebuilt (e.g. `x` does not fit the transcription).
  std::variant<Plan, std::string> rebuild(const ResolvedRequest& request, bool thermal, std::vector<double> x) const;
  // A one-line description of the job for the PLANNING ack.
  std::string describe(const OptimalJob& job) const;

 private:
  struct Solved;
  Solved solve(const planning::optimal::PlanRequest& rq, const planning::optimal::WarmStart* warm,
               const std::atomic<bool>* cancel) const;

  spacecraft::SpacecraftModel model_;
  ephem::EphemerisModel ephemeris_;
  thermal::SsvThresholds thresholds_;
  OptimalOptions options_;
  struct Memory {
    std::string id;
    planning::optimal::PlanRequest request;
    planning::optimal::WarmStart warm;
  };
  std::optional<Memory> last_;
};

// Whether a warm start from `previous` suits `next`: same algorithm, end attitudes, duration and segments.
bool warm_compatible(const planning::optimal::PlanRequest& previous, const planning::optimal::PlanRequest& next);

// One planning job at a time on a worker thread. A cancelled job keeps running until its solve notices the flag
// (the next Ipopt iteration; the closed-loop screening is not interruptible); its outcome is then dropped, and a
// new job may start meanwhile on a thread of its own. The destructor cancels and joins everything.
class PlanningWorker {
 public:
  using Work = std::function<OptimalOutcome(const std::atomic<bool>* cancel)>;
  // `on_done` runs on the worker thread when a job finishes (e.g. to wake the service's loop); may be empty.
  explicit PlanningWorker(std::function<void()> on_done = {}) : on_done_(std::move(on_done)) {}
  ~PlanningWorker();
  PlanningWorker(const PlanningWorker&) = delete;
  PlanningWorker& operator=(const PlanningWorker&) = delete;

  // Starts `work` for `id`; throws std::logic_error while another job is active (not cancelled).
  void start(const std::string& id, Work work);
  // The active job's id, if any.
  std::optional<std::string> active() const;
  // Cancels the active job (its outcome will never be returned). Returns whether there was one.
  bool cancel();
  // The active job's outcome once it has finished (then it is no longer active); joins finished threads.
  std::optional<OptimalOutcome> take();

 private:
  struct Job {
    std::string id;
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    std::optional<OptimalOutcome> outcome;
    std::thread thread;
  };
  void reap();

  std::function<void()> on_done_;
  mutable std::mutex mutex_;
  std::shared_ptr<Job> active_;
  std::vector<std::shared_ptr<Job>> retired_;
};

}  // namespace gnc::maneuver
