#pragma once
// The planner's executive: what the vehicle is told to do at every control tick. Holds an LVLH attitude, or
// flies a committed plan from its start to its end and then holds the final attitude (docs/design.md §8, §11).
// A hold is the degenerate eigenaxis maneuver (angle 0): its reference carries the inverse-dynamics
// feed-forward of holding in LVLH against gravity gradient and aero.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "maneuver/request.hpp"
#include "maneuver/screening.hpp"
#include "planning/eigenaxis.hpp"
#include "planning/optimal/optimal_plan.hpp"

namespace gnc::maneuver {

struct Plan {
  ResolvedRequest request;
  std::function<planning::ReferencePoint(double t_s)> reference;  // eigenaxis or optimal path, [t0, tf]
  trajectory::Trajectory samples;  // the planned path every sample_dt (plan message, screening)
  Screening screening;
  std::string detail;              // how it was planned (optimal: solver and closed-loop figures), one line
  std::shared_ptr<const planning::optimal::OptimalPlan> optimal;  // OPM/TCOPM: the solution (what a restart rebuilds)
  double t0_s() const { return request.t0_s; }
  double tf_s() const { return request.t0_s + request.duration_s; }
};

enum class EventKind { kStarted, kCompleted };
struct Event {
  EventKind kind;
  std::string id;
};

struct TickReference {
  planning::ReferencePoint reference;
  std::string context_id;  // the maneuver or hold being flown
  bool maneuvering = false;
  std::vector<Event> events;
};

struct ExecutiveOptions {
  double control_dt_s = 0.1;
  double plan_sample_dt_s = 10.0;
  Envelope envelope;
};

class Executive {
 public:
  Executive(const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris, const thermal::SsvThresholds& thresholds,
            const math::Quat& initial_q_B_L, std::string initial_id, const ExecutiveOptions& options);

  // Eigenaxis: validates, plans and screens; changes nothing. Returns the reason when it cannot be flown.
  // (OPM/TCOPM are planned off the logic thread by OptimalPlanner and committed here.)
  std::variant<Plan, std::string> plan(const ManeuverRequest& request, double t_now_s) const;
  // The maneuver being planned (optimal, in a worker), waiting for its start or flying, if any.
  std::optional<std::string> busy() const;
  std::string busy_reason() const;  // why a new maneuver or hold is refused (empty when not busy)
  // The maneuver being planned, if any. While planning, the executive keeps flying its hold; hold() and a second
  // maneuver are refused (busy); abort() ends the planning and returns its id (the caller cancels the solve).
  const std::optional<std::string>& planning() const { return planning_; }
  void begin_planning(const std::string& id);  // throws std::logic_error when busy
  void end_planning();
  // Schedules a plan from plan() or the optimal planner; it starts at its t0 (throws std::logic_error when busy).
  void commit(Plan plan);
  // Holds `attitude` (default: the current reference attitude) from the next tick; returns the reason when
  // refused (a maneuver is in progress; the target is more than the envelope's tolerance away).
  std::optional<std::string> hold(const std::string& id, const std::string& attitude, double t_now_s);
  // Stops the pending or flying maneuver and holds the reference attitude of now. Returns its id, or the
  // reason when there is nothing to abort.
  std::variant<std::string, std::string> abort(const std::string& id, double t_now_s);

  TickReference at_tick(double t_s);

  // What a restarted planner needs to resume exactly: the hold (attitude, its start, the context id) and whether
  // the committed plan has started. The plan itself is rebuilt by the caller (eigenaxis_plan_for / the optimal
  // planner) and handed to restore().
  struct Snapshot {
    math::Quat hold_q_B_L = math::Quat::Identity();
    double hold_t0_s = 0.0;
    std::string context_id;
    bool started = false;
  };
  Snapshot snapshot() const { return {hold_q_B_L_, hold_t0_s_, context_id_, started_}; }
  void restore(const Snapshot& snapshot, std::optional<Plan> plan);
  // The plan's reference path for an eigenaxis request (what plan() flies), without validation or screening.
  Plan eigenaxis_plan_for(const ResolvedRequest& request) const;
  // Ends the pending or flying maneuver without completing it and holds `q_B_L` (the measured attitude) from
  // t_now_s under `id`; returns the ended maneuver's id, if there was one.
  std::optional<std::string> end_and_hold(const math::Quat& q_B_L, double t_now_s, const std::string& id);
  const std::optional<Plan>& plan_in_progress() const { return plan_; }
  // The attitude the vehicle is told to hold now (the start of a maneuver unless --from says otherwise).
  const math::Quat& current_q_B_L() const { return hold_q_B_L_; }

 private:
  void hold_at(const math::Quat& q_B_L, double t_s, std::string id);

  spacecraft::SpacecraftModel model_;
  ephem::EphemerisModel ephemeris_;
  thermal::SsvThresholds thresholds_;
  ExecutiveOptions options_;
  std::optional<Plan> plan_;
  std::optional<std::string> planning_;
  bool started_ = false;
  std::unique_ptr<planning::EigenaxisManeuver> hold_;
  math::Quat hold_q_B_L_;
  double hold_t0_s_ = 0.0;
  std::string context_id_;
  planning::ReferencePoint last_;
};

}  // namespace gnc::maneuver
